"""Run metrics on synthetic runs with hand-computed answers.

A straight road along +x: x = s, y = d; lane 0 at d = 0, lane 1 at d = 4 m.
"""

import json
import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf import metrics
from sumo_apf.config import MetricsParams, VehicleParams
from sumo_apf.cosim import TRAFFIC_COLUMNS, TRAJECTORY_COLUMNS
from sumo_apf.geometry.footprint import corners, overlaps

EGO = VehicleParams()  # length 4.85, cg_to_front 2.15: footprint centre 0.275 m behind the CG
LEAD_LENGTH = 4.0
LEAD_WIDTH = 1.8


def trajectory(t, s, speed, d=0.0, lane=0, mode="keep", **columns) -> pd.DataFrame:
    """A trajectory table with every column of the real file; unspecified ones are zero."""
    t = np.asarray(t, dtype=float)
    n = len(t)
    cols = {}
    for name, dtype in TRAJECTORY_COLUMNS.items():
        if dtype is object:
            cols[name] = np.full(n, "", dtype=object)
        else:
            cols[name] = np.zeros(n, dtype=dtype)
    d = np.broadcast_to(np.asarray(d, dtype=float), (n,))
    speed = np.broadcast_to(np.asarray(speed, dtype=float), (n,))
    given_cols = {"t": t, "s": s, "x": s, "d": d, "y": d, "speed": speed, "vx": speed}
    given_cols |= {"lane": np.broadcast_to(lane, (n,)), "mode": np.broadcast_to(mode, (n,))}
    given_cols["plan_target_lane"] = -1  # no planner's word: the metrics infer the target
    for name, value in (given_cols | columns).items():
        cols[name] = np.broadcast_to(value, (n,)).astype(cols[name].dtype)
    frame = pd.DataFrame(cols)
    for name in ("mode", "target_id", "mpc_status", "speed_status"):  # as in the parquet file
        frame[name] = pd.Categorical(frame[name])
    return frame


def vehicle(vid, t, s, speed, d=0.0, lane=0, yaw=0.0, length=LEAD_LENGTH, width=LEAD_WIDTH,
            entering=False):  # fmt: skip
    """Traffic rows of one vehicle; s, d of its footprint centre."""
    t = np.asarray(t, dtype=float)
    n = len(t)

    def full(v):
        return np.broadcast_to(np.asarray(v, dtype=float), (n,)).copy()

    return pd.DataFrame(
        {
            "t": t, "id": vid, "x": full(s), "y": full(d), "yaw": full(yaw),
            "speed": full(speed), "accel": 0.0, "s": full(s), "d": full(d),
            "lane": np.broadcast_to(lane, (n,)).astype(np.int64), "length": length,
            "width": width, "entering": np.broadcast_to(entering, (n,)).astype(bool),
        }
    )  # fmt: skip


def traffic(*vehicles) -> pd.DataFrame:
    frame = pd.concat(vehicles, ignore_index=True).sort_values(["t", "id"], kind="stable")
    frame = frame.reset_index(drop=True)[list(TRAFFIC_COLUMNS)]
    frame["id"] = pd.Categorical(frame["id"])
    return frame


def no_traffic() -> pd.DataFrame:
    frame = pd.DataFrame({c: np.zeros(0, dtype=dt) for c, dt in TRAFFIC_COLUMNS.items()})
    frame["id"] = pd.Categorical(frame["id"])
    return frame


def rear_to(gap, ego_s, length=LEAD_LENGTH):
    """[m] centre s of a vehicle whose rear bumper is ``gap`` ahead of the ego's front bumper."""
    return ego_s + EGO.cg_to_front + gap + 0.5 * length


# ---- (1) constant-speed approach --------------------------------------------------------------


def approach(t_end=3.99):
    """Ego 20 m/s, leader 10 m/s, gap 50 - 10 t; ticks at 0.01 + 0.02 k, SUMO steps at 0.05 j."""
    t = np.arange(0.01, t_end + 1e-9, 0.02)
    t_sumo = np.arange(0.0, t_end + 0.05 + 1e-9, 0.05)
    lead = vehicle("lead", t_sumo, rear_to(50.0, 0.0) + 10.0 * t_sumo, 10.0)
    return trajectory(t, 20.0 * t, 20.0), traffic(lead), t


def test_constant_speed_approach_ttc_tet_tit_drac_thw():
    traj, traf, t = approach()
    summary, per_tick = metrics.compute(traj, traf, EGO, MetricsParams(ttc_threshold=3.0))
    gap = 50.0 - 10.0 * t
    np.testing.assert_allclose(per_tick["gap_m"], gap, rtol=0, atol=1e-9)
    np.testing.assert_allclose(per_tick["closing_speed_mps"], 10.0, atol=1e-12)
    np.testing.assert_allclose(per_tick["ttc_s"], (50.0 - 10.0 * t) / 10.0, atol=1e-10)
    np.testing.assert_allclose(per_tick["drac_mps2"], 10.0**2 / (2 * gap), rtol=1e-9)
    np.testing.assert_allclose(per_tick["thw_s"], gap / 20.0, rtol=1e-9)
    assert (per_tick["leader_id"] == "lead").all()
    assert (per_tick["target_lane"] == -1).all() and np.isinf(per_tick["ttc_target_s"]).all()
    # TTC = 4.99 - 0.02 k at ticks k = 0..199: below 3 s for k = 100..199
    assert summary["min_ttc_s"] == pytest.approx(1.01, abs=1e-9)
    assert summary["tet_s"] == pytest.approx(100 * 0.02, abs=1e-9)
    # TIT = 0.02 * sum_{k=100}^{199} (0.02 k - 1.99) = 0.02 * (0.02 * 14950 - 199) = 2.0
    assert summary["tit_s2"] == pytest.approx(2.0, abs=1e-9)
    assert summary["min_gap_m"] == pytest.approx(10.1, abs=1e-9)
    assert summary["min_thw_s"] == pytest.approx(10.1 / 20.0, abs=1e-9)
    assert summary["max_drac_mps2"] == pytest.approx(100.0 / (2 * 10.1), rel=1e-9)
    # same lane, same line: the 2-D TTC is the 1-D one (all within the 10 s horizon)
    np.testing.assert_allclose(per_tick["ttc_2d_s"], per_tick["ttc_s"], atol=1e-9)
    assert summary["min_ttc_2d_s"] == pytest.approx(1.01, abs=1e-9)
    assert summary["collisions"] == 0 and summary["collision_events"] == []
    assert summary["travel_time_s"] == pytest.approx(3.98)
    assert summary["distance_m"] == pytest.approx(79.6)
    assert summary["path_length_m"] == pytest.approx(79.6)
    assert summary["mean_speed_mps"] == pytest.approx(20.0)
    assert summary["lane_changes"] == 0 and summary["lane_change_episodes"] == 0
    assert summary["ttc_threshold_s"] == 3.0
    assert list(per_tick.columns) == list(metrics.PER_TICK_COLUMNS)
    assert per_tick.index.equals(traj.index)


def test_threshold_is_a_parameter():
    traj, traf, _ = approach()
    summary, _ = metrics.compute(traj, traf, EGO, MetricsParams(ttc_threshold=2.0))
    # TTC = 4.99 - 0.02 k < 2 for k = 150..199; TIT = 0.02 * sum (0.02 k - 2.99) = 0.5
    assert summary["tet_s"] == pytest.approx(50 * 0.02, abs=1e-9)
    assert summary["tit_s2"] == pytest.approx(0.02 * (0.02 * 8725 - 50 * 2.99), abs=1e-9)
    assert summary["ttc_threshold_s"] == 2.0


# ---- (2) braking leader ---------------------------------------------------------------------


def test_braking_leader():
    """Both at 20 m/s, gap 30 m; the leader brakes at 2 m/s^2: gap 30 - t^2, closing 2 t."""
    t = np.arange(0, 201) * 0.02
    t_sumo = np.arange(0, 81) * 0.05
    lead = vehicle(
        "lead", t_sumo, rear_to(30.0, 0.0) + 20.0 * t_sumo - t_sumo**2, 20.0 - 2.0 * t_sumo
    )
    summary, per_tick = metrics.compute(trajectory(t, 20.0 * t, 20.0), traffic(lead), EGO)
    gap, closing = 30.0 - t**2, 2.0 * t
    ttc = np.divide(gap, closing, out=np.full_like(t, np.inf), where=closing > 0)
    at_steps = np.arange(0, 201, 5)  # ticks at SUMO steps: exact; between: linear interpolation
    np.testing.assert_allclose(per_tick["gap_m"].to_numpy()[at_steps], gap[at_steps], atol=1e-9)
    np.testing.assert_allclose(per_tick["gap_m"], gap, atol=2 * 0.05**2 / 8 + 1e-9)
    np.testing.assert_allclose(per_tick["closing_speed_mps"], closing, atol=1e-9)
    assert per_tick["ttc_s"].iloc[0] == math.inf  # equal speeds: not closing
    assert per_tick["drac_mps2"].iloc[0] == 0.0
    np.testing.assert_allclose(per_tick["ttc_s"].to_numpy()[1:], ttc[1:], rtol=1e-3)
    np.testing.assert_allclose(
        per_tick["ttc_s"].to_numpy()[at_steps[1:]], ttc[at_steps[1:]], rtol=1e-9
    )
    assert summary["min_ttc_s"] == pytest.approx(14.0 / 8.0, abs=1e-9)  # at t = 4 s
    # TTC < 3 s  <=>  t^2 + 6 t - 30 > 0  <=>  t > sqrt(39) - 3 = 3.245: ticks 3.26 .. 4.00
    below = t > math.sqrt(39) - 3
    assert np.count_nonzero(below) == 38
    assert summary["tet_s"] == pytest.approx(38 * 0.02, abs=1e-9)
    # interpolating a parabola between SUMO steps shortens the gap by <= b h^2 / 8 = 0.625 mm,
    # i.e. TTC by <= 0.625 mm / 6.5 m/s at these ticks
    tit_bound = np.count_nonzero(below) * 0.02 * 0.05**2 * 2.0 / 8 / 6.5
    assert summary["tit_s2"] == pytest.approx(np.sum((3.0 - ttc[below]) * 0.02), abs=tit_bound)
    assert summary["max_drac_mps2"] == pytest.approx(2 * 16.0 / 14.0, rel=1e-9)  # 2t^2/(30-t^2)
    assert summary["min_thw_s"] == pytest.approx(14.0 / 20.0, abs=1e-9)
    assert summary["min_gap_m"] == pytest.approx(14.0, abs=1e-9)


# ---- (3) cut-in and lane changes --------------------------------------------------------------


def test_cut_in_ttc_appears_when_the_vehicle_enters_the_lane():
    """A 15 m/s car in lane 1 is reported in lane 0 from t = 2 s, 30 m ahead of the ego."""
    t = np.arange(0, 200) * 0.02
    t_sumo = np.arange(0, 81) * 0.05
    in_lane = t_sumo >= 2.0
    cut = vehicle(
        "cut", t_sumo, rear_to(40.0, 0.0) + 15.0 * t_sumo, 15.0,
        d=np.where(in_lane, 0.0, 4.0), lane=np.where(in_lane, 0, 1),
    )  # fmt: skip
    far = vehicle("far", t_sumo, rear_to(200.0, 0.0) + 20.0 * t_sumo, 20.0)  # never closing
    summary, per_tick = metrics.compute(trajectory(t, 20.0 * t, 20.0), traffic(cut, far), EGO)
    before = t < 2.0
    assert np.isinf(per_tick["ttc_s"][before]).all()
    assert (per_tick["leader_id"][before] == "far").all()
    assert (per_tick["leader_id"][~before] == "cut").all()
    gap = 40.0 - 5.0 * t[~before]
    np.testing.assert_allclose(per_tick["ttc_s"][~before], gap / 5.0, atol=1e-9)
    assert per_tick["ttc_s"].iloc[100] == pytest.approx(6.0, abs=1e-9)  # t = 2.00 s, 30 m
    assert summary["min_ttc_s"] == pytest.approx((40.0 - 5.0 * 3.98) / 5.0, abs=1e-9)
    assert summary["min_gap_m"] == pytest.approx(40.0 - 5.0 * 3.98, abs=1e-9)


def test_lane_change_adds_the_target_lane_leader():
    """Ego changes 0 -> 1 over t in [1, 3) (crossing at t = 2); a 10 m/s car is in lane 1."""
    t = np.arange(0, 200) * 0.02
    t_sumo = np.arange(0, 81) * 0.05
    changing = (t >= 1.0) & (t < 3.0)
    d = np.clip(2.0 * (t - 1.0), 0.0, 4.0)
    lane = (t >= 2.0).astype(np.int64)
    traj = trajectory(t, 20.0 * t, 20.0, d=d, lane=lane, mode=np.where(changing, "change", "keep"))
    slow = vehicle("slow", t_sumo, rear_to(60.0, 0.0) + 10.0 * t_sumo, 10.0, d=4.0, lane=1)
    ahead0 = vehicle("ahead0", t_sumo, rear_to(80.0, 0.0) + 20.0 * t_sumo, 20.0)
    summary, per_tick = metrics.compute(traj, traffic(slow, ahead0), EGO)
    ttc_slow = (60.0 - 10.0 * t) / 10.0
    np.testing.assert_array_equal(per_tick["target_lane"], np.where(changing, 1, -1))
    np.testing.assert_allclose(per_tick["ttc_target_s"][changing], ttc_slow[changing], atol=1e-9)
    assert np.isinf(per_tick["ttc_target_s"][~changing]).all()
    assert (per_tick["target_leader_id"][changing] == "slow").all()
    # the ego's own lane: lane 0 (not closing on ahead0) until t = 2, then lane 1 (slow)
    assert np.isinf(per_tick["ttc_s"][t < 2.0]).all()
    np.testing.assert_allclose(per_tick["ttc_s"][t >= 2.0], ttc_slow[t >= 2.0], atol=1e-9)
    np.testing.assert_allclose(
        per_tick["ttc_min_s"], np.where(t >= 1.0, ttc_slow, np.inf), atol=1e-9
    )
    assert summary["lane_changes"] == 1 and summary["lane_change_episodes"] == 1
    # TTC = 6 - t < 3 s for t > 3: ticks 3.02 .. 3.98
    assert summary["tet_s"] == pytest.approx(49 * 0.02, abs=1e-9)
    assert summary["min_ttc_s"] == pytest.approx(6.0 - 3.98, abs=1e-9)


def test_a_car_alongside_in_the_target_lane_is_no_leader_to_follow():
    """Ego (20 m/s) changes 0 -> 1 over t in [1, 3) while passing a 15 m/s car in lane 1
    whose centre is 1 m ahead of the ego's at t = 1: overlapping along s, it is alongside
    (a lateral conflict), not a target-lane leader with TTC 0. Breaks with the old mask
    (any centre ahead), which gave ttc_target_s = 0 for every tick it was alongside."""
    t = np.arange(0, 200) * 0.02
    t_sumo = np.arange(0, 81) * 0.05
    changing = (t >= 1.0) & (t < 3.0)
    d = np.clip(2.0 * (t - 1.0), 0.0, 4.0)
    lane = (t >= 2.0).astype(np.int64)
    traj = trajectory(t, 20.0 * t, 20.0, d=d, lane=lane, mode=np.where(changing, "change", "keep"))
    centre = 20.0 * 1.0 + (EGO.cg_to_front - 0.5 * EGO.length) + 1.0  # 1 m ahead at t = 1
    beside = vehicle("beside", t_sumo, centre - 15.0 + 15.0 * t_sumo, 15.0, d=4.0, lane=1)
    _, per_tick = metrics.compute(traj, traffic(beside), EGO)
    before_ego_passes = changing & (t < 1.2)  # its centre still ahead of the ego's
    assert before_ego_passes.any()
    assert np.isinf(per_tick["ttc_target_s"][changing]).all()
    assert (per_tick["target_leader_id"][before_ego_passes].isna()
            | (per_tick["target_leader_id"][before_ego_passes] == "")).all()  # fmt: skip


def test_target_lane_of_a_change_cut_off_by_the_end_of_the_log():
    is_change = np.array([0, 1, 1, 1, 0, 0, 1, 1], dtype=bool)
    lane = np.array([1, 1, 1, 0, 0, 0, 0, 0])
    d = np.array([4.0, 4.0, 3.0, 1.9, 0.0, 0.0, 0.0, 0.5])
    # first episode ends in lane 0; the second was cut off in lane 0 while moving left
    np.testing.assert_array_equal(
        metrics.target_lanes(is_change, lane, d), [-1, 0, 0, 0, -1, -1, 1, 1]
    )
    assert metrics.change_episodes(is_change) == [(1, 3), (6, 7)]
    summary, _ = metrics.compute(
        trajectory(np.arange(8) * 0.02, np.arange(8) * 0.4, 20.0, d=d, lane=lane,
                   mode=np.where(is_change, "change", "keep")),
        no_traffic(), EGO,
    )  # fmt: skip
    assert summary["lane_changes"] == 1 and summary["lane_change_episodes"] == 1


# ---- (4) collisions -------------------------------------------------------------------------


def test_rear_end_collision_is_one_event():
    traj, traf, t = approach(t_end=5.99)
    summary, per_tick = metrics.compute(traj, traf, EGO)
    # gap 50 - 10 t <= 0 first at the tick t = 5.01 (gap -0.1 m); overlap lasts past 5.99
    assert summary["collisions"] == 1
    (event,) = summary["collision_events"]
    assert event["other"] == "lead" and event["ego_mode"] == "keep"
    assert event["t"] == pytest.approx(5.01, abs=1e-9)
    assert event["relative_speed_mps"] == pytest.approx(10.0, abs=1e-9)
    contact = t > 5.0
    assert (per_tick["ttc_s"][contact & (per_tick["leader_id"] == "lead")] == 0.0).all()
    assert per_tick["ttc_2d_s"].iloc[np.flatnonzero(contact)[0]] == 0.0
    assert summary["min_ttc_s"] == 0.0 and summary["max_drac_mps2"] == math.inf
    assert metrics.json_safe(summary)["max_drac_mps2"] is None


def test_each_new_contact_is_an_event():
    """A car alongside at 20 m/s swerves into the ego (|y| = 1 < 1.825) at t = 1 and t = 3."""
    t = np.arange(0, 200) * 0.02
    t_sumo = np.arange(0, 81) * 0.05
    close = ((t_sumo >= 1.0) & (t_sumo <= 1.5)) | ((t_sumo >= 3.0) & (t_sumo <= 3.2))
    side = vehicle("side", t_sumo, 20.0 * t_sumo - 0.275, 20.0, d=np.where(close, 1.0, 5.0),
                   lane=np.where(close, 0, 1))  # fmt: skip
    summary, _ = metrics.compute(trajectory(t, 20.0 * t, 20.0), traffic(side), EGO)
    assert [e["other"] for e in summary["collision_events"]] == ["side", "side"]
    # interpolated y is 2.6 at the ticks 0.02 s either side of a swerve: no earlier contact
    np.testing.assert_allclose([e["t"] for e in summary["collision_events"]], [1.0, 3.0])
    np.testing.assert_allclose([e["relative_speed_mps"] for e in summary["collision_events"]], 0)


# ---- (5) 2-D TTC ----------------------------------------------------------------------------


def box(x, y, yaw=0.0, length=4.0, width=2.0):
    return corners(x, y, yaw, length, width)


def test_2d_ttc_crossing_courses():
    # ego x in [-2 + 10 t, 2 + 10 t], y in [-1, 1]; other x in [29, 31], y in [-17 + 5t, -13 + 5t]
    ego, v_ego = box(0.0, 0.0), np.array([10.0, 0.0])
    v_other = np.array([0.0, 5.0])
    hit = metrics.time_to_overlap(ego, box(30.0, -15.0, math.pi / 2), v_other - v_ego)
    assert hit == pytest.approx(2.7, abs=1e-12)  # x from 2.7 to 3.3, y from 2.4 to 3.6
    miss = metrics.time_to_overlap(ego, box(30.0, -20.0, math.pi / 2), v_other - v_ego)
    assert miss == math.inf  # x from 2.7 to 3.3, y from 3.4 to 4.6
    late = metrics.time_to_overlap(ego, box(30.0, -15.0, math.pi / 2), v_other - v_ego, horizon=2.0)
    assert late == math.inf


def test_2d_ttc_parallel_and_head_on():
    ego = box(0.0, 0.0)
    # next lane, overtaking: never overlap
    assert metrics.time_to_overlap(ego, box(-20.0, 4.0), np.array([10.0, 0.0])) == math.inf
    # same line, moving apart / same speed
    assert metrics.time_to_overlap(ego, box(10.0, 0.0), np.array([5.0, 0.0])) == math.inf
    assert metrics.time_to_overlap(ego, box(10.0, 0.0), np.array([0.0, 0.0])) == math.inf
    # head-on: gap 50 - 4 closed at 20 m/s
    assert metrics.time_to_overlap(
        ego, box(50.0, 0.0, math.pi), np.array([-20.0, 0.0])
    ) == pytest.approx(2.3, abs=1e-12)
    # overlapping now
    assert metrics.time_to_overlap(ego, box(3.0, 1.0), np.array([0.0, 0.0])) == 0.0


def test_touching_footprints_overlap_now_and_a_nan_velocity_keeps_the_contact():
    """Edge to edge counts (as ``overlaps``); a velocity that is not a number makes the
    time to overlap unknown (inf), not the overlap there is now."""
    ego = box(0.0, 0.0)
    touching = box(4.0, 0.0)  # front edge on rear edge (4 m long boxes)
    ttc, now = metrics.overlap_times(ego, touching, np.array([0.0, 0.0]))
    assert ttc == 0.0 and now and overlaps(ego, touching)
    ttc, now = metrics.overlap_times(box(0.0, 0.0), box(2.0, 0.5), np.array([np.nan, 0.0]))
    assert ttc == math.inf and now


def test_2d_ttc_rotated_footprint():
    """A 2 m square at 45 deg moving along its diagonal at 5 m/s onto a parked 4 x 2 m box:
    its leading edge x + y = 2c + sqrt(2) meets the corner (-2, -1) when c = -(3 + sqrt 2)/2."""
    c0 = -10.0
    v = 5.0 * np.array([1.0, 1.0]) / math.sqrt(2)
    ttc = metrics.time_to_overlap(box(0.0, 0.0), box(c0, c0, math.pi / 4, 2.0, 2.0), v)
    expected = (-(3 + math.sqrt(2)) / 2 - c0) * math.sqrt(2) / 5.0
    assert ttc == pytest.approx(expected, abs=1e-12)


_coord = st.floats(-30, 30)
_rect = st.tuples(_coord, _coord, st.floats(-math.pi, math.pi), st.floats(1, 6), st.floats(1, 3))
_vel = st.tuples(st.floats(-20, 20), st.floats(-20, 20))


@settings(max_examples=200, deadline=None)
@given(_rect, _rect, _vel)
def test_2d_ttc_matches_brute_force_sampling(ra, rb, v):
    """No sampled instant before the analytic TTC overlaps; at the TTC the boxes touch;
    a TTC of 0 is an overlap now (the contacts ``compute`` counts)."""
    a, b, v = box(*ra), box(*rb), np.array(v)
    ttc = metrics.time_to_overlap(a, b, v, horizon=5.0)
    assert (ttc == 0.0) == overlaps(a, b)
    times = np.linspace(0.0, 5.0, 2001)
    hit = overlaps(a, b[None] + times[:, None, None] * v)
    if np.isinf(ttc):
        assert not hit.any()
        return
    assert 0.0 <= ttc <= 5.0
    assert not hit[times < ttc - 1e-9].any()
    xb, yb, yawb, lb, wb = rb
    grown = corners(xb, yb, yawb, lb + 1e-6, wb + 1e-6) + ttc * v
    assert overlaps(a, grown)


def test_2d_ttc_in_compute_uses_velocity_vectors():
    """Ego at 10 m/s along +x; a car crossing at 5 m/s along +y (as in the crossing test)."""
    veh = VehicleParams(length=4.0, width=2.0, lf=1.2, front_overhang=0.8)  # centre = CG
    t = np.array([0.0, 0.02])
    traf = traffic(vehicle("cross", [0.0, 0.05], [30.0, 30.0], 5.0, d=[-15.0, -14.75],
                           lane=-1, yaw=math.pi / 2, length=4.0, width=2.0))  # fmt: skip
    summary, per_tick = metrics.compute(trajectory(t, 10.0 * t, 10.0), traf, veh)
    np.testing.assert_allclose(per_tick["ttc_2d_s"], [2.7, 2.68], atol=1e-9)
    assert (per_tick["ttc_2d_id"] == "cross").all()
    assert summary["min_ttc_2d_s"] == pytest.approx(2.68, abs=1e-9)
    assert np.isinf(per_tick["ttc_s"]).all()  # not in the ego's lane


# ---- (6) comfort and tracking -----------------------------------------------------------------


def test_comfort_and_tracking_on_sinusoids():
    """Signals A sin(pi t) on 20 ms ticks over [0, 4] s: central differences peak at
    A sin(pi h) / h (where cos = +-1, at ticks t = 1, 2, 3)."""
    h = 0.02
    t = np.arange(0, 201) * h
    w = math.pi
    wave = np.sin(w * t)
    traj = trajectory(
        t, 20.0 * t, 20.0, lat_accel=2.0 * wave, accel=1.5 * wave, steer=0.05 * wave,
        lateral_error=0.1 * wave,
    )  # fmt: skip
    summary, per_tick = metrics.compute(traj, no_traffic(), EGO)
    gain = math.sin(w * h) / h
    assert summary["peak_lat_accel_mps2"] == pytest.approx(2.0, abs=1e-12)
    assert summary["peak_lat_jerk_mps3"] == pytest.approx(2.0 * gain, rel=1e-9)
    assert summary["peak_long_jerk_mps3"] == pytest.approx(1.5 * gain, rel=1e-9)
    assert summary["peak_steer_rate_radps"] == pytest.approx(0.05 * gain, rel=1e-9)
    np.testing.assert_allclose(
        per_tick["lat_jerk_mps3"][1:-1], 2.0 * gain * np.cos(w * t[1:-1]), rtol=1e-9, atol=1e-9
    )
    assert summary["peak_tracking_error_m"] == pytest.approx(0.1, abs=1e-12)
    # sum of sin^2(pi k / 50) over k = 0..200 is 100 (4 whole periods, and sin(4 pi) = 0)
    assert summary["rms_tracking_error_m"] == pytest.approx(0.1 * math.sqrt(100 / 201), rel=1e-9)


# ---- (7) no traffic, alignment, JSON ----------------------------------------------------------


def test_no_traffic_gives_defaults_and_valid_json():
    t = np.arange(0, 50) * 0.02
    summary, per_tick = metrics.compute(trajectory(t, 20.0 * t, 20.0), no_traffic(), EGO)
    assert summary["collisions"] == 0 and summary["collision_events"] == []
    assert summary["tet_s"] == 0.0 and summary["tit_s2"] == 0.0
    assert summary["max_drac_mps2"] == 0.0
    for key in ("min_ttc_s", "min_ttc_2d_s", "min_thw_s", "min_gap_m"):
        assert summary[key] == math.inf  # "never": null in JSON
    assert per_tick["leader_id"].isna().all() and np.isinf(per_tick["ttc_s"]).all()
    text = json.dumps(metrics.json_safe(summary), allow_nan=False)
    assert json.loads(text)["min_ttc_s"] is None
    finite = {k: v for k, v in summary.items() if not k.startswith("min_")}
    assert all(math.isfinite(v) for v in finite.values() if isinstance(v, float))


def test_empty_trajectory_does_not_crash():
    summary, per_tick = metrics.compute(trajectory([], [], 0.0), no_traffic(), EGO)
    assert len(per_tick) == 0 and summary["travel_time_s"] == 0.0 and summary["collisions"] == 0
    json.dumps(metrics.json_safe(summary), allow_nan=False)


def test_alignment_interpolates_inside_observed_runs_only():
    """Seen at 0.05 .. 0.50 and 1.00 .. 1.20 s (left the range in between): no tick before
    0.05, between 0.50 and 1.00 or after 1.20 sees it; inside it is interpolated."""
    t_sumo = np.concatenate([np.arange(1, 11), np.arange(20, 25)]) * 0.05
    traf = traffic(vehicle("v", t_sumo, 100.0 + 10.0 * t_sumo, 10.0, yaw=3.1 + 0.1 * t_sumo))
    t_ego = np.arange(0, 75) * 0.02
    nb = metrics.align_traffic(t_ego, traf)
    seen = t_ego[nb.tick]
    inside = ((t_ego >= 0.05 - 1e-9) & (t_ego <= 0.5 + 1e-9)) | (
        (t_ego >= 1.0 - 1e-9) & (t_ego <= 1.2 + 1e-9)
    )
    np.testing.assert_allclose(seen, t_ego[inside])
    np.testing.assert_allclose(nb.s, 100.0 + 10.0 * seen, atol=1e-9)
    # yaw interpolated along the short arc across +-pi
    yaw = (3.1 + 0.1 * seen + math.pi) % (2 * math.pi) - math.pi
    np.testing.assert_allclose((nb.yaw + math.pi) % (2 * math.pi) - math.pi, yaw, atol=1e-9)


def test_following_measures_conventions():
    ttc, thw, drac = metrics.following_measures(
        np.array([np.inf, 20.0, 20.0, -1.0, -1.0, 20.0]),
        np.array([np.nan, -2.0, 4.0, 4.0, -1.0, 4.0]),
        np.array([10.0, 10.0, 10.0, 10.0, 10.0, 0.0]),
    )
    np.testing.assert_array_equal(ttc, [np.inf, np.inf, 5.0, 0.0, 0.0, 5.0])
    np.testing.assert_array_equal(thw, [np.inf, 2.0, 2.0, 0.0, 0.0, np.inf])
    np.testing.assert_array_equal(drac, [0.0, 0.0, 0.4, np.inf, 0.0, 0.4])


def test_planner_target_lane_wins_for_back_to_back_changes():
    """Two changes with no keep between them (left, then straight back): the planner's
    logged target lane tells them apart where the mode column cannot."""
    t = np.arange(0.0, 8.0, 0.02)
    d = np.where(t < 4.0, 4.0 * t / 4.0, 4.0 - 4.0 * (t - 4.0) / 4.0)
    lane = (d > 2.0).astype(np.int64)
    planned = np.where(t < 4.0, 1, 0)
    traj = trajectory(t, 20.0 * t, 20.0, d=d, lane=lane, mode="change",
                      plan_target_lane=planned)  # fmt: skip
    empty = pd.DataFrame({c: pd.Series(dtype=dt) for c, dt in TRAFFIC_COLUMNS.items()})
    _, per_tick = metrics.compute(traj, empty, EGO)
    np.testing.assert_array_equal(per_tick["target_lane"], planned)


def test_crossing_traffic_on_another_road_is_a_junction_conflict_not_a_leader():
    """The ego drives +x at 10 m/s through the origin at t = 5 s; a car on the crossing road
    (lane -1) drives +y and reaches the origin 0.5 s later: a near miss. The same car 8 s
    later is no conflict."""
    t = np.arange(0.0, 10.0, 0.05)
    traj = trajectory(t, 10.0 * t - 50.0, 10.0)
    near = vehicle("cross", t, 0.0, 10.0, d=10.0 * t - 55.0, lane=-1, yaw=math.pi / 2)
    far = vehicle("late", t, 0.0, 10.0, d=10.0 * t - 135.0, lane=-1, yaw=math.pi / 2)
    summary, per_tick = metrics.compute(traj, traffic(near, far), VehicleParams())
    assert summary["junction_conflicts"] == 1
    assert summary["junction_conflict_ids"] == ["cross"]
    # on another road: never the ego's leader, whatever its projection says
    assert not per_tick["leader_id"].astype(str).eq("cross").any()


def test_a_feeder_placed_where_it_will_enter_is_no_leader():
    """A car on a side road that will turn into the ego's road ahead is placed, for the
    planner, in the ego's lane at its entry (``entering``); it is 20 m off, on the side
    road (its x, y). As a leader it gave a gap of -4.9 m and a TTC of 0 on a generated grid with no
    contact. Flagged, it is on another road for the metrics; unflagged, the same rows lead."""
    t = np.arange(0.0, 2.0, 0.05)
    traj = trajectory(t, 10.0 * t, 10.0)
    beside = dict(t=t, s=10.0 * t + 1.0, speed=5.0)  # overlapping the ego along s

    def off_the_road(rows):  # where it is: on the side road, 20 m to the ego's left
        return rows.assign(y=rows["y"] + 20.0, yaw=math.pi / 2)

    placed = off_the_road(vehicle("side", entering=True, **beside))
    summary, per_tick = metrics.compute(traj, traffic(placed), VehicleParams())
    assert not per_tick["leader_id"].astype(str).eq("side").any()
    assert summary["min_gap_m"] == math.inf and summary["min_ttc_s"] == math.inf
    assert summary["collisions"] == 0
    unflagged = off_the_road(vehicle("side", **beside))
    summary, _ = metrics.compute(traj, traffic(unflagged), VehicleParams())
    assert summary["min_gap_m"] < 0.0
