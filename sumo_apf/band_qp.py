"""Strictly convex QPs with a banded Hessian and simple bounds, by banded solves.

    minimise  1/2 x'Hx + g'x   subject to   lo <= x <= hi,   x_i = held_i (i in ``held``)

H symmetric positive definite with bandwidth w, given by its upper bands in LAPACK's
storage: ``bands[w - k, j] = H[j - k, j]``. The path smoothing QPs are of this form
(a diagonal plus the third-difference penalty, w = 3, ~130 variables, every variable
bounded): clarabel's interior point takes ~13 iterations of a 400-row KKT system; this
takes a few banded Cholesky solves (LAPACK's ``pbsv``), as many as bounds come active.
So is the road's box smoothing (``geometry.smoothing``: one axis of a route's 1 m points,
thousands of variables, the box holding at a few corners).

The method is the dual active set of Goldfarb and Idnani, on bounds only: from the
minimiser over the free variables (the held ones and those with lo = hi fixed), add the
most violated bound, moving the point from where it is to where that bound holds; where a
bound already in the set would turn its multiplier's sign on the way it is dropped
first, and the point re-solved without it. Every point is the minimiser with its set of
variables at their bounds, so the answer is that of the QP to the solves' rounding,
with each multiplier's sign checked: a bound at lo has dP/dx_i >= 0, at hi <= 0.

Statuses as ``qp.QpResult`` names them: "Solved"; "PrimalInfeasible" (lo > hi, or a held
value outside its bounds); "NonFinite"; "NumericalError" (a solve found H not positive
definite); "MaxIterations". Nothing raises; callers read ``ok`` and fall back.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.linalg.blas import dsbmv
from scipy.linalg.lapack import dpbsv

from sumo_apf.qp import QpResult

_FEASIBLE = 1e-9  # [units of x] a bound this little violated holds (the solves' rounding)
_SIGN = 1e-11  # [-] a multiplier below -_SIGN * |H| * max(1, |x|) has the wrong sign


def solve_banded_qp(
    bands: np.ndarray,
    g: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    held: np.ndarray,
    held_values: np.ndarray,
    max_iter: int | None = None,
    guess: tuple[np.ndarray, np.ndarray] | None = None,
) -> QpResult:
    """The QP of the module. ``held``: bool mask of the variables held at
    ``held_values`` (one value per True entry); ``max_iter``: banded solves at most
    (default 3 n); ``guess``: (at_lo, at_hi) masks of bounds expected active (a previous
    answer's, ``active_sides``): the method starts from them, those whose multiplier
    has the wrong sign dropped, instead of from none. One solve where they are the
    optimum's; the same answer either way."""
    t0 = time.perf_counter()
    n = g.size
    w = bands.shape[0] - 1
    max_iter = 3 * n if max_iter is None else int(max_iter)
    x = np.zeros(n)
    x[held] = held_values
    finite = all(np.isfinite(a).all() for a in (bands, g, held_values))
    if not finite or np.isnan(lo).any() or np.isnan(hi).any():  # (infinite bounds: none)
        return _result(np.full(n, np.nan), "NonFinite", t0, 0, None)
    tied = (lo == hi) & ~held
    x[tied] = lo[tied]
    fixed = held | tied
    outside = (x[held] < lo[held] - _FEASIBLE) | (x[held] > hi[held] + _FEASIBLE)
    if np.any(lo > hi) or outside.any():
        return _result(np.full(n, np.nan), "PrimalInfeasible", t0, 0, None)
    system = _Banded(bands, g, w)
    sign_tol = _SIGN * np.abs(bands).max()
    at_lo, at_hi = np.zeros(n, bool), np.zeros(n, bool)
    if guess is not None:
        at_lo = guess[0] & ~fixed & np.isfinite(lo)
        at_hi = guess[1] & ~fixed & ~at_lo & np.isfinite(hi)
        x = np.where(at_lo, lo, np.where(at_hi, hi, x))
    x, ok = system.minimise(x, ~(fixed | at_lo | at_hi))
    solves = 1
    while ok and (at_lo | at_hi).any() and solves < max_iter:
        # a guessed bound whose multiplier has the wrong sign leaves the set, the most
        # wrong first, until the point is one the dual active set may start from
        m = system.multipliers(x, at_lo, at_hi)
        j = int(np.argmin(m))
        if m[j] >= -sign_tol * max(1.0, float(np.abs(x).max())):
            break
        at_lo[j] = at_hi[j] = False
        x, ok = system.minimise(x, ~(fixed | at_lo | at_hi))
        solves += 1
    while ok and solves < max_iter:
        free = ~(fixed | at_lo | at_hi)
        below, above = np.where(free, lo - x, 0.0), np.where(free, x - hi, 0.0)
        i_lo, i_hi = int(np.argmax(below)), int(np.argmax(above))
        if max(below[i_lo], above[i_hi]) <= _FEASIBLE:
            x[~held] = np.minimum(np.maximum(x[~held], lo[~held]), hi[~held])
            return _result(x, "Solved", t0, solves, at_lo | at_hi)
        to_lo = below[i_lo] >= above[i_hi]
        i = i_lo if to_lo else i_hi
        bound = lo[i] if to_lo else hi[i]
        # move x_i to its bound; a bound in the set whose multiplier would change sign
        # on the way is dropped at the crossing, and the step tried again without it
        while ok and solves < max_iter:
            target = x.copy()
            target[i] = bound
            without_i = free.copy()
            without_i[i] = False
            moved, ok = system.minimise(target, without_i)
            solves += 1
            in_set = at_lo | at_hi
            if not ok or not in_set.any():
                x = moved
                break
            tol = sign_tol * max(1.0, float(np.abs(moved).max()))
            m_now = system.multipliers(x, at_lo, at_hi)
            m_moved = system.multipliers(moved, at_lo, at_hi)
            crossing = in_set & (m_moved < -tol)
            if not crossing.any():
                x = moved
                break
            with np.errstate(divide="ignore", invalid="ignore"):
                share = np.where(crossing, m_now / (m_now - m_moved), np.inf)
            j = int(np.argmin(share))
            at_lo[j] = at_hi[j] = False
            free[j] = True
            x, ok = system.minimise(x, free)
            solves += 1
        if ok:
            (at_lo if to_lo else at_hi)[i] = True
            x[i] = bound
    status = "NumericalError" if not ok else "MaxIterations"
    return _result(np.full(n, np.nan), status, t0, solves, None)


def upper_bands(M, w: int) -> np.ndarray:
    """The upper bands of symmetric M (sparse or dense, bandwidth w) in the storage above:
    ``bands[w - k, j] = M[j - k, j]``."""
    bands = np.zeros((w + 1, M.shape[0]))
    for k in range(w + 1):
        bands[w - k, k:] = M.diagonal(k)
    return bands


def active_sides(res: QpResult, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(at_lo, at_hi): the active bounds of an answer of ``solve_banded_qp``, by side."""
    active = res.active if res.active is not None else np.zeros(res.x.size, bool)
    at_lo = active & (np.abs(res.x - lo) <= np.abs(res.x - hi))
    return at_lo, active & ~at_lo


class _Banded:
    """H (upper bands) and g, for minimisers over subsets of the variables."""

    def __init__(self, bands: np.ndarray, g: np.ndarray, w: int) -> None:
        self.bands, self.g, self.w = bands, g, w

    def gradient(self, x: np.ndarray) -> np.ndarray:
        """H x + g (BLAS's banded product: a third of the bands' slices' time)."""
        return dsbmv(self.w, 1.0, self.bands, x, beta=1.0, y=self.g)

    def multipliers(self, x: np.ndarray, at_lo: np.ndarray, at_hi: np.ndarray) -> np.ndarray:
        """Each bound's multiplier at x (>= 0 where its sign is right), inf off the set."""
        r = self.gradient(x)
        return np.where(at_lo, r, np.where(at_hi, -r, np.inf))

    def minimise(self, x: np.ndarray, free: np.ndarray) -> tuple[np.ndarray, bool]:
        """(x with its ``free`` entries the minimiser given the others, ok)."""
        out = np.where(free, 0.0, x)
        if not free.any():
            return out, True
        # H with the other variables' rows and columns made rows of the identity: the
        # free ones' system as it is (their coupling to the others moved to the right-
        # hand side), and the others solved to their own values, still one band matrix
        fixed = ~free
        w = self.w
        sub = self.bands.copy()
        for k in range(1, w + 1):
            sub[w - k, k:][fixed[k:] | fixed[:-k]] = 0.0
        sub[w][fixed] = 1.0
        rhs = np.where(free, -self.gradient(out), out)
        _, sol, info = dpbsv(sub, rhs, lower=0, overwrite_ab=1, overwrite_b=1)
        if info != 0:
            return out, False
        return sol, True


def _result(x, status: str, t0: float, solves: int, active) -> QpResult:
    return QpResult(x, status, time.perf_counter() - t0, solves, "band", active)
