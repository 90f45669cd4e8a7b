"""What the road itself asks the ego to avoid, as the paper's obstacles.

A lane the route cannot follow further (it ends, or the route leaves it for an exit or a
turn) ends in a *wall*: a virtual stopped vehicle across that lane (Apollo's stop wall),
placed ``lane_end_margin`` before the end and, where more changes are still needed from
that lane, one change length (speed x ``lane_change_time``) earlier per further change.
In the paper's terms it is a target obstacle like a stopped car: the Fig. 5 strategy
leaves the lane with its own lane-change path and speed QP, no lane whose wall is near is
ever a target, and an ego that finds no gap follows the wall and stops before the end.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_apf.config import RoadParams
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours

WALL_PREFIX = "lane-end:"
_WALL_LENGTH = 0.1  # [m] along s: a line across the lane


def is_wall(vehicle_id: str) -> bool:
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
    for lane in range(int(layout.lowest_lane(ego_s)), int(layout.highest_lane(ego_s)) + 1):
        end = float(layout.route_end(ego_s, lane))
        if not math.isfinite(end):
            continue
        needed = abs(layout.changes_needed(ego_s, lane))
        if needed == 0:  # every lane here ends: nothing better to change to
            continue
        wall = end - params.lane_end_margin - (needed - 1) * change_length(ego_speed, params)
        if wall - ego_s > reach:
            continue
        s = wall + 0.5 * _WALL_LENGTH
        rows.append((lane, s, float(layout.centre(wall, lane)), float(layout.width(wall, lane))))
    if not rows:
        return traffic
    lane, s, d, w = (np.array(c) for c in zip(*rows, strict=True))
    x, y = line.to_cartesian(s, d)
    n = len(rows)
    walls = Neighbours(
        tuple(f"{WALL_PREFIX}{k}" for k in lane), x, y, line.heading(s), np.zeros(n),
        np.zeros(n), np.full(n, _WALL_LENGTH), w, s, d, lane.astype(int),
    )  # fmt: skip
    return traffic.joined(walls)
