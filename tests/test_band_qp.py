"""The banded dual active set (``band_qp``): the optimum of the QP, as clarabel finds it.

Problems of the path smoothing's form (a diagonal plus a third-difference penalty, with
bounds that bind over stretches and held ends) and random banded ones: the same optimal
objective as clarabel (relative 1e-7), the KKT conditions at the answer, the statuses
of infeasible and broken data, and the standard method's smoother falling back to
clarabel when the banded solver fails.
"""

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.band_qp import active_sides, solve_banded_qp
from sumo_apf.planning import baseline
from sumo_apf.planning.gdm import difference, smoothing_settings
from sumo_apf.qp import ClarabelQp


def _dense(bands: np.ndarray) -> np.ndarray:
    w = bands.shape[0] - 1
    H = np.diag(bands[w])
    for k in range(1, w + 1):
        H += np.diag(bands[w - k, k:], k) + np.diag(bands[w - k, k:], -k)
    return H


def _smoothing_bands(n: int, ell: float, h: float = 1.0) -> np.ndarray:
    jerk = (difference(n, 3, h).T @ difference(n, 3, h)).toarray()
    bands = np.zeros((4, n))
    for k in range(4):
        bands[3 - k, k:] = 2.0 * h * ell**3 * np.diag(jerk, k)
    bands[3] += 2.0 * h / ell**3
    return bands


def _clarabel(bands, g, lo, hi, held, values):
    """The same QP through clarabel: the held entries as equality rows, bounds as rows."""
    n = g.size
    rows = np.flatnonzero(held)
    E = sp.csc_matrix((np.ones(rows.size), (np.arange(rows.size), rows)), shape=(rows.size, n))
    A = sp.vstack([E, sp.eye(n), -sp.eye(n)], format="csc")
    P = sp.csc_matrix(np.triu(_dense(bands)))
    qp = ClarabelQp(P, A, n_eq=rows.size, settings=smoothing_settings())
    return qp.solve(g, np.concatenate([values, hi, -lo]))


def _objective(bands, g, x):
    return 0.5 * x @ _dense(bands) @ x + g @ x


def _kkt_holds(bands, g, lo, hi, held, x, tol=1e-9):
    r = _dense(bands) @ x + g  # dP/dx: 0 where free, >= 0 at lo, <= 0 at hi
    scale = np.abs(bands).max() * max(1.0, np.abs(x).max())
    free = ~held & (x > lo + 1e-9) & (x < hi - 1e-9)
    at_lo, at_hi = ~held & (x <= lo + 1e-9), ~held & (x >= hi - 1e-9)
    return (
        np.all(x >= lo - tol)
        and np.all(x <= hi + tol)
        and np.all(np.abs(r[free]) <= 1e-7 * scale)
        and np.all(r[at_lo & ~at_hi] >= -1e-7 * scale)
        and np.all(r[at_hi & ~at_lo] <= 1e-7 * scale)
    )


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(5, 60), w=st.integers(1, 3),
       noise=st.floats(0.0, 0.3))  # fmt: skip
def test_a_guessed_active_set_gives_the_same_optimum(seed, n, w, noise):
    """Started from a guessed set of active bounds (the optimum's, with a share ``noise``
    of the bounds flipped in or out, either side), the method reaches the optimum it
    reaches from none: the KKT conditions hold, the same objective; and one solve when
    the guess is the optimum's own set."""
    problem = _random_problem(seed, n, w)
    bands, g, lo, hi, held, values = problem
    rng = np.random.default_rng(seed + 1)
    cold = solve_banded_qp(*problem)
    at_lo, at_hi = active_sides(cold, lo, hi)
    own = solve_banded_qp(bands, g, lo, hi, held, values, guess=(at_lo, at_hi))
    assert own.ok and own.iterations == 1
    np.testing.assert_allclose(own.x, cold.x, rtol=1e-9, atol=1e-9)
    flip_lo, flip_hi = rng.random(n) < noise, rng.random(n) < noise
    guess = (at_lo ^ flip_lo, at_hi ^ flip_hi)
    warm = solve_banded_qp(bands, g, lo, hi, held, values, guess=guess)
    assert warm.ok and _kkt_holds(bands, g, lo, hi, held, warm.x)
    f_warm, f_cold = _objective(bands, g, warm.x), _objective(bands, g, cold.x)
    assert f_warm == pytest.approx(f_cold, rel=1e-9, abs=1e-12)


def _random_problem(seed: int, n: int, w: int):
    """(bands, g, lo, hi, held, values): a random positive definite band-w QP whose
    bounds bind in places, a tenth of its variables held."""
    rng = np.random.default_rng(seed)
    L = np.tril(np.triu(rng.normal(size=(n, n)), -w))  # banded factor: H = L L' + I
    H = L @ L.T + np.eye(n)
    H = np.triu(np.tril(H, w), -w)  # (L L' of a band-w L has band 2w: cut, then fix PD)
    H += np.eye(n) * max(0.0, 1.0 - np.linalg.eigvalsh(H).min())
    bands = np.zeros((w + 1, n))
    for k in range(w + 1):
        bands[w - k, k:] = np.diag(H, k)
    g = 3.0 * rng.normal(size=n)
    lo, hi = -rng.uniform(0.0, 1.0, n), rng.uniform(0.0, 1.0, n)
    held = rng.random(n) < 0.1
    return bands, g, lo, hi, held, rng.uniform(lo[held], hi[held])


def test_a_diagonal_hessian_is_the_clipped_minimiser():
    rng = np.random.default_rng(1)
    n = 50
    bands = np.zeros((4, n))
    bands[3] = rng.uniform(0.5, 3.0, n)
    g = rng.normal(size=n)
    lo, hi = np.full(n, -0.3), np.full(n, 0.4)
    held = np.zeros(n, bool)
    res = solve_banded_qp(bands, g, lo, hi, held, np.zeros(0))
    assert res.ok and res.solver == "band"
    np.testing.assert_allclose(res.x, np.clip(-g / bands[3], lo, hi), rtol=1e-12, atol=1e-14)


@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(20, 140),
    ell=st.floats(10.0, 24.0),
    change=st.floats(-3.6, 3.6),
    start=st.floats(0.0, 60.0),
    slope=st.floats(-0.1, 0.1),
    band=st.floats(0.0, 0.5),
)
def test_path_smoothing_problems_reach_clarabels_optimum(n, ell, change, start, slope, band):
    """A raw lane change (a step of ``change`` at ``start``) within its own range plus
    ``band``: the spline overshoots and the bounds hold over stretches at both ends."""
    s = np.arange(n, dtype=float)
    y = np.where(s < start, 0.0, change)
    bands = _smoothing_bands(n, ell)
    g = -2.0 * y / ell**3
    lo = np.full(n, min(0.0, change) - band)
    hi = np.full(n, max(0.0, change) + band)
    lo[: int(0.2 * n)] = min(lo[0], slope)  # the heading's widening near the ego
    hi[: int(0.2 * n)] = max(hi[0], slope)
    held = np.zeros(n, bool)
    held[[0, 1, n - 3, n - 2, n - 1]] = True
    values = np.array([0.0, slope, y[-1], y[-1], y[-1]])
    res = solve_banded_qp(bands, g, lo, hi, held, values)
    assert res.ok
    assert np.array_equal(res.x[held], values)
    assert _kkt_holds(bands, g, lo, hi, held, res.x)  # optimal: the KKT conditions hold
    ref = _clarabel(bands, g, lo, hi, held, values)
    if ref.ok:  # (clarabel stops short on some of these ill-conditioned ones)
        f_band, f_ref = _objective(bands, g, res.x), _objective(bands, g, ref.x)
        assert f_band <= f_ref + 1e-7 * max(1.0, abs(f_ref))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(5, 60), w=st.integers(1, 3))
def test_random_banded_problems_reach_clarabels_optimum(seed, n, w):
    bands, g, lo, hi, held, values = _random_problem(seed, n, w)
    res = solve_banded_qp(bands, g, lo, hi, held, values)
    ref = _clarabel(bands, g, lo, hi, held, values)
    assert res.ok and ref.ok
    assert _kkt_holds(bands, g, lo, hi, held, res.x)
    f_band, f_ref = _objective(bands, g, res.x), _objective(bands, g, ref.x)
    assert f_band == pytest.approx(f_ref, rel=1e-7, abs=1e-9)


def test_statuses_of_infeasible_and_broken_data():
    n = 12
    bands = _smoothing_bands(n, 10.0)
    g, lo, hi = np.zeros(n), np.full(n, -1.0), np.full(n, 1.0)
    held = np.zeros(n, bool)
    held[0] = True
    outside = solve_banded_qp(bands, g, lo, hi, held, np.array([1.5]))
    assert outside.infeasible and not outside.ok
    assert _clarabel(bands, g, lo, hi, held, np.array([1.5])).infeasible  # clarabel agrees
    crossed = hi.copy()
    crossed[5] = -2.0
    assert solve_banded_qp(bands, g, lo, crossed, held, np.array([0.0])).infeasible
    nan = g.copy()
    nan[3] = np.nan
    assert solve_banded_qp(bands, nan, lo, hi, held, np.array([0.0])).status == "NonFinite"
    indefinite = bands.copy()
    indefinite[-1, 4] = -1.0
    broken = solve_banded_qp(indefinite, g, lo, hi, held, np.array([0.0]))
    assert broken.status == "NumericalError" and not broken.ok
    pull = np.full(n, -50.0)  # every bound binds: one solve is not enough
    capped = solve_banded_qp(bands, pull, lo, hi, held, np.array([0.0]), max_iter=1)
    assert capped.status == "MaxIterations" and not capped.ok


def test_the_standard_methods_smoother_falls_back_to_clarabel(monkeypatch):
    """When the banded solver fails, clarabel answers the same QP: the same path. (A car
    40 m ahead in the ego's lane: the path changes lanes and its bounds bind.)"""
    from test_baseline import ego_at, planner, traffic  # noqa: PLC0415 (its fixtures)

    ego, cars = ego_at(100.0, 0.3, 0), traffic(("o", 140.0, 0.0, 0, 10.0))
    ref = planner().plan(ego, cars)
    calls = []

    def failing(*args, **kwargs):
        calls.append(1)
        return solve_banded_qp(*args, max_iter=0, **kwargs)  # MaxIterations: not ok

    monkeypatch.setattr(baseline, "solve_banded_qp", failing)
    p = planner()
    again = p.plan(ego, cars)
    assert calls and p.last.path.feasible
    np.testing.assert_array_equal(ref.s, again.s)
    np.testing.assert_allclose(ref.d, again.d, atol=1e-4)
