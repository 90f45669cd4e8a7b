"""Hazard model (eqs 5-11): profile values, analytic gradients against finite differences."""

import dataclasses

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from sumo_apf.config import ApfParams
from sumo_apf.errors import ConfigError
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.planning.apf import HazardField, Obstacle

P = ApfParams()
TWO = LaneLayout([LaneSection(0.0, (4.0, 4.0))])
THREE = LaneLayout([LaneSection(0.0, (3.5, 3.5, 3.5))])
VARYING = LaneLayout(
    [
        LaneSection(0.0, (3.5, 3.2)),
        LaneSection(40.0, (3.75, 3.25, 3.5)),
        LaneSection(90.0, (3.0, 4.2)),
    ]
)
LAYOUTS = {"two": TWO, "three": THREE, "varying": VARYING}
FD_STEP = 1e-5  # [m] central differences: truncation ~1e-11, round-off ~1e-11
KINK_GAP = 1e-3  # [m] points this close to a kink are skipped (>> FD_STEP)


def car(s, d=0.0):
    return Obstacle(s=s, d=d, length=4.6, width=1.8)


CAR50 = car(50.0)


def field_(layout=TWO, speed=19.44, target=1, obstacles=(CAR50,), **params):
    return HazardField(dataclasses.replace(P, **params), layout, speed, target, obstacles)


# ------------------------------------------------------------------ A(d), eq 7
@pytest.mark.parametrize("name", LAYOUTS)
def test_lane_profile_values_on_centres_lines_and_edges(name):
    layout = LAYOUTS[name]
    f = field_(layout)
    for s in (5.0, 60.0, 120.0):
        n = int(layout.lane_count(s))
        centres = layout.centres(s)[:n]
        lines = layout.lane_lines(s)[: n + 1]
        a, slope = f.lane_profile(np.full(n, s), centres)
        np.testing.assert_array_equal(a, 0.0)
        np.testing.assert_allclose(slope, 0.0, atol=1e-15)
        a, slope = f.lane_profile(np.full(n + 1, s), lines)
        expected = np.full(n + 1, P.lane_line_height)
        expected[[0, -1]] = 1.0
        np.testing.assert_allclose(a, expected, rtol=0, atol=1e-15)
        np.testing.assert_allclose(slope, 0.0, atol=1e-14)


def test_lane_profile_is_eq7_for_two_lanes():
    """Eq 7 with D_r = 0, D_l = L_w = 4 m: the two-lane profile of the paper."""
    f = field_()
    d = np.linspace(-2.0, 6.0, 401)
    pm, lw = P.lane_line_height, 4.0
    amp = np.abs(np.sign(d - lw) + np.sign(d - 0.0)) * (1 - pm) / 4 + pm / 2
    eq7 = amp * (np.cos(2 * np.pi * (d + 0.5 * lw) / lw) + 1)
    np.testing.assert_allclose(f.lane_profile(10.0, d)[0], eq7, atol=1e-12)


def test_lane_profile_is_continuous_across_unequal_widths():
    layout = LaneLayout([LaneSection(0.0, (3.0, 4.5, 3.25))])
    f = field_(layout)
    for line in layout.lane_lines(0.0)[1:3]:
        a, g = f.lane_profile(0.0, np.array([line - 1e-9, line + 1e-9]))
        assert a[0] == pytest.approx(a[1], abs=1e-9)
        assert g[0] == pytest.approx(g[1], abs=1e-7)


def test_beyond_the_edges_the_potential_keeps_rising_and_pushes_back():
    """From 5 cm beyond an edge on, even beside the obstacle (A(s) = 0, P_O pushing out)."""
    for s in (10.0, 50.0):
        f = field_()
        d_left = np.linspace(6.05, 9.0, 31)
        d_right = np.linspace(-2.05, -5.0, 31)
        assert np.all(np.diff(f.potential(s, d_left)) > 0)
        assert np.all(np.diff(f.potential(s, d_right)) > 0)
        assert np.all(f.gradient(s, d_left[1:])[1] > 0)  # force -dP/dd points back
        assert np.all(f.gradient(s, d_right[1:])[1] < 0)
    a, slope = field_().lane_profile(10.0, np.array([-3.0, 7.5]))
    np.testing.assert_array_equal(a, 1.0)
    np.testing.assert_array_equal(slope, 0.0)


# ------------------------------------------------------------------ A(s), eqs 8, 10
def test_barrier_amplitude_values():
    f = field_(speed=19.44)
    sd = P.time_headway * 19.44 + P.standstill_distance
    assert f.desired_gap == pytest.approx(sd)
    st_ = P.barrier_range
    assert sd < st_
    so = 50.0
    s = so + np.array([0.0, sd, -sd, 0.5 * (sd + st_), -st_, st_, st_ + 30.0, -sd - 1e-3])
    a, _ = f.barrier_amplitude(s)
    np.testing.assert_allclose(a, [0, 0, 0, 0.5, 1, 1, 1, 1e-3 / (st_ - sd)], atol=1e-12)
    _, slope = f.barrier_amplitude(np.array([so + 40.0, so - 40.0]))
    np.testing.assert_allclose(slope, [1 / (st_ - sd), -1 / (st_ - sd)])


def test_barrier_ramp_when_desired_gap_reaches_barrier_range():
    f = field_(speed=40.0)  # S_d = 65 m > S_t = 60 m
    assert f.desired_gap > P.barrier_range
    assert f.barrier_end == pytest.approx(f.desired_gap + P.min_barrier_ramp)
    a, _ = f.barrier_amplitude(50.0 + np.array([f.desired_gap, f.barrier_end]))
    np.testing.assert_allclose(a, [0.0, 1.0])


def test_barrier_uses_the_nearest_obstacle_and_is_one_without_obstacles():
    f = field_(obstacles=(car(50.0), car(200.0)))
    s = np.linspace(0.0, 300.0, 601)
    single = [field_(obstacles=(car(so),)).barrier_amplitude(s)[0] for so in (50.0, 200.0)]
    np.testing.assert_allclose(f.barrier_amplitude(s)[0], np.minimum(*single))
    empty = field_(obstacles=())
    np.testing.assert_array_equal(empty.barrier_amplitude(s)[0], 1.0)
    assert empty.aim_s is None
    assert np.all(np.isfinite(empty.potential(s, 1.0)))


# ------------------------------------------------------------------ P_A, P_O (eqs 9, 11)
def test_attraction_minimum_at_target_centre_past_the_obstacle():
    f = field_()
    assert f.aim_s == pytest.approx(50.0 + 0.5 * P.attraction_offset)
    value, gs, gd = f.attraction(f.aim_s, 4.0)
    assert value == pytest.approx(0.0)
    _, gs, gd = f.attraction(10.0, 1.0)
    assert (gs, gd) == (pytest.approx(-0.01), pytest.approx(-0.01))


def test_repulsion_is_one_at_the_obstacle_and_floor_far_away():
    f = field_(obstacles=(car(50.0, 0.3),))
    floor = P.repulsion_threshold / (1 - P.repulsion_threshold)
    assert f.repulsion(50.0, 0.3)[0] == pytest.approx(1.0)
    far = f.repulsion(np.array([150.0, 50.0, -40.0]), np.array([0.3, 6.0, 0.0]))
    np.testing.assert_allclose(far[0], floor)
    np.testing.assert_array_equal(far[1], 0.0)
    np.testing.assert_array_equal(far[2], 0.0)
    # continuous at the threshold contour G = 2 P_t, where eq 11's two branches meet
    ds = np.sqrt(-np.log(2 * P.repulsion_threshold) / P.repulsion_s)
    v = f.repulsion(50.0 + ds + np.array([-1e-7, 1e-7]), 0.3)[0]
    np.testing.assert_allclose(v, floor, atol=1e-6)
    # eq 11 verbatim inside the contour
    g = np.exp(-P.repulsion_s * 25.0 - P.repulsion_d * 0.49)
    pt = P.repulsion_threshold
    assert f.repulsion(55.0, 1.0)[0] == pytest.approx(abs(g - pt) / (1 - pt))


def test_bad_parameters_are_refused():
    with pytest.raises(ConfigError):
        field_(repulsion_threshold=0.5)
    with pytest.raises(ConfigError):
        field_(lane_line_height=1.5)
    with pytest.raises(ConfigError):
        field_(target=-1)


# ------------------------------------------------------------------ gradients
def _near_kink(f: HazardField, s: float, d: float) -> bool:
    lay = f.layout
    starts = [sec.s_start for sec in lay.sections]
    if min(abs(s - x) for x in starts) < 2 * KINK_GAP:
        return True
    n = int(lay.lane_count(s))
    marks = np.concatenate([lay.lane_lines(s)[: n + 1], lay.centres(s)[:n]])
    marks = np.append(marks, f.target_centre(s))  # |d - D_target|
    if np.min(np.abs(d - marks)) < KINK_GAP:  # A''(d) jumps at lines and centres
        return True
    if f.obstacles:
        rel = np.array([s - o.s for o in f.obstacles])
        dist = np.sort(np.abs(rel))
        if abs(s - f.aim_s) < KINK_GAP:
            return True
        if min(abs(dist[0] - f.desired_gap), abs(dist[0] - f.barrier_end)) < KINK_GAP:
            return True
        if len(dist) > 1 and dist[1] - dist[0] < KINK_GAP:  # nearest obstacle switches
            return True
        pt, c1, c2 = P.repulsion_threshold, P.repulsion_s, P.repulsion_d
        for o in f.obstacles:
            off = np.array([[1, 0], [-1, 0], [0, 1], [0, -1], [0, 0]]) * KINK_GAP
            g = np.exp(-c1 * (s + off[:, 0] - o.s) ** 2 - c2 * (d + off[:, 1] - o.d) ** 2)
            inside = g > 2 * pt
            if inside.any() and not inside.all():  # the contour G = 2 P_t
                return True
    return False


def _check_gradient(f: HazardField, s: float, d: float) -> None:
    gs, gd = f.gradient(s, d)
    h = FD_STEP
    fd_s = (f.potential(s + h, d) - f.potential(s - h, d)) / (2 * h)
    fd_d = (f.potential(s, d + h) - f.potential(s, d - h)) / (2 * h)
    assert abs(fd_s - gs) <= 1e-6 * abs(gs) + 1e-9, (s, d, gs, fd_s)
    assert abs(fd_d - gd) <= 1e-6 * abs(gd) + 1e-9, (s, d, gd, fd_d)
    # the plain-float twin used by the descent, and its lateral second derivative
    gs2, gd2, hdd = f.gradient_hessian_at(s, d)
    assert gs2 == pytest.approx(float(gs), rel=1e-12, abs=1e-15)
    assert gd2 == pytest.approx(float(gd), rel=1e-12, abs=1e-15)
    fd_h = (f.gradient(s, d + h)[1] - f.gradient(s, d - h)[1]) / (2 * h)
    assert abs(fd_h - hdd) <= 1e-5 * abs(hdd) + 1e-7, (s, d, hdd, fd_h)


obstacle_st = st.builds(
    Obstacle,
    s=st.floats(20.0, 140.0),
    d=st.floats(-0.5, 7.5),
    length=st.floats(3.5, 6.0),
    width=st.floats(1.5, 2.2),
)


@settings(max_examples=300, deadline=None)
@given(
    layout=st.sampled_from(list(LAYOUTS)),
    speed=st.floats(0.0, 35.0),
    target=st.integers(0, 2),
    obstacles=st.lists(obstacle_st, min_size=0, max_size=2),
    s=st.floats(-10.0, 170.0),
    d=st.floats(-5.0, 12.0),
)
def test_gradient_matches_central_differences(layout, speed, target, obstacles, s, d):
    f = field_(LAYOUTS[layout], speed, target, tuple(obstacles))
    assume(not _near_kink(f, s, d))
    _check_gradient(f, s, d)


@pytest.mark.parametrize("name", LAYOUTS)
def test_gradient_on_a_grid_through_the_obstacle_field(name):
    """Dense deterministic points where every term is active (ramp, contour, lanes)."""
    f = field_(LAYOUTS[name], obstacles=(car(60.0, 0.2), car(75.0, 3.4)))
    checked = 0
    for s in np.linspace(5.3, 140.7, 37):
        for d in np.linspace(-3.1, 9.9, 23):
            if not _near_kink(f, s, d):
                _check_gradient(f, s, d)
                checked += 1
    assert checked > 700


def test_vectorised_grid_equals_pointwise():
    f = field_(VARYING, obstacles=(car(60.0, 0.2), car(95.0, 3.4)), target=2)
    S, D = np.meshgrid(np.linspace(-5.0, 150.0, 41), np.linspace(-4.0, 10.0, 29))
    pot = f.potential(S, D)
    gs, gd = f.gradient(S, D)
    assert pot.shape == gs.shape == gd.shape == S.shape
    for i, j in np.ndindex(S.shape):
        assert pot[i, j] == f.potential(S[i, j], D[i, j])
        assert gs[i, j] == f.gradient(S[i, j], D[i, j])[0]
        assert gd[i, j] == f.gradient(S[i, j], D[i, j])[1]
    # broadcasting a row of s against a column of d gives the same grid
    np.testing.assert_array_equal(f.potential(S[:1], D[:, :1]), pot)


# ------------------------------------------------------------------ P_U, eqs 5-11 by hand
FLOOR = 0.1 / 0.9  # P_s = P_t / (1 - P_t), eq 11 far from the obstacle


@pytest.mark.parametrize(
    ("s", "d", "expected"),
    [
        # two 4 m lanes (edges -2, 6 m, line 2 m), v_h = 10 m/s: S_d = 1.5 * 10 + 5 = 20 m,
        # S_t = 60 m; TO at (50, 0); target lane 1 (centre 4 m); aim s = 50 + 40 / 2 = 70 m
        # the TO's centre: A(s) = 0, G = 1 so P_O = 1; P_A = (4 + 20) / 100
        (50.0, 0.0, 0.0 + (4 + 20) / 100 + 1.0),
        # 50 m before: A(s) = (50 - 20) / 40 = 0.75 on the lane line (A(d) = P_m = 0.4)
        (0.0, 2.0, 0.75 * 0.4 + (2 + 70) / 100 + FLOOR),
        # right lane, 1 m right of its centre (half of the edge's rise: 0.5)
        (0.0, -1.0, 0.75 * 0.5 + (5 + 70) / 100 + FLOOR),
        # 80 m past: A(s) = 1; halfway from the left lane's centre to the edge (h = 1)
        (130.0, 5.0, 1.0 * 0.5 + (1 + 60) / 100 + FLOOR),
        # 1 m beyond the left edge, at |s - s_o| = S_d: A(s) = 0; W = 10 * 1^2; A(d) = 1
        (30.0, 7.0, 0.0 + 10.0 + (3 + 40) / 100 + FLOOR),
        # inside the repulsion: G = exp(-0.005 * 100 - 0.3 * 1) > 2 P_t
        (40.0, 1.0, 0.0 + (3 + 30) / 100 + (np.exp(-0.8) - 0.1) / 0.9),
        # a quarter into the ramp, a quarter lane left of the right centre: 0.5 (1 - cos 90deg) 0.4
        (80.0, 1.0, 0.25 * 0.5 * 0.4 + (3 + 10) / 100 + FLOOR),
    ],
)
def test_potential_is_eqs_5_to_11_at_chosen_points(s, d, expected):
    f = field_(TWO, speed=10.0, target=1, obstacles=(car(50.0),))
    assert float(f.potential(s, d)) == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_potential_without_obstacles_is_the_lane_profile_and_attraction():
    """No TO: A(s) = 1 everywhere, no aim point, P_O = 0 (eq 9 with the lateral term only)."""
    f = field_(THREE, target=2, obstacles=())
    # three 3.5 m lanes: edges -1.75, 8.75 m; centres 0, 3.5, 7; target centre 7 m
    for s, d, expected in ((10.0, 0.0, 7 / 100), (200.0, 1.75, 0.4 + 5.25 / 100),
                           (5.0, 8.75, 1.0 + 1.75 / 100), (5.0, 7.0, 0.0)):  # fmt: skip
        assert float(f.potential(s, d)) == pytest.approx(expected, abs=1e-12)
