"""The road's speed cap: lane limits, curves, the steering's rate, approached in time."""

import math

import numpy as np
import pytest

from sumo_apf.config import RoadParams, VehicleParams
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.planning.road_speed import RoadSpeed

R = 50.0  # [m] a motorway ramp's radius


def _straight_then_arc(straight: float = 300.0, arc_angle: float = np.pi / 2) -> ReferenceLine:
    xs = np.linspace(0.0, straight, int(straight) + 1)
    a = np.linspace(0.0, arc_angle, 200)[1:]
    arc = np.column_stack([straight + R * np.sin(a), R * (1 - np.cos(a))])
    return ReferenceLine(np.vstack([np.column_stack([xs, np.zeros_like(xs)]), arc]))


def test_a_curve_is_entered_at_the_lateral_acceleration_it_allows_and_braked_for_in_time():
    params = RoadParams()
    line = _straight_then_arc()
    layout = LaneLayout([LaneSection(0.0, (3.5,), speed_limits=(40.0,))])
    road = RoadSpeed(line, layout, params, VehicleParams())
    in_arc = road.cap(np.linspace(320.0, 360.0, 20), 0)
    v_arc = math.sqrt(params.max_lateral_accel / (1.0 / R))
    # the transition from straight to arc ramps the curvature: within 3 % on the arc
    np.testing.assert_allclose(in_arc, v_arc, rtol=0.03)
    # x metres before the arc the cap is what braking at a_dec from there allows
    for x in (50.0, 100.0, 150.0):
        expect = math.sqrt(v_arc**2 + 2.0 * params.anticipation_decel * x)
        assert road.cap(300.0 - x, 0) == pytest.approx(expect, rel=0.06)
    # far before it, the lane's limit (or the braking distance, whichever is lower)
    far = math.sqrt(v_arc**2 + 2.0 * params.anticipation_decel * 295.0)
    assert road.cap(5.0, 0) == pytest.approx(min(40.0, far), rel=0.03)


def test_desired_speed_never_exceeds_the_lane_limit():
    line = ReferenceLine(np.column_stack([np.linspace(0, 500, 51), np.zeros(51)]))
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2), speed_limits=(13.89, 22.22))])
    road = RoadSpeed(line, layout, RoadParams(), VehicleParams())
    assert road.desired(100.0, 0, 70 / 3.6) == pytest.approx(13.89)
    assert road.desired(100.0, 1, 70 / 3.6) == pytest.approx(70 / 3.6)


def test_a_lower_limit_ahead_is_approached_at_the_anticipation_deceleration():
    params = RoadParams()
    line = ReferenceLine(np.column_stack([np.linspace(0, 800, 81), np.zeros(81)]))
    layout = LaneLayout(
        [LaneSection(0.0, (3.5,), speed_limits=(30.0,)), LaneSection(500.0, (3.5,),
                                                                     speed_limits=(15.0,))]
    )  # fmt: skip
    road = RoadSpeed(line, layout, params, VehicleParams())
    assert road.cap(600.0, 0) == pytest.approx(15.0)
    x = 100.0
    assert road.cap(500.0 - x, 0) == pytest.approx(
        math.sqrt(15.0**2 + 2 * params.anticipation_decel * x), rel=0.02
    )


def test_a_tight_turn_is_capped_by_how_fast_the_steering_can_wind_on():
    """An urban 90 deg turn of 6 m radius: the lateral-acceleration cap alone (3.9 m/s)
    would need the steering to go from 0 to L/R = 0.47 rad over the bend's entry faster
    than share x max_steer_rate."""
    vehicle = VehicleParams()
    params = RoadParams()
    r = 6.0
    xs = np.linspace(0.0, 60.0, 61)
    a = np.linspace(0.0, np.pi / 2, 60)[1:]
    pts = np.vstack([np.column_stack([xs, np.zeros_like(xs)]),
                     np.column_stack([60 + r * np.sin(a), r * (1 - np.cos(a))])])  # fmt: skip
    line = ReferenceLine(pts)
    layout = LaneLayout([LaneSection(0.0, (3.2,), speed_limits=(13.89,))])
    road = RoadSpeed(line, layout, params, vehicle)
    s = np.arange(50.0, 70.0, 1.0)  # the cap's own 1 m grid: the curvature's rise there
    v = road.cap(s, 0)
    # at every point of the entry: steering rate L v dkappa/ds within the share
    kappa = np.abs(line.curvature(s))
    rate = vehicle.wheelbase * v * np.abs(np.gradient(kappa, s))
    assert np.max(rate) <= params.steer_rate_share * vehicle.max_steer_rate * 1.05
    assert np.min(v) < math.sqrt(params.max_lateral_accel * r)


@pytest.mark.parametrize("turn", [1.0, -1.0])  # left, right
def test_the_lane_on_a_bends_outside_is_capped_by_its_own_wider_radius(turn):
    """Two lanes 3.5 m apart on an arc of R = 50 m (lane 1 at d = +3.5, on the left): in a
    left turn lane 1 is on the inside (r = R - 3.5), in a right turn on the outside
    (r = R + 3.5); each lane's cap is sqrt(a_lat r) of its own radius."""
    params = RoadParams()
    line = _straight_then_arc()
    if turn < 0:  # the same road mirrored: a right turn
        pts = np.column_stack(line.to_cartesian(np.arange(0.0, line.length, 0.5), 0.0))
        line = ReferenceLine(pts * [1.0, -1.0])
    layout = LaneLayout([LaneSection(0.0, (3.5, 3.5), speed_limits=(40.0, 40.0))])
    road = RoadSpeed(line, layout, params, VehicleParams())
    s = np.linspace(320.0, 360.0, 20)
    for lane, d in ((0, 0.0), (1, 3.5)):
        r = R - turn * d
        np.testing.assert_allclose(road.cap(s, lane), math.sqrt(params.max_lateral_accel * r),
                                   rtol=0.03)  # fmt: skip
