"""GDM lane-change path (eqs 12-14): the paper's scenario-1 geometry and variations.

Every accepted path must (a) end within 0.1 m of the target centre past the obstacle,
(b) keep the ego's footprint (4.85 x 1.85 m, centred on the path point) >= 0.5 m
laterally from the obstacle's footprint while they overlap in s, (c) stay below the
anti-slip curvature the smoothing enforces, lateral_accel_share * mu g / v^2 (eq 16 with
its margin), and (d) have s strictly increasing.
"""

import dataclasses

import numpy as np
import pytest
import scipy.sparse
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.config import GRAVITY, ApfParams, VehicleParams
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.planning import gdm
from sumo_apf.planning.apf import HazardField, Obstacle
from sumo_apf.planning.gdm import Descent, GdmPath, descend, difference, plan_path

P = ApfParams()
VEH = VehicleParams()
TWO = LaneLayout([LaneSection(0.0, (4.0, 4.0))])
V_S1 = 70.0 / 3.6  # [m/s] scenario 1
VARYING = LaneLayout(
    [
        LaneSection(0.0, (3.5, 3.5)),
        LaneSection(30.0, (3.75, 3.25, 3.5)),
        LaneSection(70.0, (3.2, 3.6)),
    ]
)


def obstacle(s, d=0.0, length=4.6, width=1.8):
    return Obstacle(s=s, d=d, length=length, width=width)


def lateral_gap(path: GdmPath, o: Obstacle, veh: VehicleParams = VEH) -> float:
    """[m] least lateral gap between the footprints while they overlap in s (linear interp)."""
    s = np.arange(path.s[0], path.s[-1], 0.05)
    d = np.interp(s, path.s, path.d)
    overlap = np.abs(s - o.s) < 0.5 * (o.length + veh.length)
    if not overlap.any():
        return np.inf
    return float(np.min(np.abs(d[overlap] - o.d)) - 0.5 * (o.width + veh.width))


def lane_change_span(path: GdmPath) -> tuple[float, float]:
    """[m] s where the path has covered 5 % and 95 % of its lateral move."""
    frac = (path.d - path.d[0]) / (path.d[-1] - path.d[0])
    return float(path.s[np.argmax(frac > 0.05)]), float(path.s[np.argmax(frac > 0.95)])


def assert_path_ok(path: GdmPath, f: HazardField, o: Obstacle, speed: float, veh=VEH):
    assert isinstance(path, GdmPath)
    assert path.converged and path.feasible and path.ok
    # (d) strictly increasing s, raw and smoothed
    assert np.all(np.diff(path.s) > 0) and np.all(np.diff(path.raw_s) > 0)
    assert np.all(np.isfinite(path.d))
    # (a) settled on the target centre past the obstacle
    assert path.s[-1] > o.s + 0.5 * (o.length + veh.length)
    assert abs(path.d[-1] - f.target_centre(path.s[-1])) < 0.1
    # (b) clearance
    assert lateral_gap(path, o, veh) >= P.lateral_clearance - 1e-6
    # (c) anti-slip bound of eq 16 with the margin the smoothing QP enforces
    limit = P.lateral_accel_share * veh.friction * GRAVITY / speed**2
    assert np.max(np.abs(path.curvature())) < limit


def scenario(dist=50.0, speed=V_S1, d0=0.0, ego_lane=0, layout=TWO, o_offset=0.0, **kw):
    centres = layout.centres(0.0)
    o = obstacle(dist, centres[ego_lane] + o_offset, **kw)
    target = 1 - ego_lane if layout.max_lanes == 2 else ego_lane + 1
    f = HazardField(P, layout, speed, target, (o,))
    return f, o, plan_path(f, 0.0, centres[ego_lane] + d0, VEH)


# ------------------------------------------------------------------ scenario 1
def test_scenario_1_lane_change_is_safe_and_comfortable():
    f, o, path = scenario()
    assert_path_ok(path, f, o, V_S1)
    assert path.d[0] == 0.0 and abs(path.d[-1] - 4.0) < 1e-6
    ay = V_S1**2 * np.max(np.abs(path.curvature()))
    assert ay < 2.5  # [m/s^2] comfortable
    start, end = lane_change_span(path)
    assert 40.0 <= end - start <= 80.0
    assert lateral_gap(path, o) > 0.8  # well clear, the clearance constraint is not active
    # monotone: no overshoot beyond the target centre, no swerve to the right
    assert path.d.min() >= -1e-6 and path.d.max() <= 4.0 + 1e-6
    assert 0 < path.steps <= P.max_steps


@pytest.mark.parametrize("dist", [30.0, 50.0, 80.0])
@pytest.mark.parametrize("speed", [10.0, 15.0, V_S1, 25.0])
@pytest.mark.parametrize("d0", [-0.3, 0.0, 0.3])
def test_distances_speeds_and_offsets(dist, speed, d0):
    f, o, path = scenario(dist, speed, d0)
    assert_path_ok(path, f, o, speed)


@pytest.mark.parametrize("dist", [30.0, 50.0, 80.0])
@pytest.mark.parametrize("d0", [-0.3, 0.0, 0.3])
def test_return_manoeuvre_to_the_right(dist, d0):
    f, o, path = scenario(dist, V_S1, d0, ego_lane=1)
    assert f.target_lane == 0
    assert_path_ok(path, f, o, V_S1)
    assert path.d.max() <= 4.0 + d0 + 1e-6  # never swerves left first


def test_three_lanes_and_changing_widths():
    three = LaneLayout([LaneSection(0.0, (3.5, 3.5, 3.5))])
    f, o, path = scenario(layout=three, ego_lane=1)
    assert_path_ok(path, f, o, V_S1)
    assert abs(path.d[-1] - 7.0) < 1e-6
    f, o, path = scenario(layout=VARYING)
    assert_path_ok(path, f, o, V_S1)
    assert abs(path.d[-1] - 3.4) < 1e-6  # lane 1's centre beyond s = 70 m


@settings(max_examples=60, deadline=None)
@given(
    width=st.floats(3.2, 4.2),
    lanes=st.integers(2, 3),
    ego_lane=st.integers(0, 2),
    left=st.booleans(),
    speed=st.floats(10.0, 25.0),
    dist=st.floats(30.0, 90.0),
    d0=st.floats(-0.3, 0.3),
    o_offset=st.floats(-0.3, 0.3),
    o_length=st.floats(3.5, 5.5),
    o_width=st.floats(1.6, 2.0),
    s0=st.floats(0.0, 200.0),
)
def test_bounded_geometries(
    width, lanes, ego_lane, left, speed, dist, d0, o_offset, o_length, o_width, s0
):
    ego_lane = min(ego_lane, lanes - 1)
    target = ego_lane + (1 if left else -1)
    if not 0 <= target < lanes:
        target = ego_lane - 1 if left else ego_lane + 1
    layout = LaneLayout([LaneSection(0.0, (width,) * lanes)])
    centre = layout.centres(0.0)[ego_lane]
    o = obstacle(s0 + dist, centre + o_offset, o_length, o_width)
    f = HazardField(P, layout, speed, target, (o,))
    path = plan_path(f, s0, centre + d0, VEH)
    assert path.s[0] == s0 and path.d[0] == pytest.approx(centre + d0)
    assert_path_ok(path, f, o, speed)


# ------------------------------------------------------------------ descent details
def test_raw_descent_moves_forward_where_the_obstacle_pushes_back():
    """Starting inside the repulsive field right behind the obstacle: F_s < 0 there."""
    o = obstacle(12.0)
    f = HazardField(P, TWO, V_S1, 1, (o,))
    assert -f.gradient(0.0, 0.0)[0] < 0  # the field pushes the ego back
    raw = descend(f, 0.0, 0.0)
    assert isinstance(raw, Descent)
    assert np.all(np.diff(raw.s) > 0)
    assert np.all(np.diff(raw.s) >= P.step_length * P.min_forward_share * (1 - 1e-12))


def test_trapped_descent_is_not_converged():
    """Attracted to the obstacle's own lane (the paper's printed D_r): GDM is trapped."""
    o = obstacle(50.0)
    f = HazardField(P, TWO, V_S1, 0, (o,))
    path = plan_path(f, 0.0, 0.0, VEH)
    assert not path.converged and not path.ok
    assert path.raw_s[-1] < o.s  # stopped at the obstacle, not through it
    assert np.all(np.diff(path.s) > 0)


def test_descent_without_obstacle_is_refused():
    with pytest.raises(ValueError, match="target obstacle"):
        descend(HazardField(P, TWO, V_S1, 1, ()), 0.0, 0.0)


def test_start_state_is_kept():
    f = HazardField(P, TWO, V_S1, 1, (obstacle(60.0),))
    path = plan_path(f, 5.0, 0.1, VEH, start_slope=0.02)
    assert path.s[0] == 5.0 and path.d[0] == pytest.approx(0.1)
    assert path.slope[0] == pytest.approx(0.02)
    d2 = np.diff(path.d, 2) / P.path_spacing**2
    assert abs(d2[0]) < 1e-8  # no curvature step at the ego
    assert np.allclose(np.diff(path.s), P.path_spacing)
    # heading slightly away from the target lane (on a bend, say): still a good path
    for slope in (-0.03, -0.005, 0.005, 0.03):
        path = plan_path(f, 5.0, 0.0, VEH, start_slope=slope)
        assert path.ok and path.slope[0] == pytest.approx(slope)
        assert path.d.max() <= 4.0 + 1e-6  # no overshoot of the target centre


def moving_lanes(length=150.0, width=3.5):
    """Two lanes, the reference line on the left one moving over to the right one by a
    smoothstep over ``length`` (network.py's blend within an edge): in line coordinates
    both lanes move left by a lane width."""
    sections = []
    for s in np.arange(0.0, length + 1.0, 1.0):
        f = min(s / length, 1.0)
        shift = width * f * f * (3.0 - 2.0 * f)
        sections.append(LaneSection(float(s), (width, width), offsets=(shift - width, shift)))
    return LaneLayout(sections)


@pytest.mark.parametrize("start", [20.0, 40.0, 60.0])
def test_change_into_a_lane_moving_against_the_line_does_not_overshoot(start):
    """Off the lane end of the line's own lane (a turning lane ahead), into the lane the
    line moves to: the path approaches that lane's centre from its side, never past it,
    and is in it (within settle_tolerance) from the lane end on, where the route turns."""
    layout = moving_lanes()
    wall_s, v = 148.0, 13.7  # [m] the lane-end wall, [m/s] as on netgenerate's grid
    wall = Obstacle(s=wall_s + 0.05, d=float(layout.centre(wall_s, 1)), length=0.1, width=3.5)
    f = HazardField(P, layout, v, 0, (wall,))
    path = plan_path(f, start, float(layout.centre(start, 1)), VEH, settle_by=wall_s)
    assert path.ok
    offset = path.d - f.target_centre(path.s)  # [m] from the target lane's centre
    assert offset.min() > -P.settle_tolerance  # the target is to the right: not past it
    after = path.s >= wall_s
    assert np.abs(offset[after]).max() <= P.settle_tolerance + 1e-6


def test_infeasible_emergency_is_flagged():
    """An obstacle 12 m ahead at 25 m/s cannot be cleared within mu g: not feasible."""
    f = HazardField(P, TWO, 25.0, 1, (obstacle(12.0),))
    path = plan_path(f, 0.0, 0.0, VEH)
    assert not path.feasible and not path.ok
    assert np.all(np.isfinite(path.d)) and np.all(np.diff(path.s) > 0)


def test_low_friction_bounds_the_curvature():
    """mu = 0.2, TO 60 m ahead at 70 km/h: the change needs the whole of 0.8 mu g (the bound
    binds), and no more."""
    wet = dataclasses.replace(VEH, friction=0.2)
    o = obstacle(60.0)
    f = HazardField(P, TWO, V_S1, 1, (o,))
    path = plan_path(f, 0.0, 0.0, wet)
    limit = P.lateral_accel_share * wet.friction * GRAVITY / V_S1**2
    assert path.ok
    peak = np.max(np.abs(np.diff(path.d, 2))) / P.path_spacing**2
    assert 0.99 * limit <= peak <= limit * (1 + 1e-6)
    assert_path_ok(path, f, o, V_S1, wet)


def test_coupled_field_with_two_obstacles():
    """The 'standard method' field of scenario 5.1: both obstacles repel, the aim point is
    past the farther one (obstacles[0]): the path clears both and settles past the far one,
    15 m later than the single-obstacle path does."""
    near, far = obstacle(60.0), obstacle(75.0)
    single = plan_path(HazardField(P, TWO, V_S1, 1, (near,)), 0.0, 0.0, VEH)
    f = HazardField(P, TWO, V_S1, 1, (far, near))
    coupled = plan_path(f, 0.0, 0.0, VEH)
    assert single.ok and coupled.ok
    for o in (near, far):
        assert lateral_gap(coupled, o) >= P.lateral_clearance - 1e-6
    assert_path_ok(coupled, f, far, V_S1)
    # the raw descent stops at the target centre near the aim point s_far + S_s / 2
    aim = far.s + 0.5 * P.attraction_offset
    assert abs(coupled.raw_s[-1] - aim) < 2.0
    assert coupled.raw_s[-1] - single.raw_s[-1] == pytest.approx(far.s - near.s, abs=1.0)


# ------------------------------------------------------------------ curvature
def test_curvature_of_a_sine_on_a_straight_road():
    s = np.linspace(0.0, 100.0, 2001)
    amp, k = 1.5, 2 * np.pi / 50.0
    path = GdmPath(s, amp * np.sin(k * s), True, 0, True, s, s)
    d1, d2 = amp * k * np.cos(k * s), -amp * k**2 * np.sin(k * s)
    np.testing.assert_allclose(
        path.curvature()[5:-5], (d2 / (1 + d1**2) ** 1.5)[5:-5], atol=1e-4 * amp * k**2
    )


def test_curvature_with_reference_curvature_matches_cartesian():
    radius = 150.0
    phi = np.linspace(0.0, 1.2 * np.pi, 1200)
    line = ReferenceLine(np.c_[radius * np.cos(phi - np.pi / 2), radius * np.sin(phi - np.pi / 2)])
    s = np.linspace(10.0, 400.0, 3901)
    d = 2.0 + 1.5 * np.tanh((s - 200.0) / 30.0)
    path = GdmPath(s, d, True, 0, True, s, s)
    x, y = line.to_cartesian(s, d)
    dx, dy = np.gradient(x, s), np.gradient(y, s)
    ddx, ddy = np.gradient(dx, s), np.gradient(dy, s)
    cart = (dx * ddy - dy * ddx) / np.hypot(dx, dy) ** 3
    frenet = path.curvature(line.curvature(s))
    np.testing.assert_allclose(frenet[5:-5], cart[5:-5], atol=2e-5)
    # constant offset on a circle: radius R - d
    flat = GdmPath(s, np.full_like(s, 3.0), True, 0, True, s, s)
    np.testing.assert_allclose(flat.curvature(1.0 / radius), 1.0 / (radius - 3.0), rtol=1e-12)


# ------------------------------------------------------------------ work per plan
def test_work_per_plan():
    """The cost of a plan counted, not timed: the descent's steps (a TO 80 m ahead at
    gamma = 0.5 m: ~s_aim / gamma, within max_steps) and one smoothing QP structure
    reused by every plan of one grid size."""
    f = HazardField(P, TWO, V_S1, 1, (obstacle(80.0),))
    path = plan_path(f, 0.0, 0.0, VEH)
    aim = 80.0 + 0.5 * P.attraction_offset
    assert aim / P.step_length <= path.steps < 1.5 * aim / P.step_length
    assert path.steps < P.max_steps
    gdm._smoothing_solver.cache_clear()
    for _ in range(5):
        plan_path(f, 0.0, 0.0, VEH)
    info = gdm._smoothing_solver.cache_info()
    assert (info.misses, info.hits) == (1, 4)


@pytest.mark.parametrize("n, h", [(7, 1.0), (40, 1.0), (133, 1.0), (40, 0.5), (61, 1.7)])
def test_the_reused_smoothing_solver_holds_each_plans_p(n, h):
    """The P data each plan scatters into the reused solver is 2 h (I / l^3 + D3'D3 l^3)
    entry for entry, in the solver's pattern order, and A holds the rows gdm.py lists:
    the start's d, slope and curvature, the end's three d, the bounds, +-D2."""
    ell = 12.5
    qp, eye, jerk = gdm._smoothing_solver(n, h, False)
    D3 = difference(n, 3, h)
    P = qp.P_pattern.copy()
    P.data = 2.0 * h * (eye / ell**3 + jerk * ell**3)
    expected = scipy.sparse.triu(2.0 * h * (scipy.sparse.eye(n) / ell**3 + D3.T @ D3 * ell**3))
    assert abs(P - expected).max() <= 1e-12 * abs(expected).max()
    start = np.zeros((3, n))
    start[0, 0], start[1, :2], start[2, :3] = 1.0, (-1.0, 1.0), (1.0, -2.0, 1.0)
    end = np.eye(n)[-3:]
    D2 = difference(n, 2, h).toarray()
    for curvature_rows in (False, True):
        qp = gdm._smoothing_solver(n, h, curvature_rows)[0]
        rows = [start, end, np.eye(n), -np.eye(n)] + ([D2, -D2] if curvature_rows else [])
        np.testing.assert_allclose(qp.A_pattern.toarray(), np.vstack(rows), rtol=1e-15)


# ------------------------------------------------------------------ uniform stretches
def _same_descent(a: Descent, b: Descent) -> bool:
    return (
        np.array_equal(a.s, b.s)
        and np.array_equal(a.d, b.d)
        and np.array_equal(np.signbit(a.d), np.signbit(b.d))
        and np.array_equal(a.backward, b.backward)
        and (a.steps, a.converged, a.trapped) == (b.steps, b.converged, b.trapped)
    )


@settings(max_examples=80, deadline=None)
@given(
    layout=st.sampled_from([TWO, VARYING]),
    target=st.integers(0, 1),
    speed=st.floats(0.0, 30.0),
    obstacles=st.lists(
        st.tuples(
            st.floats(-20.0, 150.0), st.sampled_from([0.0, 1.75, 4.0, 5.5]), st.floats(-0.5, 0.5)
        ),
        max_size=3,
    ),
    d0=st.sampled_from([0.0, 1.75, 2.0, 4.0, 6.0, -0.4]),
    standard=st.booleans(),
)
def test_the_uniform_stretches_are_the_plain_loops_floats(
    layout, target, speed, obstacles, d0, standard
):
    """Where d stands still and the field is the same along s, ``descend`` appends the
    repeated step in one go: the path, its flags and its step count are those of the
    plain loop of eq 14, float for float (sign of zero included)."""
    obs = tuple(obstacle(s, d + off) for s, d, off in obstacles)
    if not obs and not standard:
        obs = (obstacle(60.0),)
    f = HazardField(P, layout, speed, target, obs)
    kwargs = {"goal_s": 100.0, "footprint": (2.4, 0.9)} if standard else {}
    fast = descend(f, 0.0, d0, **kwargs)
    with pytest.MonkeyPatch.context() as m:
        m.setattr(gdm, "_uniform_run", lambda *args: np.empty(0))
        plain = descend(f, 0.0, d0, **kwargs)
    assert _same_descent(fast, plain)


def test_a_free_road_is_one_uniform_stretch(monkeypatch):
    """From a lane centre with nothing in range the descent to a goal 100 m ahead is 200
    steps of gamma, found with a handful of field evaluations (the field's aim point,
    90 m, splits the stretch: the descent swaps its s-term for the goal's)."""
    f = HazardField(P, TWO, V_S1, 0, (obstacle(70.0, d=4.0),))  # next lane: out of reach
    calls = []
    evaluate = HazardField.gradient_hessian_at
    monkeypatch.setattr(HazardField, "gradient_hessian_at",
                        lambda self, s, d: calls.append(s) or evaluate(self, s, d))  # fmt: skip
    raw = descend(f, 0.0, 0.0, goal_s=100.0)
    assert raw.converged and raw.steps == 200 and np.all(raw.d == 0.0)
    np.testing.assert_allclose(np.diff(raw.s), P.step_length, rtol=1e-12)
    assert len(calls) <= 5


def _crawl_free(field, s0, d0, **kwargs) -> Descent:
    with pytest.MonkeyPatch.context() as m:
        m.setattr(gdm, "_centre_crawl", lambda *args: (np.empty(0), False))
        return descend(field, s0, d0, **kwargs)


def _close_descent(a: Descent, b: Descent) -> bool:
    """The same steps, stops and flags; s to the rounding of the clamp's step (an ulp of
    it a step); d within the crawl's tolerance."""
    return (
        (a.steps, a.converged, a.trapped) == (b.steps, b.converged, b.trapped)
        and np.array_equal(a.backward, b.backward)
        and np.abs(a.s - b.s).max() <= 1e-12
        and np.abs(a.d - b.d).max() <= gdm.CRAWL_TOLERANCE
    )


@settings(max_examples=120, deadline=None)
@given(
    layout=st.sampled_from([TWO, VARYING]),
    speed=st.floats(5.0, 30.0),
    ahead=st.floats(20.0, 90.0),
    offset=st.sampled_from([0.0, 1e-10, -3e-11, 1e-7, 0.05, 0.4]),
    second=st.none() | st.tuples(st.floats(-10.0, 120.0), st.sampled_from([0.0, 4.0])),
    standard=st.booleans(),
)
def test_a_crawl_along_the_centre_is_the_plain_loops_path(
    layout, speed, ahead, offset, second, standard
):
    """A car (nearly) dead ahead in the ego's lane: the clamp crawls the path into it at
    gamma eta a step, zig-zagging off the centre by ~1e-10 m. Appended at once, the crawl
    gives the plain loop's steps, stops and flags, its s to the last bits and its d within
    CRAWL_TOLERANCE; an offset car, whose push is more than a sliver, is left to the loop."""
    obs = (obstacle(ahead, d=offset),)
    if second is not None:
        obs += (obstacle(second[0], d=second[1]),)
    f = HazardField(P, layout, speed, 0, obs)
    kwargs = {"goal_s": 100.0, "footprint": (2.4, 0.9)} if standard else {}
    assert _close_descent(descend(f, 0.0, 0.0, **kwargs), _crawl_free(f, 0.0, 0.0, **kwargs))


def test_a_car_dead_ahead_is_crawled_to_in_one_go(monkeypatch):
    """The standard method's descent towards a car 60 m ahead in its lane (1e-10 m off
    the centre, as SUMO's positions are): trapped ~280 steps later after a crawl of
    ~200 steps of gamma eta, found with a handful of plain-float field evaluations."""
    f = HazardField(P, TWO, V_S1, 0, (obstacle(60.0, d=1e-10),))
    calls = []
    evaluate = HazardField.gradient_hessian_at
    monkeypatch.setattr(HazardField, "gradient_hessian_at",
                        lambda self, s, d: calls.append(s) or evaluate(self, s, d))  # fmt: skip
    raw = descend(f, 0.0, 0.0, goal_s=100.0, footprint=(2.4, 0.9))
    crawl = np.isclose(np.diff(raw.s), P.step_length * P.min_forward_share, rtol=1e-12)
    assert raw.trapped and not raw.converged and crawl.sum() > 150
    assert raw.s[-1] >= 60.0 - 0.5 * 4.6 - 2.4  # in the box grown by the ego's half length
    assert len(calls) <= 10
    monkeypatch.undo()
    assert _close_descent(raw, _crawl_free(f, 0.0, 0.0, goal_s=100.0, footprint=(2.4, 0.9)))


@settings(max_examples=200, deadline=None)
@given(
    s=st.floats(-30.0, 160.0),
    d=st.sampled_from([0.0, 1.75, 3.5, 3.625, 5.5, 0.3, -0.2, 7.4]),
    speed=st.floats(0.0, 30.0),
    o_s=st.lists(st.floats(0.0, 120.0), min_size=0, max_size=3),
    frac=st.floats(0.0, 1.0, exclude_max=True),
)
def test_uniform_until_bounds_a_stretch_of_the_same_field(s, d, speed, o_s, frac):
    """Anywhere in [s, uniform_until(s, d)) the plain-float gradient at d is what it is at
    s, and so is d2P/dd2 off the lane centres."""
    obs = tuple(obstacle(x, d=0.0 if i % 2 else 3.5) for i, x in enumerate(o_s))
    f = HazardField(P, VARYING, speed, 1, obs)
    bound = f.uniform_until(s, d)
    assert bound >= s
    if bound > s:
        later = s + frac * (min(bound, s + 500.0) - s)
        here, there = f.gradient_hessian_at(s, d), f.gradient_hessian_at(later, d)
        centre = any(d in sec.centres for sec in VARYING.sections)
        assert there[:2] == here[:2] and (centre or there[2] == here[2])


def test_keep_clear_holds_each_passed_obstacle_on_its_side():
    """The raw path passes one car on its left and one on its right: the bounds keep the
    ego's footprint lateral_clearance from each (widened by a grid step in s); a car
    behind the ego and one the raw path never reached leave the bounds as they were."""
    p, veh = ApfParams(), VehicleParams()
    s = np.arange(0.0, 200.0, p.path_spacing)
    raw = Descent(np.array([0.0, 60.0, 120.0]), np.array([0.0, 3.5, 0.0]), True, 2)
    cars = (
        Obstacle(40.0, 0.0, 4.5, 1.8),  # raw d at 40 m is 2.33: passed on its left
        Obstacle(60.0, 7.0, 12.0, 2.5),  # a truck, raw d 3.5 < 7: passed on its right
        Obstacle(-20.0, 3.5, 4.5, 1.8),  # behind the ego
        Obstacle(150.0, 0.0, 4.5, 1.8),  # beyond the raw path's end
    )
    lo, hi = np.full(s.size, -5.0), np.full(s.size, 12.0)
    gdm.keep_clear(s, raw, cars, veh, p, lo, hi)
    for o, side in ((cars[0], 1), (cars[1], -1)):
        near = np.abs(s - o.s) <= 0.5 * (o.length + veh.length) + p.path_spacing
        gap = 0.5 * (o.width + veh.width) + p.lateral_clearance
        bound = lo if side > 0 else hi
        np.testing.assert_array_equal(bound[near], o.d + side * gap)
    untouched = np.abs(s - 40.0) > 0.5 * (4.5 + veh.length) + p.path_spacing
    assert np.all(lo[untouched] == -5.0)
    assert np.all(hi[np.abs(s - 60.0) > 0.5 * (12.0 + veh.length) + p.path_spacing] == 12.0)


def _change_out_of_an_ending_lane(layout: LaneLayout, target: int) -> GdmPath:
    """From standstill in lane 2 (d = 6.4) at s = 40, out of it before its wall at
    s = 55 (a lane end 15 m ahead), into ``target``: as the strategy plans it."""
    wall = Obstacle(s=55.0, d=6.4, length=0.1, width=3.2)
    field = HazardField(P, layout, 0.0, target, (wall,))
    return plan_path(field, 40.0, 6.4, VehicleParams(), settle_by=55.0)


def test_a_change_into_a_lane_that_ends_soon_after_settles_before_its_end():
    """The middle lane of two changes to an exit: lane 1 ends at 95 m, the path's
    settling tail (30 m past the raw path) would run past it, where D_target is lane 0's
    centre, 3.2 m over. No path followed that step: an ego stood 75 s 40 m before the
    exit, lane 1 free beside it. The tail now ends with the lane, in it."""
    layout = LaneLayout([LaneSection(0.0, (3.2, 3.2, 3.2)), LaneSection(95.0, (3.2,))])
    path = _change_out_of_an_ending_lane(layout, 1)
    assert path.ok
    assert path.s[-1] < 95.0
    settled = path.s >= 55.0
    np.testing.assert_allclose(path.d[settled], 3.2, atol=P.settle_tolerance + 1e-9)


def test_a_change_into_a_lane_bending_away_at_the_path_end_is_feasible():
    """Lane 1's centre moves 4 cm a metre across the line from 80 m on, past the path's
    end (the line bends away from the lanes before a junction). The path's last three samples are
    held flat at the centre's last value; the bounds around the moving centre excluded
    them, so every change into it failed (a car stood 90 s at the end of its lane)."""
    sections = [LaneSection(0.0, (3.2, 3.2, 3.2))]
    for k in range(60):
        shift = 0.04 * (k + 1)
        sections.append(LaneSection(80.0 + k, (3.2, 3.2, 3.2),
                                    offsets=(shift, 3.2 + shift, 6.4 + shift)))  # fmt: skip
    path = _change_out_of_an_ending_lane(LaneLayout(sections), 1)
    assert path.ok and path.s[-1] < 140.0
    off = np.abs(path.d - LaneLayout(sections).centre(path.s, 1))
    assert np.all(off[(path.s >= 55.0)][:-3] <= P.settle_tolerance + 1e-6)  # held flat after
