"""From a SUMO network and a route to the reference line, lane layout and corridor.

The reference line follows a *chain* of lanes through the route: on each edge the lane
the route can be followed furthest on without a lane change (SUMO's "best lanes"), into
the next edge through the junction-internal lanes of its connection. Where the chain's
lane does not continue (an acceleration lane, a lane drop) the chain moves over to the
lane that does, blended over the edge's last ``_BLEND_LENGTH``. The chain is resampled
every metre and smoothed within a box of its points (``geometry.smoothing``), so the
line's curvature is the road's, without spikes where lanes are added, at merge kinks or
polyline corners.

Every lane of the route's edges is then projected onto that line: its centre offset
d(s) (lanes to the right at d < 0), width, speed limit and the interval of s where it
exists, as a ``LaneLayout`` whose lane indices are stable along the route (lanes are
numbered by their order across the road, matched edge to edge through connections,
so left-hand networks and lanes appearing on either side need no special case). The
smoothing's own shift of the chain is removed from the offsets, so a lane's centre is
where SUMO's lane shape is, except within the box at a corner.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib

from sumo_apf.errors import GeometryError, InputError
from sumo_apf.geometry.corridor import Corridor, CorridorLane
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.geometry.smoothing import resample, smooth_polyline

_SPACING = 1.0  # [m] resampling of the chain and of lane shapes; the layout's s grid
# [m] a corner is rounded off within this box; the tracker follows 0.15 m p90 on top.
SMOOTHING_BOUND = 0.3
# [m] per axis: a junction turn tighter than the car can steer may be cut this far inside
# the box (on the road before and after it, the lane's room beside the car); SUMO draws
# some urban right turns at r ~ 3 m, and a generated one needed 1.5 m for r = 5.5 m
JUNCTION_ROOM = 1.5
_OFF_LANE_MARGIN = 0.3  # [m] kept inside the offset at which SUMO takes a car off its lane
_BLEND_LENGTH = 150.0  # [m] the chain moves to a continuing lane over this (or the edge)
_SEARCH_MARGIN = 30.0  # [m] + 5 %: window of s around an edge's chain position for projection
_JUNCTION_GAP = 80.0  # [m] a lane absent for at most this between two edges is bridged
_SECTION_TOLERANCE = 0.01  # [m] grid rows closer than this are one layout section
# A two-way street narrower than two cars (OpenStreetMap's lanes=1 for both directions:
# SUMO gives each half the carriageway, lanes 1.6 m apart) has its lane's centre moved
# away from the oncoming lane until a car of the ego's width centred there clears the
# ego by this [m]: centred, a 1.85 m car met every oncoming one 0.2 m deep, which
# SUMO's drivers, checked by lane, pass through
_ONCOMING_CLEARANCE = 0.1
_ONCOMING_SHIFT_MAX = 0.5  # [m] at most (a truck there cannot clear an oncoming car)
_ONCOMING_RAMP = 10.0  # [m] the shift comes in and goes out over this at the edge's ends
_U_TURN_APPROACH = 5.0  # [m] before a U-turn handed to SUMO: its turning speed holds here


@dataclass(frozen=True)
class RouteGeometry:
    line: ReferenceLine
    layout: LaneLayout
    edge_ids: tuple[str, ...]
    speed_limit: float  # [m/s] the fastest lane limit along the route
    corridor: Corridor


def speed_limit(net, edge_ids: list[str], vclass: str = "passenger") -> float:
    """[m/s] the highest speed limit of the lanes ``vclass`` may use on these edges."""
    return max(
        (lane.getSpeed() for eid in edge_ids if net.hasEdge(eid)
         for lane in _drivable_lanes(net.getEdge(eid), vclass)),
        default=0.0,
    )  # fmt: skip


def check_speed(what: str, speed: float, limit: float, margin: float) -> None:
    """Refuse ``speed`` [m/s] above the road's ``limit`` by more than ``margin``
    (``limit`` 0: none known, nothing to check)."""
    if limit > 0 and speed > limit + margin:
        raise InputError(
            f"{what} = {speed * 3.6:.1f} km/h exceeds the route's speed limit of "
            f"{limit * 3.6:.1f} km/h by more than ego.speed_limit_margin = "
            f"{margin * 3.6:.1f} km/h"
        )


def before_u_turn(net, edges: tuple[str, ...]) -> tuple[tuple[str, ...], str]:
    """(the route's edges up to its first U-turn, the junction it turns back at; "" when
    it does not). A U-turn is an edge followed by one back between the same two
    junctions, or by one SUMO reaches only through turnaround connections (one back to
    a different junction): a reference line cannot follow a turn on the spot, so the
    stack drives to it and gives the vehicle back to SUMO there (on a generated random
    network such a route stood 14 m before its turn for good)."""
    for k in range(1, len(edges)):
        a, b = net.getEdge(edges[k - 1]), net.getEdge(edges[k])
        here, came_from = a.getToNode().getID(), a.getFromNode().getID()
        links = a.getConnections(b)
        if (b.getFromNode().getID() == here and b.getToNode().getID() == came_from) or (
            links and all(c.getDirection() in _TURNAROUNDS for c in links)
        ):
            return edges[:k], here
    return edges, ""


def read_net(path: Path) -> sumolib.net.Net:
    """The network of ``path``, read once per file version (read-only: do not modify).

    Why cached: sumolib's graph is cyclic (edges, lanes, nodes and connections point at
    each other), so a graph read per run is garbage only a full collection frees; a
    process doing many runs on one network (a batch worker, the soak) keeps one.
    """
    if not path.is_file():
        raise InputError(f"{path}: network file does not exist")
    st = path.stat()
    try:
        return _read_net(str(path.resolve()), st.st_ino, st.st_mtime_ns, st.st_ctime_ns, st.st_size)
    except Exception as exc:  # sumolib raises SAX/Expat errors of several types
        raise InputError(f"{path}: cannot read SUMO network ({exc})") from exc


@lru_cache(maxsize=8)
def _read_net(path: str, *_version: int) -> sumolib.net.Net:
    """``_version``: the file's inode, times and size; any change reads it anew."""
    return sumolib.net.readNet(path, withInternal=True)


def _drivable_lanes(edge, vclass: str) -> list:
    """The lanes of ``edge`` that ``vclass`` may use, ordered right to left by geometry
    (in a left-hand network SUMO's lane 0 is the leftmost)."""
    lanes = [lane for lane in edge.getLanes() if lane.allows(vclass)]
    if len(lanes) < 2:
        return lanes
    a, b = (np.asarray(lanes[i].getShape(), float) for i in (0, 1))
    mid = len(a) // 2
    ta = a[min(mid + 1, len(a) - 1)] - a[max(mid - 1, 0)]
    rel = b[len(b) // 2] - a[mid]
    left_of = ta[0] * rel[1] - ta[1] * rel[0] > 0  # lane 1 left of lane 0: SUMO's order
    return lanes if left_of else lanes[::-1]


def via_lanes(net, via: str) -> list[str]:
    """The internal lanes of a connection from its first one ``via`` (a turn with an
    internal junction passes two), in order."""
    out: list[str] = []
    while via and via not in out:
        out.append(via)
        nxt = [c.getViaLaneID() for c in net.getLane(via).getOutgoing() if c.getViaLaneID()]
        via = next((v for v in nxt if v.startswith(":")), "")
    return out


def _junction_room(net, via: str, vehicle_width: float) -> float:
    """[m] per axis, how far a junction lane's turn may be cut (``JUNCTION_ROOM``), but
    never so far that SUMO takes the car off that lane: placed further from its centre
    than half the lane's and the car's widths, no driver sees it (moveToXY)."""
    off_lane = 0.5 * (net.getLane(via).getWidth() + vehicle_width) - _OFF_LANE_MARGIN
    return min(JUNCTION_ROOM, off_lane / math.sqrt(2.0))


def _via_shapes(net, connection) -> list[tuple[str, np.ndarray]]:
    """(id, shape) of the internal lanes a connection passes through (possibly split)."""
    return [(v, np.asarray(net.getLane(v).getShape(), dtype=float))
            for v in via_lanes(net, connection.getViaLaneID())]  # fmt: skip


def _connections(from_lane, to_lanes: list) -> list:
    allowed = {id(x) for x in to_lanes}
    return [c for c in from_lane.getOutgoing() if id(c.getToLane()) in allowed]


def _lane_indices(edges: list[list]) -> list[list[int]]:
    """Stable lane indices: rank across the road plus a shift per edge that makes
    connected lanes share an index (the most common shift; ties: the geometrically
    closest pair); the rightmost lane anywhere is 0."""
    shifts = [0]
    for i in range(1, len(edges)):
        votes: dict[int, list[float]] = {}
        for a_rank, a in enumerate(edges[i - 1]):
            end = np.asarray(a.getShape()[-1])
            for c in _connections(a, edges[i]):
                b_rank = edges[i].index(c.getToLane())
                gap = float(np.hypot(*(np.asarray(c.getToLane().getShape()[0]) - end)))
                votes.setdefault(a_rank + shifts[-1] - b_rank, []).append(gap)
        # not connected: the spline bridges the gap; keep the right lanes aligned
        best = max(votes, key=lambda k: (len(votes[k]), -min(votes[k])), default=shifts[-1])
        shifts.append(best)
    low = min(shifts)
    return [
        [r + sh - low for r in range(len(lanes))] for lanes, sh in zip(edges, shifts, strict=True)
    ]


def _reach(edges: list[list]) -> list[dict[int, float]]:
    """[m] per edge and lane rank: how far the route can be followed from that lane's
    start without a lane change (SUMO's best-lanes length)."""
    reach: list[dict[int, float]] = [{} for _ in edges]
    for i in range(len(edges) - 1, -1, -1):
        for r, lane in enumerate(edges[i]):
            ahead = 0.0
            if i + 1 < len(edges):
                nxt = [edges[i + 1].index(c.getToLane()) for c in _connections(lane, edges[i + 1])]
                ahead = max((reach[i + 1][k] for k in nxt), default=0.0)
            reach[i][r] = lane.getLength() + ahead
    return reach


def _straight(edges, index, i: int, r: int) -> list[int]:
    """Ranks in edge i+1 that lane r of edge i leads to without changing lane index."""
    nxt = edges[i + 1]
    ranks = [nxt.index(c.getToLane()) for c in _connections(edges[i][r], nxt)]
    return [b for b in ranks if index[i + 1][b] == index[i][r]]


def _chain(edges, index, reach) -> list[tuple[int, int]]:
    """(lane rank at the edge's start, lane rank at its end) per edge: the lanes whose
    centres the reference line follows. It goes straight on (same lane index) wherever
    it can; where its lane does not go straight on it moves over within the edge
    (``_blend``) to the lane that does and leads furthest, never through a diagonal
    junction connection (a merge's or a diverge's sideways jump of a lane width)."""
    cur = max(range(len(edges[0])), key=lambda r: (reach[0][r], -r))
    out = []
    for i in range(len(edges)):
        end = cur
        last = i + 1 == len(edges)
        if not last and not _straight(edges, index, i, cur):
            ok = [r for r in range(len(edges[i])) if _straight(edges, index, i, r)]
            if not ok:  # no lane goes straight on: any that continues
                ok = [r for r in range(len(edges[i])) if _connections(edges[i][r], edges[i + 1])]
            if ok:
                end = max(ok, key=lambda r: (reach[i][r], -abs(r - cur)))
        out.append((cur, end))
        if last:
            break
        here = index[i][end]
        ranks = _straight(edges, index, i, end) or [
            edges[i + 1].index(c.getToLane()) for c in _connections(edges[i][end], edges[i + 1])
        ]
        cur = (
            max(ranks, key=lambda r: (reach[i + 1][r], -abs(index[i + 1][r] - here)))
            if ranks
            else min(range(len(edges[i + 1])), key=lambda r: abs(index[i + 1][r] - here))
        )
    return out


def _blend(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Points moving from polyline a to the parallel polyline b over b's last
    ``_BLEND_LENGTH`` (a smoothstep in the fraction of the blend)."""
    pa, sa = resample(a, _SPACING)
    n = len(pa)
    pb, _ = resample(b, sa[-1] / max(n - 1, 1))
    pb = pb[:n] if len(pb) >= n else np.vstack([pb, np.repeat(pb[-1:], n - len(pb), 0)])
    start = max(sa[-1] - _BLEND_LENGTH, 0.0)
    f = np.clip((sa - start) / max(sa[-1] - start, 1e-9), 0.0, 1.0)
    w = (f * f * (3.0 - 2.0 * f))[:, None]
    return (1.0 - w) * pa + w * pb


def _project_shape(line, shape, s_lo, s_hi, residual) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(arc length along the shape, s, d) of a lane shape's 1 m samples; d has the
    smoothing's shift of the chain removed."""
    pts, arc = resample(shape, _SPACING)
    s, d = line.to_frenet_window(pts[:, 0], pts[:, 1], s_lo, s_hi)
    return arc, s, d - np.interp(s, *residual)


def route_geometry(
    net,
    edge_ids: list[str],
    vclass: str = "passenger",
    max_curvature: float = np.inf,
    vehicle_width: float = 0.0,
    turn_to: str = "",
) -> RouteGeometry:
    """Reference line, lane layout and corridor along ``edge_ids`` (in order).

    ``max_curvature`` [1/m]: the line bends no tighter where the smoothing box allows
    (the ego's steering limit with a margin; see ``geometry.smoothing``).
    ``vehicle_width`` [m]: a lane too close to its street's oncoming lane for two cars
    of this width has its centre moved away from it (``_ONCOMING_CLEARANCE``).
    ``turn_to``: the edge the route turns back onto after its last (``before_u_turn``),
    where the vehicle is handed to SUMO: every lane's limit over its last
    ``_U_TURN_APPROACH`` is the turnaround's, so SUMO gets it at its turning speed
    (handed over at 31 m/s in a lane without the turnaround, SUMO stopped a car at
    31 m/s^2). The lane is SUMO's to choose from there: a change of the stack's own to
    the turnaround's lane would be one more forced merge right before the hand-back."""
    turn_lanes = _drivable_lanes(net.getEdge(turn_to), vclass) if turn_to else None
    edges, ids = [], []
    for eid in edge_ids:
        if not net.hasEdge(eid):
            raise GeometryError(f"route edge '{eid}' is not in the network")
        edge = net.getEdge(eid)
        if edge.getFunction() == "internal":
            continue
        lanes = _drivable_lanes(edge, vclass)
        if not lanes:
            raise GeometryError(f"route edge '{eid}' has no lane that allows '{vclass}'")
        edges.append(lanes)
        ids.append(eid)
    if not edges:
        raise GeometryError("the route has no drivable edge")
    index = _lane_indices(edges)
    reach = _reach(edges)
    chain = _chain(edges, index, reach)

    # The chain's raw points and where each edge starts along them.
    pieces, starts, rooms = [], [], []
    n_points = 0
    for i, (r0, r1) in enumerate(chain):
        shape = np.asarray(edges[i][r0].getShape(), float)
        if r1 != r0:
            shape = _blend(shape, np.asarray(edges[i][r1].getShape(), float))
        starts.append(n_points)
        pieces.append(shape)
        rooms.append(np.full(len(shape), 0.5 * (edges[i][r1].getWidth() - vehicle_width)))
        n_points += len(shape)
        if i + 1 < len(edges):
            nxt = edges[i + 1][chain[i + 1][0]]
            conn = next((c for c in _connections(edges[i][r1], [nxt])), None)
            for vid, vshape in _via_shapes(net, conn) if conn is not None else []:
                pieces.append(vshape)
                rooms.append(np.full(len(vshape), _junction_room(net, vid, vehicle_width)))
                n_points += len(vshape)
    points = np.concatenate(pieces)
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    edge_start_raw = arc[starts]
    raw, raw_s = resample(points, _SPACING)
    if raw_s[-1] < 2.0 * _SPACING:
        raise GeometryError("the route is too short for a reference line")
    # each 1 m point's room: that of the shape point before it
    room = np.concatenate(rooms)[np.searchsorted(arc, raw_s * arc[-1] / raw_s[-1], "right") - 1]
    line = ReferenceLine(smooth_polyline(raw, SMOOTHING_BOUND, max_curvature, room))
    # The smoothing's shift of the chain, e(s): taken off every lane's offset below.
    rs, rd = line.to_frenet_window(
        raw[:, 0], raw[:, 1], raw_s - _window(raw_s), raw_s + _window(raw_s)
    )
    order = np.argsort(rs)
    residual = (rs[order], rd[order])
    scale = line.length / max(raw_s[-1], 1e-9)

    grid = np.arange(0.0, line.length, _SPACING)
    n_idx = max(max(ix) for ix in index) + 1
    C = np.full((len(grid), n_idx), np.nan)
    W, V = C.copy(), C.copy()
    edge_of_row = np.zeros(len(grid), dtype=int)
    stops: list[list[float]] = [[] for _ in range(n_idx)]  # [m] where each lane stops serving
    junctions: list[tuple] = []
    stretches: list[CorridorLane] = []
    shift = np.zeros_like(C)  # [m] lanes' centres moved off an oncoming lane, per row
    for i, lanes in enumerate(edges):
        s_mid = edge_start_raw[i] * scale
        length = max(lane.getLength() for lane in lanes)
        lo, hi = s_mid - _window(s_mid) - _SEARCH_MARGIN, s_mid + length * 1.05 + _SEARCH_MARGIN
        for r, lane in enumerate(lanes):
            a, s, d = _project_shape(line, lane.getShape(), lo, hi, residual)
            k = index[i][r]
            # a row stands for [s, s + 1 m): present if the lane covers half of it; the
            # route's first and last lanes reach its ends
            first = -math.inf if i == 0 else s[0] - 0.5 * _SPACING
            last = math.inf if i + 1 == len(edges) else s[-1] - 0.5 * _SPACING
            rows = (grid >= first) & (grid <= last)
            C[rows, k] = np.interp(grid[rows], s, d)
            _away_from_oncoming(lane, vehicle_width, grid, s, shift[:, k])
            W[rows, k] = lane.getWidth()
            V[rows, k] = lane.getSpeed()
            edge_of_row[rows] = i
            continues = i + 1 == len(edges) or bool(_connections(lane, edges[i + 1]))
            if not continues:  # the route leaves this lane here (an exit, a turn elsewhere)
                stops[k].append(float(s[-1]))
            if i + 1 == len(edges) and turn_lanes is not None:
                _approach_u_turn(net, edges[i], turn_lanes, grid, rows, s[-1], V[:, k])
            stretches.append(CorridorLane(lane.getID(), k, a * _pos_scale(lane, a), s))
        if i + 1 < len(edges):
            inner, shapes = _junction_stretches(net, line, edges, index, i, hi, residual)
            stretches += inner
            junctions += shapes
    for i in range(1, len(edges)):  # after every route lane's stretch is known
        stretches += _feeder_stretches(net, edges, index, i, stretches, set(ids))
    _fill_junctions(grid, C, W, V, junctions)
    _bridge_junctions(C, W, V)
    C += shift
    E = _route_ends(grid, C, stops, line.length)
    sections = _sections(grid, C, W, V, E, [ids[i] for i in edge_of_row])
    return RouteGeometry(
        line, LaneLayout(sections), tuple(ids), speed_limit(net, ids, vclass), Corridor(stretches)
    )


def _approach_u_turn(net, lanes, turn_lanes, grid, rows, end: float, limit) -> None:
    """Cap ``limit`` (a lane's column of limits) over the last ``_U_TURN_APPROACH`` of the
    rows ``rows`` before ``end`` [m] at the slowest turnaround lane from ``lanes`` into
    ``turn_lanes`` (SUMO's turning speed), in place."""
    speeds = [net.getLane(v).getSpeed() for lane in lanes for c in _connections(lane, turn_lanes)
              for v, _ in _via_shapes(net, c)]  # fmt: skip
    if speeds:
        near = rows & (grid >= end - _U_TURN_APPROACH)
        limit[near] = np.minimum(limit[near], min(speeds))


def _away_from_oncoming(lane, width: float, grid: np.ndarray, s: np.ndarray,
                        shift: np.ndarray) -> None:  # fmt: skip
    """Move ``lane`` (its shape spans ``s`` on the line) away from the nearest lane of its
    street's other direction where the two are closer than two cars of ``width`` and
    the clearance: in place in ``shift`` (its column of the rows ``grid``), in full along
    the lane and tapered to nothing over ``_ONCOMING_RAMP`` beyond its ends (a car waiting
    at the junction keeps clear too; the largest of two lanes' shifts holds)."""
    edge = lane.getEdge()
    back = [e for e in edge.getToNode().getOutgoing() if e.getToNode() is edge.getFromNode()
            and e.getFunction() != "internal"]  # fmt: skip
    if width <= 0.0 or not back:
        return
    geo = sumolib.geomhelper
    shape = lane.getShape()
    mid = geo.positionAtShapeOffset(shape, 0.5 * geo.polyLength(shape))
    gap, oncoming = min(((geo.distancePointToPolygon(mid, o.getShape()), o)
                         for e in back for o in e.getLanes()), key=lambda g: g[0])  # fmt: skip
    amount = min(width + _ONCOMING_CLEARANCE - gap, _ONCOMING_SHIFT_MAX)
    if amount <= 0.0:
        return
    # the side it lies on: the cross product of our heading with the way to it
    a, b = np.asarray(shape[0], float), np.asarray(shape[-1], float)
    other = oncoming.getShape()
    rel = np.asarray(geo.positionAtShapeOffset(other, 0.5 * geo.polyLength(other))) - mid
    left = (b - a)[0] * rel[1] - (b - a)[1] * rel[0] > 0.0
    beyond = np.maximum(np.maximum(s[0] - grid, grid - s[-1]), 0.0)
    here = (-amount if left else amount) * np.clip(1.0 - beyond / _ONCOMING_RAMP, 0.0, 1.0)
    shift[:] = np.where(np.abs(here) > np.abs(shift), here, shift)


def _window(s):
    """[m] how far a point's s may be from its raw arc length (smoothing shortens)."""
    return 0.05 * np.asarray(s) + _SEARCH_MARGIN


def _pos_scale(lane, arc: np.ndarray) -> float:
    """SUMO lane positions run over the lane's length, which may differ from its shape's."""
    return lane.getLength() / max(float(arc[-1]), 1e-9)


def _junction_stretches(net, line, edges, index, i, s_end, residual):
    """Internal lanes of the connections from edge i's lanes into edge i+1's: their
    corridor stretches, and (straight on?, lane, s, d, width, speed limit) of their shapes."""
    out, shapes = [], []
    lo = s_end - max(lane.getLength() for lane in edges[i]) * 1.05 - _SEARCH_MARGIN
    for r, a in enumerate(edges[i]):
        for c in _connections(a, edges[i + 1]):
            k = index[i + 1][edges[i + 1].index(c.getToLane())]
            for vid, vshape in _via_shapes(net, c):
                if np.sum(np.hypot(*np.diff(vshape, axis=0).T)) < 0.05:
                    continue  # a zero-length internal lane: nothing to stand on
                arc, s, d = _project_shape(line, vshape, lo, s_end + 2 * _SEARCH_MARGIN, residual)
                out.append(CorridorLane(vid, k, arc * _pos_scale(net.getLane(vid), arc), s))
                via = net.getLane(vid)
                shapes.append((index[i][r] == k, k, s, d, via.getWidth(), via.getSpeed()))
    return out, shapes


def _fill_junctions(grid, C, W, V, shapes) -> None:
    """Lane centres through junctions from SUMO's internal lanes that go straight on (a
    lane's own course; a diverging or merging connection is a lane change), in place,
    where no normal lane covers the row; the limit is the internal lane's (SUMO's turning
    speed)."""
    for straight, k, s, d, width, speed in shapes:
        if not straight:
            continue
        order = np.argsort(s)
        s, d = s[order], d[order]
        rows = (grid >= s[0]) & (grid <= s[-1]) & np.isnan(C[:, k])
        C[rows, k] = np.interp(grid[rows], s, d)
        W[rows, k] = width
        V[rows, k] = speed


# SUMO's link directions of a U-turn (right- and left-hand traffic)
_TURNAROUNDS = ("t", "T")


def _feeder_stretches(net, edges, index, i, known, route_ids) -> list[CorridorLane]:
    """Lanes outside the route that lead into edge i's lanes (on-ramps, side roads), and
    the junction lanes of their connections: a vehicle on one is placed where it will
    enter, at the start of the lane it joins. Not through a U-turn: on a two-way street
    that is the other direction's lane, whose oncoming cars were placed in the ego's lane
    (a phantom leader ahead, or a car behind met head-on on a narrow street)."""
    starts = {st.lane_id: st for st in known}
    out = []
    for r, lane in enumerate(edges[i]):
        target = starts.get(lane.getID())
        if target is None:
            continue
        for edge in lane.getEdge().getIncoming():
            if edge.getID() in route_ids or edge.getFunction() == "internal":
                continue
            for src in edge.getLanes():
                for c in src.getOutgoing():
                    if c.getToLane() is not lane or c.getDirection() in _TURNAROUNDS:
                        continue
                    k = index[i][r]
                    vias = [(v, net.getLane(v).getLength()) for v, _ in _via_shapes(net, c)]
                    ahead = sum(length for _, length in vias)  # [m] lane end to entry
                    s_in = float(target.s[0])
                    pos = np.array([0.0, src.getLength()])
                    s = np.array([s_in - ahead - src.getLength(), s_in - ahead])
                    out.append(CorridorLane(src.getID(), k, pos, s, feeder=True))
                    # its junction lanes too: a vehicle crossing the junction would
                    # otherwise be on another road, out of view, until it has entered
                    for vid, length in vias:
                        if length > 0.0:
                            pos = np.array([0.0, length])
                            s = np.array([s_in - ahead, s_in - ahead + length])
                            out.append(CorridorLane(vid, k, pos, s, feeder=True))
                        ahead -= length
    return out


def _bridge_junctions(C, W, V) -> None:
    """Fill a lane's absence of at most ``_JUNCTION_GAP`` between two stretches where
    it exists (the junction between two edges) by linear interpolation, in place."""
    n = C.shape[0]
    rows = np.arange(n)
    for k in range(C.shape[1]):
        have = ~np.isnan(C[:, k])
        if not have.any():
            continue
        idx = np.flatnonzero(have)
        gaps = np.flatnonzero(np.diff(idx) > 1)
        for g in gaps:
            a, b = idx[g], idx[g + 1]
            if b - a - 1 > _JUNCTION_GAP / _SPACING:
                continue
            sl = rows[a + 1 : b]
            for M in (C, W):
                M[sl, k] = np.interp(sl, [a, b], [M[a, k], M[b, k]])
            V[sl, k] = min(V[a, k], V[b, k])
    # Rows with no lane at all (a gap longer than the bridge): the nearest row's lanes.
    empty = np.all(np.isnan(C), axis=1)
    if empty.any() and not empty.all():
        src = np.flatnonzero(~empty)
        near = src[np.clip(np.searchsorted(src, rows[empty]), 0, len(src) - 1)]
        C[empty], W[empty], V[empty] = C[near], W[near], V[near]


def _route_ends(grid, C, stops, length) -> np.ndarray:
    """[m] per grid row and lane: the s where the route needs another lane (the lane
    ends, or the route does not continue from it); inf where it can be followed to the
    route's end (SUMO's best-lanes length, as an absolute s)."""
    E = np.full(C.shape, np.nan)
    for k in range(C.shape[1]):
        have = ~np.isnan(C[:, k])
        # end of each run of rows where the lane exists
        run_end = np.full(len(grid), np.nan)
        last = np.nan
        for j in range(len(grid) - 1, -1, -1):
            if not have[j]:
                last = np.nan
                continue
            if np.isnan(last):
                last = grid[j] if j + 1 < len(grid) else math.inf
            run_end[j] = last
        stop = np.sort(np.asarray(stops[k]))
        nxt = (
            stop[np.minimum(np.searchsorted(stop, grid - _SPACING), len(stop) - 1)]
            if len(stop)
            else np.full(len(grid), math.inf)
        )
        nxt = np.where(nxt >= grid - _SPACING, nxt, math.inf)
        E[have, k] = np.minimum(run_end, nxt)[have]
    E[length - _SPACING <= E] = math.inf
    return E


def _sections(grid, C, W, V, E, edge_ids) -> list[LaneSection]:
    """Grid rows merged into sections where the lanes are the same within tolerance: a
    section ends where a row's lanes, route ends or limits change, or its centres or
    widths move ``_SECTION_TOLERANCE`` from the section's first row."""
    n_lanes = C.shape[1]
    present = ~np.isnan(C)
    lo = present.argmax(axis=1)
    hi = n_lanes - 1 - present[:, ::-1].argmax(axis=1)
    column = np.arange(n_lanes)
    inside = (column >= lo[:, None]) & (column <= hi[:, None])
    C, W, V, E = (np.where(inside, M, 0.0) for M in (C, W, V, E))
    for j in np.flatnonzero((inside & ~present).any(axis=1)):
        # a lane missing between two present ones: interpolated, not a lane to drive on
        ok, x = present[j], column[inside[j]]
        ok_x = column[ok]
        for M in (C, W, V):
            M[j, x] = np.interp(x, ok_x, M[j, ok_x])
        E[j, x] = np.where(ok[x], E[j, x], grid[j])
    changed = np.ones(len(grid), dtype=bool)  # the lanes, their ends or limits change
    changed[1:] = ((lo[1:] != lo[:-1]) | (hi[1:] != hi[:-1])
                   | (E[1:] != E[:-1]).any(axis=1) | (V[1:] != V[:-1]).any(axis=1))  # fmt: skip
    bounds = [*np.flatnonzero(changed).tolist(), len(grid)]
    sections = []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        j = a
        while j < b:
            lanes = slice(int(lo[j]), int(hi[j]) + 1)
            c, w, v, e = (M[j, lanes] for M in (C, W, V, E))
            sections.append(LaneSection(float(grid[j]), tuple(w.tolist()), edge_ids[j],
                                        tuple(c.tolist()), int(lo[j]), tuple(v.tolist()),
                                        tuple(e.tolist())))  # fmt: skip
            moved = ((np.abs(C[j + 1 : b] - C[j]) >= _SECTION_TOLERANCE).any(axis=1)
                     | (np.abs(W[j + 1 : b] - W[j]) >= _SECTION_TOLERANCE).any(axis=1))  # fmt: skip
            j = j + 1 + int(moved.argmax()) if moved.any() else b
    return sections
