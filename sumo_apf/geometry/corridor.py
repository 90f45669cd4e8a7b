"""The ego's corridor: which SUMO lanes belong to its road, and where along s they lie.

Built once per route (``sumo_apf.sumo.network.route_geometry``) from the network's
lane shapes projected onto the reference line. A neighbour is in the ego's lanes only
if SUMO has it on one of these lanes; its s comes from that lane's own mapping of lane
position to s, not from a projection that could land on another road passing nearby.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass

import numpy as np

from sumo_apf.geometry import PLAIN_FLOAT_MAX


@dataclass(frozen=True)
class CorridorLane:
    """One stretch of a SUMO lane on the corridor (a lane the route visits twice has two).

    ``pos`` [m] SUMO lane positions of sample points, increasing; ``s`` [m] their arc
    length on the reference line. ``lane`` [-] the layout's lane index it joins: for a
    lane of the route's edges its own, for a junction-internal lane the one it leads to,
    for a feeder (a lane outside the route whose traffic joins it, e.g. an on-ramp) the
    corridor lane it enters, with s placed where it will enter.
    """

    lane_id: str
    lane: int
    pos: np.ndarray
    s: np.ndarray
    feeder: bool = False


class Corridor:
    def __init__(self, lanes: list[CorridorLane]) -> None:
        self._by_id: dict[str, list[CorridorLane]] = {}
        for ln in lanes:
            self._by_id.setdefault(ln.lane_id, []).append(ln)
        self._tables = _StretchTables(self._by_id)

    def __contains__(self, lane_id: str) -> bool:
        return lane_id in self._by_id

    def lane_ids(self) -> set[str]:
        return set(self._by_id)

    def stretches(self, lane_id: str) -> list[CorridorLane]:
        return self._by_id.get(lane_id, [])

    def locate(
        self, lane_ids: list[str], lane_pos: np.ndarray, s_near: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For vehicles on SUMO lanes at lane positions ``lane_pos`` [m]: (s [m] estimate,
        lane index, feeder mask). Off the corridor: s NaN, lane -1. Where a lane is
        visited twice, the stretch nearest ``s_near`` [m] (the ego's s) is taken (the
        first one on a tie)."""
        if len(lane_ids) <= PLAIN_FLOAT_MAX:
            return self._locate_plain(lane_ids, lane_pos, s_near)
        tab = self._tables
        row = np.fromiter((tab.row.get(lid, -1) for lid in lane_ids), int, len(lane_ids))
        n = len(row)
        s = np.full(n, np.nan)
        lane = np.full(n, -1, dtype=int)
        feeder = np.zeros(n, dtype=bool)
        on = np.flatnonzero(row >= 0)
        if not on.size:
            return s, lane, feeder
        options = tab.options[row[on]]  # (k, most stretches of one lane id); -1: none
        pos = np.asarray(lane_pos, float)[on]
        if options.shape[1] == 1:  # no lane visited twice: one stretch per vehicle
            best = options[:, 0]
            s[on] = tab.interp(best, pos)
        else:  # every vehicle against every stretch of its lane id, the nearest kept
            cand = tab.interp(np.maximum(options, 0), pos[:, None])
            gap = np.where(options >= 0, np.abs(cand - s_near), np.inf)
            pick = np.argmin(gap, axis=1)[:, None]  # the first of equal gaps, as the loop did
            best = np.take_along_axis(options, pick, 1)[:, 0]
            s[on] = np.take_along_axis(cand, pick, 1)[:, 0]
        lane[on] = tab.lane[best]
        feeder[on] = tab.feeder[best]
        return s, lane, feeder

    def _locate_plain(self, lane_ids, lane_pos, s_near: float):
        """``locate`` vehicle by vehicle in plain floats: the same interpolation
        arithmetic and choice of stretch, so the same arrays."""
        by_id = self._tables.plain
        n = len(lane_ids)
        s, lane, feeder = [math.nan] * n, [-1] * n, [False] * n
        for i, (lid, x) in enumerate(zip(lane_ids, np.asarray(lane_pos, float).tolist(),
                                         strict=True)):  # fmt: skip
            options = by_id.get(lid)
            if options is None:
                continue
            if len(options) == 1:
                best, s[i] = options[0], options[0].interp(x)
            else:  # the stretch nearest s_near, the first on a tie (np.argmin's)
                cand = [st.interp(x) for st in options]
                k = min(range(len(cand)), key=lambda j: abs(cand[j] - s_near))
                best, s[i] = options[k], cand[k]
            lane[i], feeder[i] = best.lane, best.feeder
        return np.array(s), np.array(lane, dtype=int), np.array(feeder, dtype=bool)


@dataclass(frozen=True)
class _PlainStretch:
    """One stretch's samples as plain-float lists (``_StretchTables.interp`` on one)."""

    pos: list[float]
    s: list[float]
    slope: list[float]
    lane: int
    feeder: bool

    def interp(self, x: float) -> float:
        pos = self.pos
        if x < pos[0]:
            return self.s[0]
        xc = min(x, pos[-1])
        j = bisect_right(pos, xc) - 1  # the last sample at or before xc (searchsorted's)
        return self.slope[j] * (xc - pos[j]) + self.s[j]


class _StretchTables:
    """All stretches' (pos, s) samples in flat arrays, so one tick maps every vehicle's
    lane position to s with whole-array operations (no loop over vehicles).

    ``interp`` does numpy's ``np.interp`` arithmetic on stretch k (the same segment, slope
    and clamping; at a sample slope x 0 leaves its s), so the results are identical to
    the loop over stretches it replaces; ``tests/test_corridor.py`` checks that.
    """

    def __init__(self, by_id: dict[str, list[CorridorLane]]) -> None:
        stretches = [ln for options in by_id.values() for ln in options]
        self.row = {lid: i for i, lid in enumerate(by_id)}
        width = max((len(v) for v in by_id.values()), default=1)
        self.options = np.full((max(len(by_id), 1), width), -1, dtype=int)
        k = 0
        for i, options in enumerate(by_id.values()):
            self.options[i, : len(options)] = np.arange(k, k + len(options))
            k += len(options)
        self.lane = np.array([ln.lane for ln in stretches] or [-1], dtype=int)
        self.feeder = np.array([ln.feeder for ln in stretches] or [False], dtype=bool)
        pos = [np.asarray(ln.pos, float) for ln in stretches] or [np.zeros(1)]
        s = [np.asarray(ln.s, float) for ln in stretches] or [np.full(1, np.nan)]
        sizes = np.array([len(p) for p in pos])
        first = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        last = first + sizes - 1
        self.pos, self.s = np.concatenate(pos), np.concatenate(s)
        self.first_pos, self.first_s = self.pos[first], self.s[first]
        self.last_pos = self.pos[last]
        # np.interp's slope of each segment; 0 at a stretch's last sample, so a position
        # clamped there gives exactly that sample's s
        self.slope = np.zeros_like(self.pos)
        inner = np.ones(len(self.pos), bool)
        inner[last] = False
        nxt = np.flatnonzero(inner) + 1
        with np.errstate(divide="ignore", invalid="ignore"):
            self.slope[inner] = (self.s[nxt] - self.s[inner]) / (self.pos[nxt] - self.pos[inner])
        # complex keys sort by (stretch, pos): one searchsorted finds every segment
        self.keys = np.repeat(np.arange(len(sizes)), sizes) + 1j * self.pos
        # per lane id, its stretches' samples as lists for Corridor._locate_plain
        self.plain: dict[str, list[_PlainStretch]] = {}
        k = 0
        for lid, options in by_id.items():
            for ln in options:
                sl = slice(first[k], last[k] + 1)
                self.plain.setdefault(lid, []).append(_PlainStretch(
                    self.pos[sl].tolist(), self.s[sl].tolist(), self.slope[sl].tolist(),
                    int(ln.lane), bool(ln.feeder)))  # fmt: skip
                k += 1

    def interp(self, k: np.ndarray, x: np.ndarray) -> np.ndarray:
        """[m] s at lane position ``x`` on stretch ``k`` (broadcast together)."""
        xc = np.minimum(np.maximum(x, self.first_pos[k]), self.last_pos[k])
        j = np.searchsorted(self.keys, k + 1j * xc, side="right") - 1
        out = self.slope[j] * (xc - self.pos[j]) + self.s[j]
        return np.where(x < self.first_pos[k], self.first_s[k], out)
