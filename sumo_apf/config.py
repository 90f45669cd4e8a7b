"""Every parameter of the ego stack, with its unit and where its value came from.

Frozen dataclasses, one per component. ``SimConfig`` gathers them; ``with_overrides``
applies dotted-path overrides (``"mpc.q_lateral": 5.0``) and validates the result.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

from sumo_apf.errors import ConfigError

# the planners a run may use (--planner, a scenario's or a study's planner)
PLANNER_NAMES = ("apf", "standard", "sumo", "lane-keep")

GRAVITY = 9.81  # [m/s^2]
AIR_DENSITY = 1.206  # [kg/m^3] at 20 degC, sea level


@dataclass(frozen=True)
class VehicleParams:
    """A mid-size passenger car (D-segment sedan, ~1.6 t, front-engined proportions).

    The paper's Table 2 (CarSim vehicle) is missing from the text; these values are
    typical of a mid-size sedan (e.g. CarSim's D-class sedan and published data for
    cars such as the VW Passat / Toyota Camry).
    """

    mass: float = 1600.0  # [kg] curb mass + driver
    yaw_inertia: float = 2900.0  # [kg m^2] Iz, ~ m * 0.9 * lf * lr
    lf: float = 1.20  # [m] CG to front axle
    lr: float = 1.65  # [m] CG to rear axle (wheelbase 2.85 m)
    length: float = 4.85  # [m] bumper to bumper
    width: float = 1.85  # [m]
    front_overhang: float = 0.95  # [m] front axle to front bumper
    cg_height: float = 0.55  # [m]
    cornering_stiffness_front: float = 120_000.0  # [N/rad] C_f, both front tyres
    cornering_stiffness_rear: float = 135_000.0  # [N/rad] C_r, both rear tyres (understeer)
    friction: float = 0.9  # [-] tyre-road friction coefficient mu, dry asphalt
    rolling_resistance: float = 0.012  # [-] f in eq 33, passenger tyre on asphalt
    drag_coefficient: float = 0.29  # [-] C_d in eq 33
    frontal_area: float = 2.25  # [m^2] A in eq 33
    # [rad] road-wheel angle limit (bicycle model, ~34 deg): the turning circle of the
    # cars above, 11.4 m kerb to kerb (0.50 rad would be 13.3 m, a large van's)
    max_steer: float = 0.60
    max_steer_rate: float = 0.60  # [rad/s] road-wheel rate limit of the steering actuator
    steer_time_constant: float = 0.05  # [s] first-order lag of the steering actuator
    max_drive_force: float = 6400.0  # [N] ~4 m/s^2 at low speed (four in-wheel motors)
    max_drive_power: float = 150_000.0  # [W] motor power limit
    max_brake_force: float = 14_000.0  # [N] ~0.9 g, friction-limited anyway
    force_time_constant: float = 0.08  # [s] first-order lag of motors and brakes
    front_drive_share: float = 0.5  # [-] share of drive force on the front axle (4 motors)

    @property
    def wheelbase(self) -> float:
        """[m] lf + lr."""
        return self.lf + self.lr

    @property
    def cg_to_front(self) -> float:
        """[m] distance from CG to the front bumper (SUMO's vehicle position)."""
        return self.lf + self.front_overhang

    @property
    def cg_to_rear(self) -> float:
        """[m] distance from CG to the rear bumper."""
        return self.length - self.cg_to_front


@dataclass(frozen=True)
class PlantParams:
    """Numerical settings of the nonlinear ego plant (not the paper's; ours)."""

    kinematic_blend_low: float = 1.0  # [m/s] below: purely kinematic single-track model
    kinematic_blend_high: float = 3.0  # [m/s] above: purely dynamic model with tyres
    tyre_shape: float = 1.3  # [-] magic-formula C, typical lateral value for car tyres
    tyre_curvature: float = -1.0  # [-] magic-formula E: lateral force peaks at ~6-9 deg slip
    # (E = 0.97 is the usual longitudinal value; with C = 1.3 it gives no peak below 90 deg)


@dataclass(frozen=True)
class LateralMpcParams:
    """Lateral MPC of eqs 28-30 on the linear 2-DOF model.

    Weights tuned in closed loop (tests/test_mpc.py) at 10-30 m/s, with and without a
    50-80 ms steering lag the MPC does not model; the paper gives no values.
    """

    horizon: int = 35  # [-] N_p prediction steps (0.7 s at 20 ms); longer = robust to lag
    control_horizon: int = 5  # [-] N_c input moves; fewer moves = smoother, robust to lag
    q_lateral: float = 10.0  # [1/m^2] weight on lateral position error Y - Y_ref
    q_heading: float = 80.0  # [1/rad^2] weight on heading error; damps the Y response
    r_steer_rate: float = 500.0  # [1/rad^2] weight on (Delta u)^2; less = faster but lag-prone
    slack_weight: float = 1.0e5  # [-] rho on the squared slack epsilon
    max_lateral_error: float = 1.0  # [m] soft bound |Y - Y_ref|
    max_heading_error: float = 0.3  # [rad] soft bound |psi - psi_ref|
    min_speed: float = 5.0  # [m/s] model speed floor; Euler at 20 ms is non-monotone below ~4.3
    # [-] of mu g the steering bound allows in a steady turn (bicycle.friction_steer_limit):
    # above the planner's 0.8 (ApfParams.lateral_accel_share) so a planned path stays trackable
    steer_friction_share: float = 0.9
    # [m] E: the tracker hands the MPC a lateral error e as E tanh(e / E), so from far off
    # it closes in at a bounded heading instead of diving at the steering bound (overshoot)
    approach_lateral_error: float = 1.0


@dataclass(frozen=True)
class LongitudinalParams:
    """Preview PI speed controller of eqs 31-33."""

    preview_time: float = 1.0  # [s] preview distance L = max(min, v * time) (eq 31)
    min_preview_distance: float = 5.0  # [m]
    kp: float = 0.6  # [-] proportional gain on the acceleration error
    ki: float = 0.4  # [1/s] integral gain on the acceleration error
    max_accel: float = 3.0  # [m/s^2] comfort limit of the demanded acceleration
    max_decel: float = 8.0  # [m/s^2] limit of the demanded deceleration (positive)
    integral_limit: float = 2.0  # [m/s^2] clamp of K_I * integral (anti-windup)
    stop_speed: float = 0.3  # [m/s] v_ref at or below this is a stop request (eq 31 never stops)
    stop_decel: float = 1.0  # [m/s^2] least deceleration of a stop request; also the hold brake
    standstill_speed: float = 0.05  # [m/s] below this a stop request holds the car at rest


@dataclass(frozen=True)
class FallbackParams:
    """What the tracker does when a QP fails (documented in README)."""

    brake_decel: float = 3.0  # [m/s^2] comfortable braking while the MPC is failing


@dataclass(frozen=True)
class ApfParams:
    """Hazard model (eqs 5-11) and gradient-descent path (eqs 12-14).

    The paper gives no values; each default is chosen so that the GDM lane-change path
    is smooth at 70 km/h and clears the obstacle (see tests/test_apf.py, test_gdm.py).
    """

    lane_line_height: float = 0.4  # [-] P_m; holds a path in lane against P_A unless A(s) < 3 %
    time_headway: float = 1.5  # [s] t_h of eq 10, a common ACC time gap
    standstill_distance: float = 5.0  # [m] d_0 of eq 10, a queueing gap
    barrier_range: float = 60.0  # [m] S_t of eq 8: above S_d (42.5 m) up to 25 m/s
    attraction_offset: float = 40.0  # [m] S_s of eq 9: aim 20 m past TO, room to settle
    repulsion_threshold: float = 0.1  # [-] P_t of eq 11: field cut off where G = 2 P_t = 0.2
    repulsion_s: float = 0.005  # [1/m^2] c_1: cut-off 18 m along s, inside S_d at 70 km/h
    repulsion_d: float = 0.3  # [1/m^2] c_2: cut-off 2.3 m across = half widths + 0.5 m
    step_length: float = 0.5  # [m] gamma of eq 14: half the smoothed path's grid
    max_steps: int = 600  # [-] GDM iterations at most; a TO at 120 m needs ~290
    attraction_scale: float = 100.0  # [m] divisor of eq 9, the paper's value
    min_barrier_ramp: float = 10.0  # [m] S_t - S_d at least, i.e. above 30 m/s
    edge_wall_gain: float = 10.0  # [1/m^2] k_w: beats P_O's steepest push (0.52) 2.6 cm out
    min_forward_share: float = 0.1  # [-] eta, F_s >= eta |F|: >= 5 cm forward per GDM step
    settle_tolerance: float = 0.05  # [m] GDM stops this close to the target centre
    path_spacing: float = 1.0  # [m] grid of the smoothed path, the tracker's reference spacing
    settle_length: float = 30.0  # [m] straight tail after the raw path, ~1.5 s at 70 km/h
    smoothing_time: float = 0.8  # [s] tau, l = v tau: scenario 1 peaks at 1.9 m/s^2 lateral
    min_smoothing_length: float = 10.0  # [m] l at low speed, a car's length scale
    lateral_accel_share: float = 0.8  # [-] of mu g (eq 16) the path may use; tracking margin
    lateral_clearance: float = 0.5  # [m] footprint gap kept to each obstacle passed


@dataclass(frozen=True)
class SpeedPlanParams:
    """Lane-change speed QP (eqs 15-20) and car-following MPC (eqs 21-23).

    The paper gives no values; each is chosen in tests/test_speed.py (closed loop at
    50 ms re-planning, point-mass ego). Decelerations are stored as positive numbers.
    """

    dt: float = 0.1  # [s] prediction step of both speed planners (2 planner periods)
    horizon: int = 50  # [-] prediction steps (5 s): covers a 70 km/h lane change, >> 1 s preview
    max_speed: float = 36.0  # [m/s] absolute speed cap of both planners (~130 km/h motorway)
    # ---- lane-change QP (eqs 15-20)
    lc_weight_speed: float = 1.0  # [s^2/m^2] omega_v on (v - v_0)^2: keep the speed constant
    lc_weight_jerk: float = 20.0  # [s^4/m^2] omega_Da on (a_k - a_k-1)^2: ~comfortable jerk
    lc_max_accel: float = 2.0  # [m/s^2] a_max of a lane change: comfort, not performance
    lc_max_decel: float = 3.0  # [m/s^2] -a_min: a change that needs harder braking is not begun
    lc_min_speed: float = 0.0  # [m/s] v_min: the ego may slow but never reverse
    lc_slip_window_accel: float = 0.25  # [m/s^2] eq 16 uses max kappa over s_bar +- a t^2/2
    lc_slip_refinements: int = 2  # [-] re-solves with kappa at the planned s if eq 16 breaks
    # ---- car-following MPC (eqs 21-23)
    cf_control_horizon: int = 20  # [-] N_c moves (2 s), a held after; 50 gave the same loop
    cf_weight_clearance: float = 0.1  # [1/m^2] omega_Dd on (ds - S_d)^2: 70->50 km/h in ~11 s
    cf_weight_speed: float = 0.5  # [s^2/m^2] omega_Dv on (v_obs - v_h)^2: more = slow creep to stop
    cf_weight_jerk: float = 200.0  # [s^4/m^2] omega_Da on (Delta a_h)^2: cut-in brakes <= 2.5
    cf_max_jerk: float = 10.0  # [m/s^3] |Delta a_h| <= this * dt: brake build-up ~0.5 s to -5
    cf_ttc: float = 2.5  # [s] TTC of eq 22: ds >= TTC (v_h - v_obs), a usual warning TTC
    cf_min_gap: float = 3.0  # [m] ds_s of eq 22, below d_0 so the standstill gap satisfies it
    cf_max_clearance_shortfall: float = 100.0  # [m] -Delta ds_min; envelope, ds_s binds first
    cf_max_clearance_excess: float = 1000.0  # [m] Delta ds_max; envelope, never binds
    cf_max_speed_error: float = 40.0  # [m/s] -Delta v_min (ego faster); envelope, v_max binds first
    cf_slack_weight: float = 1.0e5  # [1/m^2] rho on eps^2 (eps in metres of gap)
    cf_slack_linear_weight: float = 1.0e4  # [1/m] linear rho on eps: exact penalty
    cf_slack_speed_scale: float = 0.1  # [1/s] v_h <= v_max relaxes by this * eps [m/s]
    cf_slack_ttc_scale: float = 5.0  # [-] TTC row relaxes by this * eps: advisory vs ds_s
    cf_overspeed_decel: float = 2.0  # [m/s^2] above v_desired: slow down at this, comfortably


@dataclass(frozen=True)
class StrategyParams:
    """The lane-change strategy of the paper's Fig. 5."""

    target_horizon: float = 120.0  # [m] D_t: a slower leader nearer than this is a TO
    slower_margin: float = 1.0  # [m/s] "slower" = below the desired speed by more than this
    change_done_tolerance: float = 0.2  # [m] the change ends this close to the target centre
    # [m] further than this from its committed path, the ego re-plans from where it is
    # (a quarter lane: the tracker holds 0.1 m, a path left by more is no longer followed)
    replan_deviation: float = 1.0
    passing_sides: str = "left,right"  # sides tried in order: "left", "right" or both
    leader_range: float = 150.0  # [m] vehicles ahead in the lane nearer than this are followed
    plan_length: float = 150.0  # [m] length of the reference handed to the tracker
    # Gap acceptance for the target lane's follower (``planning/gap_acceptance.py``): it
    # must be able to stay g_0 behind the ego braking at b after tau, the MOBIL / LC2013
    # safe-gap criterion. b: a comfortable braking (MOBIL's b_safe ~4, SUMO's passenger
    # decel 4.5 m/s^2 is its normal maximum); tau: SUMO's default driver tau; g_0: SUMO's
    # default minGap.
    follower_decel: float = 3.0  # [m/s^2] b
    follower_reaction_time: float = 1.0  # [s] tau
    follower_min_gap: float = 2.5  # [m] g_0
    # [s] after no change to a TO was feasible, the next try comes this much later (the
    # same TO; a new TO is tried at once): a driver's glance, not every 50 ms cycle. In
    # dense traffic ~97 % of tries fail and they were a third of the planner's time.
    retry_interval: float = 0.25


@dataclass(frozen=True)
class PlannerParams:
    """Obstacle prediction (``sumo_apf/prediction.py``); not the paper's, which
    places the TO where it is now ("none", the default: the paper's results unchanged)."""

    prediction: str = "none"  # "none" | "cv" | "ca" | "lane"
    horizon: float = 3.0  # [s] how far ahead a cut-in or a braking leader is foreseen


@dataclass(frozen=True)
class BaselineParams:
    """The paper's comparison method of scenario 5 (ref [21], "standard method").

    GDM over the coupled field of every obstacle in range, re-planned every cycle, and
    the optimal velocity planner of eq 34. The paper gives no values; the GDM and field
    parameters are the planner's own (ApfParams), so only the method differs.
    """

    front_range: float = 150.0  # [m] obstacles ahead nearer than this enter the field
    rear_range: float = 20.0  # [m] and those behind by less: P_O reaches ~18 m along s
    path_length: float = 100.0  # [m] GDM path ahead of the ego = S_f of a free path (~v t_f)
    dt: float = 0.1  # [s] eq 34 discretisation step (as the planner's speed QPs)
    horizon: int = 50  # [-] steps: t_f = 5 s, as the planner's speed QPs
    weight_terminal: float = 10.0  # [1/m^2] rho_1 on (S(t_f) - S_f)^2
    weight_speed: float = 0.1  # [s/m^2] rho_2 on (v - v_max)^2
    weight_accel: float = 0.4  # [s^3/m^2] rho_3 on a^2: tau = sqrt(rho_3/rho_2) = 2 s
    max_accel: float = 2.0  # [m/s^2] a_max, the lane-change QP's comfort limit
    max_decel: float = 6.0  # [m/s^2] -a_min: hard braking (~0.6 g) for a trapped path
    min_speed: float = 0.0  # [m/s] v_min: never reverse


@dataclass(frozen=True)
class QpParams:
    """Which solver takes the small dense QPs (lateral MPC, car-following MPC,
    lane-change speed QP, the standard method's eq 34); the GDM and road smoothing QPs
    are clarabel's (the standard method's path smoothing by banded solves first,
    ``band_qp``, clarabel behind them)."""

    solver: str = "daqp"  # "daqp" (falls back to clarabel on any failure) or "clarabel"


@dataclass(frozen=True)
class TimingParams:
    """The ego's own clock; every period must be an integer multiple of the plant step."""

    plant_dt: float = 0.01  # [s] nonlinear plant integration step (<= 10 ms)
    controller_dt: float = 0.02  # [s] paper: controller period 20 ms
    planner_dt: float = 0.05  # [s] paper: planner period 50 ms


@dataclass(frozen=True)
class EgoParams:
    """The ego's task."""

    desired_speed: float = 70.0 / 3.6  # [m/s] paper's scenarios: 70 km/h
    perception_range: float = 150.0  # [m] radius in which neighbours are read
    lane_keep_preview: float = 60.0  # [m] length of the lane-keeping reference ahead
    # [m/s] desired and scripted speeds may exceed the route's fastest lane limit by this
    # (SUMO's own drivers exceed limits by their speedFactor, ~10 %); more is refused
    speed_limit_margin: float = 20.0 / 3.6


@dataclass(frozen=True)
class RoadParams:
    """What the road asks of the ego's speed (``sumo_apf/planning/road_speed.py``; the
    paper's roads have no limits or tight bends, so these are a driver's, not the paper's)."""

    speed_limit_factor: float = 1.0  # [-] the desired speed never exceeds limit x this
    # [m/s^2] curves are entered at most at sqrt(this / kappa): a comfortable driver's
    # 2-3 m/s^2 (urban turns are driven at ~2-2.5, motorway ramps ~3)
    max_lateral_accel: float = 2.5
    # [m/s^2] the speed is brought down to a curve's or a lower limit's speed at this, from
    # far enough ahead; below the car-following planner's cf_overspeed_decel (2 m/s^2)
    anticipation_decel: float = 1.5
    # [s] a lane change needs about speed x this of road (the paper's changes take 4-6 s):
    # the end of a lane the route leaves stands this much earlier per further change needed
    lane_change_time: float = 5.0
    lane_end_margin: float = 1.0  # [m] the lane-end wall stands this far before the end (Apollo)
    # [m] an ego with no gap yet stops this far before its lane-end wall: the room a change
    # from standstill needs (two arcs of the car's tightest turn across a 3.2 m lane take
    # 7.5 m, plus the path smoothing's spread); 3 m left it no path at all
    lane_end_wait_room: float = 12.0
    # [-] share of vehicle.max_steer_rate a bend's entry may need at the planned speed
    steer_rate_share: float = 0.5
    # [-] the reference line bends at most this share of the car's tightest turn
    # (tan(max_steer) / wheelbase) where the smoothing box allows: room to correct errors;
    # grid turns: 0.9 gave 0.10 m p90 / 0.48 m max off SUMO's lanes, 0.75 in a wider
    # junction box cut the corners by 0.8 m
    steer_curvature_share: float = 0.9
    amber_decel: float = 3.0  # [m/s^2] an amber light is a stop line if this stops the ego
    # [s] time gap kept ahead of and behind the ego in a merge the road forces (the lane
    # ends): merging drivers accept 0.5-1 s; eq 10's 1.5 s both ways fits no dense flow
    merge_time_headway: float = 0.7
    merge_standstill: float = 2.0  # [m] ... plus this (SUMO's minGap is 2.5 m)
    stop_line_margin: float = 1.0  # [m] a red light's wall stands this far before the line
    # giving way at a link without right of way (planning/junction_gaps.py): the ego
    # crosses speeding up at this [m/s^2] (a driver pulling out; SUMO's cars 2.6) ...
    junction_accel: float = 1.5
    junction_gap: float = 1.0  # [s] ... with this to every foe (SUMO's jmTimegapMinor)
    # [s] within speed x this x the changes needed of its end, the ego never changes away
    # from the lanes the route needs (SUMO's LC2013 urgency scale)
    urgency_time: float = 10.0


@dataclass(frozen=True)
class EmergencyParams:
    """Emergency braking below the planner (``sumo_apf/control/emergency.py``; not the
    paper's, whose planner has no such layer)."""

    # [m/s^2] brake at the friction limit when stopping the closing before ``stop_gap``
    # needs more than this: above the car-following QP's usual braking (<= 3-4 m/s^2)
    trigger_decel: float = 4.5
    trigger_ttc: float = 1.0  # [s] ... or when the time to collision falls below this
    release_decel: float = 2.0  # [m/s^2] let go once the need is back below this
    stop_gap: float = 2.0  # [m] gap left when the closing is stopped
    lateral_margin: float = 0.3  # [m] a vehicle is in the path within half widths + this
    stop_speed: float = 0.3  # [m/s] stopped: the planner takes over again


@dataclass(frozen=True)
class MetricsParams:
    """Surrogate safety measures of ``sumo_apf/metrics.py`` (evaluation only, not the paper's)."""

    ttc_threshold: float = 3.0  # [s] TTC* of TET/TIT: the usual upper value (1.5-3 s in SSM use)
    # [s] a vehicle on another road (crossing or merging traffic) within this 2-D TTC of
    # the ego is a junction conflict: the usual 1.5 s of conflict studies
    conflict_ttc: float = 1.5
    ttc_2d_horizon: float = 10.0  # [s] 2-D constant-velocity TTC look-ahead; later = none (inf),
    # constant velocity says nothing useful about road traffic more than ~10 s ahead
    # [s] TTC threshold of SUMO's SSM device (``--ssm``): it logs an encounter only below
    # its thresholds; 0 = ttc_2d_horizon, so every encounter within our horizon is logged
    ssm_ttc_threshold: float = 0.0

    @property
    def ssm_ttc(self) -> float:
        """[s] the TTC threshold handed to SUMO's SSM device."""
        return self.ssm_ttc_threshold if self.ssm_ttc_threshold > 0 else self.ttc_2d_horizon


@dataclass(frozen=True)
class OutcomeParams:
    """When a run has failed: the ego left the road or lost control (``sumo_apf/outcome.py``).

    Evaluation, not the paper's. The off-road rule is issue 12's. The loss-of-control
    bounds follow the plant (``sumo_apf/vehicle.py``): a stable car has |r| <= mu g / v
    (the tyres' lateral force bounds v r) and, from the rear axle's kinematics
    beta = l_r r / v - alpha_r, |beta| <= l_r mu g / v^2 + the rear tyre's slip at its force
    peak (6.1 deg with the default magic formula; the front's is 9.4 deg). Past that peak
    the rear's force falls with slip: the car spins. Checked on the plant with steer
    sines of 0.04-0.2 rad at 0.3-1.5 Hz and 8-36 m/s (``tests/test_outcome.py``): runs
    that recover stay within 6.8 deg of the slip bound's base and 0.26 rad/s of mu g / v
    for 0.3 s; spins pass both by far (|beta| 47-85 deg).
    """

    off_road_lane_share: float = 0.5  # [-] of the nearest lane's width the CG lies outside
    # every lane (its centre more than half a lane beyond the road's edge), issue 12
    off_road_time: float = 1.0  # [s] ... for longer than this: a run has left the road (issue 12)
    control_time: float = 0.3  # [s] a control bound broken for longer than this: lost control;
    # 6 SUMO steps of 50 ms, so one noisy tick does not end a run; a spin takes ~1 s to develop
    side_slip_limit: float = 0.175  # [rad] 10 deg: |beta| above l_r mu g / v^2 + this is a spin;
    # the rear tyre's peak slip (6.1 deg) + 4 deg, the lower end of ESC's usual 10-12 deg
    yaw_rate_margin: float = 0.4  # [rad/s] |r| above mu g / v + this is a spin; stable sines
    # stay within 0.26 rad/s of mu g / v (beta' of a few degrees of side slip at ~1 Hz)
    speed_floor: float = 5.0  # [m/s] v in both bounds is at least this: finite at rest; below it
    # the plant is (nearly) kinematic and its side slip is the geometric l_r tan(delta) / L
    # [s] standing (below stuck_speed) longer than this, the stack's ego is stuck: SUMO's
    # --time-to-teleport default; a run whose ego waits at a lane end for a gap that never
    # comes would otherwise last until the simulation's end (none: forever)
    stuck_time: float = 300.0
    stuck_speed: float = 0.1  # [m/s]


@dataclass(frozen=True)
class PerceptionParams:
    """What the planner perceives of SUMO's traffic (``sumo_apf/sensing.py``, tracked by
    ``sumo_apf/tracking.py``). Not the paper's: it assumes perfect, instant perception,
    which is the default here (every option off: the planner gets SUMO's truth). The
    detection range stays ``ego.perception_range``.
    """

    position_sigma: float = 0.0  # [m] Gaussian noise on x and on y (each axis, world frame)
    speed_sigma: float = 0.0  # [m/s] Gaussian noise on the speed
    heading_sigma: float = 0.0  # [rad] Gaussian noise on the heading
    # [s] 0: white noise (independent each SUMO step); > 0: first-order Gauss-Markov
    # noise per vehicle and channel with this correlation time (same standard deviation)
    correlation_time: float = 0.0
    latency: float = 0.0  # [s] the planner sees the world this late (whole SUMO steps, up)
    miss_probability: float = 0.0  # [-] chance a vehicle goes undetected in a SUMO step
    field_of_view: float = 2.0 * math.pi  # [rad] full angle about the ego's heading; 2 pi: all
    occlusion: bool = False  # a nearer vehicle's footprint on the line of sight hides one

    @property
    def all_round(self) -> bool:
        """The field of view is the full circle (up to 1e-4 rad)."""
        return self.field_of_view >= 2.0 * math.pi - _FULL_CIRCLE_TOLERANCE

    @property
    def enabled(self) -> bool:
        """Any option on: the planner gets perceived, tracked states, not SUMO's truth."""
        return (
            self.position_sigma > 0 or self.speed_sigma > 0 or self.heading_sigma > 0
            or self.latency > 0 or self.miss_probability > 0 or not self.all_round
            or self.occlusion
        )  # fmt: skip


_FULL_CIRCLE_TOLERANCE = 1e-4  # [rad] a field of view this close to 2 pi is all round


@dataclass(frozen=True)
class SimConfig:
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    plant: PlantParams = field(default_factory=PlantParams)
    mpc: LateralMpcParams = field(default_factory=LateralMpcParams)
    longitudinal: LongitudinalParams = field(default_factory=LongitudinalParams)
    fallback: FallbackParams = field(default_factory=FallbackParams)
    apf: ApfParams = field(default_factory=ApfParams)
    speed: SpeedPlanParams = field(default_factory=SpeedPlanParams)
    strategy: StrategyParams = field(default_factory=StrategyParams)
    planner: PlannerParams = field(default_factory=PlannerParams)
    road: RoadParams = field(default_factory=RoadParams)
    emergency: EmergencyParams = field(default_factory=EmergencyParams)
    metrics: MetricsParams = field(default_factory=MetricsParams)
    outcome: OutcomeParams = field(default_factory=OutcomeParams)
    perception: PerceptionParams = field(default_factory=PerceptionParams)
    baseline: BaselineParams = field(default_factory=BaselineParams)
    qp: QpParams = field(default_factory=QpParams)
    timing: TimingParams = field(default_factory=TimingParams)
    ego: EgoParams = field(default_factory=EgoParams)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def periods_in_plant_steps(timing: TimingParams, sumo_step: float) -> dict[str, int]:
    """Each period as a whole number of plant steps; refuses periods that do not divide.

    Returns {"controller": n, "planner": n, "sumo": n}.
    """
    if timing.plant_dt <= 0 or timing.plant_dt > 0.01 + 1e-12:
        raise ConfigError(f"timing.plant_dt = {timing.plant_dt} s: expected 0 < plant_dt <= 0.01 s")
    out = {}
    for name, period in (
        ("controller", timing.controller_dt),
        ("planner", timing.planner_dt),
        ("sumo", sumo_step),
    ):
        ratio = period / timing.plant_dt
        n = round(ratio)
        if n < 1 or abs(ratio - n) > 1e-6:
            key = "SUMO step length" if name == "sumo" else f"timing.{name}_dt"
            raise ConfigError(
                f"{key} = {period} s is not a whole multiple of timing.plant_dt = "
                f"{timing.plant_dt} s"
            )
        out[name] = n
    return out


_SIGNED = {"plant.tyre_curvature"}  # the only parameters that may be negative


def _validate(cfg: SimConfig) -> None:
    """Refuse impossible values: non-finite numbers, non-positive sizes, negative weights."""
    for section in dataclasses.fields(cfg):
        obj = getattr(cfg, section.name)
        for f in dataclasses.fields(obj):
            value = getattr(obj, f.name)
            key = f"{section.name}.{f.name}"
            if isinstance(value, str):
                continue
            if not math.isfinite(value):
                raise ConfigError(f"{key} = {value}: expected a finite number")
            if value < 0 and key not in _SIGNED:
                raise ConfigError(f"{key} = {value}: expected a value >= 0")
    positive = {
        "vehicle": (
            "mass",
            "yaw_inertia",
            "lf",
            "lr",
            "length",
            "width",
            "friction",
            "max_steer",
            "max_steer_rate",
            "max_drive_force",
            "max_brake_force",
        ),
        "mpc": ("horizon", "control_horizon", "min_speed", "approach_lateral_error"),
        # the GDM's step, its forward share and the field's scales: 0 stalls or divides
        "apf": (
            "step_length",
            "max_steps",
            "min_forward_share",
            "attraction_scale",
            "repulsion_s",
            "repulsion_d",
            "min_barrier_ramp",
            "path_spacing",
            "min_smoothing_length",
        ),
        "speed": ("dt", "horizon", "max_speed"),
        "baseline": ("path_length", "dt", "horizon"),
        "longitudinal": ("min_preview_distance", "max_accel", "max_decel"),
        "timing": ("plant_dt", "controller_dt", "planner_dt"),
        "plant": ("kinematic_blend_low",),
        "ego": ("perception_range", "lane_keep_preview"),
        "emergency": ("trigger_decel", "release_decel", "stop_speed"),
        "strategy": ("follower_decel",),
        "road": (
            "speed_limit_factor",
            "max_lateral_accel",
            "anticipation_decel",
            "lane_change_time",
            "amber_decel",
            "steer_rate_share",
            "steer_curvature_share",
            "junction_accel",
        ),
        "outcome": (
            "off_road_lane_share",
            "side_slip_limit",
            "speed_floor",
            "stuck_time",
            "stuck_speed",
        ),
    }
    for section, names in positive.items():
        for name in names:
            value = getattr(getattr(cfg, section), name)
            if value <= 0:
                raise ConfigError(f"{section}.{name} = {value}: expected a value > 0")
    for section in ("speed", "baseline"):
        if getattr(cfg, section).horizon < 2:
            raise ConfigError(
                f"{section}.horizon = {getattr(cfg, section).horizon}: expected at least 2 steps"
            )
    if cfg.mpc.control_horizon > cfg.mpc.horizon:
        raise ConfigError(
            f"mpc.control_horizon = {cfg.mpc.control_horizon} exceeds mpc.horizon = "
            f"{cfg.mpc.horizon}"
        )
    sides = cfg.strategy.passing_sides.split(",")
    if (
        not sides
        or any(side not in ("left", "right") for side in sides)
        or len(set(sides)) < len(sides)
    ):
        raise ConfigError(
            f"strategy.passing_sides = {cfg.strategy.passing_sides!r}: expected 'left', "
            "'right', 'left,right' or 'right,left'"
        )
    if cfg.planner.prediction not in ("none", "cv", "ca", "lane"):
        raise ConfigError(
            f"planner.prediction = {cfg.planner.prediction!r}: expected 'none', 'cv', 'ca' "
            "or 'lane'"
        )
    if cfg.qp.solver not in ("daqp", "clarabel"):
        raise ConfigError(f"qp.solver = {cfg.qp.solver!r}: expected 'daqp' or 'clarabel'")
    if cfg.vehicle.front_drive_share > 1:
        raise ConfigError(
            f"vehicle.front_drive_share = {cfg.vehicle.front_drive_share}: expected 0..1"
        )
    if cfg.plant.kinematic_blend_high <= cfg.plant.kinematic_blend_low:
        raise ConfigError("plant.kinematic_blend_high must exceed plant.kinematic_blend_low")
    _validate_perception(cfg.perception)
    periods_in_plant_steps(cfg.timing, cfg.timing.plant_dt)  # SUMO's step is checked at run


def _validate_perception(p: PerceptionParams) -> None:
    """Sigmas, latency and correlation time >= 0 are checked with every value above."""
    if not p.miss_probability < 1:
        raise ConfigError(
            f"perception.miss_probability = {p.miss_probability}: expected 0 <= value < 1"
        )
    if not 0 < p.field_of_view <= 2.0 * math.pi + _FULL_CIRCLE_TOLERANCE:
        raise ConfigError(
            f"perception.field_of_view = {p.field_of_view}: expected 0 < value <= 2 pi rad"
        )


def with_overrides(cfg: SimConfig, overrides: dict[str, Any]) -> SimConfig:
    """A copy of ``cfg`` with dotted-path overrides applied, e.g. {"mpc.horizon": 20}."""
    sections: dict[str, dict[str, Any]] = {}
    for path, value in overrides.items():
        section, _, name = path.partition(".")
        if not hasattr(cfg, section) or not dataclasses.is_dataclass(getattr(cfg, section)):
            raise ConfigError(f"unknown configuration section '{section}' in '{path}'")
        obj = getattr(cfg, section)
        names = {f.name: f for f in dataclasses.fields(obj)}
        if name not in names:
            raise ConfigError(
                f"unknown configuration key '{path}' (known in {section}: {', '.join(names)})"
            )
        current = getattr(obj, name)
        if isinstance(current, str):
            if not isinstance(value, str):
                raise ConfigError(f"{path} = {value!r}: expected a string")
            sections.setdefault(section, {})[name] = value
            continue
        if isinstance(current, bool):
            if not isinstance(value, bool):
                raise ConfigError(f"{path} = {value!r}: expected true or false")
            sections.setdefault(section, {})[name] = value
            continue
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{path} = {value!r}: expected a number")
        if isinstance(current, int) and not isinstance(value, int):
            if float(value).is_integer():
                value = int(value)
            else:
                raise ConfigError(f"{path} = {value!r}: expected an integer")
        sections.setdefault(section, {})[name] = type(current)(value)
    new = dataclasses.replace(
        cfg, **{s: dataclasses.replace(getattr(cfg, s), **kv) for s, kv in sections.items()}
    )
    _validate(new)
    return new


def default_config() -> SimConfig:
    cfg = SimConfig()
    _validate(cfg)
    return cfg
