"""The paper's comparison method ("standard method", scenario 5) on a straight road.

Closed loops here are kinematic: every 50 ms the ego moves along the reference just
planned (s += v dt; d, heading and speed are the reference's at the new s), obstacles
move at constant speed. The measured numbers are printed (pytest -s) and asserted as
what the method does, whether or not that is what the paper reports.
"""

import math
import time

import numpy as np
import pytest

from sumo_apf.config import BaselineParams, default_config
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.baseline import OptimalVelocityPlanner, StandardPlanner

V = 70 / 3.6  # [m/s] the ego's speed and desired speed in the paper's scenarios
DT = 0.05  # [s] planner period
LINE = ReferenceLine(np.array([[0.0, 0.0], [2000.0, 0.0]]))
TWO_LANES = LaneLayout([LaneSection(0.0, (4.0, 4.0))])
CFG = default_config()
VEH = CFG.vehicle
OB_LEN, OB_WID = 4.6, 1.8  # [m] obstacle footprint


def ego_at(s, d, lane, speed=V, yaw=0.0, accel=0.0, t=0.0):
    return EgoObservation(t, s, d, yaw, speed, accel, s, d, lane)


def traffic(*cars):
    """cars: (id, s, d, lane, speed)."""
    if not cars:
        return Neighbours.empty()
    ids, s, d, lane, speed = zip(*cars, strict=True)
    n = len(cars)
    s, d = np.array(s, float), np.array(d, float)
    return Neighbours(tuple(ids), s, d, np.zeros(n), np.array(speed, float), np.zeros(n),
                      np.full(n, OB_LEN), np.full(n, OB_WID), s, d, np.array(lane))  # fmt: skip


def planner():
    return StandardPlanner(CFG, LINE, TWO_LANES)


def closed_loop(cars, duration, s0=0.0, d0=0.0, v0=V):
    """Kinematic closed loop. cars: (id, s0, d, speed); returns per-cycle arrays."""
    p = planner()
    s, d, v, yaw, a = s0, d0, v0, 0.0, 0.0
    rows, plans, times = [], [], []
    for k in range(int(round(duration / DT))):
        t = k * DT
        now = [(i, cs + sp * t, cd, int(cd > 2.0), sp) for i, cs, cd, sp in cars]
        ego = ego_at(s, d, int(d > 2.0), v, yaw, a, t)
        t0 = time.perf_counter()
        ref = p.plan(ego, traffic(*now))
        times.append(time.perf_counter() - t0)
        rows.append((t, s, d, v, a))
        plans.append((ref.mode, ref.target_id, p.last.trapped, p.last.path_end))
        s_new = s + v * DT
        at = ref.sample(s_new)
        a = (float(at["speed"]) - v) / DT
        s, d, v, yaw = s_new, float(at["d"]), float(at["speed"]), float(at["yaw"])
    out = {k: np.array(x) for k, x in zip("tsdva", zip(*rows, strict=True), strict=True)}
    out["plans"], out["times"] = plans, np.array(times)
    return out


def gaps(run, cars):
    """Per obstacle: least max(longitudinal, lateral) footprint gap [m] (< 0: overlap),
    and the least lateral gap while the footprints overlap in s."""
    out = {}
    for cid, cs, cd, sp in cars:
        so = cs + sp * run["t"]
        lon = np.abs(run["s"] - so) - 0.5 * (VEH.length + OB_LEN)
        lat = np.abs(run["d"] - cd) - 0.5 * (VEH.width + OB_WID)
        out[cid] = float(np.min(np.maximum(lon, lat)))
        beside = lon < 0
        out[cid + "_beside"] = float(np.min(lat[beside])) if beside.any() else math.inf
    return out


# ---------------------------------------------------------------------------- path


def test_single_static_obstacle_is_passed_on_the_left():
    p = planner()
    ref = p.plan(ego_at(100.0, 0.0, 0), traffic(("o", 150.0, 0.0, 0, 0.0)))
    assert ref.mode == "change" and ref.target_id == "o"
    assert p.last.target_lane == 1 and not p.last.trapped
    assert p.last.path_end == pytest.approx(BaselineParams().path_length)
    # beside the obstacle the footprints keep the lateral clearance, then the left lane
    beside = np.abs(ref.s - 150.0) <= 0.5 * (OB_LEN + VEH.length)
    assert np.min(ref.d[beside]) - 0.5 * (OB_WID + VEH.width) >= CFG.apf.lateral_clearance
    assert ref.sample(200.0)["d"] == pytest.approx(4.0, abs=0.1)
    assert np.max(np.abs(np.diff(ref.d))) < 0.5  # continuous d(s) on the 1 m grid
    assert np.all(ref.speed > V - 0.1)  # a free path: cruise
    info = ref.info
    assert p.clock.totals["path"] > 0 and p.clock.totals["speed"] > 0
    assert info.speed_status == "Solved" and not info.fallback


def test_no_obstacle_keeps_the_lane_at_the_desired_speed():
    p = planner()
    ref = p.plan(ego_at(100.0, 0.0, 0), traffic())
    assert ref.mode == "keep" and ref.target_id == ""
    assert np.allclose(ref.d, 0.0, atol=0.05)
    assert np.allclose(ref.speed, V, atol=0.05)


def test_coupled_field_traps_the_path_behind_the_right_obstacle():
    """Scenario 5.2 at t = 0: the left lane's car is nearer, so the right lane is the
    lower-potential lane, and GDM runs into the right car's repulsion: a local minimum
    ~18 m (the contour of P_O along s) before it."""
    p = planner()
    cars = traffic(("R", 50.0, 0.0, 0, 45 / 3.6), ("L", 40.0, 4.0, 1, 55 / 3.6))
    ref = p.plan(ego_at(0.0, 0.0, 0), cars)
    reach = math.sqrt(math.log(1 / (2 * CFG.apf.repulsion_threshold)) / CFG.apf.repulsion_s)
    assert p.last.trapped and p.last.target_lane == 0
    assert p.last.path_end == pytest.approx(50.0 - reach, abs=1.0)
    assert ref.mode == "keep" and ref.target_id == "R"
    assert p.last.speed.a[0] < -4.0  # eq 34 brakes hard for the short path


@pytest.mark.parametrize("yaw", [0.1, 0.2, 0.3])
def test_a_path_replanned_from_an_ego_heading_for_the_edge_stays_on_the_road(yaw):
    """The smoothing's range is widened near the ego on the side its heading points to;
    the road's edges still bound it. Without them an ego in the left lane heading left
    got a path off the road, followed it, and the next cycle's path went further (a
    generated motorway: d = 8.5 m on a road whose left edge is at 4.8 m)."""
    p = planner()
    d0 = 4.5  # in the left lane (centre 4 m, edge 6 m), its footprint on the road
    ref = p.plan(ego_at(100.0, d0, 1, yaw=yaw), traffic(("o", 160.0, 4.0, 1, 15.0)))
    on_road = 6.0 - 0.5 * VEH.width
    ahead = ref.s > 100.0
    assert np.max(ref.d[ahead]) <= on_road + 1e-6


def test_blocked_road_stops_before_the_obstacles():
    """Both lanes blocked by static cars: the path is trapped, eq 34 brakes to its end."""
    cars = [("r", 80.0, 0.0, 0.0), ("l", 80.0, 4.0, 0.0)]
    run = closed_loop(cars, 20.0)
    g = gaps(run, cars)
    print(f"\nblocked road: stopped at s = {run['s'][-1]:.1f} m, v = {run['v'][-1]:.2f} m/s,"
          f" gap {g['r']:.1f} m, peak decel {-run['a'].min():.2f} m/s^2")  # fmt: skip
    assert all(trapped for _, _, trapped, _ in run["plans"])
    assert run["v"][-1] < 0.5
    assert g["r"] > CFG.apf.standstill_distance
    assert np.max(np.abs(run["d"])) < 0.1


def test_non_finite_obstacle_is_ignored():
    p = planner()
    cars = traffic(("nan", float("nan"), 0.0, 0, 0.0), ("o", 150.0, 0.0, 0, 0.0))
    ref = p.plan(ego_at(100.0, 0.0, 0), cars)
    assert ref.mode == "change" and np.all(np.isfinite(ref.d))


# ---------------------------------------------------------------------------- eq 34


@pytest.fixture(scope="module")
def eq34():
    return OptimalVelocityPlanner(BaselineParams())


def _within_bounds(plan, params, v_max):
    assert np.all(plan.a <= params.max_accel + 1e-6)
    assert np.all(plan.a >= -params.max_decel - 1e-6)
    assert np.all(plan.v >= params.min_speed - 1e-6)
    assert np.all(plan.v <= max(v_max, plan.v[0]) + 1e-6)
    # the double integrator holds
    assert np.allclose(np.diff(plan.v), plan.a * params.dt, atol=1e-5)


def test_eq34_without_obstacle_converges_to_v_max(eq34):
    params = eq34.params
    plan = eq34.plan(10.0, params.path_length, V)
    assert plan.ok and plan.status == "Solved"
    _within_bounds(plan, params, V)
    assert plan.a[0] == pytest.approx(params.max_accel, abs=0.05)  # S_f pulls: full throttle
    v = 10.0
    for _ in range(int(20.0 / DT)):  # re-planned every 50 ms
        plan = eq34.plan(v, params.path_length, V)
        v = float(np.interp(DT, plan.t, plan.v))
    assert v == pytest.approx(V, abs=0.02)


def test_eq34_brakes_for_a_near_path_end(eq34):
    params = eq34.params
    plan = eq34.plan(V, 40.0, V)  # stopping takes 31.5 m at a_min
    assert plan.ok
    _within_bounds(plan, params, V)
    assert plan.a[0] < -4.0
    assert plan.s[-1] == pytest.approx(40.0, abs=1.0)
    assert plan.v[-1] < 0.2 * V  # eq 34 weighs S(t_f), not v(t_f): it ends slow, not at rest
    # farther ends brake less; an end nearer than the stopping distance brakes at a_min
    assert eq34.plan(V, 60.0, V).a[0] > plan.a[0]
    short = eq34.plan(V, 20.0, V)
    assert short.ok and short.a[0] == pytest.approx(-params.max_decel, abs=1e-3)


def test_eq34_above_v_max_comes_down_within_bounds(eq34):
    plan = eq34.plan(25.0, 200.0, V)
    assert plan.ok
    _within_bounds(plan, eq34.params, V)
    assert plan.v[-1] < 25.0 and plan.v[-1] > V - 0.5


@pytest.mark.parametrize(
    "args", [(float("nan"), 50.0, V), (V, float("inf"), V), (V, 50.0, float("nan"))]
)
def test_eq34_non_finite_is_not_ok(eq34, args):
    plan = eq34.plan(*args)
    assert not plan.ok and plan.status == "NonFinite"


# ---------------------------------------------------------------------------- scenario 5


def test_scenario_5_1_two_static_obstacles():
    """Paper: both methods avoid the obstacles at 60 and 75 m; the standard method
    "tends to turn back to the right lane" between them. Measured here: it does not;
    the left lane is the lower-potential lane throughout, and 4 m off the obstacles'
    centres the coupled field is flat (P_O reaches 2.3 m across), so d rises
    monotonically past both obstacles."""
    cars = [("a", 60.0, 0.0, 0.0), ("b", 75.0, 0.0, 0.0)]
    run = closed_loop(cars, 10.0)
    s, d, v = run["s"], run["d"], run["v"]
    g = gaps(run, cars)
    between = (s >= 60.0) & (s <= 75.0)
    drop_between = float(np.max(np.maximum.accumulate(d[between]) - d[between]))
    d_at = np.interp([60.0, 67.5, 75.0], s, d)
    t_cross = float(run["t"][np.argmax(d > 2.0)])
    print(f"\n5.1: d at s = 60 / 67.5 / 75 m: {d_at.round(2)}; largest drop of d between the"
          f" obstacles {drop_between:.3f} m; lane line crossed at t = {t_cross:.2f} s"
          f" (s = {np.interp(t_cross, run['t'], s):.1f} m); peak d {d.max():.2f} m;"
          f" lateral gap beside a / b {g['a_beside']:.2f} / {g['b_beside']:.2f} m;"
          f" v in [{v.min():.2f}, {v.max():.2f}] m/s;"
          f" plan {1e3 * run['times'].mean():.1f} ms mean,"
          f" {1e3 * np.percentile(run['times'], 99):.1f} ms p99")  # fmt: skip
    assert g["a_beside"] >= CFG.apf.lateral_clearance and g["b_beside"] >= 0.5
    assert drop_between < 0.01  # no swerve back towards the right lane between them
    assert np.all(np.diff(d_at) > 0)
    assert s[-1] > 75.0 + 10.0 and abs(d[-1] - 4.0) < 0.1  # passed, in the left lane
    assert d.max() < 4.0 + 0.7  # overshoot of the re-planned path (heading carried on)
    assert v.min() > V - 0.1  # no braking: the path is never trapped
    assert not any(trapped for _, _, trapped, _ in run["plans"])


def test_scenario_5_2_trapped_brakes_hard_overtakes_late():
    """Paper: trapped in a local minimum at the start, brakes hard, overtakes only once
    the left car is ~80 m ahead, with needless steering."""
    cars = [("R", 50.0, 0.0, 45 / 3.6), ("L", 40.0, 4.0, 55 / 3.6)]
    run = closed_loop(cars, 60.0)
    t, s, d, v, a = (run[k] for k in "tsdva")
    g = gaps(run, cars)
    s_r = 50.0 + 45 / 3.6 * t
    s_l = 40.0 + 55 / 3.6 * t
    i_cross = int(np.argmax(d > 2.0))  # first crossing of the lane line
    i_start = int(np.argmax(d > 0.1))  # first lateral move
    i_pass = int(np.argmax(s - VEH.cg_to_rear > s_r + 0.5 * OB_LEN))  # ego's rear passes R
    back = np.flatnonzero((t > t[i_pass]) & (d < 2.0))
    i_back = int(back[0]) if back.size else None
    trapped_early = [trapped for _, _, trapped, _ in run["plans"][: int(4.0 / DT)]]
    lat_v = np.gradient(d, t)
    reversals = int(np.sum(np.diff(np.sign(lat_v[np.abs(lat_v) > 0.02])) != 0))
    print(f"\n5.2: peak decel {-a.min():.2f} m/s^2 at t = {t[np.argmin(a)]:.2f} s,"
          f" min speed {v[: int(10 / DT)].min() * 3.6:.1f} km/h at t ="
          f" {t[np.argmin(v[: int(10 / DT)])]:.2f} s;"
          f" trapped in {np.mean(trapped_early):.0%} of the first 4 s;"
          f" lateral move starts t = {t[i_start]:.2f} s (L {s_l[i_start] - s[i_start]:.1f} m"
          f" ahead); lane line crossed t = {t[i_cross]:.2f} s (L"
          f" {s_l[i_cross] - s[i_cross]:.1f} m, R {s_r[i_cross] - s[i_cross]:.1f} m ahead,"
          f" v {v[i_cross] * 3.6:.1f} km/h); R passed at t = {t[i_pass]:.2f} s;"
          f" back in the right lane t = {t[i_back] if i_back is not None else None}"
          f" s; lateral direction reversals {reversals}; v end {v[-1] * 3.6:.1f} km/h;"
          f" least gaps R / L {g['R']:.2f} / {g['L']:.2f} m;"
          f" plan {1e3 * run['times'].mean():.1f} ms mean,"
          f" {1e3 * np.percentile(run['times'], 99):.1f} ms p99,"
          f" {1e3 * run['times'].max():.1f} ms max")  # fmt: skip
    assert all(trapped_early[:10])  # trapped from the start
    assert -a.min() > 5.0 and -a.min() <= BaselineParams().max_decel + 0.2  # brakes hard
    assert v[: int(10 / DT)].min() < 0.5 * V
    assert t[i_cross] > 10.0  # overtakes late ...
    assert s_l[i_cross] - s[i_cross] > 60.0  # ... once the left car is far ahead
    assert min(g["R"], g["L"]) > 1.0  # never touches either car
    assert i_back is not None and v[-1] == pytest.approx(V, abs=0.1)  # then back, at speed
