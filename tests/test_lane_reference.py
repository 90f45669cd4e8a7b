"""The lane-centre reference read from a lane's geometry computed once on the lattice
(``PlanningRoad.lane_reference``) against the plan computed from scratch
(``PlanningRoad.reference``), and against the circle's analytic values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_apf.config import RoadParams, VehicleParams
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.planning.scaffold import BACK, SPACING, PlanningRoad

R = 200.0  # [m] radius of the reference line
WIDTH = 3.5  # [m]
# lane 1 starts at s = 120 m (before it the nearest lane's centre is its centre)
LAYOUT = LaneLayout([LaneSection(0.0, (WIDTH,)), LaneSection(120.0, (WIDTH, WIDTH))])


def _road() -> PlanningRoad:
    phi = np.linspace(0.0, 2.5, 3000)  # a left turn through more than pi/2 ... and beyond
    line = ReferenceLine(np.c_[R * np.sin(phi), R * (1.0 - np.cos(phi))])
    return PlanningRoad(line, LAYOUT, RoadParams(), VehicleParams())


@pytest.mark.parametrize("lane", [0, 1])
@pytest.mark.parametrize("s_ego", [3.2, 95.7, 351.05])
def test_the_lane_reference_is_the_plan_from_scratch(lane: int, s_ego: float) -> None:
    road = _road()
    s = road.lattice(s_ego, 150.0)
    assert s[0] == max(math.ceil(s_ego - BACK), 0) and np.all(np.diff(s) == SPACING)
    v = np.linspace(20.0, 25.0, s.size)
    fast = road.lane_reference(s, v, lane, "follow", "car")
    slow = road.reference(s, road.centre(s, lane), v, lane, "follow", "car")
    inner = slice(2, -2)  # the plan's own end differences are one-sided
    for name in ("s", "d", "x", "y"):
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name))
    for name in ("yaw", "curvature", "speed"):
        np.testing.assert_array_equal(getattr(fast, name)[inner], getattr(slow, name)[inner])
    # at the plan's ends the from-scratch heading is a one-sided difference: the chord's,
    # off by up to h kappa / 2; the lattice's central one is off by O(h^2 kappa^3)
    assert np.abs(fast.yaw - slow.yaw).max() <= 0.51 * SPACING / (R - WIDTH * lane)
    assert (fast.mode, fast.target_id, fast.target_lane) == ("follow", "car", -1)
    assert -math.pi <= fast.yaw[0] < math.pi


def test_the_lane_reference_on_a_circle_has_its_analytic_values() -> None:
    """Lane k's centre is a circle of radius R - d_k: curvature 1 / (R - d_k), heading
    s / R; its speed is the road's cap there, constant on the circle and within eq 16's
    sqrt(mu g (R - d_k))."""
    road = _road()
    s = road.lattice(300.0, 150.0)
    ref = road.lane_reference(s, 100.0, 1)
    radius = R - WIDTH
    np.testing.assert_allclose(ref.curvature, 1.0 / radius, rtol=2e-4)
    np.testing.assert_allclose(ref.yaw, s / R, atol=1e-4)
    np.testing.assert_allclose(ref.speed, road.speed.cap(s, 1), rtol=1e-12)
    assert np.ptp(ref.speed) < 1e-3 * ref.speed[0]
    assert ref.speed.max() <= math.sqrt(VehicleParams().friction * 9.81 * radius)


def test_the_lane_geometry_is_read_only_and_built_once() -> None:
    road = _road()
    s = road.lattice(50.0, 150.0)
    first = road.lane_reference(s, 20.0, 0)
    with pytest.raises(ValueError):
        first.x[0] = 0.0
    again = road.lane_reference(road.lattice(80.0, 150.0), 20.0, 0)
    assert np.shares_memory(first.x, again.x)


def test_off_the_lattice_the_reference_is_computed_from_scratch() -> None:
    road = _road()
    s = road.grid(50.3, 150.0)  # ego-anchored: not the lattice
    ref = road.lane_reference(s, 20.0, 0)
    expected = road.reference(s, road.centre(s, 0), 20.0, 0)
    np.testing.assert_array_equal(ref.curvature, expected.curvature)


class _Path:
    """A lane change's path as the planners hand it on: s, d [m]."""

    def __init__(self, s0: float, s1: float) -> None:
        self.s = np.linspace(s0, s1, 81)
        u = (self.s - s0) / (s1 - s0)
        self.d = WIDTH * (10 * u**3 - 15 * u**4 + 6 * u**5)  # lane 0 -> lane 1, smooth


@pytest.mark.parametrize("s_ego", [150.0, 171.3, 240.2, 262.0])
def test_the_path_reference_is_the_plan_from_scratch(s_ego: float) -> None:
    """A committed change's plans, the ego moving along (and past the end of) its path:
    each one the same as computed from scratch on the inner points, from the geometry
    computed at the path's first plan."""
    road, path = _road(), _Path(150.0, 230.0)
    road.path_reference(road.lattice(150.0, 150.0), path, 20.0, 1, "change", "car", None, 1)
    s = road.lattice(s_ego, 150.0)
    v = np.linspace(20.0, 25.0, s.size)
    fast = road.path_reference(s, path, v, 1, "change", "car", None, 1)
    d = np.where(s <= path.s[-1], np.interp(s, path.s, path.d), road.centre(s, 1))
    slow = road.reference(s, d, v, 1, "change", "car", None, 1)
    inner = slice(2, -2)
    for name in ("s", "d", "x", "y"):
        np.testing.assert_array_equal(getattr(fast, name), getattr(slow, name))
    for name in ("yaw", "curvature", "speed"):
        np.testing.assert_array_equal(getattr(fast, name)[inner], getattr(slow, name)[inner])
    assert (fast.mode, fast.target_id, fast.target_lane) == ("change", "car", 1)
    assert -math.pi <= fast.yaw[0] < math.pi
    # past the path's end the reference is lane 1's centre, a circle of radius R - WIDTH
    after = s[inner] > path.s[-1] + 2.0
    np.testing.assert_allclose(fast.curvature[inner][after], 1.0 / (R - WIDTH), rtol=2e-4)
