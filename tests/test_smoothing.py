"""Bounded smoothing of road polylines (geometry/smoothing.py): a turn drawn tighter
than the car can steer is cut on its inside, within the room it is given."""

import numpy as np
import pytest

from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.geometry.smoothing import resample, smooth_polyline

BOUND = 0.3  # [m] the box every point keeps (network.SMOOTHING_BOUND)
KAPPA = 0.2  # [1/m] the bend bound: a car's tightest turn, r = 5 m


def right_turn(radius: float, angle: float = np.pi / 2) -> np.ndarray:
    """40 m east, a right turn of ``angle`` on a circle of ``radius`` [m], 40 m on:
    1 m points, as route_geometry resamples SUMO's shapes."""
    a = np.linspace(0.0, angle, 50)
    arc = np.column_stack([radius * np.sin(a), radius * (np.cos(a) - 1.0)])
    out = np.array([np.cos(angle), -np.sin(angle)])
    pts = np.vstack([[[-40.0, 0.0]], arc, [arc[-1] + 40.0 * out]])
    return resample(pts, 1.0)[0]


def peak_curvature(points: np.ndarray) -> float:
    line = ReferenceLine(points)
    return float(np.max(np.abs(line.curvature(np.arange(5.0, line.length - 5.0, 0.25)))))


def test_a_turn_tighter_than_the_car_is_cut_on_its_inside_within_its_room():
    raw = right_turn(3.0)
    room = 1.5
    out = smooth_polyline(raw, BOUND, KAPPA, room)
    # the car can drive it: the bound holds (the tightening's 1 % and the spline's share)
    assert peak_curvature(out) < 1.03 * KAPPA
    move = out - raw
    assert np.max(np.abs(move)) <= room + 1e-9
    # the apex moves towards the circle's centre (inside), the rest stays near the lane
    centre = np.array([0.0, -3.0])
    apex = int(np.argmin(np.hypot(*(raw - (centre + 3.0 * np.array([1, 1]) / np.sqrt(2))).T)))
    assert np.hypot(*(out[apex] - centre)) < 3.0 - 0.5
    outward = np.hypot(*(out - centre).T) - np.hypot(*(raw - centre).T)
    near_turn = np.hypot(*(raw - centre).T) < 15.0
    assert np.max(outward[near_turn]) < 0.6  # the entry and exit swing out a little only
    # within the box alone it is rounded as far as the box allows, still too tight
    boxed = smooth_polyline(raw, BOUND, KAPPA)
    assert np.max(np.abs(boxed - raw)) <= BOUND + 1e-9
    assert KAPPA * 1.05 < peak_curvature(boxed) < peak_curvature(smooth_polyline(raw, BOUND))


def test_a_turn_the_box_can_round_leaves_the_room_unused():
    raw = right_turn(5.5)
    boxed = smooth_polyline(raw, BOUND, KAPPA)
    assert peak_curvature(boxed) < 1.03 * KAPPA
    np.testing.assert_array_equal(smooth_polyline(raw, BOUND, KAPPA, 1.5), boxed)


@pytest.mark.parametrize("radius", [2.0, 3.0, 4.0])
def test_more_room_never_makes_a_turn_tighter(radius):
    raw = right_turn(radius, angle=2.0)
    peaks = [peak_curvature(smooth_polyline(raw, BOUND, KAPPA, room)) for room in (0.3, 0.8, 1.5)]
    assert peaks[0] >= peaks[1] - 1e-3 >= peaks[2] - 2e-3


def corners(origin: tuple[float, float]) -> np.ndarray:
    """An OpenStreetMap-like way far from the origin (UTM-sized coordinates): straights
    of 60 m with corners of 30-60 degrees, resampled at 1 m and rounded to SUMO's 1 cm."""
    heading = np.cumsum(np.radians([0.0, 45.0, -30.0, 45.0, 60.0]))
    legs = 60.0 * np.column_stack([np.cos(heading), np.sin(heading)])
    pts = np.asarray(origin) + np.vstack([[0.0, 0.0], np.cumsum(legs, axis=0)])
    return np.round(resample(pts, 1.0)[0], 2)


def test_the_box_smoothing_is_its_qps_optimum_far_from_the_origin():
    """The least sum of squared third differences plus the deviation term, each point
    within the box: KKT holds per axis (zero gradient where a point is free, the sign
    that pushes against the box where it is held). Solved in absolute coordinates,
    clarabel's relative tolerance left these corners centimetres off it."""
    from sumo_apf.geometry.smoothing import _DEVIATION_WEIGHT, _difference

    raw = corners((512_345.0, 5_804_321.0))
    out = smooth_polyline(raw, BOUND)
    move = out - raw
    assert np.max(np.abs(move)) <= BOUND + 1e-8  # (1 ulp of 5.8e6 m is 1e-9 m)
    D = _difference(len(raw), 3)
    held = np.abs(np.abs(move) - BOUND) < 1e-8
    assert held.any()  # the corners use the whole box
    for axis in range(2):
        gradient = D.T @ (D @ out[:, axis]) + _DEVIATION_WEIGHT * move[:, axis]
        free = ~held[:, axis]
        assert np.max(np.abs(gradient[free])) < 1e-6  # (clarabel's: 0.7-1.0)
        pushes = -np.sign(move[~free, axis]) * gradient[~free]
        assert np.all(pushes >= 0.0)
    # the same road at the origin is the same smoothing (to rounding)
    at_origin = smooth_polyline(raw - raw[0], BOUND) + raw[0]
    assert np.max(np.abs(at_origin - out)) < 1e-6


def test_clarabel_takes_over_the_box_smoothing_with_the_same_answer(monkeypatch):
    """Where the banded solves run out (one allowed here, the corners need more)."""
    from sumo_apf.geometry import smoothing

    raw = corners((512_345.0, 5_804_321.0))
    banded = smooth_polyline(raw, BOUND)
    monkeypatch.setattr(smoothing, "_MAX_BAND_SOLVES", 1)
    assert np.max(np.abs(smooth_polyline(raw, BOUND) - banded)) < 1e-4  # its tolerance


def test_a_bounded_bend_far_from_the_origin_is_the_same_bend():
    """The curvature-bounded solve in the moves too: UTM-sized coordinates shift the
    answer by no more than clarabel's tolerance."""
    raw = right_turn(3.0)
    at_origin = smooth_polyline(raw, BOUND, KAPPA, 1.5)
    offset = np.array([512_345.0, 5_804_321.0])
    far = smooth_polyline(raw + offset, BOUND, KAPPA, 1.5) - offset
    assert np.max(np.abs(far - at_origin)) < 1e-4
