"""Closed-loop physics of the lateral MPC (eqs 28-30).

The plant is the continuous 2-DOF model (linear tyres) with the exact kinematics
X' = u cos(psi) - v_y sin(psi), Y' = u sin(psi) + v_y cos(psi), integrated with RK4 at
5 ms between 20 ms MPC ticks, optionally behind a first-order steering lag the MPC
does not model. The reference is handed over the way the co-simulation does it: in
a frame aligned with the road at the ego, sampled at the distances u k dt ahead.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import clarabel
import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.config import LateralMpcParams, VehicleParams
from sumo_apf.control import bicycle
from sumo_apf.control.mpc import LateralMpc, LateralProblem
from sumo_apf.qp import QpResult, default_settings

VEH = VehicleParams()
PARAMS = LateralMpcParams()
DT = 0.02  # [s] controller period
SUB = 4  # plant RK4 steps per tick (5 ms)
RATE = VEH.max_steer_rate * DT  # [rad] largest steering change per tick
TOL = 1e-9  # [rad] numerical slack on the limit checks

# road(x, s) -> (lateral, heading, y_ref, psi_ref, tracking error); x = [vy, psi, r, X, Y]
Road = Callable[[np.ndarray, np.ndarray], tuple[float, float, np.ndarray, np.ndarray, float]]


@dataclasses.dataclass
class Trace:
    t: np.ndarray  # [s]
    error: np.ndarray  # [m] lateral tracking error
    steer: np.ndarray  # [rad] commands
    ok: np.ndarray  # [-]


def simulate(
    road: Road,
    speed: float,
    duration: float,
    x0: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0),
    steer_lag: float = 0.0,
    params: LateralMpcParams = PARAMS,
) -> Trace:
    mpc = LateralMpc(VEH, params, DT)
    A, B = bicycle.continuous_matrices(VEH, speed, LateralMpcParams(min_speed=0.1))
    A_lat, B_lat = A[np.ix_([0, 2], [0, 2])], B[[0, 2], 0]

    def rhs(x: np.ndarray, delta: float) -> np.ndarray:
        vy, psi, r = x[0], x[1], x[2]
        lat = A_lat @ np.array([vy, r]) + B_lat * delta
        c, s = math.cos(psi), math.sin(psi)
        return np.array([lat[0], r, lat[1], speed * c - vy * s, speed * s + vy * c])

    x = np.array(x0, dtype=float)
    s_ahead = speed * DT * np.arange(1, params.horizon + 1)
    steer = actual = 0.0
    h = DT / SUB
    t, err, cmds, oks = [], [], [], []
    for i in range(round(duration / DT)):
        lateral, heading, y_ref, psi_ref, e = road(x, s_ahead)
        cmd = mpc.step(LateralProblem(speed, x[0], x[2], heading, lateral, steer, y_ref, psi_ref))
        t.append(i * DT)
        err.append(e)
        cmds.append(cmd.steer)
        oks.append(cmd.ok)
        steer = cmd.steer
        for _ in range(SUB):
            actual = actual + h / steer_lag * (steer - actual) if steer_lag > 0 else steer
            k1 = rhs(x, actual)
            k2 = rhs(x + h / 2 * k1, actual)
            k3 = rhs(x + h / 2 * k2, actual)
            k4 = rhs(x + h * k3, actual)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return Trace(np.array(t), np.array(err), np.array(cmds), np.array(oks))


def straight(y_of_x: Callable, dy_of_x: Callable) -> Road:
    """Straight road along +X; the reference is Y = y(X), so the local frame is global."""

    def road(x, s):
        X, Y, psi = x[3], x[4], x[1]
        return Y, psi, y_of_x(X + s), np.arctan(dy_of_x(X + s)), Y - float(y_of_x(X))

    return road


def circle(radius: float) -> Road:
    """Left-hand arc through the origin heading +X; centre (0, R). The frame is
    re-aligned each tick at the ego's foot point on the arc."""

    def road(x, s):
        X, Y, psi = x[3], x[4], x[1]
        phi = math.atan2(X, radius - Y)  # road heading at the foot point
        lateral = radius - math.hypot(X, Y - radius)  # left of the lane centre > 0
        return lateral, psi - phi, radius * (1 - np.cos(s / radius)), s / radius, lateral

    return road


def zero(X):
    return np.zeros_like(np.asarray(X, dtype=float))


def quintic(offset: float, length: float, start: float = 20.0) -> tuple[Callable, Callable]:
    def y(X):
        t = np.clip((np.asarray(X) - start) / length, 0.0, 1.0)
        return offset * (10 * t**3 - 15 * t**4 + 6 * t**5)

    def dy(X):
        t = np.clip((np.asarray(X) - start) / length, 0.0, 1.0)
        return offset / length * (30 * t**2 - 60 * t**3 + 30 * t**4)

    return y, dy


def assert_within_limits(steer: np.ndarray) -> None:
    assert np.all(np.abs(steer) <= VEH.max_steer + TOL)
    assert np.all(np.abs(np.diff(np.r_[0.0, steer])) <= RATE + TOL)


# ---------------------------------------------------------------- closed loop


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
@pytest.mark.parametrize("steer_lag", [0.0, VEH.steer_time_constant])
def test_initial_offset_decays_without_overshoot(speed: float, steer_lag: float) -> None:
    tr = simulate(straight(zero, zero), speed, 5.0, x0=(0, 0, 0, 0, 0.5), steer_lag=steer_lag)
    assert tr.ok.all()
    late = tr.t >= 3.0
    assert np.all(np.abs(tr.error[late]) < 0.02)
    assert tr.error.min() > -0.05  # overshoot below 10 % of the 0.5 m offset
    assert_within_limits(tr.steer)


def test_initial_offset_settling_margin_at_20() -> None:
    tr = simulate(straight(zero, zero), 20.0, 5.0, x0=(0, 0, 0, 0, 0.5))
    settled = tr.t[np.nonzero(np.abs(tr.error) >= 0.02)[0].max() + 1]
    assert settled < 1.5  # requirement 3 s
    assert tr.error.min() > -0.01  # < 2 % overshoot


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
@pytest.mark.parametrize("steer_lag", [0.0, VEH.steer_time_constant])
def test_lane_change_tracking(speed: float, steer_lag: float) -> None:
    y, dy = quintic(4.0, 4.0 * speed)  # 4 m over 4 s
    tr = simulate(straight(y, dy), speed, 20.0 / speed + 4.0 + 3.0, steer_lag=steer_lag)
    assert tr.ok.all()
    assert np.abs(tr.error).max() < 0.05  # requirement 0.15 m
    assert np.abs(tr.error[-25:]).max() < 0.005  # back on the new lane
    assert_within_limits(tr.steer)


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_constant_curvature_steady_state(speed: float) -> None:
    radius = 350.0
    tr = simulate(circle(radius), speed, 8.0)
    assert tr.ok.all()
    steady = tr.t >= 5.0
    assert np.abs(tr.error[steady]).max() < 0.02  # requirement 0.05 m
    # Steering settles at the curve's steady-state value (yaw rate u / R).
    delta_ss = (VEH.wheelbase + bicycle.understeer_gradient(VEH) * speed**2) / radius
    assert tr.steer[-1] == pytest.approx(delta_ss, rel=0.02)


def test_huge_reference_step_respects_limits() -> None:
    def far(X):
        return np.full_like(np.asarray(X, dtype=float), 50.0)

    tr = simulate(straight(far, zero), 20.0, 3.0)
    assert tr.ok.all()
    assert_within_limits(tr.steer)
    assert np.abs(tr.steer).max() > 0.9 * VEH.max_steer  # the limit is actually reached


def test_out_of_range_previous_command_is_clipped() -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    n = PARAMS.horizon
    cmd = mpc.step(LateralProblem(20.0, 0, 0, 0, 0, 2.0, np.full(n, 10.0), np.zeros(n)))
    assert cmd.ok
    assert VEH.max_steer - RATE - TOL <= cmd.steer <= VEH.max_steer + TOL


# ---------------------------------------------------------------- fallback


def nominal(**changes) -> LateralProblem:
    n = PARAMS.horizon
    base = LateralProblem(20.0, 0.1, 0.02, 0.01, 0.3, 0.04, np.zeros(n), np.zeros(n))
    return dataclasses.replace(base, **changes)


def test_nan_reference_falls_back() -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    y_ref = np.zeros(PARAMS.horizon)
    y_ref[7] = np.nan
    cmd = mpc.step(nominal(y_ref=y_ref, steer=0.04))
    assert not cmd.ok
    assert cmd.status == "NonFinite"
    assert mpc.failures == 1
    assert cmd.steer == 0.04  # previous command held
    # The next good problem solves again; the counter keeps the history.
    assert mpc.step(nominal()).ok
    assert mpc.failures == 1


@pytest.mark.parametrize(
    "changes",
    [
        {"speed": math.nan},
        {"vy": math.inf},
        {"heading": math.nan},
        {"steer": math.nan},
        {"steer": 3.0, "psi_ref": np.full(PARAMS.horizon, np.nan)},
        {"y_ref": np.zeros(PARAMS.horizon - 1)},
    ],
)
def test_bad_data_fallback_is_finite_and_within_limits(changes: dict) -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    first = mpc.step(nominal())
    cmd = mpc.step(nominal(**changes))
    assert not cmd.ok
    assert mpc.failures == 1
    assert math.isfinite(cmd.steer)
    assert abs(cmd.steer) <= VEH.max_steer
    if not math.isfinite(changes.get("steer", 0.0)):
        assert cmd.steer == first.steer  # unknown u_{-1}: the last command is held


def test_infeasible_looking_problem_is_softened_not_failed() -> None:
    """A reference 30 m away violates the output bounds at every step; the slack
    absorbs it, the solve succeeds."""
    cmd = LateralMpc(VEH, PARAMS, DT).step(nominal(y_ref=np.full(PARAMS.horizon, 30.0)))
    assert cmd.ok


@given(
    speed=st.floats(0.0, 45.0),
    vy=st.floats(-1.0, 1.0),
    r=st.floats(-0.5, 0.5),
    psi=st.floats(-0.3, 0.3),
    lateral=st.floats(-3.0, 3.0),
    prev=st.floats(-0.6, 0.6),
    target=st.floats(-6.0, 6.0),
)
@settings(deadline=None, max_examples=40)
def test_any_bounded_problem_solves_within_limits(speed, vy, r, psi, lateral, prev, target):
    n = PARAMS.horizon
    s = max(speed, 1.0) * DT * np.arange(1, n + 1)
    y_ref = target * np.clip(s / 30.0, 0.0, 1.0)
    cmd = LateralMpc(VEH, PARAMS, DT).step(
        LateralProblem(speed, vy, r, psi, lateral, prev, y_ref, np.gradient(y_ref, s))
    )
    assert cmd.ok
    clipped = min(max(prev, -VEH.max_steer), VEH.max_steer)
    assert abs(cmd.steer) <= VEH.max_steer + TOL
    assert abs(cmd.steer - clipped) <= RATE + TOL


# ---------------------------------------------------------------- the QP itself


def simulated_outputs(speed: float, x0: np.ndarray, prev: float, du: np.ndarray) -> np.ndarray:
    """[psi_1 .. psi_Np, Y_1 .. Y_Np] of the Euler model stepped one tick at a time."""
    Ad, Bd = bicycle.euler_matrices(VEH, speed, DT, PARAMS)
    delta = prev + np.cumsum(du)
    x, psi, lateral = np.array(x0, dtype=float), [], []
    for k in range(PARAMS.horizon):
        x = Ad @ x + Bd[:, 0] * delta[min(k, len(du) - 1)]
        psi.append(x[bicycle.IDX_PSI])
        lateral.append(x[bicycle.IDX_Y])
    return np.array(psi + lateral)


def sparse_form_solution(speed: float, problem: LateralProblem) -> tuple[np.ndarray, float]:
    """(Du_0 .. Du_{Nc-1}, eps) of eqs 28-30 posed the textbook way, states as variables
    and the dynamics as equalities, assembled with loops, solved with default settings."""
    p, veh = PARAMS, VEH
    n, nc, nx = p.horizon, p.control_horizon, bicycle.N_STATES
    Ad, Bd = bicycle.euler_matrices(veh, speed, DT, p)
    iu, ie = nx * n, nx * n + nc  # z = [x_1..x_n | Du_0..Du_nc-1 | eps]
    nz = ie + 1
    prev = problem.steer
    x0 = np.array([problem.vy, problem.heading, problem.yaw_rate, problem.lateral])
    P = np.zeros((nz, nz))
    q = np.zeros(nz)
    for k in range(n):
        P[nx * k + 1, nx * k + 1] = 2 * p.q_heading
        P[nx * k + 3, nx * k + 3] = 2 * p.q_lateral
        q[nx * k + 1] = -2 * p.q_heading * problem.psi_ref[k]
        q[nx * k + 3] = -2 * p.q_lateral * problem.y_ref[k]
    for j in range(nc):
        P[iu + j, iu + j] = 2 * p.r_steer_rate
    P[ie, ie] = 2 * p.slack_weight
    eq, beq = [], []
    for k in range(n):  # x_{k+1} - A x_k - B (prev + sum_{j <= min(k, nc-1)} Du_j) = 0
        row = np.zeros((nx, nz))
        row[:, nx * k : nx * k + nx] = np.eye(nx)
        if k > 0:
            row[:, nx * (k - 1) : nx * k] = -Ad
        for j in range(min(k, nc - 1) + 1):
            row[:, iu + j] -= Bd[:, 0]
        eq.append(row)
        beq.append(Bd[:, 0] * prev + (Ad @ x0 if k == 0 else 0.0))
    ineq, bineq = [], []
    for k in range(n):
        for idx, ref, tol in ((1, problem.psi_ref[k], p.max_heading_error),
                              (3, problem.y_ref[k], p.max_lateral_error)):  # fmt: skip
            for sign in (1.0, -1.0):
                row = np.zeros(nz)
                row[nx * k + idx], row[ie] = sign, -1.0
                ineq.append(row)
                bineq.append(tol + sign * ref)
    for j in range(nc):
        for sign in (1.0, -1.0):
            row = np.zeros(nz)
            row[iu : iu + j + 1] = sign
            ineq.append(row)
            bineq.append(veh.max_steer - sign * prev)
            row = np.zeros(nz)
            row[iu + j] = sign
            ineq.append(row)
            bineq.append(veh.max_steer_rate * DT)
    row = np.zeros(nz)
    row[ie] = -1.0
    ineq.append(row)
    bineq.append(0.0)
    A = sp.csc_matrix(np.vstack(eq + [np.array(ineq)]))
    b = np.concatenate([np.concatenate(beq), bineq])
    cones = [clarabel.ZeroConeT(nx * n), clarabel.NonnegativeConeT(len(bineq))]
    P_upper = sp.csc_matrix(np.triu(P))
    sol = clarabel.DefaultSolver(P_upper, q, A, b, cones, default_settings()).solve()
    assert str(sol.status) == "Solved"
    x = np.array(sol.x)
    return x[iu:ie], float(x[ie])


@pytest.mark.parametrize("speed", [0.0, 7.0, 25.0, 40.0])
def test_condensed_prediction_matches_the_model_stepped_tick_by_tick(speed: float) -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    rng = np.random.default_rng(3)
    x0 = rng.normal(0.0, [0.3, 0.05, 0.1, 0.5])
    du = rng.normal(0.0, 0.005, PARAMS.control_horizon)
    Ad, Bd = bicycle.euler_matrices(VEH, speed, DT, PARAMS)
    theta, c = mpc.predict(Ad, Bd, x0, 0.03)
    expected = simulated_outputs(speed, x0, 0.03, du)
    np.testing.assert_allclose(theta @ du + c, expected, rtol=1e-10, atol=1e-12)


RAMP = np.linspace(0.0, 1.0, PARAMS.horizon)
AT_REST = {"vy": 0.0, "yaw_rate": 0.0, "heading": 0.0, "lateral": 0.0, "steer": 0.0}


@pytest.mark.parametrize(
    "speed, changes, regime",
    [
        (20.0, {**AT_REST, "y_ref": 0.02 * RAMP}, "interior"),  # no bound active
        (
            12.0,
            {**AT_REST, "y_ref": 0.05 * RAMP, "psi_ref": np.full(PARAMS.horizon, 0.004)},
            "interior",
        ),
        (8.0, {"y_ref": 1.5 * RAMP}, "rate"),  # a lane change: the rate limit binds
        (30.0, {"y_ref": np.full(PARAMS.horizon, 30.0)}, "slack"),  # output bounds soften
        (25.0, {"steer": 0.495, "psi_ref": np.full(PARAMS.horizon, 0.3)}, "rate"),
    ],
)
def test_condensed_optimum_equals_the_sparse_form(speed, changes, regime) -> None:
    """The whole minimiser (every move and the slack), not just the command applied."""
    problem = nominal(speed=speed, **changes)
    mpc = LateralMpc(VEH, PARAMS, DT)
    assert mpc.step(problem).ok
    Ad, Bd = bicycle.euler_matrices(VEH, speed, DT, PARAMS)
    x0 = np.array([problem.vy, problem.heading, problem.yaw_rate, problem.lateral])
    ref = np.concatenate([problem.psi_ref, problem.y_ref])
    H, q, A, b = mpc._fill(Ad, Bd, x0, problem.steer, ref)
    # clarabel's defaults on both forms: this compares the formulations
    # (tests/test_qp_settings.py compares the tuned settings with the defaults)
    res = mpc._default_solver(H, A).solve(q, b)
    du, eps = sparse_form_solution(speed, problem)
    np.testing.assert_allclose(res.x[:-1], du, atol=1e-6)
    assert res.x[-1] == pytest.approx(eps, abs=1e-5)  # an unused slack is 0 to ~1e-6 only
    rate = VEH.max_steer_rate * DT
    if regime == "interior":
        assert np.max(np.abs(du)) < 0.9 * rate and eps < 1e-6
    elif regime == "rate":
        assert np.max(np.abs(du)) > rate - 1e-6
    else:
        assert eps > 1.0


@pytest.mark.parametrize("speed", [0.0, 12.0, 35.0])
def test_the_dense_H_is_symmetric_to_the_last_bit(speed: float) -> None:
    """``DaqpQp.solve_dense`` takes H as it is: G'G makes it exactly symmetric (a product
    Theta' (W Theta) would not be), and equal to 2 (Theta' W Theta + R I)."""
    mpc = LateralMpc(VEH, PARAMS, DT)
    Ad, Bd = bicycle.euler_matrices(VEH, speed, DT, PARAMS)
    x0 = np.array([0.1, 0.02, -0.05, 0.3])
    ref = np.linspace(0.0, 0.5, 2 * PARAMS.horizon)
    H, q, A, b = mpc._fill(Ad, Bd, x0, 0.01, ref)
    np.testing.assert_array_equal(H, H.T)
    theta, c = mpc.predict(Ad, Bd, x0, 0.01)
    w = np.repeat([PARAMS.q_heading, PARAMS.q_lateral], PARAMS.horizon)
    nc = PARAMS.control_horizon
    expected = 2.0 * (theta.T @ (w[:, None] * theta) + PARAMS.r_steer_rate * np.eye(nc))
    np.testing.assert_allclose(H[:nc, :nc], expected, rtol=1e-12)
    np.testing.assert_allclose(q[:nc], 2.0 * theta.T @ (w * (c - ref)), rtol=1e-12)


def test_pattern_fixed_across_speeds() -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    qp = mpc._qp
    patterns = [(m.indices.copy(), m.indptr.copy()) for m in (qp.P_pattern, qp.A_pattern)]
    for speed in (3.0, 12.0, 35.0):
        assert mpc.step(nominal(speed=speed)).ok
    assert mpc._qp is qp
    for m, (indices, indptr) in zip((qp.P_pattern, qp.A_pattern), patterns, strict=True):
        np.testing.assert_array_equal(m.indices, indices)
        np.testing.assert_array_equal(m.indptr, indptr)


def test_on_reference_means_no_steering() -> None:
    cmd = LateralMpc(VEH, PARAMS, DT).step(
        nominal(vy=0.0, yaw_rate=0.0, heading=0.0, lateral=0.0, steer=0.0)
    )
    assert cmd.ok
    assert abs(cmd.steer) < 1e-7


def test_mirror_symmetry() -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    y_ref = np.linspace(0.0, 1.5, PARAMS.horizon)
    a = mpc.step(nominal(y_ref=y_ref, psi_ref=np.full(PARAMS.horizon, 0.05)))
    b = mpc.step(
        nominal(
            vy=-0.1,
            yaw_rate=-0.02,
            heading=-0.01,
            lateral=-0.3,
            steer=-0.04,
            y_ref=-y_ref,
            psi_ref=np.full(PARAMS.horizon, -0.05),
        )
    )
    assert a.steer == pytest.approx(-b.steer, abs=1e-6)


def test_rejects_bad_construction() -> None:
    with pytest.raises(ValueError):
        LateralMpc(VEH, PARAMS, 0.0)
    with pytest.raises(ValueError):
        LateralMpc(VEH, dataclasses.replace(PARAMS, control_horizon=PARAMS.horizon + 1), DT)


def test_a_failed_fast_solve_is_solved_again_with_the_defaults(monkeypatch) -> None:
    """The fast settings can run out of iterations on an extreme problem; that tick is
    re-solved by a default-settings solver built from its own data, not a fallback."""
    problem = nominal(y_ref=np.linspace(0.0, 1.5, PARAMS.horizon))
    expected = LateralMpc(VEH, PARAMS, DT).step(problem)
    mpc = LateralMpc(VEH, PARAMS, DT)
    monkeypatch.setattr(
        mpc._qp,
        "solve_dense",
        lambda *a, **k: QpResult(np.full(mpc._qp.n, np.nan), "MaxIterations", 0.0, 100),
    )
    cmd = mpc.step(problem)
    assert cmd.ok and mpc.failures == 0
    assert cmd.status == "Solved" and cmd.iterations > 100  # both solves counted
    assert cmd.steer == pytest.approx(expected.steer, abs=1e-6)


# ---------------------------------------------------------------- the tick's steering bound


def test_the_ticks_steer_limit_bounds_every_command() -> None:
    """A reference 10 m away at 30 m/s under a 0.05 rad bound (the friction limit there):
    the command climbs at the rate limit to the bound and stays on it."""
    mpc = LateralMpc(VEH, PARAMS, DT)
    n, prev, cmds = PARAMS.horizon, 0.0, []
    for _ in range(20):
        cmd = mpc.step(LateralProblem(30.0, 0, 0, 0, 0, prev, np.full(n, 10.0), np.zeros(n), 0.05))
        assert cmd.ok
        cmds.append(prev := cmd.steer)
    assert np.all(np.abs(cmds) <= 0.05 + TOL)
    assert cmds[-1] == pytest.approx(0.05, abs=1e-6)
    assert_within_limits(np.array(cmds))


def test_a_previous_command_beyond_the_limit_comes_in_at_the_rate() -> None:
    """The bound fell below u_{-1} (the speed rose): the QP stays feasible and the
    command moves toward the bound at the rate limit, however hard the reference pulls."""
    mpc = LateralMpc(VEH, PARAMS, DT)
    n = PARAMS.horizon
    cmd = mpc.step(LateralProblem(30.0, 0, 0, 0, 0, 0.3, np.full(n, 10.0), np.zeros(n), 0.05))
    assert cmd.ok
    assert cmd.steer == pytest.approx(0.3 - RATE, abs=1e-9)


def test_a_nan_steer_limit_falls_back() -> None:
    mpc = LateralMpc(VEH, PARAMS, DT)
    cmd = mpc.step(nominal(steer_limit=math.nan))
    assert not cmd.ok and cmd.status == "NonFinite" and mpc.failures == 1
    assert cmd.steer == nominal().steer
