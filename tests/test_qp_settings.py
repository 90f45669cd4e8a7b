"""Each QP's tuned clarabel settings reproduce the default settings' optimum, and DAQP
(``qp.DaqpQp``, the equalities eliminated) reproduces clarabel's.

``tests/data/qps_<owner>.npz`` hold QPs recorded along the paper scenarios S1 and S3
(and S5-2 with the standard method, for eq 34) by ``tools/record_qps.py`` (evenly spaced
over the run; one sparsity pattern per file). Each is solved by a fresh solver with
``qp.default_settings`` and by one persistent solver with the owner's tuned settings,
built from the data the run's solver was built with (clarabel equilibrates once, then
keeps that scaling) and updated in place as in the run: the same status,
the same optimal objective (relative 1e-6) and, for the lateral MPC, the same
minimiser (1e-6). The speed QPs' end-of-horizon states are ill-conditioned in the
solver's sense: clarabel's own defaults, updated in place, differ from a fresh solve
by up to 1.8e-3 m there and 5e-4 m/s in the planned speeds. For them the planned
speeds (the odd entries of the state block) are held to 1e-3 m/s.

DAQP solves the same sets in one persistent solver (warm-started, as in a run): the same
optimal objective (relative 1e-6), the same minimiser for the MPC, the same planned
speeds for the speed QPs, the same status where clarabel reports infeasibility; and
when DAQP fails (an iteration limit of 1) clarabel answers and the result says so.
"""

import dataclasses
from pathlib import Path

import clarabel
import numpy as np
import pytest
import scipy.sparse as sp

from sumo_apf.config import SpeedPlanParams, default_config, with_overrides
from sumo_apf.control import mpc
from sumo_apf.control.mpc import LateralProblem
from sumo_apf.errors import ConfigError
from sumo_apf.planning import speed_qp
from sumo_apf.planning.car_following import CarFollowingMpc
from sumo_apf.planning.speed_qp import SpeedPlanEgo
from sumo_apf.qp import DaqpQp, PersistentQp, RowBlocks, default_settings, make_qp

DATA = Path(__file__).parent / "data"
TUNED = {
    "LateralMpc": mpc.solver_settings,
    "CarFollowingMpc": speed_qp.solver_settings,
    "LaneChangeSpeedPlanner": speed_qp.solver_settings,
    "OptimalVelocityPlanner": speed_qp.solver_settings,  # the standard method's eq 34
}
TOLERANCE = 1e-6  # [-] on the relative objective and the MPC's minimiser
SPEED_TOLERANCE = 1e-3  # [m/s] on the speed QPs' planned speeds
# [m/s] DAQP against clarabel's defaults on the speed QPs: clarabel's side of the gap
# (DAQP's objective is the lower one) reaches 1.2e-3 m/s on the lane-change set
DAQP_SPEED_TOLERANCE = 2e-3
STATES = 2 * SpeedPlanParams().horizon  # [-] speed QPs: [s_k or Dds_k, v_k or Dv_k] first


def _load(owner: str):
    """The recorded QPs, with P and A holding the data the run's solver was built with:
    clarabel equilibrates once, from those, and keeps that scaling through updates."""
    z = np.load(DATA / f"qps_{owner}.npz")
    P = sp.csc_matrix((z["P_built"], z["P_indices"], z["P_indptr"]), shape=tuple(z["shape_P"]))
    A = sp.csc_matrix((z["A_built"], z["A_indices"], z["A_indptr"]), shape=tuple(z["shape_A"]))
    return P, A, int(z["n_eq"]), z["P_data"], z["A_data"], z["q"], z["b"]


def _cones(n_eq: int, m: int) -> list:
    return [clarabel.ZeroConeT(n_eq)] * bool(n_eq) + [clarabel.NonnegativeConeT(m - n_eq)]


def _objective(P: sp.csc_matrix, q: np.ndarray, x: np.ndarray) -> float:
    full = P + sp.triu(P, k=1).T  # P holds the upper triangle only
    return 0.5 * x @ (full @ x) + q @ x


def test_every_owner_has_a_recorded_set():
    assert set(TUNED) <= {p.name[4:-4] for p in DATA.glob("qps_*.npz")}


@pytest.mark.parametrize("owner", sorted(TUNED))
def test_tuned_settings_reproduce_the_default_optimum(owner):
    P, A, n_eq, P_data, A_data, q, b = _load(owner)
    tuned = PersistentQp(P, A, n_eq=n_eq, settings=TUNED[owner]())
    solved = 0
    for k in range(len(q)):
        P.data, A.data = P_data[k].copy(), A_data[k].copy()
        ref = clarabel.DefaultSolver(P, q[k], A, b[k], _cones(n_eq, A.shape[0]), default_settings())
        sol = ref.solve()
        res = tuned.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k])
        assert res.status == str(sol.status), (owner, k)
        if res.status != "Solved":
            continue
        solved += 1
        x_ref = np.array(sol.x)
        obj = _objective(P, q[k], res.x)
        assert abs(obj - sol.obj_val) <= TOLERANCE * max(1.0, abs(sol.obj_val)), (owner, k)
        if owner == "LateralMpc":
            assert np.max(np.abs(res.x - x_ref)) <= TOLERANCE, (owner, k)
        else:
            speeds = slice(1, STATES, 2)
            assert np.max(np.abs(res.x[speeds] - x_ref[speeds])) <= SPEED_TOLERANCE, (owner, k)
    assert solved >= len(q) // 2


def _fresh_default(P, A, n_eq, P_data, A_data, q, b):
    P, A = P.copy(), A.copy()
    P.data, A.data = P_data.copy(), A_data.copy()
    cones = _cones(n_eq, A.shape[0])
    return P, clarabel.DefaultSolver(P, q, A, b, cones, default_settings()).solve()


@pytest.mark.parametrize("owner", sorted(TUNED))
def test_daqp_reproduces_clarabels_optimum(owner):
    P, A, n_eq, P_data, A_data, q, b = _load(owner)
    daqp_qp = DaqpQp(P, A, n_eq, fallback=False)
    solved = infeasible = 0
    for k in range(len(q)):
        res = daqp_qp.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k])
        P_k, sol = _fresh_default(P, A, n_eq, P_data[k], A_data[k], q[k], b[k])
        ref = str(sol.status)
        if ref == "PrimalInfeasible":
            assert res.status == ref, (owner, k)
            infeasible += 1
            continue
        assert ref == "Solved" and res.status == "Solved" and res.solver == "daqp", (owner, k)
        solved += 1
        obj = _objective(P_k, q[k], res.x)
        assert abs(obj - sol.obj_val) <= TOLERANCE * max(1.0, abs(sol.obj_val)), (owner, k)
        # an active-set solution is exact for its active set: never worse than clarabel's
        assert obj <= sol.obj_val + 1e-9 * max(1.0, abs(sol.obj_val)), (owner, k)
        x_ref = np.array(sol.x)
        if owner == "LateralMpc":
            assert np.max(np.abs(res.x - x_ref)) <= TOLERANCE, (owner, k)
        else:  # the gap is clarabel's: its 1e-8 relative gap on objectives of ~1e4
            speeds = slice(1, STATES, 2)
            gap = np.max(np.abs(res.x[speeds] - x_ref[speeds]))
            assert gap <= DAQP_SPEED_TOLERANCE, (owner, k)
    assert solved >= len(q) // 2
    if owner == "LaneChangeSpeedPlanner":
        assert infeasible > 0  # the set holds refused lane changes: the status is checked


@pytest.mark.parametrize("owner", sorted(TUNED))
def test_a_failed_daqp_solve_falls_back_to_clarabel(owner):
    P, A, n_eq, P_data, A_data, q, b = _load(owner)
    fast = DaqpQp(P, A, n_eq, settings=default_settings(), iter_limit=1)
    fell_back = 0
    for k in range(len(q)):
        res = fast.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k])
        P_k, sol = _fresh_default(P, A, n_eq, P_data[k], A_data[k], q[k], b[k])
        if res.fallback:
            fell_back += 1
            assert res.solver == "clarabel" and res.active is None
        assert res.status == str(sol.status), (owner, k)
        if res.ok:
            obj = _objective(P_k, q[k], res.x)
            assert abs(obj - sol.obj_val) <= TOLERANCE * max(1.0, abs(sol.obj_val)), (owner, k)
    # the recorded lateral MPC problems are all unconstrained at the optimum: DAQP
    # needs no iteration beyond the first, so a limit cannot fail them (see below)
    assert fell_back > 0 or owner == "LateralMpc"


def test_a_trusted_infeasibility_certificate_skips_clarabel_but_failures_do_not():
    """The lane-change QP's refusals: with ``trust_infeasible`` DAQP's own verdict stands
    (the same status as clarabel's, no fallback); a solve DAQP fails otherwise (here its
    iteration limit) still goes to clarabel."""
    P, A, n_eq, P_data, A_data, q, b = _load("LaneChangeSpeedPlanner")
    trusting = DaqpQp(P, A, n_eq, settings=default_settings(), trust_infeasible=True)
    limited = DaqpQp(P, A, n_eq, settings=default_settings(), trust_infeasible=True,
                     iter_limit=1)  # fmt: skip
    refused = limited_fell_back = 0
    for k in range(len(q)):
        res = trusting.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k])
        _, sol = _fresh_default(P, A, n_eq, P_data[k], A_data[k], q[k], b[k])
        assert res.status == str(sol.status) and not res.fallback, k
        refused += res.status == "PrimalInfeasible"
        limited_fell_back += (
            limited.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k]).solver == "clarabel"
        )
    assert refused > 0 and limited_fell_back > 0


def test_a_failed_daqp_tick_of_the_mpc_is_solved_by_clarabel(monkeypatch):
    from sumo_apf import qp

    cfg = default_config()
    problem = LateralProblem(
        15.0, 0.1, 0.02, 0.01, 0.3, 0.01, np.linspace(0.0, 1.5, cfg.mpc.horizon),
        np.zeros(cfg.mpc.horizon),
    )  # fmt: skip
    expected = mpc.LateralMpc(cfg.vehicle, cfg.mpc, 0.02).step(problem)
    assert expected.solver == "daqp" and not expected.qp_fallback
    failing = mpc.LateralMpc(cfg.vehicle, cfg.mpc, 0.02)
    n = failing.n_ctrl + 1
    monkeypatch.setattr(
        qp.daqp, "solve", lambda *a, **k: (np.zeros(n), 0.0, -4, {"iterations": 1, "lam": 0})
    )
    cmd = failing.step(problem)
    assert cmd.ok and cmd.qp_fallback and cmd.solver == "clarabel"
    assert failing.qp_fallbacks == 1 and failing.failures == 0
    assert cmd.steer == pytest.approx(expected.steer, abs=1e-6)


def test_a_non_convex_problem_goes_to_clarabel_and_is_reported():
    P = sp.csc_matrix(-np.eye(2))  # DAQP refuses a negative definite H
    A = sp.csc_matrix(np.vstack([np.eye(2), -np.eye(2)]))
    res = DaqpQp(P, A).solve(np.zeros(2), np.ones(4))
    assert res.fallback and res.solver == "clarabel"


def test_warm_start_keeps_the_active_set():
    P = sp.csc_matrix(np.eye(2))
    A = sp.csc_matrix(np.array([[1.0, 0.0], [0.0, 1.0]]))
    qp = DaqpQp(P, A)
    first = qp.solve(np.array([-2.0, 0.5]), np.array([1.0, 1.0]))
    assert first.ok and first.active.tolist() == [True, False]
    np.testing.assert_allclose(first.x, [1.0, -0.5], atol=1e-12)
    again = qp.solve(np.array([-3.0, 0.5]), np.array([1.0, 1.0]))
    assert again.ok and again.active.tolist() == [True, False]


def test_the_workspace_warm_starts_and_restarts_cold_after_a_refusal():
    """The sparse route keeps one DAQP workspace: a re-solve starts from the last working
    set (one iteration), and after an infeasible problem the next one is solved from
    scratch, right (the same answer as a fresh solver's)."""
    rng = np.random.default_rng(5)
    G = rng.normal(size=(8, 8))
    P = sp.csc_matrix(G @ G.T + np.eye(8))
    A = sp.csc_matrix(np.vstack([rng.normal(size=(12, 8)), np.eye(8), -np.eye(8)]))
    q, b = rng.normal(size=8) * 5.0, np.r_[rng.uniform(0.0, 1.0, 12), np.full(16, 0.5)]
    qp = DaqpQp(P, A)
    first = qp.solve(q, b)
    again = qp.solve(q * 1.001, b)
    assert first.ok and first.iterations > 1 and again.ok and again.iterations <= 1
    refused = qp.solve(q, np.r_[b[:20], np.full(8, -1.0)])  # x <= 0.5 and x >= 1
    assert refused.infeasible
    after = qp.solve(q * 1.001, b)
    fresh = DaqpQp(P, A).solve(q * 1.001, b)
    assert after.ok and after.iterations == fresh.iterations
    np.testing.assert_allclose(after.x, fresh.x, rtol=1e-12, atol=1e-12)


def test_condensed_equalities_give_the_sparse_answer():
    """min x0^2 + x1^2 + u^2 with x0 = 1 + u, x1 = x0 + u and x1 <= 0.5."""
    P = sp.csc_matrix(2.0 * np.eye(3))
    rows = RowBlocks(3)
    dyn = rows.equal("dynamics", np.array([[1.0, 0.0, -1.0], [-1.0, 1.0, -1.0]]))
    cap = rows.below("cap", np.array([[0.0, 1.0, 0.0]]))
    assert (dyn, cap) == (slice(0, 2), slice(2, 3)) and rows["cap"] == cap
    b = np.zeros(rows.m)
    b[dyn], b[cap] = [1.0, 0.0], 0.5
    q = np.zeros(3)
    a = make_qp("daqp", P, rows.matrix(), rows.n_eq).solve(q, b)
    c = make_qp("clarabel", P, rows.matrix(), rows.n_eq, default_settings()).solve(q, b)
    assert a.ok and c.ok and a.solver == "daqp" and not a.fallback
    np.testing.assert_allclose(a.x, c.x, atol=1e-7)


def test_a_persistent_daqp_solver_follows_every_kind_of_data_change():
    """One DaqpQp solved again and again while P, the inequality rows, the equality rows
    or nothing change between solves (its condensed H, T'P and rows are rebuilt only for
    what changed): every answer is a fresh clarabel solve's."""
    rng = np.random.default_rng(7)
    n, n_eq, m_in = 6, 2, 5
    P = sp.csc_matrix(np.diag(rng.uniform(1.0, 3.0, n)) + 0.1 * np.ones((n, n)))
    E = np.hstack([np.eye(n_eq) + 0.2 * rng.normal(size=(n_eq, n_eq)),
                   rng.normal(size=(n_eq, n - n_eq))])  # fmt: skip
    A = sp.csc_matrix(np.vstack([E, rng.normal(size=(m_in, n))]))
    daqp_qp = DaqpQp(P, A, n_eq)
    P_data, A_data = daqp_qp.P_pattern.data.copy(), daqp_qp.A_pattern.data.copy()
    rows_of = daqp_qp.A_pattern.indices
    for k in range(40):
        change = k % 4  # 0: nothing, 1: P, 2: inequality rows, 3: equality rows
        if change == 1:
            P_data = P_data * rng.uniform(0.8, 1.25, P_data.size)
        elif change:
            part = rows_of >= n_eq if change == 2 else rows_of < n_eq
            A_data = A_data.copy()
            A_data[part] *= rng.uniform(0.9, 1.1, int(part.sum()))
        q, b = rng.normal(size=n), np.r_[rng.normal(size=n_eq), rng.uniform(0.1, 1.0, m_in)]
        got = daqp_qp.solve(q, b, P_data=P_data, A_data=A_data)
        P_now, A_now = daqp_qp.P_pattern.copy(), daqp_qp.A_pattern.copy()
        P_now.data, A_now.data = P_data, A_data
        want = make_qp("clarabel", P_now, A_now, n_eq, default_settings()).solve(q, b)
        assert got.ok and want.ok and not got.fallback, k
        np.testing.assert_allclose(got.x, want.x, atol=1e-6, err_msg=f"solve {k}")


def test_row_blocks_refuse_an_equality_after_an_inequality():
    rows = RowBlocks(2)
    rows.below("box", np.eye(2))
    with pytest.raises(ValueError):
        rows.equal("late", np.eye(2))
    with pytest.raises(ValueError):
        rows.below("box", np.eye(2))


def test_qp_solver_is_validated():
    cfg = default_config()
    assert cfg.qp.solver == "daqp"
    assert with_overrides(cfg, {"qp.solver": "clarabel"}).qp.solver == "clarabel"
    with pytest.raises(ConfigError):
        with_overrides(cfg, {"qp.solver": "osqp"})
    with pytest.raises(ValueError):
        make_qp("osqp", sp.eye(1), sp.eye(1))


@pytest.mark.parametrize("gap", [None, 40.0, 8.0])
def test_speed_planners_agree_on_both_solvers(gap):
    cfg = default_config()
    plans = [
        CarFollowingMpc(cfg.speed, dataclasses.replace(SpeedPlanEgo.of(cfg), solver=s)).plan(
            20.0, 0.0, gap, v_lead=15.0, v_desired=25.0
        )
        for s in ("daqp", "clarabel")
    ]
    assert all(p.ok for p in plans)
    np.testing.assert_allclose(plans[0].v, plans[1].v, atol=SPEED_TOLERANCE)


def _dense(pattern: sp.csc_matrix, data: np.ndarray) -> np.ndarray:
    M = pattern.copy()
    M.data = data.copy()
    return M.toarray()


def test_daqp_dense_route_is_the_sparse_route():
    """The lateral MPC hands DAQP its dense H and A (``solve_dense``, every row as
    given): the same answers as the sparse route (its rows in compact form, a set-up
    workspace), warm starts and the clarabel fallback included; and clarabel behind the
    same call solves the same problem."""
    P, A, n_eq, P_data, A_data, q, b = _load("LateralMpc")
    assert n_eq == 0
    sparse = DaqpQp(P, A, settings=TUNED["LateralMpc"]())
    dense = DaqpQp(P, A, settings=TUNED["LateralMpc"]())
    upper = sp.triu(P, format="csc")
    upper.sort_indices()
    for k in range(len(q)):
        H_upper = _dense(upper, P_data[k])
        H = H_upper + np.triu(H_upper, 1).T  # symmetric, as the MPC's G'G
        A_k = _dense(dense.A_pattern, A_data[k])
        a = sparse.solve(q[k], b[k], P_data=P_data[k], A_data=A_data[k])
        d = dense.solve_dense(H, q[k], A_k, b[k])
        assert (a.status, a.solver, a.fallback) == (d.status, d.solver, d.fallback), k
        np.testing.assert_allclose(a.x, d.x, rtol=1e-9, atol=1e-10)
    c = PersistentQp(P, A, settings=default_settings()).solve_dense(H, q[-1], A_k, b[-1])
    np.testing.assert_allclose(c.x, a.x, rtol=1e-6, atol=1e-7)
    # every bound -1 (the steering boxes then contradict each other): DAQP fails, and
    # both routes hand the same problem to clarabel
    b_bad = -np.ones_like(b[-1])
    a = sparse.solve(q[-1], b_bad, P_data=P_data[-1], A_data=A_data[-1])
    d = dense.solve_dense(H, q[-1], A_k, b_bad)
    assert a.fallback and d.fallback and a.solver == d.solver == "clarabel"
    assert a.status == d.status == "PrimalInfeasible"
    np.testing.assert_array_equal(a.x, d.x)
    # after a fallback the sparse route of the same solver starts from fresh numbers
    again = dense.solve(q[0], b[0], P_data=P_data[0], A_data=A_data[0])
    first = DaqpQp(P, A, settings=TUNED["LateralMpc"]()).solve(
        q[0], b[0], P_data=P_data[0], A_data=A_data[0]
    )
    np.testing.assert_allclose(again.x, first.x, rtol=0, atol=1e-12)
