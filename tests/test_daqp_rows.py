"""DAQP's compact rows (``sumo_apf/daqp_rows.py``): the same feasible set in fewer
constraints, so the same minimiser, and the active set mapped both ways."""

from __future__ import annotations

import daqp
import numpy as np

from sumo_apf.daqp_rows import DAQP_INF, CompactRows


def test_equal_opposite_and_single_entry_rows_are_grouped():
    A = np.array([
        [1.0, 2.0],  # u0 + 2 u1 <= 4
        [-2.0, -4.0],  # u0 + 2 u1 >= -1
        [3.0, 6.0],  # u0 + 2 u1 <= 3: tighter than the first
        [2.0, 0.0],  # u0 <= 1
        [-1.0, 0.0],  # u0 >= -5
        [0.0, 1.0],  # u1 <= 7
    ])  # fmt: skip
    b = np.array([4.0, 2.0, 9.0, 2.0, 5.0, 7.0])
    rows = CompactRows(A)
    assert rows.size == 3 and rows.A.shape == (1, 2)  # two bounds + one general row
    np.testing.assert_allclose(rows.A[0], [0.5, 1.0])
    upper, lower = rows.sides(b)
    np.testing.assert_allclose(upper, [1.0, 7.0, 1.5])
    np.testing.assert_allclose(lower, [-5.0, -DAQP_INF, -0.5])


def _random_problem(rng: np.random.Generator, n: int = 6):
    """H positive definite; rows with repeats: scaled copies, opposite ones, unit rows."""
    G = rng.normal(size=(n, n))
    H = G @ G.T + 0.5 * np.eye(n)
    base = rng.normal(size=(5, n))
    units = np.eye(n)[rng.choice(n, 3, replace=False)]
    pieces = [base, 2.0 * base[:3], -base[1:4] * 0.5, units, -3.0 * units[:2], units]
    A = np.vstack(pieces)
    b = rng.uniform(-0.2, 2.0, A.shape[0]) * np.abs(A).max(axis=1)
    return H, rng.normal(size=n) * 3.0, A, b


def test_the_compact_problem_has_the_original_minimiser_and_verdict():
    rng = np.random.default_rng(7)
    solved = refused = 0
    for _ in range(200):
        H, f, A, b = _random_problem(rng)
        m = A.shape[0]
        x0, _, flag0, info0 = daqp.solve(H, f, A, b, np.full(m, -DAQP_INF), np.zeros(m, np.int32))
        rows = CompactRows(A)
        upper, lower = rows.sides(b)
        assert rows.size < m
        if np.any(lower > upper):
            assert flag0 < 0  # sides that cross: infeasible as the rows are
            refused += 1
            continue
        x1, _, flag1, info1 = daqp.solve(H, f, rows.A, upper, lower,
                                         np.zeros(rows.size, np.int32))  # fmt: skip
        assert (flag0 > 0) == (flag1 > 0)
        if flag0 > 0:
            solved += 1
            np.testing.assert_allclose(x1, x0, rtol=1e-9, atol=1e-9)
            # the binding rows found from the compact multipliers hold with equality
            act = rows.active_rows(np.asarray(info1["lam"]), b, upper, lower)
            assert act.any() == np.any(info1["lam"] != 0.0)
            np.testing.assert_allclose((A @ x1)[act], b[act], atol=1e-8)
            assert np.all(A @ x1 <= b + 1e-8)
        else:
            refused += 1
    assert solved > 50 and refused > 10, (solved, refused)  # both kinds were met


def test_the_active_rows_as_a_warm_start_leave_no_iteration():
    """The binding rows found from a compact solve, handed back as DAQP's sense, are its
    whole working set: the same answer with at most one iteration."""
    rng = np.random.default_rng(11)
    checked = 0
    for _ in range(100):
        H, f, A, b = _random_problem(rng)
        rows = CompactRows(A)
        upper, lower = rows.sides(b)
        if np.any(lower > upper):
            continue
        x, _, flag, info = daqp.solve(H, f, rows.A, upper, lower, np.zeros(rows.size, np.int32))
        if flag <= 0 or info["iterations"] < 2:
            continue
        act = rows.active_rows(np.asarray(info["lam"]), b, upper, lower)
        again = daqp.solve(H, f, rows.A, upper, lower, rows.sense(act))
        assert again[2] > 0 and again[3]["iterations"] <= 1
        np.testing.assert_allclose(again[0], x, rtol=1e-9, atol=1e-9)
        checked += 1
    assert checked > 10
