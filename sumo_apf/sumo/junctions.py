"""Right of way at junctions: the stop lines where the ego must give way now.

For each link on the ego's route ahead without right of way (SUMO's ``getNextLinks``:
a minor road's, a permissive turn's, a stop sign's), its foes are the links whose
junction-internal lanes cross its own (``lane.getInternalFoes``) and that have priority:
state major (``M``), or green (``G``) at a signal now. The vehicles on a foe's approach
(its incoming lane and the lanes before it, within ``_APPROACH_REACH``) or inside the box
on its lanes go to ``junction_gaps.clear_to_cross``; a link that is not clear is a stop
line (``road_hazards.YIELD``), which ``SignalPolicy`` treats like an amber light.

SUMO's own verdict on the link (getNextLinks' isOpen) is not used: it asks whether a car
arriving now at the speed limit may go, and an ego that had slowed for the line and was
let in at 3 m/s made five cars of a platoon on the major road brake at 8-9 m/s^2.
Junctions where every link is equal (right before left, all-way stop) have no foe with
priority here: the ego does not wait there (README, *Signals*).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType

import numpy as np

from sumo_apf.config import RoadParams
from sumo_apf.perception import Detections
from sumo_apf.planning.junction_gaps import clear_to_cross
from sumo_apf.planning.road_hazards import YIELD, YIELD_PREFIX

_APPROACH_REACH = 150.0  # [m] a foe's approach is followed back this far from its stop line
_PRIORITY = frozenset("MG")  # link states with right of way over a link without it


@dataclass(frozen=True)
class FoeLink:
    """A link crossing the ego's, with where its vehicles are measured from."""

    state: str  # its state in the network (a signal's links: the signal's now)
    tls: str  # the traffic light controlling it, or ""
    tl_index: int
    approach: dict  # lane id -> [m] from that lane's start to the link's stop line
    box: dict  # its internal lanes -> [m] from the stop line to where each starts
    crossing: float  # [m] their length


class JunctionFoes:
    """The foes of the ego's links, from the network (read once per link)."""

    def __init__(self, net) -> None:
        self.net = net
        self._chains: dict[str, tuple[tuple[str, ...], float]] = {}  # first internal lane ->
        self._link_of: dict[str, object] = {}  # internal lane -> its connection
        self._indexed: set[str] = set()  # junctions whose internal lanes are in _link_of
        self._foes: dict[str, tuple[FoeLink, ...]] = {}

    def _chain(self, via: str) -> tuple[tuple[str, ...], float]:
        """The internal lanes of a connection from its first one (a turn with an internal
        junction has two), and their length."""
        if via not in self._chains:
            lanes, lane = [via], self.net.getLane(via)
            while True:
                nxt = [c.getViaLaneID() or c.getToLane().getID() for c in lane.getOutgoing()]
                nxt = [v for v in nxt if v.startswith(":") and v not in lanes]
                if not nxt:
                    break
                lanes.append(nxt[0])
                lane = self.net.getLane(nxt[0])
            length = sum(self.net.getLane(v).getLength() for v in lanes)
            self._chains[via] = (tuple(lanes), length)
        return self._chains[via]

    def foes(self, api: ModuleType, from_lane: str, via: str) -> tuple[FoeLink, ...]:
        """The links crossing the one from ``from_lane`` through ``via``."""
        if via not in self._foes:
            self._index(self.net.getLane(from_lane).getEdge().getToNode())
            crossing = set()
            for internal in self._chain(via)[0]:
                crossing.update(api.lane.getInternalFoes(internal))
            links = {id(self._link_of[v]): self._link_of[v] for v in crossing if v in self._link_of}
            self._foes[via] = tuple(self._foe_link(c) for c in links.values())
        return self._foes[via]

    def _index(self, node) -> None:
        if node.getID() in self._indexed:
            return
        self._indexed.add(node.getID())
        for conn in node.getConnections():
            if conn.getViaLaneID():
                for internal in self._chain(conn.getViaLaneID())[0]:
                    self._link_of[internal] = conn

    def _foe_link(self, conn) -> FoeLink:
        approach: dict[str, float] = {}
        frontier = [(conn.getFromLane(), 0.0)]  # (lane, [m] from its end to the stop line)
        while frontier:
            lane, offset = frontier.pop()
            if lane.getID() in approach or offset > _APPROACH_REACH:
                continue
            approach[lane.getID()] = start = offset + lane.getLength()
            # the boxes between are left out: a foe before them is taken as that much closer
            frontier += [(b, start) for b in lane.getIncoming() if not b.getID().startswith(":")]
        lanes, crossing = self._chain(conn.getViaLaneID())
        starts = np.cumsum([0.0] + [self.net.getLane(v).getLength() for v in lanes[:-1]])
        tls = conn.getTLSID() or ""
        return FoeLink(conn.getState(), tls, conn.getTLLinkIndex() if tls else -1, approach,
                       dict(zip(lanes, starts.tolist(), strict=True)), crossing)  # fmt: skip

    def stop_lines(
        self, api: ModuleType, ego_id: str, front_s: float, speed: float, det: Detections,
        ego_length: float, params: RoadParams, reach: float, desired_speed: float,
    ) -> tuple[tuple[str, float, str, frozenset[str]], ...]:  # fmt: skip
        """(id, s [m] of the stop line, YIELD, ids of the foes it gives way to) of the
        links ahead within ``reach`` [m] of the front bumper (at ``front_s``) where the
        ego (``speed`` [m/s] now) must give way now; none while it is inside a junction
        (it has entered: no line holds it)."""
        veh = api.vehicle
        lane = veh.getLaneID(ego_id)
        if not lane or lane.startswith(":"):
            return ()
        distance = self.net.getLane(lane).getLength() - veh.getLanePosition(ego_id)
        out = []
        for approached, has_prio, _, _, via, state, _, _ in veh.getNextLinks(ego_id):
            if distance > reach or not via:
                break
            crossing = self._chain(via)[1]
            if not has_prio and state not in "rRuyY":  # signals' own stop lines elsewhere
                foes = [f for f in self.foes(api, lane, via) if _state(api, f) in _PRIORITY]
                v_max = min(desired_speed, self.net.getLane(via).getSpeed())
                ids, *vehicles = _foe_vehicles(foes, det)
                if not clear_to_cross(distance, speed, crossing, ego_length,
                                      params.junction_accel, v_max, *vehicles,
                                      params.junction_gap):  # fmt: skip
                    out.append((f"{YIELD_PREFIX}{via}", front_s + distance, YIELD,
                                frozenset(ids)))  # fmt: skip
            distance += crossing + self.net.getLane(approached).getLength()
            lane = approached
        return tuple(out)


def _state(api: ModuleType, foe: FoeLink) -> str:
    """The foe link's state now (a signal's: its colour)."""
    if not foe.tls:
        return foe.state
    return api.trafficlight.getRedYellowGreenState(foe.tls)[foe.tl_index]


def _foe_vehicles(foes: list[FoeLink], det: Detections) -> tuple:
    """(ids, and as arrays: distance of the front to the stop line, speed, crossing,
    length) of the detected vehicles on the foes' approaches or inside the box on their
    lanes."""
    ids, rows = [], []
    for i, lane in enumerate(det.lane_ids):
        front = float(det.lane_pos[i] + 0.5 * det.length[i])
        for foe in foes:
            if lane in foe.approach:
                distance = foe.approach[lane] - front
            elif lane in foe.box:
                distance = -(foe.box[lane] + front)  # < 0: inside the box
            else:
                continue
            ids.append(det.ids[i])
            rows.append((distance, float(det.speed[i]), foe.crossing, float(det.length[i])))
            break
    columns = np.array(rows, dtype=float).reshape(-1, 4).T
    return (ids, *columns)
