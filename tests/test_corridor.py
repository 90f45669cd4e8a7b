"""Corridor.locate (whole-array) against the straightforward loop it replaced."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_apf.geometry import PLAIN_FLOAT_MAX
from sumo_apf.geometry.corridor import Corridor, CorridorLane


def _reference_locate(corridor: Corridor, lane_ids, lane_pos, s_near):
    """The per-vehicle loop: np.interp on every stretch, the nearest to s_near first."""
    n = len(lane_ids)
    s, lane, feeder = np.full(n, np.nan), np.full(n, -1, dtype=int), np.zeros(n, dtype=bool)
    for i, lid in enumerate(lane_ids):
        best = None
        for ln in corridor.stretches(lid):
            si = float(np.interp(lane_pos[i], ln.pos, ln.s))
            if best is None or abs(si - s_near) < abs(best[0] - s_near):
                best = (si, ln)
        if best is not None:
            s[i], lane[i], feeder[i] = best[0], best[1].lane, best[1].feeder
    return s, lane, feeder


def _random_corridor(rng) -> Corridor:
    lanes = []
    for k in range(rng.integers(1, 7)):
        for _ in range(rng.integers(1, 4)):  # a lane the route visits up to three times
            m = int(rng.integers(1, 12))
            step = np.where(rng.random(m) < 0.15, 0.0, rng.uniform(0.1, 30.0, m))
            pos = np.cumsum(step) - rng.uniform(0.0, 5.0)  # repeated samples included
            s = rng.uniform(0.0, 800.0) + np.cumsum(rng.uniform(0.05, 35.0, m))
            lanes.append(CorridorLane(f"e{k}_0", int(rng.integers(0, 3)), pos, s,
                                      bool(rng.random() < 0.3)))  # fmt: skip
    return Corridor(lanes)


@pytest.mark.parametrize("seed", range(40))
def test_locate_is_identical_to_the_loop_over_vehicles(seed):
    rng = np.random.default_rng(seed)
    corridor = _random_corridor(rng)
    known = sorted(corridor.lane_ids())
    n = int(rng.integers(0, 60))
    ids = [known[rng.integers(len(known))] if rng.random() < 0.8 else "other_0"
           for _ in range(n)]  # fmt: skip
    stretch = [corridor.stretches(i) for i in ids]
    pos = rng.uniform(-10.0, 300.0, n)
    # exact knots, both ends and beyond, and ties between stretches
    for i in range(n):
        if stretch[i] and rng.random() < 0.3:
            pos[i] = rng.choice(stretch[i][0].pos)
    s_near = float(rng.uniform(0.0, 900.0))
    got = corridor.locate(ids, pos, s_near)
    want = _reference_locate(corridor, ids, pos, s_near)
    for g, w in zip(got, want, strict=True):
        np.testing.assert_array_equal(g, w)
        assert g.dtype == w.dtype


def test_locate_takes_the_first_stretch_on_a_tie():
    pos = np.array([0.0, 10.0])
    corridor = Corridor([CorridorLane("a_0", 0, pos, np.array([0.0, 10.0])),
                         CorridorLane("a_0", 1, pos, np.array([20.0, 30.0]))])  # fmt: skip
    s, lane, _ = corridor.locate(["a_0"], np.array([0.0]), 10.0)
    assert s[0] == 0.0 and lane[0] == 0


def test_a_car_on_a_lane_the_layout_does_not_have_yet_keeps_its_own_lane():
    """Lanes 1 and 2 begin at s = 100 m (lane 0 on its own before). A car on SUMO lane
    "main_2" (corridor lane 2) half a metre before that, 6.4 m left of the reference line,
    is in lane 2, not in lane 0, the only lane present where it is; one on "main_1" at
    110 m straddling into lane 2 is in the lane nearest to it."""
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection
    from sumo_apf.geometry.refline import ReferenceLine
    from sumo_apf.perception import Detections, place_on_road

    line = ReferenceLine(np.array([[0.0, 0.0], [400.0, 0.0]]))
    layout = LaneLayout([LaneSection(0.0, (3.2,)), LaneSection(100.0, (3.2, 3.2, 3.2))])
    corridor = Corridor([
        CorridorLane("main_1", 1, np.array([0.0, 300.0]), np.array([99.5, 399.5])),
        CorridorLane("main_2", 2, np.array([0.0, 300.0]), np.array([99.5, 399.5])),
    ])  # fmt: skip
    x, y = np.array([99.5, 110.0]), np.array([6.4, 5.0])
    n = len(x)
    z = np.zeros(n)
    det = Detections(("a", "b"), x, y, z, z, z, np.full(n, 4.6), np.full(n, 1.8),
                     ("main_2", "main_1"), np.array([0.0, 10.5]))  # fmt: skip
    placed = place_on_road(det, line, layout, corridor, 90.0)
    assert placed.lane.tolist() == [2, 2]
    assert placed.s == pytest.approx([99.5, 110.0])


def test_a_car_standing_in_the_junction_on_another_roads_lane_is_in_the_egos_lane():
    """Two lanes (centres 0 and 3.2 m). Inside a junction, on internal lanes of other
    roads: "a" crosses the ego's road at 10 m/s (yaw 90 deg), "b" turns across from the
    other side (yaw 180 deg), "c" waits in the box beside the road (its centre off it).
    "d" is on another road's normal lane over the ego's lane (a bridge): another road.
    "a" and "b" are obstacles in the lane they stand in that do not move on along s;
    "c" and "d" stay on another road, their speeds as reported."""
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection
    from sumo_apf.geometry.refline import ReferenceLine
    from sumo_apf.perception import Detections, place_on_road

    line = ReferenceLine(np.array([[0.0, 0.0], [400.0, 0.0]]))
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2))])
    corridor = Corridor([CorridorLane("main_0", 0, np.array([0.0, 400.0]),
                                      np.array([0.0, 400.0]))])  # fmt: skip
    x, y = np.array([120.0, 125.0, 130.0, 140.0]), np.array([0.3, 3.0, 6.5, 0.0])
    yaw = np.array([0.5 * np.pi, np.pi, 0.5 * np.pi, 0.0])
    speed = np.array([10.0, 6.0, 4.0, 15.0])
    n = len(x)
    z = np.zeros(n)
    det = Detections(("a", "b", "c", "d"), x, y, yaw, speed, z, np.full(n, 4.6),
                     np.full(n, 1.8), (":J1_3_0", ":J1_7_0", ":J1_5_0", "bridge_0"),
                     z)  # fmt: skip
    placed = place_on_road(det, line, layout, corridor, 100.0)
    assert placed.lane.tolist() == [0, 1, -1, -1]
    assert placed.s == pytest.approx(x) and placed.d == pytest.approx(y)
    assert placed.speed[:2] == pytest.approx([0.0, 0.0], abs=1e-9)
    assert placed.speed[2:].tolist() == [4.0, 15.0]
    assert det.speed.tolist() == [10.0, 6.0, 4.0, 15.0]  # the detections are not changed
    on = placed.on_corridor()
    assert on.ids == ("a", "b")


def test_a_feeder_waiting_on_its_approach_is_not_yet_in_the_egos_lane():
    """A cross street feeds the ego's road at 200 m (its traffic turns in, lane 0). A car
    on it moving towards the junction is placed where it will enter; one standing at its
    stop line (its signal, its right of way) is another road's: placed at the entry it
    blocked a driven car at its own stop line, which another driven car waited for in
    turn (a grid junction held up for good)."""
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection
    from sumo_apf.geometry.refline import ReferenceLine
    from sumo_apf.perception import Detections, place_on_road

    line = ReferenceLine(np.array([[0.0, 0.0], [400.0, 0.0]]))
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2))])
    corridor = Corridor([
        CorridorLane("main_0", 0, np.array([0.0, 400.0]), np.array([0.0, 400.0])),
        CorridorLane("cross_0", 0, np.array([0.0, 100.0]), np.array([200.0, 200.0]),
                     feeder=True),
    ])  # fmt: skip
    x, y = np.array([198.0, 198.0]), np.array([-30.0, -20.0])
    n = len(x)
    z = np.zeros(n)
    det = Detections(("moving", "waiting"), x, y, np.full(n, 0.5 * np.pi),
                     np.array([8.0, 0.0]), z, np.full(n, 4.6), np.full(n, 1.8),
                     ("cross_0", "cross_0"), np.array([70.0, 80.0]))  # fmt: skip
    placed = place_on_road(det, line, layout, corridor, 150.0)
    assert placed.lane.tolist() == [0, -1]
    assert placed.s[0] == pytest.approx(200.0) and placed.d[0] == pytest.approx(0.0)
    assert placed.on_corridor().ids == ("moving",)
    # placed where it will enter, not where it is (the logs' following metrics skip it)
    assert placed.entering.tolist() == [True, False]
    assert placed.on_corridor().entering.tolist() == [True]


def test_a_car_in_the_junction_where_the_route_ends_is_in_the_way_only_right_there():
    """The route ends at 400 m, at a junction. A car on an internal lane there, its centre
    2 m past the end, stands in the ego's way (at s = the end); one 40 m on, in a
    junction further ahead, does not."""
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection
    from sumo_apf.geometry.refline import ReferenceLine
    from sumo_apf.perception import Detections, place_on_road

    line = ReferenceLine(np.array([[0.0, 0.0], [400.0, 0.0]]))
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2))])
    corridor = Corridor([CorridorLane("main_0", 0, np.array([0.0, 400.0]),
                                      np.array([0.0, 400.0]))])  # fmt: skip
    x, y = np.array([402.0, 440.0]), np.array([0.3, 0.0])
    n = len(x)
    z = np.zeros(n)
    det = Detections(("near", "far"), x, y, z, z, z, np.full(n, 4.6), np.full(n, 1.8),
                     (":J9_4_0", ":J10_1_0"), z)  # fmt: skip
    placed = place_on_road(det, line, layout, corridor, 350.0)
    assert placed.lane.tolist() == [0, -1]
    assert placed.s[0] == pytest.approx(line.length)


@pytest.mark.parametrize("seed", range(40))
def test_locate_of_a_few_vehicles_is_identical_to_the_loop(seed):
    """Up to geometry.PLAIN_FLOAT_MAX take the plain-float loop: the same arrays."""
    rng = np.random.default_rng(1000 + seed)
    corridor = _random_corridor(rng)
    known = sorted(corridor.lane_ids())
    n = int(rng.integers(0, PLAIN_FLOAT_MAX + 1))
    ids = [known[rng.integers(len(known))] if rng.random() < 0.8 else "other_0"
           for _ in range(n)]  # fmt: skip
    pos = rng.uniform(-10.0, 300.0, n)
    for i in range(n):
        st = corridor.stretches(ids[i])
        if st and rng.random() < 0.4:  # exact knots, first and last included
            pos[i] = rng.choice(st[int(rng.integers(len(st)))].pos)
    s_near = float(rng.uniform(0.0, 900.0))
    got = corridor.locate(ids, pos, s_near)
    want = _reference_locate(corridor, ids, pos, s_near)
    for g, w in zip(got, want, strict=True):
        np.testing.assert_array_equal(g, w)
        assert g.dtype == w.dtype and g.shape == w.shape


@pytest.mark.parametrize("yaw", [0.0, 0.3, 0.25 * np.pi, 0.5 * np.pi, 2.5, -0.7])
def test_a_footprints_d_range_is_that_of_its_corners(yaw):
    """place_on_road's d_lo, d_hi: the least and greatest d of the footprint's corners
    (a straight road: d is y) for a heading within 60 degrees of the road's either way
    (a car along the road spans d -+ w/2); headed across, d -+ w/2."""
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection
    from sumo_apf.geometry.refline import ReferenceLine
    from sumo_apf.perception import Detections, place_on_road

    line = ReferenceLine(np.array([[0.0, 0.0], [400.0, 0.0]]))
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2))])
    corridor = Corridor([CorridorLane("main_0", 0, np.array([0.0, 400.0]),
                                      np.array([0.0, 400.0]))])  # fmt: skip
    length, width = np.array([12.0, 4.6]), np.array([2.5, 1.8])
    x, y = np.array([100.0, 150.0]), np.array([0.4, -0.3])
    z = np.zeros(2)
    det = Detections(("truck", "car"), x, y, np.full(2, yaw), z, z, length, width,
                     ("main_0", "main_0"), x)  # fmt: skip
    placed = place_on_road(det, line, layout, corridor, 120.0)
    for i in range(2):
        corner_y = [y[i] + a * 0.5 * length[i] * np.sin(yaw) + b * 0.5 * width[i] * np.cos(yaw)
                    for a in (-1, 1) for b in (-1, 1)]  # fmt: skip
        if abs(np.cos(yaw)) < 0.5:  # across
            corner_y = [y[i] - 0.5 * width[i], y[i] + 0.5 * width[i]]
        assert placed.d_lo[i] == pytest.approx(min(corner_y), abs=1e-9)
        assert placed.d_hi[i] == pytest.approx(max(corner_y), abs=1e-9)


def test_a_feeders_d_range_is_where_it_will_enter():
    """A 12 m truck on a slip road joining lane 0 at 45 degrees, its centre 4.5 m right of
    lane 0's: placed in lane 0 at the lane's centre (where it will enter), its d range
    is that lane's centre -+ half its width, not its footprint where it is (in a junction
    box the lanes of every approach overlap)."""
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection
    from sumo_apf.geometry.refline import ReferenceLine
    from sumo_apf.perception import Detections, place_on_road

    line = ReferenceLine(np.array([[0.0, 0.0], [400.0, 0.0]]))
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2))])  # lane 0's centre at d = 0
    corridor = Corridor([
        CorridorLane("main_0", 0, np.array([0.0, 400.0]), np.array([0.0, 400.0])),
        CorridorLane("ramp_0", 0, np.array([0.0, 40.0]), np.array([180.0, 200.0]),
                     feeder=True),
    ])  # fmt: skip
    det = Detections(("truck",), np.array([196.0]), np.array([-4.5]), np.array([0.25 * np.pi]),
                     np.array([5.0]), np.zeros(1), np.array([12.0]), np.array([1.8]),
                     ("ramp_0",), np.array([32.0]))  # fmt: skip
    placed = place_on_road(det, line, layout, corridor, 150.0)
    assert placed.lane.tolist() == [0] and placed.d[0] == pytest.approx(0.0)
    assert (placed.d_lo[0], placed.d_hi[0]) == pytest.approx((-0.9, 0.9))
