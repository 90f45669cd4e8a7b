"""The one QP layer: problems built from named row blocks, two solvers, one result.

    minimise  1/2 x'Px + q'x   subject to   A x <= b   (rows [0, n_eq) are equalities)

``RowBlocks`` assembles A from named blocks (equalities first) and hands back each
block's rows as a slice, so no planner counts row offsets. The pattern of P and A is
fixed when a solver is built; each solve may replace the numbers (same pattern, CSC
``data`` order) and the vectors. ``make_qp(solver, ...)`` picks the solver:

* ``"clarabel"`` (``ClarabelQp``): interior point on the sparse problem, updated in place.
* ``"daqp"`` (``DaqpQp``): the dual active-set solver on the dense problem; equality
  rows are eliminated first (condensed: x = T u + S b_eq, u the remaining columns), it
  warm-starts from the previous solve's active set, and wherever DAQP reports anything
  but success the same problem goes to clarabel (``QpResult.fallback``).

Callers read ``QpResult.ok``; nothing raises on an infeasible or failed solve.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from functools import cache, cached_property

import clarabel
import daqp
import numpy as np
import scipy.sparse as sp
from threadpoolctl import ThreadpoolController

from sumo_apf.daqp_rows import DAQP_INF as _DAQP_INF
from sumo_apf.daqp_rows import CompactRows

SOLVERS = ("daqp", "clarabel")

_DAQP_STATUS = {
    1: "Solved", 2: "Solved", -1: "PrimalInfeasible", -2: "Cycling", -3: "DualInfeasible",
    -4: "MaxIterations", -5: "NonConvex", -6: "OverdeterminedWarmStart", -7: "MaxTime",
}  # fmt: skip
_OK_STATUS = ("Solved", "AlmostSolved")
_DAQP_PRIMAL_TOL = 1e-6  # DAQP's default primal tolerance (on rows scaled to max |a| = 1)
_SINGULAR_PIVOT = 1e-12  # [-] |pivot| / max |pivot| of an elimination block this small: singular


@dataclass(frozen=True)
class QpResult:
    x: np.ndarray  # [-] primal solution (NaN-free only when ok)
    status: str  # clarabel's status names; DAQP's flags mapped onto them; "NonFinite" data
    solve_time: float  # [s] wall-clock time of update + solve (+ fallback)
    iterations: int
    solver: str = "clarabel"  # the solver whose answer this is
    active: np.ndarray | None = None  # (m,) bool rows active at x (DAQP), for warm starts
    fallback: bool = False  # DAQP failed on this problem and clarabel answered it

    @property
    def ok(self) -> bool:
        return self.status in _OK_STATUS and math.isfinite(np.add.reduce(self.x, axis=None))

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


def check_solver(name: str) -> str:
    if name not in SOLVERS:
        raise ValueError(f"QP solver {name!r}: expected one of {', '.join(SOLVERS)}")
    return name


# ============================================================================ rows


class RowBlocks:
    """Constraint rows A x <= b from named blocks: every equality block before the
    first inequality block, so each block's slice is final when it is added."""

    def __init__(self, n: int) -> None:
        self.n = int(n)
        self._blocks: list[sp.spmatrix] = []
        self._slices: dict[str, slice] = {}
        self.m = 0
        self.n_eq = 0

    def equal(self, name: str, A: sp.spmatrix | np.ndarray) -> slice:
        """Rows A x = b (equalities)."""
        if self.m != self.n_eq:
            raise ValueError(f"equality block {name!r} after an inequality block")
        rows = self._add(name, A)
        self.n_eq = self.m
        return rows

    def below(self, name: str, A: sp.spmatrix | np.ndarray) -> slice:
        """Rows A x <= b."""
        return self._add(name, A)

    def _add(self, name: str, A: sp.spmatrix | np.ndarray) -> slice:
        A = sp.csr_matrix(A)
        if A.shape[1] != self.n:
            raise ValueError(f"block {name!r} has {A.shape[1]} columns, expected {self.n}")
        if name in self._slices:
            raise ValueError(f"block {name!r} added twice")
        rows = slice(self.m, self.m + A.shape[0])
        self._slices[name] = rows
        self._blocks.append(A)
        self.m += A.shape[0]
        return rows

    def __getitem__(self, name: str) -> slice:
        return self._slices[name]

    def matrix(self) -> sp.csc_matrix:
        """A in CSC (structural zeros of the blocks kept)."""
        return sp.vstack(self._blocks, format="csc")

    def entry_positions(
        self, pattern: sp.csc_matrix, name: str, rows: np.ndarray, cols: np.ndarray
    ) -> np.ndarray:
        """Positions in ``pattern.data`` of the entries (row ``rows[i]`` of block ``name``,
        counted from the block's first row, column ``cols[i]``)."""
        return entry_positions(pattern, self._slices[name].start + np.asarray(rows), cols)

    def data_positions(self, pattern: sp.csc_matrix, *names: str) -> np.ndarray:
        """Positions in ``pattern.data`` of every entry in the named blocks' rows."""
        hit = np.zeros(pattern.indices.shape, dtype=bool)
        for name in names:
            rows = self._slices[name]
            hit |= (pattern.indices >= rows.start) & (pattern.indices < rows.stop)
        return np.flatnonzero(hit)


# ============================================================================ clarabel


class _DenseData:
    """What both solvers share: their patterns' ``data`` read from dense arrays."""

    @cached_property
    def _dense_at(self) -> tuple[np.ndarray, np.ndarray]:
        """Flat positions, in dense (n, n) P and (m, n) A, of the patterns' entries
        (P's upper triangle, CSC order), found at the first dense solve."""
        P, A = self.P_pattern, self.A_pattern
        return (np.ravel_multi_index(csc_entries(P), P.shape),
                np.ravel_multi_index(csc_entries(A), A.shape))  # fmt: skip

    def dense_data(self, H: np.ndarray, A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(P data, A data) of this solver's patterns read from dense H and A."""
        P_at, A_at = self._dense_at
        return H.take(P_at), A.take(A_at)


class ClarabelQp(_DenseData):
    """A QP whose pattern is fixed at construction; ``solve`` updates values in place."""

    solver = "clarabel"

    def __init__(
        self,
        P: sp.spmatrix,
        A: sp.spmatrix,
        n_eq: int = 0,
        settings: clarabel.DefaultSettings | None = None,
    ) -> None:
        self._P, self._A = patterns(P, A)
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
        if not _all_finite(q, b, P_data, A_data):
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

    def solve_dense(self, H: np.ndarray, q: np.ndarray, A: np.ndarray, b: np.ndarray) -> QpResult:
        """``DaqpQp.solve_dense``'s interface: the numbers gathered from the dense arrays
        at the patterns' entries (H's upper triangle)."""
        P_data, A_data = self.dense_data(H, A)
        return self.solve(q, b, P_data, A_data)


PersistentQp = ClarabelQp  # the name its callers knew


def _all_finite(*arrays: np.ndarray | None) -> bool:
    """Whether every entry is finite, by the arrays' sums: a NaN or an infinity makes the
    sum non-finite, and a sum can overflow only with entries ~1e300 (no QP's numbers
    here). One reduction per array instead of a comparison and a reduction."""
    for a in arrays:
        if a is not None and not math.isfinite(np.add.reduce(a, axis=None)):
            return False
    return True


# ============================================================================ DAQP


class DaqpQp(_DenseData):
    """``ClarabelQp``'s interface on DAQP: the same pattern, data order and result.

    The equality rows E x = b_eq are eliminated once (and again only if their numbers
    change): with x_e the columns ``eliminate`` (default the first n_eq, e.g. the
    states of an MPC, E_e invertible) and u the others, x = T u + S b_eq. DAQP then
    solves the dense QP in u: H = T'PT (rebuilt when P changes), f = T'(P S b_eq + q),
    rows A_in T u <= b_in - A_in S b_eq, all-zero rows (switched off) left out. From
    the second solve on the same rows they go in compact form (``daqp_rows``: repeated
    rows as one two-sided row, single-entry rows as bounds), DAQP is set up once while H
    and those rows hold and each solve updates f and the bounds, starting from the last
    solve's working set (a first solve: one setup + solve from the last active set); a
    failed warm
    start is retried cold, and anything but success goes to a clarabel
    solver of the same sparse problem (``settings``), built at the first failure and
    updated in place after that (``fallback=False``: DAQP's own answer).
    ``trust_infeasible``: a cold start's certificate of primal infeasibility is the
    answer too, for a QP whose infeasibility is a routine verdict (a gap too small for
    a lane change), where confirming it with clarabel cost ~3 ms a time; other failures
    still go to clarabel.
    """

    solver = "daqp"

    def __init__(
        self,
        P: sp.spmatrix,
        A: sp.spmatrix,
        n_eq: int = 0,
        settings: clarabel.DefaultSettings | None = None,
        fallback: bool = True,
        iter_limit: int = 1000,
        eliminate: np.ndarray | None = None,
        trust_infeasible: bool = False,
    ) -> None:
        self._P, self._A = patterns(P, A)
        self.n, self.m, self.n_eq = self._P.shape[0], self._A.shape[0], int(n_eq)
        self._settings = settings
        self._use_fallback = fallback
        self._trust_infeasible = trust_infeasible
        self._clarabel: ClarabelQp | None = None
        self._P_data = self._P.data.astype(float)
        self._A_data = self._A.data.astype(float)
        elim = np.arange(self.n_eq) if eliminate is None else np.asarray(eliminate, int)
        if elim.size != self.n_eq:
            raise ValueError(f"{elim.size} eliminated columns for {self.n_eq} equalities")
        self._elim = elim
        self._keep = np.setdiff1d(np.arange(self.n), elim)
        self._in = _RowMap(self._A, self.n_eq, self.m)
        self._eq = _RowMap(self._A, 0, self.n_eq)
        self._P_perm = _symmetric_map(self._P)
        self._condense()
        self._iter_limit = int(iter_limit)
        m_in = self.m - self.n_eq
        self._blower = np.full(m_in, -_DAQP_INF)
        self._sense = np.zeros(m_in, dtype=np.int32)
        self._warm = False  # self._sense holds the last solve's active set
        self._model: daqp.Model | None = None  # the sparse route's DAQP workspace
        self._rows: CompactRows | None = None  # A_c's rows in compact form, once reused
        self._rows_seen = False  # A_c has been solved on once

    @property
    def P_pattern(self) -> sp.csc_matrix:
        return self._P

    @property
    def A_pattern(self) -> sp.csc_matrix:
        return self._A

    def solve(
        self,
        q: np.ndarray,
        b: np.ndarray,
        P_data: np.ndarray | None = None,
        A_data: np.ndarray | None = None,
    ) -> QpResult:
        t0 = time.perf_counter()
        if not _all_finite(q, b, P_data, A_data):
            return self._non_finite(t0)
        self._load(P_data, A_data)
        self._matrices()  # first: the vectors use the new matrices
        q, b = np.asarray(q, float), np.asarray(b, float)
        shift = self._S @ b[: self.n_eq] if self.n_eq else None
        f, b_c = self._vectors(q, b, shift)
        flag, iters, u, active = self._answer(self._H, self._Ac, self._used, f, b_c)
        if flag < 0:
            return self._fall_back(q, b, flag, iters, t0)
        if shift is not None:
            u = self._T @ u + shift
            active = np.concatenate([np.ones(self.n_eq, bool), active])
        return self._result(flag, iters, u, active, t0)

    def solve_dense(self, H: np.ndarray, q: np.ndarray, A: np.ndarray, b: np.ndarray) -> QpResult:
        """The problem as dense arrays, for one whose numbers all change on every solve
        (the lateral MPC): H (n, n) symmetric, A (m, n), no equality rows, every row in
        use (none is switched off). DAQP takes the arrays as they are; the sparse data
        are gathered from them (at the patterns' entries) only if clarabel must answer."""
        t0 = time.perf_counter()
        if self.n_eq:
            raise ValueError("solve_dense takes no equality rows")
        if not _all_finite(q, b, H, A):
            return self._non_finite(t0)
        flag, iters, u, active = self._answer(H, A, None, q, b)
        if flag < 0:
            self._P_data, self._A_data = self.dense_data(H, A)
            self._H = self._Ac = None  # the sparse route rebuilds from these numbers
            return self._fall_back(q, b, flag, iters, t0)
        return self._result(flag, iters, u, active, t0)

    # ---------------------------------------------------------------- internals

    def _non_finite(self, t0: float) -> QpResult:
        return QpResult(np.full(self.n, np.nan), "NonFinite", time.perf_counter() - t0, 0,
                        self.solver)  # fmt: skip

    def _answer(
        self, H: np.ndarray, A: np.ndarray, used: np.ndarray | None, f: np.ndarray,
        upper: np.ndarray,
    ) -> tuple[int, int, np.ndarray, np.ndarray]:  # fmt: skip
        """(exit flag, iterations, u, active rows) of DAQP warm started from the last
        answer's active set (a stale one retried cold); the next warm start kept."""
        flag, u, iters, active = self._daqp(H, A, used, f, upper)
        if flag < 0 and self._warm:  # a stale active set can be inconsistent: cold start
            self._warm = False
            flag, u, retry, active = self._daqp(H, A, used, f, upper)
            iters += retry
        self._warm = flag >= 0
        if self._warm:
            self._sense[:] = active  # DAQP's sense flag 1: in the warm start's active set
        return flag, iters, u, active

    def _result(
        self, flag: int, iterations: int, x: np.ndarray, active: np.ndarray, t0: float
    ) -> QpResult:
        return QpResult(x, _DAQP_STATUS.get(flag, "Solved"), time.perf_counter() - t0,
                        iterations, self.solver, active)  # fmt: skip

    def _load(self, P_data: np.ndarray | None, A_data: np.ndarray | None) -> None:
        """Take new numbers; mark what the condensed problem must rebuild (callers
        often pass unchanged numbers: a comparison is cheaper than a rebuild)."""
        if P_data is not None and not np.array_equal(P_data, self._P_data):
            self._P_data = np.array(P_data, dtype=float)
            self._H = None
        if A_data is not None and not np.array_equal(A_data, self._A_data):
            A_data = np.array(A_data, dtype=float)
            eq = self._eq.perm
            changed = not np.array_equal(A_data[eq], self._A_data[eq])
            self._A_data = A_data
            if changed:
                self._condense()
            self._Ac = None

    def _condense(self) -> None:
        """T and S of x = T u + S b_eq from the equality rows' numbers."""
        self._H = self._Ac = None
        if not self.n_eq:
            self._T = self._S = None
            return
        E = self._eq.fill(self._A_data).toarray()
        E_e, E_u = E[:, self._elim], E[:, self._keep]
        # One BLAS thread: a threaded inverse spins against whatever else runs (with the
        # other core busy, 100 x 100 took 50 ms instead of 0.5; each vehicle taken over
        # builds several of these).
        with _blas_controller().limit(limits=1, user_api="blas"):
            pivots = np.abs(np.linalg.qr(E_e, mode="r").diagonal())
            if pivots.min() <= _SINGULAR_PIVOT * max(pivots.max(), 1e-300):
                raise ValueError("the eliminated columns of the equality rows are singular")
            inv = np.linalg.inv(E_e)
            T = np.zeros((self.n, self._keep.size))
            T[self._keep, np.arange(self._keep.size)] = 1.0
            T[self._elim] = -inv @ E_u
        S = np.zeros((self.n, self.n_eq))
        S[self._elim] = inv
        self._T, self._S = T, S
        self._Tt = np.ascontiguousarray(T.T)  # f = T'(P shift + q), every solve

    def _matrices(self) -> None:
        """Rebuild H and the non-zero rows of A_c (a zero row, 0 <= b, is switched off:
        DAQP's setup would still pay for it) where their numbers changed."""
        if self._H is None or self._Ac is None:
            self._model = None  # DAQP's factorisation of H and A_c: set up again
        if self._H is None:
            P = self._P_perm.fill(self._P_data)
            if self._T is None:
                self._H = P.toarray()
            else:
                PT = np.asarray(P @ self._T)
                self._H = self._T.T @ PT
                # f = T'(P shift + q) through dense T'P (P is symmetric): a sparse
                # product per solve cost ten times a dense one
                self._TtP = np.ascontiguousarray(PT.T)
        if self._Ac is None:
            A_in = self._in.fill(self._A_data)
            A_c = A_in.toarray() if self._T is None else np.asarray(A_in @ self._T)
            self._used = np.any(A_c != 0.0, axis=1)
            self._off = np.flatnonzero(~self._used)
            self._Ac = np.ascontiguousarray(A_c[self._used])
            self._rows, self._rows_seen = None, False  # compact from their second solve on

    def _vectors(
        self, q: np.ndarray, b: np.ndarray, shift: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """(f, upper bounds) of the condensed problem (x = T u + shift)."""
        if shift is None:
            return q, b
        # A_in stays sparse: densified it cost as much per solve, 0.4 ms per new set of rows
        # (the car-following MPC's mode switches change them) and ~1 MB per vehicle
        return self._TtP @ shift + self._Tt @ q, b[self.n_eq :] - self._in.matrix @ shift

    def _daqp(
        self, H: np.ndarray, A: np.ndarray, used: np.ndarray | None, f: np.ndarray,
        upper: np.ndarray,
    ) -> tuple[int, np.ndarray, int, np.ndarray]:  # fmt: skip
        """(exit flag, u, iterations, active rows) of one DAQP solve on (H, f, the rows
        ``used`` of A; None: all of them), warm started if ``self._warm``. The dense route
        and a first solve on new sparse rows take the rows as they are, set up afresh
        (their numbers change; DAQP's in-place update of A costs more than a setup); the
        same sparse rows again go in compact form (``daqp_rows``) on a workspace kept
        while H and A_c hold (a QP whose rows change every solve would pay for both)."""
        if used is None:  # the dense route: every row as given
            return self._as_given(H, f, A, upper, self._blower, self._sense)
        active = np.zeros(used.size, bool)
        if self._off.size and upper[self._off].min() < 0.0:  # a switched-off row: 0 <= b < 0
            return -1, np.full(H.shape[0], np.nan), 0, active
        b = upper[used]
        if self._rows is None and not self._rows_seen:
            self._rows_seen = True
            flag, u, iters, active[used] = self._as_given(
                H, f, A, b, self._blower[used], self._sense[used]
            )
            return flag, u, iters, active
        if self._rows is None:
            self._rows = CompactRows(A)
        rows = self._rows
        bu, bl = rows.sides(b)
        if np.any(bl > bu + _DAQP_PRIMAL_TOL):  # two rows of one direction disagree
            return -1, np.full(H.shape[0], np.nan), 0, active
        bl = np.minimum(bl, bu)
        cold = np.zeros(bu.size, np.int32)
        model = self._model
        if model is None:
            # H and A_c are factorised once for as long as their numbers hold: a solve
            # then only updates f and the bounds (12 us against 57 for a fresh setup),
            # and DAQP keeps its working set from solve to solve (the warm start)
            model = daqp.Model()
            model.settings = {"iter_limit": self._iter_limit}
            sense = rows.sense(self._sense[used] != 0) if self._warm else cold
            flag, _ = model.setup(H, f, rows.A, bu, bl, sense)
            if flag < 0:
                return int(flag), np.full(H.shape[0], np.nan), 0, active
            self._model = model
        elif self._warm:
            model.update(f=f, bupper=bu, blower=bl)
        else:
            model.update(f=f, bupper=bu, blower=bl, sense=cold)
        u, _, flag, info = model.solve()
        active[used] = rows.active_rows(np.array(info["lam"], float), b, bu, bl)
        return int(flag), np.array(u, float), int(info["iterations"]), active

    def _as_given(
        self, H: np.ndarray, f: np.ndarray, A: np.ndarray, upper: np.ndarray,
        lower: np.ndarray, last: np.ndarray,
    ) -> tuple[int, np.ndarray, int, np.ndarray]:  # fmt: skip
        """``_daqp`` on these rows as they are, one setup + solve, warm started from the
        sense ``last`` of the last active set if ``self._warm``."""
        sense = last.copy() if self._warm else np.zeros(upper.size, np.int32)
        u, _, flag, info = daqp.solve(H, f, A, upper, lower, sense, iter_limit=self._iter_limit)
        active = np.asarray(info["lam"], float) != 0.0
        return int(flag), np.asarray(u, float), int(info["iterations"]), active

    def _fall_back(
        self, q: np.ndarray, b: np.ndarray, flag: int, iterations: int, t0: float
    ) -> QpResult:
        """DAQP failed (exit flag ``flag``): clarabel on the same problem, if enabled."""
        status = _DAQP_STATUS.get(flag, f"DaqpExit{flag}")
        if not self._use_fallback or (self._trust_infeasible and status == "PrimalInfeasible"):
            return QpResult(np.full(self.n, np.nan), status, time.perf_counter() - t0,
                            iterations, self.solver)  # fmt: skip
        if self._clarabel is None:  # built from this problem: clarabel scales it once
            P, A = self._P.copy(), self._A.copy()
            P.data, A.data = self._P_data.copy(), self._A_data.copy()
            self._clarabel = ClarabelQp(P, A, self.n_eq, self._settings)
            res = self._clarabel.solve(q, b)
        else:
            res = self._clarabel.solve(q, b, P_data=self._P_data, A_data=self._A_data)
        return QpResult(res.x, res.status, time.perf_counter() - t0,
                        iterations + res.iterations, "clarabel", None, True)  # fmt: skip


@cache
def _blas_controller() -> ThreadpoolController:
    """The process's BLAS thread pools, found once (2 ms; a limit on them then 0.15)."""
    return ThreadpoolController()


class _RowMap:
    """Rows [lo, hi) of a CSC pattern as a CSR matrix whose ``data`` are gathered from
    a data vector in the pattern's order (``perm``; ``tags``: that order per entry)."""

    def __init__(
        self, pattern: sp.csc_matrix, lo: int, hi: int, tags: np.ndarray | None = None
    ) -> None:
        tagged = pattern.copy()
        tagged.data = (np.arange(pattern.nnz) if tags is None else tags) + 1.0  # none is 0
        sub = sp.csr_matrix(tagged[lo:hi])
        sub.sort_indices()
        self.perm = sub.data.astype(np.int64) - 1
        self.matrix = sub

    def fill(self, data: np.ndarray) -> sp.csr_matrix:
        self.matrix.data[:] = data[self.perm]
        return self.matrix


def _symmetric_map(upper: sp.csc_matrix) -> _RowMap:
    """The full symmetric P as a ``_RowMap`` over its upper triangle's data order."""
    tagged = upper.copy()
    tagged.data = np.arange(1, upper.nnz + 1, dtype=float)
    both = sp.csc_matrix(tagged + sp.triu(tagged, k=1).T)  # mirrored entries share a tag
    both.sort_indices()
    return _RowMap(both, 0, upper.shape[0], tags=both.data.astype(np.int64) - 1)


def make_qp(
    solver: str,
    P: sp.spmatrix,
    A: sp.spmatrix,
    n_eq: int = 0,
    settings: clarabel.DefaultSettings | None = None,
    **daqp_options: object,
) -> ClarabelQp | DaqpQp:
    """A persistent QP on ``solver`` ("daqp" | "clarabel"); ``settings`` are clarabel's
    (the solver itself, or DAQP's fallback)."""
    if check_solver(solver) == "clarabel":
        return ClarabelQp(P, A, n_eq, settings)
    return DaqpQp(P, A, n_eq, settings, **daqp_options)


def patterns(P: sp.spmatrix, A: sp.spmatrix) -> tuple[sp.csc_matrix, sp.csc_matrix]:
    """(P's upper triangle, A) in sorted CSC, as every solver here holds them: the order
    of their ``data`` is the order new numbers are given in."""
    P_upper = sp.triu(sp.csc_matrix(P), format="csc")
    P_upper.sort_indices()
    A = sp.csc_matrix(A)
    A.sort_indices()
    return P_upper, A


def csc_entries(pattern: sp.csc_matrix) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) of ``pattern.data``'s entries: ``dense[rows, cols]`` gathers new
    values from a dense matrix in the pattern's CSC order."""
    cols = np.repeat(np.arange(pattern.shape[1]), np.diff(pattern.indptr))
    return pattern.indices.copy(), cols


def entry_positions(pattern: sp.csc_matrix, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Positions in ``pattern.data`` of the entries (rows[i], cols[i]) (binary search,
    vectorised); raises ValueError for an entry outside the pattern."""
    n_rows = pattern.shape[0]
    col_of = np.repeat(np.arange(pattern.shape[1]), np.diff(pattern.indptr))
    keys = col_of.astype(np.int64) * n_rows + pattern.indices
    want = np.asarray(cols, np.int64).ravel() * n_rows + np.asarray(rows, np.int64).ravel()
    pos = np.searchsorted(keys, want)
    if np.any(pos >= keys.size) or np.any(keys[np.minimum(pos, keys.size - 1)] != want):
        raise ValueError("an entry is not in the sparsity pattern")
    return pos
