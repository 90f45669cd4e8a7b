"""The contact check's broad phase keeps every contact the footprint test alone finds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_apf import controlled
from sumo_apf.config import default_config
from sumo_apf.geometry.footprint import corners, overlaps
from sumo_apf.perception import Neighbours
from sumo_apf.sumo.bridge import EgoPose


@pytest.mark.parametrize("seed", range(30))
def test_broad_phase_gives_the_footprint_tests_contacts(seed):
    rng = np.random.default_rng(seed)
    cfg = default_config()
    v = cfg.vehicle
    n = int(rng.integers(0, 200))
    pose = EgoPose(*rng.uniform(-5, 5, 2), float(rng.uniform(-np.pi, np.pi)), 20.0)
    x, y = rng.uniform(-9, 9, n), rng.uniform(-9, 9, n)  # many touching, many near misses
    yaw, length, width = rng.uniform(-np.pi, np.pi, n), rng.uniform(2, 12, n), rng.uniform(1, 3, n)
    traffic = Neighbours(tuple(f"v{i}" for i in range(n)), x, y, yaw, rng.uniform(0, 30, n),
                         np.zeros(n), length, width, rng.uniform(-20, 20, n),
                         rng.uniform(-4, 4, n), np.zeros(n, dtype=int))  # fmt: skip
    tracker = controlled.CollisionTracker()
    controlled.check_contacts(1.0, pose, 0.0, 0.0, "keep", traffic, cfg, tracker)
    shift = v.cg_to_front - 0.5 * v.length
    ego = corners(pose.x + shift * math.cos(pose.yaw), pose.y + shift * math.sin(pose.yaw),
                  pose.yaw, v.length, v.width)  # fmt: skip
    want = {
        traffic.ids[i] for i in np.flatnonzero(overlaps(ego, corners(x, y, yaw, length, width)))
    }
    assert {e["other"] for e in tracker.events} == want


def _side_by_side(other_d_before: float, ego_d_before: float, before: bool = True,
                  other_yaw: float = 0.0, other_lane: int = 0, other_s_before: float = -2.0):
    """A contact on a straight road along x (s = x, d = y): the ego's footprint centred
    at (0, 2), heading 0.15 rad to the left, its rear corner on a car at (-2, 0.4) in
    lane ``other_lane`` headed ``other_yaw``. The step before (0.2 s) the car was at
    (other_s_before, other_d_before) and the ego at (0, ego_d_before)."""
    cfg = default_config()
    yaw = 0.15
    shift = cfg.vehicle.cg_to_front - 0.5 * cfg.vehicle.length
    pose = EgoPose(-shift * math.cos(yaw), 2.0 - shift * math.sin(yaw), yaw, 14.0)

    def car(s, d):
        return Neighbours(("car",), np.array([s]), np.array([d]), np.array([other_yaw]),
                          np.array([10.0]), np.zeros(1), np.array([5.0]), np.array([1.8]),
                          np.array([s]), np.array([d]), np.array([other_lane]))  # fmt: skip

    tracker = controlled.CollisionTracker()
    previous = (9.8, 0.0, ego_d_before, car(other_s_before, other_d_before)) if before else None
    controlled.check_contacts(10.0, pose, 0.0, 2.0, "change", car(-2.0, 0.4), cfg, tracker,
                              previous)  # fmt: skip
    assert [e["other"] for e in tracker.events] == ["car"]  # they touch
    return tracker.events[0]["ego_at_fault"]


def test_a_car_that_jumps_sideways_into_a_changing_ego_is_at_fault():
    """SUMO's drivers change lanes in one step by default, and see a driven car in one
    lane only: one jumped into the lane a changing ego was leaving (SUMO's ramp), onto
    its rear corner. Counted as the ego's fault because the ego was changing lanes."""
    assert not _side_by_side(other_d_before=-3.2, ego_d_before=1.55)


def test_an_ego_that_changes_lanes_into_a_car_beside_it_is_at_fault():
    assert _side_by_side(other_d_before=0.4, ego_d_before=2.4)  # the ego came right
    assert _side_by_side(other_d_before=0.41, ego_d_before=2.0)  # neither: lateral noise
    assert _side_by_side(other_d_before=-3.2, ego_d_before=1.55, before=False)


def test_a_car_that_crossed_the_egos_line_within_the_step_came_from_where_it_was():
    """At long SUMO steps a car beside the ego can be on its left a step before and on
    its right at the contact: it came from the left, into the ego (the side at the
    contact alone read it as moving away)."""
    assert not _side_by_side(other_d_before=5.5, ego_d_before=2.0)


def test_only_a_car_beside_the_ego_on_its_road_can_move_into_it():
    """The same sideways jump by a car crossing the road (a junction: who had the right
    of way is not known here), by one on another road, or by one that was ahead of the
    ego a step before (a leader the ego ran into) leaves the contact the ego's."""
    assert _side_by_side(other_d_before=-3.2, ego_d_before=1.55, other_yaw=1.57)
    assert _side_by_side(other_d_before=-3.2, ego_d_before=1.55, other_lane=-1)
    assert _side_by_side(other_d_before=-3.2, ego_d_before=1.55, other_s_before=6.0)


def _from_behind(other_lane: int, target_lane: int, mode: str = "change"):
    """A car 6 m behind the ego's centre in lane ``other_lane``, headed the same way, its
    front on the rear corner of an ego pulling out towards ``target_lane`` at 0.3 rad."""
    cfg = default_config()
    yaw = -0.3
    shift = cfg.vehicle.cg_to_front - 0.5 * cfg.vehicle.length
    pose = EgoPose(-shift * math.cos(yaw), 1.0 - shift * math.sin(yaw), yaw, 2.0)
    car = Neighbours(("car",), np.array([-4.2]), np.array([2.6]), np.zeros(1),
                     np.array([4.0]), np.zeros(1), np.array([5.0]), np.array([1.8]),
                     np.array([-4.2]), np.array([2.6]), np.array([other_lane]))  # fmt: skip
    assert cfg.vehicle.cg_to_rear < 4.2  # its centre behind the ego's rear bumper
    tracker = controlled.CollisionTracker()
    controlled.check_contacts(10.0, pose, 0.0, 1.0, mode, car, cfg, tracker, None, target_lane)
    assert [e["other"] for e in tracker.events] == ["car"]  # they touch
    return tracker.events[0]["ego_at_fault"]


def test_a_car_that_runs_into_an_ego_pulling_out_of_its_lane_is_at_fault():
    """SUMO's drivers see a driven car in one lane only: one drove into the rear of an
    ego pulling out of its turn lane (lane 1, to lane 0) once SUMO counted the ego in
    lane 0 (sumolib's RiLSA example 1, 1 s steps). Pulling into the car's lane, the ego
    cut in: its fault, as is a change whose target lane is not known."""
    assert not _from_behind(other_lane=1, target_lane=0)
    assert _from_behind(other_lane=0, target_lane=0)
    assert _from_behind(other_lane=1, target_lane=-1)
    assert _from_behind(other_lane=-1, target_lane=0)  # on another road
    assert _from_behind(other_lane=1, target_lane=-1, mode="keep")  # not in line: its corner
