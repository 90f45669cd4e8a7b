"""Reference line and lane layout: analytic Frenet values, round trips, properties."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.errors import GeometryError
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine

R = 150.0  # [m]


def circle_line(radius=R, sweep=1.5 * np.pi, spacing=1.0, start_heading=0.0):
    """Counter-clockwise arc centred at the origin, starting at angle start_heading - pi/2."""
    n = int(radius * sweep / spacing) + 1
    phi = np.linspace(0.0, sweep, n) + start_heading - np.pi / 2
    return ReferenceLine(np.c_[radius * np.cos(phi), radius * np.sin(phi)])


def test_circle_analytic_frenet_values():
    line = circle_line()
    phi = np.linspace(0.1, 1.4 * np.pi, 50)
    r = R + np.linspace(-6.0, 6.0, 50)
    ang = phi - np.pi / 2
    s, d = line.to_frenet(r * np.cos(ang), r * np.sin(ang))
    np.testing.assert_allclose(s, R * phi, atol=1e-4)
    np.testing.assert_allclose(d, R - r, atol=1e-4)  # left of a CCW arc is towards the centre


def test_circle_length_heading_and_curvature():
    line = circle_line()
    assert line.length == pytest.approx(R * 1.5 * np.pi, abs=1e-4)
    s = np.linspace(5.0, line.length - 5.0, 40)
    np.testing.assert_allclose(line.curvature(s), 1.0 / R, rtol=0.01)
    heading = np.unwrap(line.heading(s))
    np.testing.assert_allclose(heading - heading[0], (s - s[0]) / R, atol=1e-6)


def test_circle_relative_heading():
    """A heading yaw against the arc's at s (start_heading + s / R): cos and sin of the
    difference."""
    line = circle_line()
    s = np.linspace(2.0, line.length - 2.0, 30)
    yaw = np.linspace(-3.0, 3.0, 30)
    cos_rel, sin_rel = line.relative_heading(s, yaw)
    np.testing.assert_allclose(cos_rel, np.cos(yaw - s / R), atol=1e-6)
    np.testing.assert_allclose(sin_rel, np.sin(yaw - s / R), atol=1e-6)


def test_clockwise_circle_has_negative_curvature():
    pts = circle_line().position(np.linspace(0, 300, 301))[::-1]
    line = ReferenceLine(pts)
    assert np.all(line.curvature(np.linspace(5, 295, 20)) < 0)


def test_straight_line_exact():
    line = ReferenceLine(np.array([[0.0, 0.0], [100.0, 100.0]]))
    assert line.length == pytest.approx(np.hypot(100, 100))
    s, d = line.to_frenet(np.array([50.0]), np.array([60.0]))
    assert s[0] == pytest.approx(np.hypot(55, 55), abs=1e-9)
    assert d[0] == pytest.approx(10 / np.sqrt(2), abs=1e-9)
    assert line.heading(10.0) == pytest.approx(np.pi / 4)


@pytest.mark.parametrize("start_heading", [0.0, 2.0, -2.5, np.pi])
def test_round_trip_any_heading(start_heading):
    line = circle_line(radius=80.0, sweep=2.0 * np.pi * 0.9, start_heading=start_heading)
    rng = np.random.default_rng(0)
    s = rng.uniform(0.0, line.length, 500)
    d = rng.uniform(-8.0, 8.0, 500)
    x, y = line.to_cartesian(s, d)
    s2, d2 = line.to_frenet(x, y)
    np.testing.assert_allclose(s2, s, atol=1e-6)
    np.testing.assert_allclose(d2, d, atol=1e-6)


@settings(deadline=None, max_examples=60)
@given(
    radius=st.floats(60.0, 2000.0),
    sweep=st.floats(0.2, 3.0),
    heading=st.floats(-np.pi, np.pi),
    frac=st.floats(0.0, 1.0),
    d=st.floats(-10.0, 10.0),
)
def test_property_round_trip(radius, sweep, heading, frac, d):
    sweep = min(sweep, 1500.0 / radius)  # keep arcs at most 1.5 km long
    line = circle_line(radius=radius, sweep=sweep, start_heading=heading)
    s = frac * line.length
    x, y = line.to_cartesian(s, d)
    s2, d2 = line.to_frenet(x, y)
    assert abs(float(s2) - s) < 1e-6
    assert abs(float(d2) - d) < 1e-6


@settings(deadline=None, max_examples=40)
@given(
    lengths=st.lists(st.floats(20.0, 200.0), min_size=1, max_size=4),
    curvatures=st.lists(st.floats(-1 / 100, 1 / 100), min_size=4, max_size=4),
)
def test_property_piecewise_road_curvature_and_continuity(lengths, curvatures):
    """Straight and arc pieces joined with continuous heading: heading integrates curvature."""
    kappa = np.concatenate([np.full(int(L), k) for L, k in zip(lengths, curvatures, strict=False)])
    heading = np.concatenate([[0.0], np.cumsum(kappa)])  # 1 m steps
    pts = np.c_[np.cumsum(np.cos(heading)), np.cumsum(np.sin(heading))]
    line = ReferenceLine(pts)
    s = np.linspace(0.0, line.length, 200)
    h = np.unwrap(line.heading(s))
    assert np.all(np.abs(np.diff(h)) < 0.1)
    x, y = line.to_cartesian(s, 3.0)
    s2, d2 = line.to_frenet(x, y)
    np.testing.assert_allclose(d2, 3.0, atol=1e-6)


def test_bad_points_rejected():
    with pytest.raises(GeometryError):
        ReferenceLine(np.array([[0.0, 0.0]]))
    with pytest.raises(GeometryError):
        ReferenceLine(np.array([[0.0, 0.0], [np.nan, 1.0]]))
    with pytest.raises(GeometryError):
        ReferenceLine(np.array([[1.0, 1.0], [1.0, 1.0 + 1e-4]]))


def test_lane_layout_changing_lanes():
    layout = LaneLayout(
        [
            LaneSection(0.0, (4.0, 4.0), "a"),
            LaneSection(100.0, (3.5, 3.75, 3.75), "b"),
            LaneSection(300.0, (3.0,), "c"),
        ]
    )
    s = np.array([50.0, 150.0, 350.0])
    np.testing.assert_array_equal(layout.lane_count(s), [2, 3, 1])
    np.testing.assert_allclose(layout.centres(50.0)[:2], [0.0, 4.0])
    np.testing.assert_allclose(layout.centres(150.0), [0.0, 3.625, 7.375])
    assert np.isnan(layout.centres(350.0)[1])
    np.testing.assert_allclose(layout.right_edge(s), [-2.0, -1.75, -1.5])
    np.testing.assert_allclose(layout.left_edge(s), [6.0, 9.25, 1.5])
    np.testing.assert_allclose(layout.lane_lines(150.0), [-1.75, 1.75, 5.5, 9.25])
    np.testing.assert_array_equal(layout.nearest_lane(s, np.array([3.0, 8.0, 3.0])), [1, 2, 0])
    np.testing.assert_array_equal(layout.on_road(s, np.array([5.9, 9.3, -1.4])), [1, 0, 1])


@pytest.mark.parametrize("length", [0.5, 3.0, 10.0])
def test_short_noisy_straight_is_a_straight_line(length):
    """A few SUMO shape points (a short junction lane) are too few to smooth: the line
    falls back to the interpolating spline instead of failing."""
    line = ReferenceLine(np.array([[0.0, 0.0], [length, 0.0]]), position_noise=0.01 / 12**0.5)
    assert line.length == pytest.approx(length, abs=1e-9)
    s, d = line.to_frenet(0.5 * length, 0.2)
    assert float(s) == pytest.approx(0.5 * length, abs=1e-9)
    assert float(d) == pytest.approx(0.2, abs=1e-9)


# ---------------------------------------------------- the planner's per-cycle fast paths


def _curvy_line() -> ReferenceLine:
    u = np.linspace(0.0, 300.0, 61)
    return ReferenceLine(np.column_stack([u, 20.0 * np.sin(u / 40.0)]))


@pytest.mark.parametrize(
    "s",
    [
        np.arange(3.0, 163.0, 1.0),  # exactly uniform: np.gradient's scalar form
        np.arange(0.1, 50.0, 0.7),  # arange's spacing, not exactly uniform
        np.array([0.0, 2.0]),  # the two-sample grid of a route end
        np.array([0.0, 0.5, 2.5, 2.6]),
    ],
)
def test_gradient_is_np_gradient_bit_for_bit(s) -> None:
    from sumo_apf.reference import Gradient

    f = np.sin(s) * 7.0 + s**2
    grad = Gradient(s)
    np.testing.assert_array_equal(grad(f), np.gradient(f, s))
    np.testing.assert_array_equal(grad(grad(f)), np.gradient(np.gradient(f, s), s))


def test_to_cartesian_is_position_and_heading_bit_for_bit() -> None:
    line = _curvy_line()
    s = np.concatenate([[-5.0, 0.0], np.arange(0.3, line.length, 0.9), [line.length, 1e4]])
    d = np.linspace(-3.0, 3.0, s.size)
    c, theta = line.position(s), line.heading(s)
    x, y = line.to_cartesian(s, d)
    np.testing.assert_array_equal(x, c[:, 0] - d * np.sin(theta))
    np.testing.assert_array_equal(y, c[:, 1] + d * np.cos(theta))


@pytest.mark.parametrize("seed", range(20))
def test_plain_float_lane_lookups_are_the_array_ones(seed):
    """has_lane_at, width_at, off_road_at, nearest_lane_at, lanes_at and route_end_at:
    the array methods' values."""
    rng = np.random.default_rng(seed)
    starts = np.sort(rng.uniform(0.0, 500.0, int(rng.integers(1, 6))))
    sections = []
    for s0 in starts:
        k = int(rng.integers(1, 4))
        offsets = tuple(np.sort(rng.uniform(-8.0, 8.0, k))) if rng.random() < 0.5 else None
        widths = tuple(rng.uniform(2.5, 4.0, k))
        first = int(rng.integers(0, 3))
        ends = tuple(np.where(rng.random(k) < 0.5, rng.uniform(0.0, 600.0, k), np.inf))
        sections.append(LaneSection(float(s0), widths, offsets=offsets, first_lane=first,
                                    route_ends=ends))  # fmt: skip
    layout = LaneLayout(sections)
    s_values = np.concatenate([rng.uniform(-20.0, 520.0, 40), starts])
    for s in s_values.tolist():
        for d in rng.uniform(-15.0, 15.0, 4).tolist():
            assert layout.off_road_at(s, d) == float(layout.off_road(s, d))
            assert layout.nearest_lane_at(s, d) == int(layout.nearest_lane(s, d))
        lanes = layout.lanes_at(s)
        assert (lanes.start, lanes.stop - 1) == (layout.lowest_lane(s), layout.highest_lane(s))
        for lane in range(-1, layout.max_lanes + 1):
            assert layout.has_lane_at(s, lane) == bool(layout.has_lane(s, lane))
            if 0 <= lane < layout.max_lanes:
                assert layout.route_end_at(s, lane) == float(layout.route_end(s, lane))
            if 0 <= lane < layout.max_lanes:
                assert layout.width_at(s, lane) == float(layout.width(s, lane))


def test_the_references_heading_unwrap_is_numpys():
    """reference._unwrap skips np.unwrap where no step jumps by more than pi: the same
    angles, signs of zero included, with and without jumps."""
    from sumo_apf.reference import _unwrap

    rng = np.random.default_rng(3)
    for _ in range(500):
        heading = np.cumsum(rng.normal(0.0, 0.6, 40))
        wrapped = np.arctan2(np.sin(heading), np.cos(heading))
        wrapped[rng.integers(0, 40)] = -0.0
        got, want = _unwrap(wrapped), np.unwrap(wrapped)
        assert np.array_equal(got, want) and np.array_equal(np.signbit(got), np.signbit(want))
