"""The lane-change strategy of Fig. 5 on a straight road, without SUMO."""

import dataclasses

import numpy as np
import pytest

from sumo_apf.config import default_config, with_overrides
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.gdm import GdmPath
from sumo_apf.planning.road_hazards import lane_end_walls
from sumo_apf.planning.strategy import ApfPlanner

V = 70 / 3.6
LINE = ReferenceLine(np.array([[0.0, 0.0], [2000.0, 0.0]]))


def layout(*widths_per_section, starts=None):
    starts = starts or [0.0] + [500.0 * (i + 1) for i in range(len(widths_per_section) - 1)]
    return LaneLayout(
        [LaneSection(s0, w) for s0, w in zip(starts, widths_per_section, strict=True)]
    )


def ego_at(s, d, lane, speed=V):
    return EgoObservation(0.0, s, d, 0.0, speed, 0.0, s, d, lane)


def traffic(*cars):
    """cars: (id, s, d, lane, speed)."""
    if not cars:
        return Neighbours.empty()
    ids, s, d, lane, speed = zip(*cars, strict=True)
    n = len(cars)
    s, d = np.array(s, float), np.array(d, float)
    return Neighbours(tuple(ids), s, d, np.zeros(n), np.array(speed, float), np.zeros(n),
                      np.full(n, 4.6), np.full(n, 1.8), s, d, np.array(lane))  # fmt: skip


def planner(lay, **overrides):
    return ApfPlanner(with_overrides(default_config(), overrides), LINE, lay)


def test_overtakes_on_the_left_by_default():
    p = planner(layout((4.0, 4.0)))
    ref = p.plan(ego_at(100.0, 0.0, 0), traffic(("to", 160.0, 0.0, 0, 0.0)))
    assert ref.mode == "change" and ref.target_id == "to"
    assert p.change.target_lane == 1
    assert ref.sample(240.0)["d"] == pytest.approx(4.0, abs=0.1)


def test_uses_the_right_when_the_left_is_missing():
    p = planner(layout((4.0, 4.0)))
    p.lane = 1
    ref = p.plan(ego_at(100.0, 4.0, 1), traffic(("to", 160.0, 4.0, 1, 0.0)))
    assert ref.mode == "change" and p.change.target_lane == 0
    assert ref.sample(240.0)["d"] == pytest.approx(0.0, abs=0.1)


def test_uses_the_right_when_configured():
    p = planner(layout((4.0, 4.0, 4.0)), **{"strategy.passing_sides": "right"})
    p.lane = 1
    p.plan(ego_at(100.0, 4.0, 1), traffic(("to", 160.0, 4.0, 1, 0.0)))
    assert p.change.target_lane == 0


def test_three_lanes_default_is_left():
    p = planner(layout((3.75, 3.75, 3.75)))
    p.lane = 1
    p.plan(ego_at(100.0, 3.75, 1), traffic(("to", 160.0, 3.75, 1, 0.0)))
    assert p.change.target_lane == 2


@pytest.mark.parametrize(
    "lay",
    [layout((4.0,)), layout((4.0, 4.0), (4.0,), starts=[0.0, 150.0])],
    ids=["single-lane road", "left lane ends ahead"],
)
def test_a_lane_that_does_not_exist_is_never_a_target(lay):
    p = planner(lay, **{"strategy.passing_sides": "left"})
    ref = p.plan(ego_at(100.0, 0.0, 0), traffic(("to", 170.0, 0.0, 0, 0.0)))
    assert ref.mode == "follow" and p.change is None
    assert np.allclose(ref.d, 0.0)
    assert ref.speed[-1] < V - 1.0  # slows for the stopped car


def test_no_target_when_the_leader_is_not_slower_or_beyond_the_horizon():
    p = planner(layout((4.0, 4.0)))
    assert p.plan(ego_at(100.0, 0.0, 0), traffic(("lead", 160.0, 0.0, 0, V))).mode == "keep"
    far = traffic(("far", 100.0 + 130.0, 0.0, 0, 0.0))
    assert p.plan(ego_at(100.0, 0.0, 0), far).mode == "keep"


def test_path_is_committed_and_speed_replanned_until_the_target_centre():
    p = planner(layout((4.0, 4.0)))
    cars = traffic(("to", 160.0, 0.0, 0, 0.0))
    first = p.plan(ego_at(100.0, 0.0, 0), cars)
    committed = p.change.path
    s = 100.0
    for _ in range(200):
        s += V * 0.05
        d = float(np.interp(s, first.s, first.d))
        before = dict(p.clock.totals)
        ref = p.plan(ego_at(s, d, int(d > 2.0)), cars)
        if p.change is None:
            break
        assert p.change.path is committed  # no path re-planning during the change
        spent = p.clock.since(before)
        assert ref.mode == "change" and spent["path"] == 0.0 and spent["speed"] > 0
    assert p.change is None and p.lane == 1 and p.lane_changes == 1
    assert p.plan(ego_at(s, 4.0, 1), cars).mode == "keep"


def test_target_lane_vehicle_alongside_blocks_the_change():
    p = planner(layout((4.0, 4.0)))
    cars = traffic(("to", 160.0, 0.0, 0, 0.0), ("side", 102.0, 4.0, 1, V))
    ref = p.plan(ego_at(100.0, 0.0, 0), cars)
    assert ref.mode == "follow" and p.change is None


def test_a_change_found_infeasible_is_tried_again_after_the_retry_interval():
    """Blocked by a car alongside at t = 0; the car is gone at 0.1 s: the same TO is
    tried again only from 0.25 s (``strategy.retry_interval``), a new TO at once, and
    with the interval 0 every cycle."""
    free = traffic(("to", 160.0, 0.0, 0, 0.0))
    blocked = traffic(("to", 160.0, 0.0, 0, 0.0), ("side", 102.0, 4.0, 1, V))

    def ego(t):
        return dataclasses.replace(ego_at(100.0 + V * t, 0.0, 0), t=t)

    p = planner(layout((4.0, 4.0)))
    assert p.plan(ego(0.0), blocked).mode == "follow"
    assert p.plan(ego(0.1), free).mode == "follow"  # not tried yet
    assert p.plan(ego(0.25), free).mode == "change"
    p = planner(layout((4.0, 4.0)))
    p.plan(ego(0.0), blocked)
    other = traffic(("to2", 160.0, 0.0, 0, 0.0))
    assert p.plan(ego(0.05), other).mode == "change"  # another TO: tried at once
    p = planner(layout((4.0, 4.0)), **{"strategy.retry_interval": 0.0})
    p.plan(ego(0.0), blocked)
    assert p.plan(ego(0.05), free).mode == "change"


def test_a_committed_change_the_ego_has_left_is_replanned_from_where_it_is():
    p = planner(layout((4.0, 4.0)))
    to = traffic(("to", 160.0, 0.0, 0, 0.0))
    p.plan(ego_at(100.0, 0.0, 0), to)
    assert p.change is not None
    path_d = float(np.interp(110.0, p.change.path.s, p.change.path.d))
    # within the tolerance of its path: the change goes on
    p.plan(ego_at(110.0, path_d + 0.5, 0), to)
    assert p.change is not None and p.replans == 0
    # thrown 1.5 m off it (to the right of the road's lane 0): dropped and planned anew
    ref = p.plan(ego_at(112.0, path_d - 1.5, 0), to)
    assert p.replans == 1
    assert ref.s[0] <= 112.0 <= ref.s[-1]
    # the new plan starts where the ego is, not on the path it left
    assert abs(ref.sample(112.0)["d"] - (path_d - 1.5)) < abs(ref.sample(112.0)["d"] - path_d)


def test_follower_gap_criterion_physics():
    """A follower must be able to brake at 3 m/s^2 after 1 s to the ego's speed and stay
    2.5 m behind: 20 m behind at +15 m/s it cannot (needs 2.5 + 15 + 37.5 = 55 m); 60 m
    behind at +5 m/s it can (needs 11.7 m, and still has it after 5 s of closing)."""
    from sumo_apf.planning.gap_acceptance import followers_can_stay_behind, required_follower_gap

    params = default_config().strategy
    assert required_follower_gap(35.0, 20.0, params) == pytest.approx(55.0)
    assert required_follower_gap(25.0, 20.0, params) == pytest.approx(2.5 + 5.0 + 25.0 / 6.0)
    assert required_follower_gap(15.0, 20.0, params) == pytest.approx(2.5)  # slower: g_0
    t = np.linspace(0.0, 5.0, 51)
    ego_s, ego_v = 20.0 * t, np.full_like(t, 20.0)

    def safe(behind, dv):  # follower's front ``behind`` m behind the ego's rear
        rel_s = -(behind + 2.3 + 2.3)  # centres: ego cg_to_rear and half a 4.6 m car
        follower = np.array([rel_s]), np.array([20.0 + dv]), np.array([4.6])
        return followers_can_stay_behind(t, ego_s, ego_v, 0, *follower, 2.3, params)

    assert not safe(20.0, 15.0)
    assert safe(60.0, 5.0)


def test_a_change_not_yet_across_is_abandoned_when_a_fast_follower_appears():
    p = planner(layout((4.0, 4.0)))
    ref = p.plan(ego_at(100.0, 0.0, 0), traffic(("to", 160.0, 0.0, 0, 0.0)))
    assert ref.mode == "change" and p.change.target_lane == 1
    # a car at +15 m/s appears 20 m behind in the target lane before the ego has crossed
    fast = ("fast", 75.0, 4.0, 1, V + 15.0)
    ref = p.plan(ego_at(102.0, 0.5, 0), traffic(("to", 160.0, 0.0, 0, 0.0), fast))
    assert p.change is None and ref.mode == "follow"
    assert ref.sample(130.0)["d"] == pytest.approx(0.0, abs=0.1)  # back to its lane


@pytest.mark.parametrize(
    "speed, merges", [(30.0, False), (12.0, True)], ids=["fast flow: wait", "slow flow: merge"]
)
def test_a_forced_merge_waits_at_the_wall_for_a_gap_the_follower_can_keep(speed, merges):
    """Lane 0 stops serving the route at 300 m: its wall is the TO. Behind the ego (10 m/s)
    in the target lane, two cars 50 m apart: it may let the first pass, but the second,
    75 m behind at 30 m/s, closes below the merge's S_e before the change is done, so the
    ego follows the wall; at 12 m/s the gap holds."""
    from sumo_apf.planning.road_hazards import lane_end_walls

    lay = LaneLayout([LaneSection(0.0, (4.0, 4.0), route_ends=(300.0, np.inf))])
    p = planner(lay)
    ego = ego_at(255.0, 0.0, 0, speed=10.0)
    flow = traffic(("first", 230.0, 4.0, 1, speed), ("second", 180.0, 4.0, 1, speed))
    cars = lane_end_walls(LINE, lay, ego.s, ego.speed, flow, p.cfg.road, 150.0)
    ref = p.plan(ego, cars)
    assert ref.target_id == "lane-end:0"
    assert (ref.mode == "change") == merges


def test_the_middle_lane_of_two_changes_to_an_exit_is_taken_near_the_exit():
    """Three lanes; the route leaves by lane 0 at 600 m, where the other two end. From
    lane 2 at 500 m, 100 m before the exit (less than the plan length), the first of the
    two changes goes to lane 1, present only up to where the route leaves it. It was
    never tried there (not present along the whole plan): on a generated motorway at 1 s
    steps the ego stood at its wall for good."""
    from sumo_apf.planning.road_hazards import lane_end_walls

    lay = LaneLayout([LaneSection(0.0, (4.0, 4.0, 4.0), route_ends=(np.inf, 600.0, 600.0)),
                      LaneSection(600.0, (4.0,))])  # fmt: skip
    p = planner(lay)
    ego = ego_at(500.0, 8.0, 2, speed=15.0)
    assert ego.s + p.cfg.strategy.plan_length > 600.0
    cars = lane_end_walls(LINE, lay, ego.s, ego.speed, Neighbours.empty(), p.cfg.road, 150.0)
    ref = p.plan(ego, cars)
    assert ref.target_id == "lane-end:2" and ref.mode == "change"
    assert ref.target_lane == 1


def test_a_red_light_beyond_a_car_the_ego_has_half_passed_still_stops_it():
    """A car whose rear the ego's front has passed (gap < 0: cutting in, or in a
    junction) is the nearest "leader"; a red light 30 m ahead in the ego's lane still
    holds. Following that car alone, a driven car drove through red lights."""
    p = planner(layout((4.0, 4.0)))
    ego = ego_at(100.0, 0.0, 0, speed=10.0)
    cars = traffic(("cutting_in", 103.0, 0.5, 0, 10.0), ("signal:J1:0:0", 130.0, 0.0, 0, 0.0))
    assert p.leader(ego, cars, 0).id == "cutting_in" and p.leader(ego, cars, 0).gap < 0
    ref = p.plan(ego, cars)
    assert ref.sample(124.0)["speed"] < 0.5  # it stops before the line
    alone = planner(layout((4.0, 4.0))).plan(ego, traffic(("cutting_in", 103.0, 0.5, 0, 10.0)))
    assert alone.sample(124.0)["speed"] > 5.0  # (the car alone: followed, on past the line)


def test_a_merge_across_at_a_standstill_does_not_wait_for_the_queue_behind_it():
    """A forced merge committed at walking pace into an empty lane (lane 0 ends at
    300 m); the ego stops with its centre across the line, and the cars that came up
    behind it in the target lane stop behind it. It goes on: the flow a merge matches
    is the one ahead once it is across (matched to the stopped queue too, it planned
    to stand, the queue with it, for good: SUMO's ramp, seed 10 with ``ca``)."""
    from sumo_apf.planning.road_hazards import lane_end_walls

    lay = LaneLayout([LaneSection(0.0, (4.0, 4.0), route_ends=(300.0, np.inf))])
    p = planner(lay)
    ego = ego_at(270.0, 0.0, 0, speed=3.0)
    p.plan(ego, lane_end_walls(LINE, lay, ego.s, ego.speed, traffic(), p.cfg.road, 150.0))
    change = p.change
    assert change is not None and change.target_lane == 1
    s = float(change.path.s[np.argmax(change.path.d > 2.5)])
    d = float(np.interp(s, change.path.s, change.path.d))
    assert s < 290.0  # the path's centre crosses well before the lane's end
    ego = ego_at(s, d, 1, speed=0.0)  # on its path, its centre across the line, at rest
    queue = traffic(("q1", s - 8.0, 4.0, 1, 0.0), ("q2", s - 15.0, 4.0, 1, 0.0))
    ref = p.plan(ego, lane_end_walls(LINE, lay, ego.s, ego.speed, queue, p.cfg.road, 150.0))
    assert p.change is change and ref.mode == "change"
    assert ref.sample(s + 10.0)["speed"] > 2.0


@pytest.mark.parametrize("speed, gives_up", [(8.0, True), (25.0, False)])
def test_a_forced_merge_is_given_up_only_while_the_ego_can_still_wait(speed, gives_up):
    """A merge committed at 200 m into an empty lane (lane 0 ends at 300 m); at 205 m,
    before the ego has crossed, a car appears 10 m behind in the target lane, 5 m/s
    faster. At 8 m/s the ego could still stop 12 m (``road.lane_end_wait_room``) before
    the end: it gives the merge up and re-plans one that lets the car pass. At 25 m/s it
    could not (104 m of braking at 3 m/s^2, 94 m left): the committed merge goes on,
    since waiting at the end without room for a change from standstill is for ever."""
    from sumo_apf.planning.road_hazards import lane_end_walls

    lay = LaneLayout([LaneSection(0.0, (4.0, 4.0), route_ends=(300.0, np.inf))])
    p = planner(lay)
    ego = ego_at(200.0, 0.0, 0, speed=8.0)
    p.plan(ego, lane_end_walls(LINE, lay, ego.s, ego.speed, traffic(), p.cfg.road, 150.0))
    first = p.change
    assert first is not None and first.let_pass == ()
    ego = ego_at(205.0, float(np.interp(205.0, first.path.s, first.path.d)), 0, speed=speed)
    fast = traffic(("fast", 195.0, 4.0, 1, speed + 5.0))
    ref = p.plan(ego, lane_end_walls(LINE, lay, ego.s, ego.speed, fast, p.cfg.road, 150.0))
    assert ref.mode == "change"
    assert (p.change is not first) == gives_up
    assert p.change.let_pass == (("fast",) if gives_up else ())


def _merge_committed_near_the_end():
    """Lane 0 ends at 300 m; a merge into lane 1 committed at 1.5 m/s from 285 m, too near
    the end to give it up (``_can_wait``). (planner, layout, path, [m] where its footprint
    enters lane 1)."""
    lay = LaneLayout([LaneSection(0.0, (4.0, 4.0), route_ends=(300.0, np.inf))])
    p = planner(lay)
    s, v = 285.0, 1.5
    p.plan(ego_at(s, 0.0, 0, v), lane_end_walls(LINE, lay, s, v, traffic(), p.cfg.road, 150.0))
    path = p.change.path
    return p, lay, path, s + p._entry(s, path, 1)


def test_a_forced_merge_past_giving_up_waits_short_of_the_lane_for_a_fast_follower():
    """Lane 0 ends at 300 m; the ego merges at 1.5 m/s from 285 m, too near the end to give
    the merge up (``_can_wait``). Then a car at 26.7 m/s is beside it and one at 27.8 m/s
    110 m behind in the target lane: it waits short of where its footprint enters the
    lane until the second has passed, then goes on. Following the car beside it (the
    nearest ahead), it crept into the lane 1 m/s faster with the second still behind:
    a car at the end of SUMO's on-ramp was so run into by a truck at 19 m/s."""
    p, lay, path, entry = _merge_committed_near_the_end()
    s, v = 285.0, 1.5
    reached_before_it_passed = -np.inf
    for k in range(1, 101):  # 5 s: the ego drives its path at the planned speed
        t = 0.05 * k
        cars = traffic(("beside", 285.0 + 26.7 * t, 4.0, 1, 26.7),
                       ("fast", 175.0 + 27.8 * t, 4.0, 1, 27.8))  # fmt: skip
        d = float(np.interp(s, path.s, path.d))
        ego = ego_at(s, d, int(d > 2.0), v)
        ref = p.plan(ego, lane_end_walls(LINE, lay, s, v, cars, p.cfg.road, 150.0))
        assert ref.mode == "change" and p.change.path is path
        v_next = float(ref.sample(s + 0.025 * v + 1e-6)["speed"])
        s, v = s + 0.025 * (v + v_next), v_next
        if 175.0 + 27.8 * t < s:  # "fast" still behind
            reached_before_it_passed = max(reached_before_it_passed, s)
    assert reached_before_it_passed < entry - 0.4
    assert s > entry - 1.0 and v > 2.0  # it has passed: the merge goes on


@pytest.mark.parametrize("follower", [False, True])
def test_a_forced_merge_crawling_up_to_its_entry_stops_for_a_follower_it_would_cut_off(
    follower,
):
    """Lane 0 ends at 300 m; a merge committed at 285 m, too near the end to give it up.
    The ego crawls at 0.3 m/s 0.3 m short of where its footprint enters the lane (nearer
    than the margin its wait keeps). With a car 20 m behind at 11 m/s in the target lane
    it stops short of the lane; with none it goes on. Going on, a merge at the end of
    SUMO's on-ramp cut in 20 m ahead of a car at 11 m/s, which ran into it."""
    p, lay, path, entry = _merge_committed_near_the_end()
    s, v = entry - 0.3, 0.3
    cars = traffic(("fast", s - 20.0, 4.0, 1, 11.0)) if follower else traffic()
    ego = ego_at(s, float(np.interp(s, path.s, path.d)), 0, v)
    ref = p.plan(ego, lane_end_walls(LINE, lay, s, v, cars, p.cfg.road, 150.0))
    assert ref.mode == "change" and p.change.path is path
    stops = ref.sample(entry)["speed"] < 0.05
    assert stops == follower


@pytest.mark.parametrize("reach, leads", [(0.5, True), (0.2, False)])
def test_a_car_across_the_lane_line_is_a_leader_in_both_lanes(reach, leads):
    """A car 40 m ahead with its centre in lane 1 and its footprint ``reach`` [m] into the
    ego's lane 0 (the lanes 4 m wide, lane 0 from d = -2 to 2): 0.3 m or more puts it in
    lane 0 too. By its centre alone, a driven car on SUMO's ramp did not see a truck
    joining at 45 degrees across its lane (50 % driven, seed 1)."""
    p = planner(layout((4.0, 4.0)))
    ego = ego_at(100.0, 0.0, 0, speed=10.0)
    d = 2.0 - reach + 0.9  # its right edge (half width 0.9) reach into lane 0
    cars = traffic(("across", 140.0, d, 1, 5.0))
    assert cars.lane[0] == 1 and cars.d_lo[0] == pytest.approx(2.0 - reach)
    leader = p.leader(ego, cars, 0)
    assert (leader is not None and leader.id == "across") == leads
    assert p.leader(ego, cars, 1).id == "across"


def test_no_gap_yet_the_ego_drives_on_along_its_ending_lane_at_the_flows_speed():
    """Lane 0 ends at 400 m, the ego at 10 m/s at 300 m, and beside it a dense column
    at 20 m/s with no gap it can take. It does not follow the end as a standing leader
    (slowing towards it) but speeds up towards the flow: an acceleration lane's use."""
    from sumo_apf.planning.road_hazards import lane_end_walls

    lay = LaneLayout([LaneSection(0.0, (4.0, 4.0), route_ends=(400.0, np.inf))])
    p = planner(lay)
    ego = ego_at(300.0, 0.0, 0, speed=10.0)
    column = traffic(*[(f"c{i}", 230.0 + 8.0 * i, 4.0, 1, 20.0) for i in range(21)])
    ref = p.plan(ego, lane_end_walls(LINE, lay, ego.s, ego.speed, column, p.cfg.road, 150.0))
    assert ref.mode == "follow" and ref.target_id == "lane-end:0"
    assert ref.sample(340.0)["speed"] > 11.5  # from 10 m/s


@pytest.mark.parametrize("to_line", [16.9, 25.0])
def test_a_change_that_would_stand_across_the_line_is_not_begun(to_line):
    """Lane 1 ends at 321 m, a red light at the end of both lanes, a car ahead in lane 0
    driving on. At 2.7 m/s 16.9 m before the line the change into lane 0 would be done
    ~16 m on, past where the ego must stand d_0 behind the line: it waits in its lane
    (it began before, and stood across the lane line, where SUMO's drivers in lane 0 do
    not see it: they ran into it at 11 m/s, spider network). 25 m before the line the
    change is done in time, and begun."""
    from sumo_apf.planning.road_hazards import lane_end_walls

    lay = LaneLayout([LaneSection(0.0, (3.2, 3.2), route_ends=(np.inf, 321.0))])
    p = planner(lay)
    ego = ego_at(303.2, 3.2, 1, speed=2.66)
    line = ego.s + to_line
    cars = traffic(("on", 313.2, 0.0, 0, 12.75), ("signal:B4:0:0", line, 0.0, 0, 0.0),
                   ("signal:B4:0:1", line, 3.2, 1, 0.0))  # fmt: skip
    ref = p.plan(ego, lane_end_walls(LINE, lay, ego.s, ego.speed, cars, p.cfg.road, 150.0))
    if to_line < 20.0:
        assert ref.mode != "change" and p.change is None
        ahead = np.linspace(ego.s, line, 20)
        assert np.allclose([ref.sample(s)["d"] for s in ahead], 3.2)  # in its lane
        assert ref.sample(line - p.cfg.apf.standstill_distance)["speed"] < 0.1
    else:
        assert ref.mode == "change" and p.change.target_lane == 0


@pytest.mark.parametrize("curvature, speed", [(500.0, 0.0), (20.0, 0.5)])
def test_a_change_that_keeps_the_ego_standing_is_given_up(curvature, speed):
    """A committed change whose speed plan creeps below 1 m/s while the ego stands or
    crawls in its lane: given up after 2 s, the ego follows in its lane. (Its path bent
    around a tight turn capped the plan at ~0.1 m/s: a driven car stood a minute in a grid
    junction's exit, and SUMO's cars ran into it four times; here the committed path's
    curvature is set so. One out of a queue crawled 17 s across at 0.33 m/s.)"""
    p = planner(layout((4.0, 4.0)))
    cars = traffic(("to", 140.0, 0.0, 0, 0.0))
    p.plan(ego_at(100.0, 0.0, 0, speed=5.0), cars)
    assert p.change is not None
    bent = np.full(p.change.path.s.shape, curvature)
    bent.flags.writeable = False
    first = p.change.path
    p._path_curvature = (first, bent)
    modes = []
    for k in range(60):
        ego = EgoObservation(0.05 * k, 100.0, 0.0, 0.0, speed, 0.0, 100.0, 0.0, 0)
        ref = p.plan(ego, cars)
        modes.append(ref.mode)
        if ref.mode == "change":
            assert ref.sample(101.0)["speed"] < 1.0
    given_up = modes.index("follow")
    assert 0.05 * given_up == pytest.approx(2.0, abs=0.051)
    # then tried again after strategy.retry_interval, on a new path
    retry = round(p.cfg.strategy.retry_interval / 0.05)
    assert set(modes[given_up : given_up + retry]) == {"follow"}
    assert p.change is None or p.change.path is not first


def _shaped_path(s0: float, d_of_offset) -> GdmPath:
    s = s0 + np.arange(0.0, 60.0, 1.0)
    d = d_of_offset(s - s0)
    return GdmPath(s, d, True, 0, True, s, d)


def _sharp(x):  # 4 m across within 5 m: ~1 1/m, far past the car's tightest turn
    return 4.0 / (1.0 + np.exp(-2.0 * (x - 2.5)))


def _gentle(x):  # the same move over ~40 m: ~0.02 1/m
    return 4.0 / (1.0 + np.exp(-0.25 * (x - 20.0)))


def _gentle_then_bent(x):  # then a tail that bends hard past the arrival (a tight turn)
    return _gentle(x) + np.where(x > 48.0, 0.5 * (x - 48.0) ** 2, 0.0)


@pytest.mark.parametrize(
    "shape, begun", [(_sharp, False), (_gentle, True), (_gentle_then_bent, True)]
)
def test_no_change_on_a_path_tighter_than_the_car_can_turn(monkeypatch, shape, begun):
    """A change path bent tighter than tan(max_steer) / wheelbase anywhere up to its
    arrival at the target centre is no path (one that moved 3.4 m across within 5 m in a
    junction's exit capped its speed at 0.1 m/s and held the car standing); the settling
    tail beyond is not held against it (it may follow the lane into a tight turn)."""
    from sumo_apf.planning import strategy

    p = planner(layout((4.0, 4.0)))
    monkeypatch.setattr(strategy, "plan_path", lambda *a, **k: _shaped_path(a[1], shape))
    ref = p.plan(ego_at(100.0, 0.0, 0, speed=5.0), traffic(("to", 140.0, 0.0, 0, 0.0)))
    assert (ref.mode == "change") == begun


def test_a_sharp_change_enters_the_lane_with_its_nose_first():
    """A change 3.2 m across within ~10 m (from standstill at a lane end) heads ~20 deg
    off the road: its front corner reaches the target lane metres before a footprint
    held square to the road would. The entry is where that corner crosses the lane's
    edge, checked against the car's corner on the path's own geometry."""
    lay = layout((3.2, 3.2))
    p = planner(lay)
    s = np.arange(0.0, 30.0, 1.0)
    d = 3.2 - 3.2 * np.clip((s - 5.0) / 10.0, 0.0, 1.0)  # lane 1's centre to lane 0's
    path = GdmPath(s, d, True, 0, True, s, d)
    enter = p._entry(0.0, path, 0)
    veh = p.cfg.vehicle
    heading = np.arctan(np.gradient(d, s))
    corner = d - 0.5 * veh.width * np.cos(heading) - veh.cg_to_front * np.abs(np.sin(heading))
    first = s[np.argmax(corner < 1.6)]  # the front-right corner past lane 0's left edge
    square = s[np.argmax(d - 0.5 * veh.width < 1.6)]  # a footprint held square to the road
    assert enter == pytest.approx(first)
    assert enter < square - 1.0


def test_a_forced_merge_crawling_up_to_its_entry_stops_for_a_car_it_meant_to_let_pass():
    """As above, with the car 20 m behind among those the merge lets pass: the plan that
    goes on (following whoever is ahead) waits for nobody, so it stops all the same."""
    p, lay, path, entry = _merge_committed_near_the_end()
    p.change = dataclasses.replace(p.change, let_pass=("fast",))
    s, v = entry - 0.3, 0.3
    ego = ego_at(s, float(np.interp(s, path.s, path.d)), 0, v)
    cars = traffic(("fast", s - 20.0, 4.0, 1, 11.0))
    ref = p.plan(ego, lane_end_walls(LINE, lay, s, v, cars, p.cfg.road, 150.0))
    assert ref.mode == "change" and p.change.path is path
    assert ref.sample(entry)["speed"] < 0.05
