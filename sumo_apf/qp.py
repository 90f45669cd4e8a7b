"""One wrapper around clarabel: a persistent QP with a fixed sparsity pattern.

    minimise  1/2 x'Px + q'x   subject to   A x <= b   (rows [0, n_eq) are equalities)

The pattern of P and A is fixed when the problem is built; each solve may replace the
numbers (same pattern) and the vectors. Callers read ``QpResult.ok``; nothing raises
on an infeasible or failed solve.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import clarabel
import numpy as np
import scipy.sparse as sp

_SOLVED = {clarabel.SolverStatus.Solved}
_ALMOST = {clarabel.SolverStatus.AlmostSolved}
_INFEASIBLE = {
    clarabel.SolverStatus.PrimalInfeasible,
    clarabel.SolverStatus.AlmostPrimalInfeasible,
}


@dataclass(frozen=True)
class QpResult:
    x: np.ndarray  # [-] primal solution (NaN-free only when ok)
    status: str  # clarabel's status name, or "NonFinite" when the data held NaN/inf
    solve_time: float  # [s] wall-clock time of update + solve
    iterations: int

    @property
    def ok(self) -> bool:
        return self.status in ("Solved", "AlmostSolved") and bool(np.all(np.isfinite(self.x)))

    @property
    def infeasible(self) -> bool:
        return self.status in ("PrimalInfeasible", "AlmostPrimalInfeasible")


def default_settings() -> clarabel.DefaultSettings:
    s = clarabel.DefaultSettings()
    s.verbose = False
    # Data updates need the pattern untouched: no presolve, keep structural zeros.
    s.presolve_enable = False
    s.input_sparse_dropzeros = False
    s.max_iter = 100
    return s


class PersistentQp:
    """A QP whose pattern is fixed at construction; ``solve`` updates values in place."""

    def __init__(
        self,
        P: sp.spmatrix,
        A: sp.spmatrix,
        n_eq: int = 0,
        settings: clarabel.DefaultSettings | None = None,
    ) -> None:
        self._P = sp.triu(sp.csc_matrix(P), format="csc")
        self._P.sort_indices()
        self._A = sp.csc_matrix(A)
        self._A.sort_indices()
        self.n = self._P.shape[0]
        self.m = self._A.shape[0]
        self.n_eq = n_eq
        cones = []
        if n_eq:
            cones.append(clarabel.ZeroConeT(n_eq))
        if self.m - n_eq:
            cones.append(clarabel.NonnegativeConeT(self.m - n_eq))
        self._cones = cones
        self._settings = settings or default_settings()
        self._solver = clarabel.DefaultSolver(
            self._P, np.zeros(self.n), self._A, np.zeros(self.m), cones, self._settings
        )

    @property
    def P_pattern(self) -> sp.csc_matrix:
        """Upper-triangular CSC pattern of P; new values must follow its ``data`` order."""
        return self._P

    @property
    def A_pattern(self) -> sp.csc_matrix:
        """CSC pattern of A; new values must follow its ``data`` order."""
        return self._A

    def solve(
        self,
        q: np.ndarray,
        b: np.ndarray,
        P_data: np.ndarray | None = None,
        A_data: np.ndarray | None = None,
    ) -> QpResult:
        t0 = time.perf_counter()
        arrays = [q, b] + [a for a in (P_data, A_data) if a is not None]
        if not all(np.all(np.isfinite(a)) for a in arrays):
            return QpResult(np.full(self.n, np.nan), "NonFinite", time.perf_counter() - t0, 0)
        kwargs = {"q": np.asarray(q, float), "b": np.asarray(b, float)}
        if P_data is not None:
            kwargs["P"] = np.asarray(P_data, float)
        if A_data is not None:
            kwargs["A"] = np.asarray(A_data, float)
        self._solver.update(**kwargs)
        sol = self._solver.solve()
        x = np.asarray(sol.x, dtype=float)
        return QpResult(x, str(sol.status), time.perf_counter() - t0, int(sol.iterations))


def csc_data_index(pattern: sp.csc_matrix, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Positions in ``pattern.data`` of entries (rows[i], cols[i]), for in-place updates."""
    rows = np.asarray(rows)
    cols = np.asarray(cols)
    out = np.empty(rows.shape, dtype=np.int64)
    for i, (r, c) in enumerate(zip(rows.ravel(), cols.ravel(), strict=True)):
        start, stop = pattern.indptr[c], pattern.indptr[c + 1]
        hit = np.nonzero(pattern.indices[start:stop] == r)[0]
        if hit.size != 1:
            raise ValueError(f"entry ({r}, {c}) is not in the sparsity pattern")
        out.flat[i] = start + hit[0]
    return out


def csc_entries(pattern: sp.csc_matrix) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) of ``pattern.data``'s entries: ``dense[rows, cols]`` gathers new
    values from a dense matrix in the pattern's CSC order."""
    cols = np.repeat(np.arange(pattern.shape[1]), np.diff(pattern.indptr))
    return pattern.indices.copy(), cols
