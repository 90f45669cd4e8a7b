"""The tracking layer: lateral MPC + longitudinal preview PI on a reference trajectory.

The MPC's 2-DOF model is linearised at small heading, so its reference is expressed
in a frame aligned with the planned path at the ego: origin at the ego's centre of
gravity, x along the path's heading there. That frame is valid at any global
heading, on any curve.

Recovery from a large error (issue 12; tests/test_tracker_recovery.py). Two things keep
the linear MPC in the regime it was tuned for:

- Steering bounded by friction: |delta| <= ``bicycle.friction_steer_limit`` at the
  current speed for ``mpc.steer_friction_share`` of what the friction circle leaves
  beside the longitudinal force applied, sqrt((mu g)^2 - (F_x / m)^2) (the actuator's
  ``max_steer`` still bounds it). Without it the MPC, whose linear tyres have no
  friction limit, asks for 0.5 rad at 30 m/s from a 2 m / 0.3 rad error and spins the
  car; bounded at mu g alone, three cars braking at the emergency layer's mu g while
  they steered back out of an abandoned lane change spun at 12-21 m/s (SUMO's ramp,
  50 % driven, seed 1; none with the circle).
- A saturated lateral error: the MPC sees the path's offset e as E tanh(e / E),
  E = ``mpc.approach_lateral_error``: within 3 % of e up to 0.3 E, never more than E.
  From further off the ego closes in at the bounded heading with which the MPC closes
  ~E, and straightens out smoothly as the seen error starts to fall, instead of diving
  at the steering bound and overshooting; nor does a current error beyond the soft
  bound ``max_lateral_error`` put the slack in charge.

Tight turns at low speed (issue 12, point 8; tests/test_tracker.py). Two things make
the MPC's reference one its model can follow exactly in a steady turn:

- The heading reference is the yaw of a car whose centre of gravity follows the path:
  the path's heading less the steady-state body slip ``bicycle.steady_state_sideslip``
  at the path's curvature, (l_r - m l_f v^2 / (C_r L)) kappa. At the CG the velocity,
  not the nose, points along the path; on a 7 m urban turn at 4 m/s the nose lies
  0.22 rad behind it. Asked for the path's own heading, the MPC weighed that heading
  error (q_heading) against the lateral one and cut the corner: the ego lagged its path
  by 0.6-0.7 m (heading error 0.2 rad) with the steering well inside its limits. A
  curvature feed-forward of the steering is not needed: the MPC penalises steering
  increments only, so it holds any steady steer at no cost, and it previews the turn
  through its reference; what was missing was a reference consistent with the turn.
- Below ``mpc.min_speed`` the model runs at the floor u, faster than the car (v_x), and
  its reference is sampled at the distances u covers, so it plans in distance. Its
  initial lateral velocity and yaw rate are scaled by u / v_x: the model starts from the
  car's own body slip v_y / v_x and path curvature r / v_x, not from a slip too small by
  v_x / u, which it read as a drift out of the turn (0.16 instead of 0.11 m off the path
  on that turn at 3 m/s). The scaled state is the car's path, travelled faster: a steady
  turn's steer at the floor differs from the car's by the understeer term only (< 2 %
  at 3-5 m/s). Lowering the floor instead would break the forward-Euler model
  (tests/test_bicycle.py); a longer ``horizon``, a smaller ``r_steer_rate`` or a lower
  ``min_speed`` alone did not help.

The slip is taken at the car's speed v_x (where its nose will point), the scale is
capped at u / ``_SCALE_FLOOR_SPEED`` when pulling away.

Fallback (a failed or non-finite MPC solve, or a non-finite speed command): the MPC
holds the previous steering command within its limits, and the longitudinal command
brakes at ``fallback.brake_decel``; the tick is counted in ``failures``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sumo_apf.config import (
    GRAVITY,
    LateralMpcParams,
    LongitudinalParams,
    QpParams,
    SimConfig,
    VehicleParams,
)
from sumo_apf.control.bicycle import friction_steer_limit, steady_state_sideslip
from sumo_apf.control.longitudinal import LongitudinalCommand, PreviewPi
from sumo_apf.control.mpc import LateralCommand, LateralMpc, LateralProblem
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.reference import ReferenceTrajectory
from sumo_apf.vehicle import ActuatorCommand, PlantState


def wrap_angle(a):
    """[rad] angle wrapped to (-pi, pi]."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


_HERE = ("d", "x", "y", "yaw", "speed")  # reference channels at the ego's s
_AHEAD = ("x", "y", "yaw", "curvature")  # channels the MPC needs along its horizon
_SPEED = ("speed",)
_TWO_PI = 2 * math.pi
# [m/s] the speed below which the model's rates stop being scaled up (see the docstring):
# the scale u / v_x stays finite (<= 10 at the default min_speed) when pulling away
_SCALE_FLOOR_SPEED = 0.5


def _wrap(a: float) -> float:
    """``wrap_angle`` of one float."""
    return (a + math.pi) % _TWO_PI - math.pi


@dataclass(frozen=True)
class TrackingStep:
    command: ActuatorCommand
    lateral: LateralCommand
    longitudinal: LongitudinalCommand
    ref_x: float  # [m] reference point at the ego's s
    ref_y: float
    ref_yaw: float  # [rad]
    ref_d: float  # [m]
    ref_speed: float  # [m/s]
    lateral_error: float  # [m] d_ego - d_ref (positive: ego left of its reference)
    heading_error: float  # [rad] yaw_ego - yaw_ref, wrapped

    @property
    def ok(self) -> bool:
        return self.lateral.ok


class Tracker:
    """The lateral MPC and the preview PI on one reference line, every ``dt`` [s]; a
    failed MPC tick holds the steering and brakes at ``brake_decel`` [m/s^2]."""

    def __init__(
        self, line: ReferenceLine, vehicle: VehicleParams, mpc: LateralMpcParams,
        longitudinal: LongitudinalParams, dt: float, brake_decel: float,
        qp: QpParams | None = None,
    ) -> None:  # fmt: skip
        self.line = line
        self.vehicle, self.params, self.dt, self.brake_decel = vehicle, mpc, dt, brake_decel
        self.mpc = LateralMpc(vehicle, mpc, dt, qp=qp)
        self.pi = PreviewPi(vehicle, longitudinal, dt)
        self._steps = np.arange(1, mpc.horizon + 1) * dt
        self._steer_cmd = 0.0
        self.failures = 0
        self._grip = vehicle.friction * GRAVITY  # [m/s^2] the friction circle's radius

    @classmethod
    def of(cls, cfg: SimConfig, line: ReferenceLine) -> Tracker:
        """The tracker a run's configuration asks for."""
        return cls(line, cfg.vehicle, cfg.mpc, cfg.longitudinal, cfg.timing.controller_dt,
                   cfg.fallback.brake_decel, cfg.qp)  # fmt: skip

    def _lateral_grip(self, state: PlantState) -> float:
        """[m/s^2] the steady lateral acceleration the steering bound allows: a share of
        what the friction circle leaves beside the longitudinal force the car applies."""
        along = state.force / self.vehicle.mass
        left = math.sqrt(max(self._grip * self._grip - along * along, 0.0))
        return self.params.steer_friction_share * left

    def step(self, state: PlantState, s: float, d: float, ref: ReferenceTrajectory) -> TrackingStep:
        """One controller tick for the ego at Frenet (s, d) with plant state ``state``."""
        ref_d, ref_x, ref_y, theta, ref_speed = ref.sample_at(s, _HERE)
        kappa = self.line.curvature_at(s)
        # Along the reference line the ego covers ds = v dt / (1 - kappa d).
        stretch = 1.0 / max(1.0 - kappa * d, 0.5)
        u = max(state.vx, self.params.min_speed)
        # below min_speed the model runs faster than the car: its rates scaled to match the
        # car's path angles (v_y / v_x, r / v_x) at the model's speed (module docstring)
        time_scale = u / max(state.vx, _SCALE_FLOOR_SPEED)
        ax, ay, ayaw, akappa = ref.sample_channels(s + u * stretch * self._steps, _AHEAD)
        c, sn = math.cos(theta), math.sin(theta)
        dx, dy = ax - state.x, ay - state.y
        heading_error = _wrap(state.yaw - theta)
        # The path's offset from the ego in the local frame, as the MPC sees it:
        # E tanh(offset / E), the offset itself when small, below E when large.
        offset = -sn * (ref_x - state.x) + c * (ref_y - state.y)
        bound = self.params.approach_lateral_error
        seen = bound * math.tanh(offset / bound)
        problem = LateralProblem(
            speed=state.vx,
            vy=state.vy * time_scale,
            yaw_rate=state.yaw_rate * time_scale,
            heading=heading_error,
            lateral=offset - seen,
            steer=self._steer_cmd,
            y_ref=-sn * dx + c * dy,
            # the yaw of a car whose CG follows the path: its heading less the body slip
            psi_ref=wrap_angle(ayaw - theta)
            - steady_state_sideslip(self.vehicle, state.vx, akappa),
            steer_limit=friction_steer_limit(self.vehicle, state.vx, self._lateral_grip(state)),
        )
        lateral = self.mpc.step(problem)
        self._steer_cmd = lateral.steer

        preview = self.pi.preview_distance(state.vx)
        (v_preview,) = ref.sample_at(s + preview * stretch, _SPEED)
        longitudinal = self.pi.step(state.vx, state.ax, v_preview)
        force = longitudinal.force
        if not (lateral.ok and math.isfinite(force)):
            # Fallback: brake at a comfortable rate (net of the road load) until solves recover.
            self.failures += 1
            brake = (
                self.pi.resistance(state.vx, 0.0)
                - self.vehicle.mass * self.brake_decel
            )
            force = min(force, brake) if math.isfinite(force) else brake
            self.pi.reset()
        return TrackingStep(
            command=ActuatorCommand(steer=lateral.steer, force=force),
            lateral=lateral,
            longitudinal=longitudinal,
            ref_x=ref_x,
            ref_y=ref_y,
            ref_yaw=theta,
            ref_d=ref_d,
            ref_speed=ref_speed,
            lateral_error=d - ref_d,
            heading_error=heading_error,
        )
