"""Physics of the speed planners: the lane-change QP (eqs 15-20) and the car-following
MPC (eqs 21-23).

Closed loops use a point-mass ego that applies the first planned acceleration for one
planner period (50 ms) and stops rather than reverses; the leader is a point mass with
a constant acceleration that also stops at rest. Gaps are bumper to bumper.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.config import (
    GRAVITY,
    ApfParams,
    LongitudinalParams,
    SpeedPlanParams,
    VehicleParams,
)
from sumo_apf.planning.car_following import (
    CarFollowingMpc,
    car_following_matrices,
    leader_disturbance,
)
from sumo_apf.planning.lane_change_speed import LaneChangeSpeedPlanner, OtherVehicles
from sumo_apf.planning.speed_qp import (
    SpeedPlanEgo,
    predict_constant_accel,
    predict_one_constant_accel,
)

VEH = VehicleParams()
APF = ApfParams()
LIM = LongitudinalParams()
PARAMS = SpeedPlanParams()
EGO = SpeedPlanEgo(
    VEH.length, VEH.cg_to_front, VEH.cg_to_rear, VEH.friction * GRAVITY,
    LIM.max_accel, LIM.max_decel, APF.time_headway, APF.standstill_distance,
)  # fmt: skip
TH, D0 = APF.time_headway, APF.standstill_distance
DS_S = PARAMS.cf_min_gap  # [m]
PLANNER_DT = 0.05  # [s] re-planning period of the closed loops
KMH = 1.0 / 3.6
MU_G = VEH.friction * GRAVITY
N = PARAMS.horizon
T = PARAMS.dt * np.arange(N + 1)
A_MIN_CF = -min(LIM.max_decel, MU_G)  # [m/s^2]
A_MAX_CF = min(LIM.max_accel, MU_G)
A_MIN_LC = -min(PARAMS.lc_max_decel, LIM.max_decel)
A_MAX_LC = min(PARAMS.lc_max_accel, LIM.max_accel)
INFEASIBLE = {"PrimalInfeasible", "AlmostPrimalInfeasible"}


@pytest.fixture(scope="module")
def cf() -> CarFollowingMpc:
    return CarFollowingMpc(PARAMS, EGO)


@pytest.fixture(scope="module")
def lc() -> LaneChangeSpeedPlanner:
    return LaneChangeSpeedPlanner(PARAMS, EGO)


def _advance(v: float, a: float, dt: float) -> tuple[float, float, float]:
    """Exact point mass over dt at acceleration a, stopping at rest: (ds, v, a_eff)."""
    if a < 0.0 and v + a * dt < 0.0:
        t_stop = v / -a
        return v * t_stop + 0.5 * a * t_stop * t_stop, 0.0, 0.0
    return v * dt + 0.5 * a * dt * dt, v + a * dt, a


@dataclasses.dataclass
class Loop:
    t: np.ndarray  # [s]
    v: np.ndarray  # [m/s] ego
    a: np.ndarray  # [m/s^2] ego, applied (first planned acceleration)
    gap: np.ndarray  # [m]
    v_lead: np.ndarray  # [m/s]
    solve_time: np.ndarray  # [s]


def _follow(
    mpc: CarFollowingMpc,
    v0: float,
    gap0: float,
    v_lead0: float,
    a_lead: float,
    duration: float,
    v_desired: float = 70 * KMH,
) -> Loop:
    v, a, gap, vl = v0, 0.0, gap0, v_lead0
    rows = []
    for i in range(round(duration / PLANNER_DT)):
        al = a_lead if vl > 0.0 else 0.0
        plan = mpc.plan(v, a, gap, vl, al, v_desired)
        assert plan.ok, plan.status
        a_cmd = float(plan.a[0])
        ds_e, v, a = _advance(v, a_cmd, PLANNER_DT)
        ds_l, vl, _ = _advance(vl, al, PLANNER_DT)
        gap += ds_l - ds_e
        rows.append(((i + 1) * PLANNER_DT, v, a_cmd, gap, vl, plan.solve_time))
    return Loop(*np.array(rows).T)


# ============================================================== car-following model


@settings(max_examples=60, deadline=None)
@given(
    gap0=st.floats(5.0, 120.0),
    v_h0=st.floats(0.0, 35.0),
    v_obs0=st.floats(0.0, 35.0),
    a_obs=st.floats(-6.0, 3.0),
    a_h=st.lists(st.floats(-8.0, 3.0), min_size=N, max_size=N),
)
def test_cf_model_is_exact_for_two_point_masses(gap0, v_h0, v_obs0, a_obs, a_h):
    """Eq 21 with Dv = v_obs - v_h, "- t_h a_h dt" and the dt^2/2 terms, propagated from
    the leader's predicted profile, equals the exact motion of two point masses."""
    dt = PARAMS.dt
    a_h = np.array(a_h)
    # exact, in closed form (not recursively): the ego under piecewise-constant a_h ...
    tj = T[:-1]
    later = T[:, None] > tj[None, :]  # step j has ended by t_k
    s_h = v_h0 * T + np.sum(later * a_h * dt * (T[:, None] - tj - 0.5 * dt), axis=1)
    v_h = v_h0 + np.sum(later * a_h * dt, axis=1)
    # ... and the leader at constant a_obs until it stops
    t_s = np.minimum(T, v_obs0 / -a_obs) if a_obs < 0.0 else T
    s_o = gap0 + v_obs0 * t_s + 0.5 * a_obs * t_s**2
    v_o = v_obs0 + a_obs * t_s
    ds_exact = (s_o - s_h) - (TH * v_h + D0)
    dv_exact = v_o - v_h

    A_d, B_d = car_following_matrices(dt, TH)
    disp, v_pred = predict_constant_accel(np.array([v_obs0]), np.array([a_obs]), T)
    w = leader_disturbance(disp[0], v_pred[0], dt)
    x = np.empty((N + 1, 2))
    x[0] = [gap0 - (TH * v_h0 + D0), v_obs0 - v_h0]
    for k in range(N):
        x[k + 1] = A_d @ x[k] + B_d[:, 0] * a_h[k] + w[k]
    np.testing.assert_allclose(x[:, 0], ds_exact, atol=1e-9 * (1 + abs(gap0)) + 1e-9)
    np.testing.assert_allclose(x[:, 1], dv_exact, atol=1e-9)


def test_cf_model_disturbance_is_eq21_for_a_moving_leader():
    """A leader that keeps moving: w = [a_obs dt^2/2, a_obs dt]; the printed "+ t_h a_h dt"
    is off by 2 t_h a_h dt per step against the same exact motion."""
    dt = PARAMS.dt
    disp, v = predict_constant_accel(np.array([20.0]), np.array([-1.5]), T[:11])
    w = leader_disturbance(disp[0], v[0], dt)
    np.testing.assert_allclose(w, np.tile([-1.5 * dt * dt / 2, -1.5 * dt], (10, 1)), atol=1e-12)
    A_d, B_d = car_following_matrices(dt, TH)
    x0 = np.array([3.0, -2.0])
    a_h = 1.2
    ours = A_d @ x0 + B_d[:, 0] * a_h
    printed = np.array([x0[0] + x0[1] * dt + TH * a_h * dt, x0[1] - a_h * dt])
    exact_gap = x0[0] + x0[1] * dt - 0.5 * a_h * dt * dt  # no leader acceleration
    exact = exact_gap - TH * a_h * dt  # S_d grows by t_h a_h dt
    assert ours[0] == pytest.approx(exact, abs=1e-12)
    assert printed[0] - exact == pytest.approx(2 * TH * a_h * dt + 0.5 * a_h * dt * dt, abs=1e-12)


def test_cf_plan_is_consistent_and_within_hard_limits(cf):
    plan = cf.plan(70 * KMH, 0.5, 30.0, 50 * KMH, -1.0, 70 * KMH)
    assert plan.ok and plan.status in ("Solved", "AlmostSolved")
    assert plan.t.shape == plan.s.shape == plan.v.shape == (N + 1,) and plan.a.shape == (N,)
    dt = PARAMS.dt
    np.testing.assert_allclose(np.diff(plan.v), plan.a * dt, atol=1e-6)
    np.testing.assert_allclose(np.diff(plan.s), plan.v[:-1] * dt + 0.5 * plan.a * dt**2, atol=1e-6)
    assert plan.s[0] == 0.0 and plan.v[0] == pytest.approx(70 * KMH)
    assert np.all(plan.a >= A_MIN_CF - 1e-6) and np.all(plan.a <= A_MAX_CF + 1e-6)
    jerk = np.abs(np.diff(np.r_[0.5, plan.a]))
    assert np.all(jerk <= PARAMS.cf_max_jerk * dt + 1e-6)


# ============================================================== car-following loops


def test_cf_follows_a_slower_leader(cf):
    """Ego at 70 km/h, leader at 50 km/h 60 m ahead: settles at 50 km/h +- 1 km/h with
    the gap within 10 % of S_d, never below ds_s, braking within the limits."""
    v_lead = 50 * KMH
    loop = _follow(cf, 70 * KMH, 60.0, v_lead, 0.0, 30.0)
    s_d = TH * loop.v + D0
    assert abs(loop.v[-1] - v_lead) <= 1 * KMH
    assert abs(loop.gap[-1] - s_d[-1]) <= 0.1 * s_d[-1]
    assert loop.gap.min() >= DS_S
    assert loop.a.min() >= A_MIN_CF - 1e-9 and loop.a.max() <= A_MAX_CF + 1e-9
    assert loop.a.min() >= -1.5  # a gentle approach: the leader is far and the gap large
    # settled (both criteria) well before the end, and stays settled
    bad = (np.abs(loop.v - v_lead) > 1 * KMH) | (np.abs(loop.gap - s_d) > 0.1 * s_d)
    assert loop.t[np.flatnonzero(bad)[-1]] < 15.0
    # no undershoot of the leader's speed worth the name
    assert loop.v.min() >= v_lead - 0.05


def test_cf_stops_behind_a_leader_braking_to_rest(cf):
    """Leader at 20 m/s braking at 4 m/s^2 to a stop, 40 m ahead of an ego at 20 m/s."""
    loop = _follow(cf, 20.0, 40.0, 20.0, -4.0, 25.0)
    assert loop.gap.min() > 0.0  # no collision
    assert loop.gap.min() >= DS_S - 0.05  # soft constraint: dips by < 5 cm (none seen)
    assert loop.v[-1] < 0.05 and loop.v_lead[-1] == 0.0  # stopped ...
    assert abs(loop.gap[-1] - D0) < 0.5  # ... at about the standstill distance d_0
    assert loop.a.min() >= A_MIN_CF - 1e-9
    assert loop.a.min() >= -4.5  # it need not brake (much) harder than the leader


def test_cf_emergency_braking_leader_uses_the_full_deceleration(cf):
    """Leader braking at 8 m/s^2 from 20 m/s, only 20 m ahead: hard braking, no collision."""
    loop = _follow(cf, 20.0, 20.0, 20.0, -8.0, 12.0)
    assert loop.gap.min() >= DS_S - 0.05
    assert loop.a.min() <= -6.0 and loop.a.min() >= A_MIN_CF - 1e-9
    assert loop.v[-1] < 0.05


def test_cf_cut_in_at_the_same_speed_drops_back_gently(cf):
    """A car at the ego's speed 12 m away (S_d = 34 m): no alarm, a comfortable drop back."""
    loop = _follow(cf, 70 * KMH, 12.0, 70 * KMH, 0.0, 20.0)
    assert loop.gap.min() >= 12.0 - 1e-6
    assert loop.a.min() >= -3.0


def test_cruise_reaches_the_desired_speed(cf):
    """From 15 m/s to 70 km/h without a leader, within the acceleration limit."""
    v, a, rows = 15.0, 0.0, []
    for _ in range(round(15.0 / PLANNER_DT)):
        plan = cf.cruise(v, a, 70 * KMH)
        assert plan.ok, plan.status
        a = float(plan.a[0])
        v += a * PLANNER_DT
        rows.append((v, a))
    v_hist, a_hist = np.array(rows).T
    t = PLANNER_DT * np.arange(1, v_hist.size + 1)
    assert a_hist.max() <= A_MAX_CF + 1e-9
    assert v_hist.max() <= 70 * KMH + 0.02  # no overshoot
    reached = t[np.argmax(np.abs(v_hist - 70 * KMH) <= 1 * KMH)]
    assert reached < 7.0  # 4.4 m/s at <= 3 m/s^2 with a jerk-smooth start and finish
    assert abs(v_hist[-1] - 70 * KMH) < 0.05
    # gap=None is the same thing
    same = cf.plan(15.0, 0.0, None, v_desired=70 * KMH)
    np.testing.assert_allclose(same.a, cf.cruise(15.0, 0.0, 70 * KMH).a, atol=1e-9)


def test_cruise_above_the_desired_speed_slows_comfortably(cf):
    """25 m/s with 70 km/h desired (the ceiling of v_h is widened to a reachable
    profile, so the plan stays feasible without the slack): a comfortable slow-down."""
    v, a, a_min = 25.0, 0.0, 0.0
    for _ in range(round(8.0 / PLANNER_DT)):
        plan = cf.cruise(v, a, 70 * KMH)
        assert plan.ok
        a = float(plan.a[0])
        a_min = min(a_min, a)
        v += a * PLANNER_DT
    assert -3.0 <= a_min <= -PARAMS.cf_overspeed_decel + 0.5
    assert abs(v - 70 * KMH) < 1 * KMH


def _planned_gaps(plan, gap: float, v_lead: float) -> np.ndarray:
    """[m] the plan's predicted bumper gaps to a leader at constant speed, steps 1..N."""
    return (gap + v_lead * plan.t - plan.s)[1:]


def test_cf_safety_row_is_hard_whenever_it_can_be_met():
    """Eq 23 as the paper has it: closing at 8 m/s from 22 m (TTC 2.75 s), ds >=
    max(TTC (v_h - v_obs), ds_s) nearly binds (TTC 2.5 s); the hard rows hold at every
    step and nothing is relaxed."""
    mpc = CarFollowingMpc(PARAMS, EGO)
    plan = mpc.plan(20.0, 0.0, 22.0, 12.0, 0.0, 25.0)
    assert plan.ok and mpc.safety_relaxed == 0
    gaps, v_h = _planned_gaps(plan, 22.0, 12.0), plan.v[1:]
    need = np.maximum(PARAMS.cf_ttc * (v_h - 12.0), DS_S)
    assert np.all(gaps >= need - 1e-6)
    assert np.min(gaps - need) < 1.0  # the TTC row shapes the plan: the test tests something


def test_cf_cut_in_closer_than_the_ego_can_brake_for_relaxes_the_row_once():
    """A car cutting in 2 m ahead 8 m/s slower: the paper's QP has no solution (ds >= ds_s
    = 3 m cannot hold), so the plan is the relaxed one, braking at the limit, and it is
    counted; the next plan with room again is hard."""
    mpc = CarFollowingMpc(PARAMS, EGO)
    plan = mpc.plan(20.0, 0.0, 2.0, 12.0, 0.0, 25.0)
    assert plan.ok and mpc.safety_relaxed == 1
    assert plan.a.min() <= A_MIN_CF + 1e-6  # brakes as hard as it may
    fresh = CarFollowingMpc(PARAMS, EGO)
    again = mpc.plan(20.0, 0.0, 60.0, 12.0, 0.0, 25.0)
    assert again.ok and mpc.safety_relaxed == 1
    np.testing.assert_allclose(again.v, fresh.plan(20.0, 0.0, 60.0, 12.0, 0.0, 25.0).v,
                               atol=1e-9)  # fmt: skip


@settings(max_examples=80, deadline=None)
@given(
    v_ego=st.floats(0.0, 36.0),
    a_ego=st.floats(-9.0, 4.0),
    gap=st.one_of(st.none(), st.floats(-2.0, 200.0)),
    v_lead=st.floats(0.0, 36.0),
    a_lead=st.floats(-8.0, 3.0),
    v_des=st.floats(0.0, 36.0),
)
def test_cf_is_always_feasible_for_finite_data(cf, v_ego, a_ego, gap, v_lead, a_lead, v_des):
    plan = cf.plan(v_ego, a_ego, gap, v_lead, a_lead, v_des)
    assert plan.ok, plan.status
    assert np.all(np.isfinite(plan.v)) and np.all(np.isfinite(plan.s))
    assert np.all(plan.a >= A_MIN_CF - 1e-5) and np.all(plan.a <= A_MAX_CF + 1e-5)
    assert plan.v.min() >= -0.05  # a hard brake near rest is released, not reversed


@pytest.mark.parametrize(
    "args",
    [
        (math.nan, 0.0, 30.0, 10.0, 0.0, 20.0),
        (10.0, 0.0, math.inf, 10.0, 0.0, 20.0),
        (10.0, 0.0, 30.0, math.nan, 0.0, 20.0),
        (10.0, 0.0, 30.0, 10.0, -math.inf, 20.0),
        (10.0, 0.0, 30.0, 10.0, 0.0, math.nan),
        (10.0, math.nan, None, 0.0, 0.0, 20.0),
        ("fast", 0.0, 30.0, 10.0, 0.0, 20.0),
    ],
)
def test_cf_non_finite_input_is_refused_without_raising(cf, args):
    plan = cf.plan(*args)
    assert not plan.ok and plan.status == "NonFinite"
    assert plan.t.shape == (N + 1,) and np.all(np.isnan(plan.v))
    # and the planner still works afterwards
    assert cf.plan(10.0, 0.0, 30.0, 10.0, 0.0, 20.0).ok


# ============================================================== lane-change QP

V0 = 70 * KMH
PATH_S = np.linspace(0.0, 120.0, 121)  # [m] longer than the 5 s horizon at 70 km/h
STRAIGHT = np.zeros_like(PATH_S)


def _one(rel_s: float, speed: float, accel: float = 0.0) -> OtherVehicles:
    return OtherVehicles(np.array([rel_s]), np.array([speed]), np.array([accel]))


def test_lc_free_target_lane_keeps_the_speed(lc):
    plan = lc.plan(V0, 0.0, PATH_S, STRAIGHT, OtherVehicles.none())
    assert plan.ok and plan.status == "Solved"
    np.testing.assert_allclose(plan.v, V0, atol=1e-3)
    np.testing.assert_allclose(plan.a, 0.0, atol=1e-3)
    np.testing.assert_allclose(plan.s, V0 * T, atol=1e-2)


def test_lc_free_lane_eases_an_initial_acceleration(lc):
    plan = lc.plan(V0, -1.0, PATH_S, STRAIGHT)
    assert plan.ok
    assert plan.a[0] > -1.0 and abs(plan.a[-1]) < 0.2  # smooth return to constant speed
    assert np.all(np.abs(np.diff(plan.a)) < 0.2)


def test_lc_vehicle_alongside_is_infeasible(lc):
    plan = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(0.0, V0))
    assert not plan.ok and plan.status in INFEASIBLE
    assert np.all(np.isnan(plan.v))


def test_lc_vehicle_far_ahead_at_the_same_speed_is_feasible(lc):
    plan = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(80.0, V0))
    assert plan.ok
    np.testing.assert_allclose(plan.v, V0, atol=1e-3)


def test_lc_slower_vehicle_ahead_makes_the_ego_slow_down_behind_it(lc):
    others = _one(45.0, 15.0)
    plan = lc.plan(V0, 0.0, PATH_S, STRAIGHT, others)
    assert plan.ok
    assert plan.v[-1] < V0 - 2.0
    s_e = TH * V0 + D0
    rear = 45.0 + 15.0 * T - VEH.length / 2
    assert np.all(plan.s + VEH.cg_to_front + s_e <= rear + 1e-4)


def test_lc_faster_vehicle_from_behind(lc):
    """20 m back and 3 m/s faster: already within S_e -> infeasible; 60 m back: it stays
    more than S_e behind over the horizon -> feasible at constant speed; 50 m back: the
    ego must speed up to stay S_e ahead -> feasible, faster; 45 m back and 6 m/s faster
    -> out of reach of a_max -> infeasible. (S_e behind = the follower's S_d.)"""
    near = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(-20.0, V0 + 3.0))
    assert not near.ok and near.status in INFEASIBLE
    far = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(-60.0, V0 + 3.0))
    assert far.ok
    np.testing.assert_allclose(far.v, V0, atol=1e-3)
    mid = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(-50.0, V0 + 3.0))
    assert mid.ok and mid.v.max() > V0 + 1.0
    front = -50.0 + (V0 + 3.0) * T + VEH.length / 2
    # S_e of a vehicle behind is its own S_d: it is the one that follows
    assert np.all(mid.s - VEH.cg_to_rear >= front + TH * (V0 + 3.0) + D0 - 1e-4)
    fast = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(-45.0, V0 + 6.0))
    assert not fast.ok and fast.status in INFEASIBLE


def test_lc_parked_vehicle_behind_needs_only_the_standstill_gap(lc):
    """A parked car 15 m behind the ego's centre: its S_d is d_0, so the change is on."""
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(-15.0, 0.0)).ok


def test_lc_braking_vehicle_ahead_is_predicted_to_stop(lc):
    """A car 40 m ahead braking at 4 m/s^2 stops after 47 m: staying S_e = 34 m behind it
    needs more braking than lc_max_decel (63 m to stop) -> infeasible; the same car at
    constant speed: fine."""
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(40.0, V0, 0.0)).ok
    plan = lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(40.0, V0, -4.0))
    assert not plan.ok and plan.status in INFEASIBLE


def test_lc_constraints_only_along_the_path(lc):
    """A stopped car 60 m ahead: on a 120 m path the ego must stop behind it (too hard:
    infeasible); on a 15 m path (the paper's N_p = S_p / v) it is past the horizon."""
    stopped = _one(60.0, 0.0)
    assert not lc.plan(V0, 0.0, PATH_S, STRAIGHT, stopped).ok
    short = np.linspace(0.0, 15.0, 16)
    assert lc.plan(V0, 0.0, short, np.zeros_like(short), stopped).ok


def test_lc_tight_curve_lowers_the_speed_to_the_anti_slip_bound(lc):
    """kappa = 0.05 1/m (R = 20 m) on [40, 60] m: v <= sqrt(mu g / kappa) = 13.3 m/s
    there, v0 before; a curve too close to brake for makes the change infeasible."""
    kappa = np.where((PATH_S >= 40.0) & (PATH_S <= 60.0), 0.05, 0.0)
    plan = lc.plan(V0, 0.0, PATH_S, kappa)
    assert plan.ok
    k_at = np.abs(np.interp(plan.s, PATH_S, kappa))
    bound = np.sqrt(MU_G / np.maximum(k_at, 1e-9))
    assert np.all(plan.v <= bound + 1e-3)
    in_curve = (plan.s >= 40.0) & (plan.s <= 60.0)
    assert in_curve.any() and plan.v[in_curve].max() <= math.sqrt(MU_G / 0.05) + 1e-3
    assert plan.v[in_curve].min() >= math.sqrt(MU_G / 0.05) - 1.0  # not needlessly slow
    assert np.all(plan.a >= A_MIN_LC - 1e-6)
    near = np.where((PATH_S >= 10.0) & (PATH_S <= 30.0), 0.05, 0.0)
    refused = lc.plan(V0, 0.0, PATH_S, near)
    assert not refused.ok and refused.status in INFEASIBLE


def test_lc_path_samples_behind_the_ego_change_nothing(lc):
    """The caller may hand the path from a little behind the ego (path_s < 0)."""
    kappa = np.where((PATH_S >= 40.0) & (PATH_S <= 60.0), 0.05, 0.0)
    longer_s = np.r_[np.arange(-10.0, 0.0), PATH_S]
    longer_k = np.r_[np.zeros(10), kappa]
    a = lc.plan(V0, 0.0, PATH_S, kappa)
    b = lc.plan(V0, 0.0, longer_s, longer_k)
    assert a.ok and b.ok
    np.testing.assert_allclose(a.v, b.v, atol=1e-6)


def test_lc_gentle_lane_change_curvature_does_not_bind(lc):
    """A typical 70 km/h lane-change path (|kappa| <= 0.004 1/m): constant speed."""
    kappa = 0.004 * np.sin(2 * np.pi * PATH_S / 80.0) * (PATH_S <= 80.0)
    plan = lc.plan(V0, 0.0, PATH_S, kappa)
    assert plan.ok
    np.testing.assert_allclose(plan.v, V0, atol=1e-3)


def test_lc_many_vehicles_and_then_fewer_agree(lc):
    """The S_e rows are bounds on s_k from the nearest vehicles: five far ones change
    nothing, one more alongside blocks, and fewer again leave nothing over."""
    far = OtherVehicles(np.linspace(150.0, 400.0, 5), np.full(5, V0), np.zeros(5))
    plan = lc.plan(V0, 0.0, PATH_S, STRAIGHT, far)
    assert plan.ok
    np.testing.assert_allclose(plan.v, V0, atol=1e-3)
    blocked = OtherVehicles(np.r_[far.rel_s, 0.0], np.r_[far.speed, V0], np.zeros(6))
    assert not lc.plan(V0, 0.0, PATH_S, STRAIGHT, blocked).ok
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(80.0, V0)).ok
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT).ok


@settings(max_examples=60, deadline=None)
@given(
    v0=st.floats(0.0, 33.0),
    a0=st.floats(-4.0, 3.0),
    ahead=st.lists(
        st.tuples(st.floats(0.0, 60.0), st.floats(0.0, 8.0), st.floats(0.0, 2.0)), max_size=3
    ),  # fmt: skip
    behind=st.lists(
        st.tuples(st.floats(0.0, 60.0), st.floats(0.0, 1.0), st.floats(-4.0, 0.0)), max_size=3
    ),  # fmt: skip
    length=st.floats(3.0, 12.0),
    curve=st.floats(0.0, 1.0),
    curve_at=st.floats(0.0, 100.0),
)
def test_lc_feasible_plans_meet_every_constraint(lc, v0, a0, ahead, behind, length, curve,
                                                 curve_at):  # fmt: skip
    """Traffic and paths for which holding v0 meets every constraint (vehicles ahead at
    least as fast, not braking, beyond S_e; vehicles behind no faster, not speeding up,
    beyond their S_e; v0^2 kappa <= mu g): the QP must find a plan, kinematically exact,
    within the bounds, keeping S_e from every vehicle at every step, meeting eq 16."""
    half = 0.5 * length
    rel, speed, accel = [], [], []
    for extra, dv, acc in ahead:  # beyond S_e = t_h v0 + d_0 from the ego's front bumper
        rel.append(VEH.cg_to_front + half + TH * v0 + D0 + 0.5 + extra)
        speed.append(v0 + dv)
        accel.append(acc)
    for extra, share, acc in behind:
        v = share * v0
        rel.append(-(VEH.cg_to_rear + half + TH * v + D0 + 0.5 + extra))
        speed.append(v)
        accel.append(acc)
    m = len(rel)
    others = OtherVehicles(np.array(rel, float), np.array(speed, float), np.array(accel, float),
                           np.full(m, length))  # fmt: skip
    peak = curve * 0.95 * MU_G / max(v0, 1.0) ** 2  # [1/m] below the bound at v0
    kappa = peak * np.exp(-(((PATH_S - curve_at) / 10.0) ** 2))
    plan = lc.plan(v0, a0, PATH_S, kappa, others)
    assert plan.ok, plan.status
    dt = PARAMS.dt
    np.testing.assert_allclose(np.diff(plan.v), plan.a * dt, atol=1e-5)
    np.testing.assert_allclose(np.diff(plan.s), plan.v[:-1] * dt + 0.5 * plan.a * dt**2, atol=1e-5)
    assert np.all(plan.a >= A_MIN_LC - 1e-5) and np.all(plan.a <= A_MAX_LC + 1e-5)
    assert plan.v.min() >= PARAMS.lc_min_speed - 1e-5
    bound = np.sqrt(MU_G / np.maximum(np.abs(np.interp(plan.s, PATH_S, kappa)), 1e-9))
    assert np.all(plan.v[1:] <= bound[1:] + 2e-3)
    ahead = others.rel_s >= 0
    # S_e is the follower's S_d: the ego's behind a vehicle, the other's ahead of one
    s_e = (TH * np.where(ahead, v0, np.maximum(others.speed, 0.0)) + D0)[:, None]
    a_eff = np.where(ahead, np.minimum(others.accel, 0), np.maximum(others.accel, 0))
    disp, _ = predict_constant_accel(others.speed, a_eff, T[1:])
    s_i = others.rel_s[:, None] + disp
    half = others.length[:, None] / 2
    tol = 1e-3
    gap_behind = (s_i - half) - (plan.s[1:] + VEH.cg_to_front)  # ego behind the other
    gap_ahead = (plan.s[1:] - VEH.cg_to_rear) - (s_i + half)
    # the constraints hold while on the path (N_p = S_p / v); the QP's nominal position
    # never runs ahead of v0 t, so every step with v0 t within the path is constrained
    on_path = v0 * T[1:] <= PATH_S[-1]
    gaps = np.where(ahead[:, None], gap_behind, gap_ahead)
    assert np.all(gaps[:, on_path] >= s_e - tol)


def test_lc_blocked_at_the_first_step_by_a_car_alongside(lc):
    """A car alongside at the ego's speed is within S_e now: blocked; one far ahead or
    behind, or none, says nothing (False)."""
    assert lc.blocked_at_first_step(V0, _one(0.0, V0))
    assert not lc.blocked_at_first_step(V0, _one(80.0, V0))
    assert not lc.blocked_at_first_step(V0, _one(-60.0, V0))
    assert not lc.blocked_at_first_step(V0, OtherVehicles.none())


def test_lc_blocked_at_the_first_step_is_the_edge_of_the_ego_s_reach(lc):
    """A car ahead at the ego's speed: the ego stays behind it with s_1 <= rel_s - L/2 -
    l_f - S_e - v0 dt, which braking at the QP's -a_min lowers by a_min dt^2 / 2. Just
    beyond that the check says blocked, just inside it does not (and the QP agrees)."""
    dt, a_min = PARAMS.dt, A_MIN_LC
    edge = VEH.length / 2 + VEH.cg_to_front + TH * V0 + D0 + 0.5 * a_min * dt * dt
    assert not lc.blocked_at_first_step(V0, _one(edge + 0.01, V0))
    assert lc.blocked_at_first_step(V0, _one(edge - 0.01, V0))
    assert not lc.plan(V0, 0.0, PATH_S, STRAIGHT, _one(edge - 0.01, V0)).ok


@settings(max_examples=150, deadline=None)
@given(
    v0=st.floats(0.0, 33.0),
    a0=st.floats(-4.0, 3.0),
    cars=st.lists(
        st.tuples(st.floats(-60.0, 60.0), st.floats(0.0, 35.0), st.floats(-4.0, 2.0)),
        min_size=1, max_size=3,
    ),  # fmt: skip
    v_max=st.floats(5.0, 40.0),
)
def test_lc_blocked_at_the_first_step_implies_no_plan(lc, v0, a0, cars, v_max):
    """The check is a necessary condition only: whenever it says blocked, the QP on a
    path (straight or curved) is infeasible."""
    rel, speed, accel = (np.array(c, float) for c in zip(*cars, strict=True))
    others = OtherVehicles(rel, speed, accel)
    if lc.blocked_at_first_step(v0, others, v_max):
        for kappa in (STRAIGHT, np.full_like(PATH_S, 0.01)):
            assert not lc.plan(v0, a0, PATH_S, kappa, others, v_max).ok


@pytest.mark.parametrize(
    "field, value",
    [
        ("v0", math.nan),
        ("a0", math.inf),
        ("kappa", math.nan),
        ("path", math.inf),
        ("rel_s", math.nan),
        ("speed", math.inf),
    ],
)
def test_lc_non_finite_input_is_refused_without_raising(lc, field, value):
    v0, a0 = (value if field == "v0" else V0), (value if field == "a0" else 0.0)
    path = PATH_S.copy()
    kappa = STRAIGHT.copy()
    if field == "kappa":
        kappa[5] = value
    if field == "path":
        path[-1] = value
    rel = np.array([value if field == "rel_s" else 80.0])
    spd = np.array([value if field == "speed" else V0])
    plan = lc.plan(v0, a0, path, kappa, OtherVehicles(rel, spd, np.zeros(1)))
    assert not plan.ok and plan.status == "NonFinite"
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT).ok


def test_lc_bad_shapes_are_refused_without_raising(lc):
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT[:-1]).status == "BadShape"
    assert lc.plan(V0, 0.0, PATH_S[::-1], STRAIGHT).status == "BadShape"
    bad = OtherVehicles(np.zeros(2), np.zeros(3), np.zeros(2))
    assert lc.plan(V0, 0.0, PATH_S, STRAIGHT, bad).status == "BadShape"
    assert lc.plan(V0, 0.0, [], []).status == "BadShape"


def test_mode_switches_give_the_plans_of_fresh_planners():
    """P and A are reloaded only when the mode changes: any sequence of follow, cruise
    and approach calls plans exactly what a new planner would for each call."""
    calls = [dict(gap=None), dict(gap=40.0, v_lead=15.0), dict(gap=38.0, v_lead=15.0),
             dict(gap=None), dict(stop=90.0), dict(stop=85.0), dict(gap=None),
             dict(gap=30.0, v_lead=12.0, a_lead=-1.0), dict(stop=80.0)]  # fmt: skip

    def plan(mpc, kw):
        if "stop" in kw:
            return mpc.approach(20.0, 0.3, kw["stop"], 25.0)
        return mpc.plan(20.0, 0.3, v_desired=25.0, **kw)

    persistent = CarFollowingMpc(PARAMS, EGO)
    for kw in calls:
        kept, fresh = plan(persistent, kw), plan(CarFollowingMpc(PARAMS, EGO), kw)
        assert kept.ok and fresh.ok
        np.testing.assert_allclose(kept.v, fresh.v, atol=1e-9)


def test_approach_drives_on_towards_a_stop_and_halts_before_it(cf):
    """An acceleration lane's end 150 m ahead, the flow beside at 25 m/s, the ego at
    10 m/s. Approaching it (the target capped by a 1.5 m/s^2 stop 12 m before it, as the
    strategy does) first speeds up towards the flow, then stops comfortably between the
    hard ds_s and the 12 m it aimed for (following the end as a standing leader stops
    d_0 = 5 m before it, braking at up to 3.6 m/s^2)."""
    v, a, gap, rows = 10.0, 0.0, 150.0, []
    for _ in range(round(40.0 / PLANNER_DT)):
        target = min(25.0, math.sqrt(2.0 * 1.5 * max(gap - 12.0, 0.0)))
        plan = cf.approach(v, a, gap, target)
        assert plan.ok, plan.status
        a = float(plan.a[0])
        gap -= v * PLANNER_DT + 0.5 * a * PLANNER_DT**2
        v = max(v + a * PLANNER_DT, 0.0)
        rows.append((v, a, gap))
    v_hist, a_hist, gap_hist = np.array(rows).T
    assert a_hist[: round(2.0 / PLANNER_DT)].min() > 0.0  # it speeds up first
    assert v_hist.max() > 15.0
    assert v_hist[-1] < 0.05 and DS_S <= gap_hist[-1] <= 12.5
    assert gap_hist.min() >= DS_S - 1e-6
    assert a_hist.min() >= -2.5


def test_one_leaders_constant_acceleration_prediction_is_the_arrays_bit_for_bit():
    """The car-following MPC's scalar path for its leader gives predict_constant_accel's
    floats, braking to rest (also at a braking too small to stop within the horizon)."""
    t = 0.1 * np.arange(51)
    for v, a in [(20.0, 0.0), (20.0, -3.0), (0.0, -1.0), (5.0, 2.0), (-1.0, 0.5),
                 (20.0, -1e-320), (12.0, -0.0)]:  # fmt: skip
        disp, speed = predict_constant_accel(np.array([v]), np.array([a]), t)
        disp1, speed1 = predict_one_constant_accel(v, a, t)
        assert np.array_equal(disp[0], disp1) and np.array_equal(speed[0], speed1), (v, a)
