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
        lane index, on-corridor mask). Off the corridor: s NaN, lane -1. Where a lane is
        visited twice, the stretch nearest ``s_near`` [m] (the ego's s) is taken."""
        n = len(lane_ids)
        s = np.full(n, np.nan)
        lane = np.full(n, -1, dtype=int)
        feeder = np.zeros(n, dtype=bool)
        for i, lid in enumerate(lane_ids):
            options = self._by_id.get(lid)
            if not options:
                continue
            best = None
            for ln in options:
                si = float(np.interp(lane_pos[i], ln.pos, ln.s))
                if best is None or abs(si - s_near) < abs(best[0] - s_near):
                    best = (si, ln)
            s[i], lane[i], feeder[i] = best[0], best[1].lane, best[1].feeder
        return s, lane, feeder
