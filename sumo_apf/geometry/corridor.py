"""The ego's corridor: which SUMO lanes belong to its road, and where along s they lie.

Built once per route (``sumo_apf.sumo.network.route_geometry``) from the network's
lane shapes projected onto the reference line. A neighbour is in the ego's lanes only
if SUMO has it on one of these lanes; its s comes from that lane's own mapping of lane
position to s, not from a projection that could land on another road passing nearby.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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

    def interp(self, k: np.ndarray, x: np.ndarray) -> np.ndarray:
        """[m] s at lane position ``x`` on stretch ``k`` (broadcast together)."""
        xc = np.minimum(np.maximum(x, self.first_pos[k]), self.last_pos[k])
        j = np.searchsorted(self.keys, k + 1j * xc, side="right") - 1
        out = self.slope[j] * (xc - self.pos[j]) + self.s[j]
        return np.where(x < self.first_pos[k], self.first_s[k], out)
