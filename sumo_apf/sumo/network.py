"""From a SUMO network and a route to the reference line and lane layout.

The reference lane is the rightmost lane of each route edge that the ego's vehicle
class may use; between edges it follows the junction-internal lanes of the
connection from that lane to the next edge (to its reference lane when connected).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import sumolib

from sumo_apf.errors import GeometryError, InputError
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine

# [m] .net.xml coordinates are rounded to 0.01 m: uniform error, sigma = 0.01 / sqrt(12).
SUMO_COORDINATE_NOISE = 0.01 / np.sqrt(12.0)


@dataclass(frozen=True)
class RouteGeometry:
    line: ReferenceLine
    layout: LaneLayout
    edge_ids: tuple[str, ...]
    speed_limit: float  # [m/s] the fastest lane limit along the route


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
    return [lane for lane in edge.getLanes() if lane.allows(vclass)]


def _internal_chain(net, connection) -> list[np.ndarray]:
    """Shapes of the internal lanes a connection passes through (possibly split in two)."""
    shapes = []
    lane_id = connection.getViaLaneID()
    seen = set()
    while lane_id and lane_id not in seen:
        seen.add(lane_id)
        lane = net.getLane(lane_id)
        shapes.append(np.asarray(lane.getShape(), dtype=float))
        nxt = [c for c in lane.getOutgoing() if c.getViaLaneID()]
        internal_next = [c.getViaLaneID() for c in nxt if c.getViaLaneID().startswith(":")]
        lane_id = internal_next[0] if internal_next else ""
    return shapes


def _connection(from_lane, to_edge, preferred_to):
    conns = [c for c in from_lane.getOutgoing() if c.getTo() == to_edge]
    for c in conns:
        if c.getToLane() is preferred_to:
            return c
    return conns[0] if conns else None


def route_geometry(net, edge_ids: list[str], vclass: str = "passenger") -> RouteGeometry:
    """Reference line and lane layout along ``edge_ids`` (normal edges, in order)."""
    edges = []
    for eid in edge_ids:
        if not net.hasEdge(eid):
            raise GeometryError(f"route edge '{eid}' is not in the network")
        edge = net.getEdge(eid)
        if edge.getFunction() == "internal":
            continue
        lanes = _drivable_lanes(edge, vclass)
        if not lanes:
            raise GeometryError(f"route edge '{eid}' has no lane that allows '{vclass}'")
        edges.append((edge, lanes))
    if not edges:
        raise GeometryError("the route has no drivable edge")

    pieces: list[np.ndarray] = []
    starts: list[np.ndarray] = []  # first point of each edge's reference lane
    for i, (_edge, lanes) in enumerate(edges):
        ref = lanes[0]
        shape = np.asarray(ref.getShape(), dtype=float)
        starts.append(shape[0])
        pieces.append(shape)
        if i + 1 < len(edges):
            nxt_edge, nxt_lanes = edges[i + 1]
            conn = _connection(ref, nxt_edge, nxt_lanes[0])
            if conn is None:
                # No connection from the reference lane; the spline bridges the gap.
                continue
            pieces.extend(_internal_chain(net, conn))
    line = ReferenceLine(np.concatenate(pieces), position_noise=SUMO_COORDINATE_NOISE)
    s_starts, _ = line.to_frenet(np.array([p[0] for p in starts]), np.array([p[1] for p in starts]))
    s_starts = np.maximum.accumulate(s_starts)
    s_starts[0] = 0.0
    sections = [
        LaneSection(float(s0), tuple(lane.getWidth() for lane in lanes), edge.getID())
        for s0, (edge, lanes) in zip(s_starts, edges, strict=True)
    ]
    ids = tuple(e.getID() for e, _ in edges)
    return RouteGeometry(line, LaneLayout(sections), ids, speed_limit(net, list(ids), vclass))
