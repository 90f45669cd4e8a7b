"""What the road itself asks the ego to avoid or stop for, as the paper's obstacles.

A lane the route cannot follow further (it ends, or the route leaves it for an exit or a
turn) ends in a *wall*: a virtual stopped vehicle across that lane (Apollo's stop wall),
placed ``lane_end_margin`` before the end and, where more changes are still needed from
that lane before the lane ends they serve, one change length (speed x
``lane_change_time``) earlier per further change (``LaneLayout.next_change``).
In the paper's terms it is a target obstacle like a stopped car: the Fig. 5 strategy
leaves the lane with its own lane-change path and speed QP, no lane whose wall is near is
ever a target, and an ego that finds no gap follows the wall and stops before the end.

A red light on the route ahead is a stop line: walls across every lane at the line, so
the ego follows them to a stop and drives on when they go at green. An amber light is
a stop line only when the ego can stop before it within ``amber_decel``; otherwise it
drives on (the dilemma zone), and that decision holds until it has passed the signal.

A link without right of way where the ego cannot cross between the foes that have
priority (``junction_gaps``, ``sumo/junctions.py``) is a stop line like an amber light:
the ego stops before it where it can within ``amber_decel`` and goes on once the gap
test passes; one it can no longer stop for comfortably it has committed to.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_apf.config import RoadParams
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours

WALL_PREFIX = "lane-end:"
SIGNAL_PREFIX = "signal:"
RED_STATES = frozenset("rRu")  # SUMO link states that mean stop (u: red-amber)
_AMBER = frozenset("yY")
YIELD = "yield"  # the state of a link where the ego must give way now (sumo/junctions.py)
YIELD_PREFIX = "yield:"
_WALL_LENGTH = 0.1  # [m] along s: a line across the lane


def is_wall(vehicle_id: str) -> bool:
    """A virtual obstacle of the road (a lane end or a stop line), not a vehicle."""
    return vehicle_id.startswith((WALL_PREFIX, SIGNAL_PREFIX))


def is_signal(vehicle_id: str) -> bool:
    return vehicle_id.startswith(SIGNAL_PREFIX)


def is_lane_end(vehicle_id: str) -> bool:
    """The wall where the route stops being able to use a lane."""
    return vehicle_id.startswith(WALL_PREFIX)


def change_length(speed: float, params: RoadParams) -> float:
    """[m] road a lane change needs at ``speed`` [m/s] (at least a car's length scale)."""
    return max(speed, 5.0) * params.lane_change_time


def lane_end_walls(
    line: ReferenceLine,
    layout: LaneLayout,
    ego_s: float,
    ego_speed: float,
    traffic: Neighbours,
    params: RoadParams,
    reach: float,
) -> Neighbours:
    """``traffic`` with a wall for every lane present at ``ego_s`` whose route end lies
    within ``reach`` [m] ahead (the ids ``lane-end:<lane>``)."""
    rows = []
    for lane in layout.lanes_at(ego_s):
        end = layout.route_end_at(ego_s, lane)
        if not math.isfinite(end):
            continue
        side, by = layout.next_change(ego_s, lane, change_length(ego_speed, params))
        if side == 0:  # every lane here ends: nothing better to change to
            continue
        wall = by - params.lane_end_margin
        if wall <= ego_s:  # too late for the changes after this one: its own end stands
            wall = end - params.lane_end_margin
        if wall - ego_s > reach:
            continue
        s = wall + 0.5 * _WALL_LENGTH
        rows.append((lane, s, float(layout.centre(wall, lane)), float(layout.width(wall, lane))))
    return traffic.joined(_walls(line, [f"{WALL_PREFIX}{r[0]}" for r in rows], rows))


def _walls(line: ReferenceLine, ids: list[str], rows: list[tuple]) -> Neighbours:
    """Stopped virtual obstacles from (lane, s, d, width) rows."""
    if not rows:
        return Neighbours.empty()
    lane, s, d, w = (np.array(c) for c in zip(*rows, strict=True))
    x, y = line.to_cartesian(s, d)
    n = len(rows)
    return Neighbours(
        tuple(ids), x, y, line.heading(s), np.zeros(n), np.zeros(n),
        np.full(n, _WALL_LENGTH), w, s, d, lane.astype(int),
    )  # fmt: skip


class SignalPolicy:
    """Which signals ahead are stop lines, with the amber decision held per signal."""

    def __init__(self, params: RoadParams) -> None:
        self.params = params
        self._going: set[str] = set()  # signals the ego decided to pass at amber

    def walls(
        self,
        line: ReferenceLine,
        layout: LaneLayout,
        ego_front_s: float,
        speed: float,
        signals: tuple[tuple, ...],
        traffic: Neighbours,
    ) -> Neighbours:
        """``traffic`` with walls at the stop lines of ``signals``: (id, s [m] of the stop
        line, SUMO link state) each, ordered along the route; a YIELD line's fourth item
        is the ids of the foes it gives way to, which leave ``traffic`` while its wall
        stands (placed in the ego's lane where they would enter, they stood before the
        line as leaders that hid it)."""
        ahead = {sid for sid, *_ in signals}
        self._going &= ahead  # passed signals are forgotten
        rows, ids, given_way_to = [], [], set()
        for sid, s_stop, state, *foes in signals:
            if sid in self._going:
                continue
            if state in _AMBER or state == YIELD:
                room = s_stop - ego_front_s - self.params.stop_line_margin
                if room <= 0.0 or speed**2 / (2.0 * room) > self.params.amber_decel:
                    self._going.add(sid)  # cannot stop comfortably: drive on
                    continue
            elif state not in RED_STATES:
                continue
            if foes:
                given_way_to.update(foes[0])
            wall = s_stop - self.params.stop_line_margin
            lanes = range(int(layout.lowest_lane(wall)), int(layout.highest_lane(wall)) + 1)
            for k in lanes:
                rows.append((k, wall + 0.5 * _WALL_LENGTH, float(layout.centre(wall, k)),
                             float(layout.width(wall, k))))  # fmt: skip
                ids.append(f"{SIGNAL_PREFIX}{sid}:{k}")
        return traffic.without(frozenset(given_way_to)).joined(_walls(line, ids, rows))
