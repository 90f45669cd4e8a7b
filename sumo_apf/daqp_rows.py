"""Dense rows A u <= b in the form DAQP solves fastest: fewer, two-sided constraints.

The speed QPs' condensed rows repeat themselves: v_k <= v_max and -v_k <= -v_min are one
row with two sides, every vehicle's S_e row at step k is the same row on s_k, and a
row with one entry (the acceleration limits, the first step's speed) is a bound on that
variable, which DAQP handles without a row of its own. ``CompactRows`` groups the rows
once per matrix (equal up to a positive scale, with the sign telling the side) and, per
solve, takes the tightest b of each side: the same feasible set, so the same minimiser.
On the lane-change QP's recorded sets 201 rows became 50 bounds + 49 rows and DAQP's
solve 163 -> 26 us.
"""

from __future__ import annotations

import numpy as np

DAQP_INF = 1e30  # DAQP's "no bound"
ACTIVE, LOWER = 1, 2  # DAQP's sense bits: in the working set, at the lower side


class CompactRows:
    """The rows of A (m, n), none all zero, as DAQP's bounds on u (its first n
    constraints) and two-sided general rows (``A``)."""

    def __init__(self, A: np.ndarray) -> None:
        m, n = A.shape
        self.scale = np.max(np.abs(A), axis=1)
        unit = A / self.scale[:, None]
        lead = unit[np.arange(m), np.argmax(unit != 0.0, axis=1)]
        self.upper = lead > 0.0  # row r: key_r u <= b_r / scale_r; else key_r u >= -that
        key = np.where(self.upper[:, None], unit, -unit)
        # equal keys sort next to each other by a projection (equal rows project equal;
        # a chance tie of different rows only splits a group: still correct)
        probe = np.random.default_rng(0).uniform(1.0, 2.0, n)
        order = np.argsort(key @ probe, kind="stable")
        sorted_key = key[order]
        starts = np.r_[True, np.any(sorted_key[1:] != sorted_key[:-1], axis=1)][:m]
        group = np.empty(m, np.int64)
        group[order] = np.cumsum(starts) - 1
        first = order[starts]  # a row of each group
        single = np.count_nonzero(key[first], axis=1) == 1  # a bound: key = e_j
        general = first[~single]
        slot = np.empty(first.size, np.int64)
        slot[single] = np.argmax(key[first[single]] != 0.0, axis=1)
        slot[~single] = n + np.arange(general.size)
        self.A = np.ascontiguousarray(key[general])
        self.n, self.size = n, n + general.size
        self.slot = slot[group]  # each row's constraint in DAQP's vectors
        self._upper_rows, self._upper_runs = _runs(np.flatnonzero(self.upper), self.slot)
        self._lower_rows, self._lower_runs = _runs(np.flatnonzero(~self.upper), self.slot)
        self._no_upper, self._no_lower = np.full(self.size, DAQP_INF), np.full(self.size, -DAQP_INF)

    def sides(self, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(upper, lower) of each constraint for the rows' b: the tightest of its rows."""
        v = b / self.scale
        upper, lower = self._no_upper.copy(), self._no_lower.copy()
        rows, (at, slots) = self._upper_rows, self._upper_runs
        if rows.size:
            upper[slots] = np.minimum.reduceat(v[rows], at)
        rows, (at, slots) = self._lower_rows, self._lower_runs
        if rows.size:
            lower[slots] = np.maximum.reduceat(-v[rows], at)
        return upper, lower

    def sense(self, active: np.ndarray) -> np.ndarray:
        """DAQP's sense of each constraint (its warm start) from the rows ``active``
        (bool, m) of an earlier solve: 1 (in the working set) at the upper side, 3 (and
        at the lower side) at the lower."""
        sense = np.zeros(self.size, np.int32)
        sense[self.slot[active & ~self.upper]] = ACTIVE | LOWER
        sense[self.slot[active & self.upper]] = ACTIVE
        return sense

    def active_rows(
        self, lam: np.ndarray, b: np.ndarray, upper: np.ndarray, lower: np.ndarray
    ) -> np.ndarray:
        """(m,) bool: the rows that bind where DAQP's multipliers ``lam`` say a side of
        the constraints ``sides(b)`` = (upper, lower) is active (lam > 0: the upper side,
        < 0: the lower): each such side's tightest rows."""
        v, lam_row = b / self.scale, lam[self.slot]
        on_upper = self.upper & (lam_row > 0.0) & (v == upper[self.slot])
        on_lower = ~self.upper & (lam_row < 0.0) & (-v == lower[self.slot])
        return on_upper | on_lower


def _runs(rows: np.ndarray, slot: np.ndarray) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """(rows sorted by their slot, (start of each slot's run in them, that slot))."""
    rows = rows[np.argsort(slot[rows], kind="stable")]
    s = slot[rows]
    at = np.flatnonzero(np.r_[True, s[1:] != s[:-1]]) if rows.size else np.zeros(0, np.int64)
    return rows, (at, s[at])
