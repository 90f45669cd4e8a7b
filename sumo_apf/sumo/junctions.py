"""Right of way at junctions: the stop lines where the ego must give way now.

For each link on the ego's route ahead without right of way (SUMO's ``getNextLinks``:
a minor road's, a permissive turn's, a stop sign's, any link of a right-before-left
junction), the lanes with right of way over it are SUMO's own answer from the
junction's logic (``lane.getFoes``: incoming lanes, and the internal lanes where turning
cars wait inside the box). The vehicles on such a lane's approach (the lane and those
before it, within ``_APPROACH_REACH``) or inside the box on its links that cross the
ego's go to ``junction_gaps.clear_to_cross``; at a signal a lane whose links all show
red now is no foe. A merge into the ego's lane approached fast (a motorway's lanes, an
on-ramp) is left to the feeders, placed in that lane where they enter. A link that is
not clear is a stop line (``road_hazards.YIELD``), which ``SignalPolicy`` treats like an
amber light.

SUMO's own verdict on the link (getNextLinks' isOpen) is not used: it asks whether a car
arriving now at the speed limit may go, and an ego that had slowed for the line and was
let in at 3 m/s made five cars of a platoon on the major road brake at 8-9 m/s^2.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType

import numpy as np

from sumo_apf.config import RoadParams
from sumo_apf.perception import Detections
from sumo_apf.planning.junction_gaps import clear_to_cross
from sumo_apf.planning.road_hazards import RED_STATES, YIELD, YIELD_PREFIX
from sumo_apf.sumo.network import via_lanes

_APPROACH_REACH = 150.0  # [m] a foe's approach is followed back this far from its stop line
_FREE_MERGE_SPEED = 60.0 / 3.6  # [m/s] a merge approached on a faster lane is driven fast


@dataclass(frozen=True)
class FoeLane:
    """A lane with right of way over the ego's link, with where its vehicles are measured
    from."""

    lane: str
    signalised: bool  # its links are a traffic light's (no foe while all show red)
    approach: dict  # lane id -> [m] from that lane's start to the foe's stop line
    box: dict  # internal lanes its links cross the ego's on -> [m] from the line to their start
    crossing: float  # [m] the longest of those links through the box


class JunctionFoes:
    """The lanes with right of way over the ego's links (read once per link)."""

    def __init__(self, net) -> None:
        self.net = net
        self._chains: dict[str, tuple[tuple[str, ...], float]] = {}  # first internal lane ->
        self._foes: dict[str, tuple[FoeLane, ...]] = {}

    def _chain(self, via: str) -> tuple[tuple[str, ...], float]:
        """``network.via_lanes`` of ``via``, and their length."""
        if via not in self._chains:
            lanes = tuple(via_lanes(self.net, via))
            self._chains[via] = (lanes, sum(self.net.getLane(v).getLength() for v in lanes))
        return self._chains[via]

    def foes(self, api: ModuleType, edge_lane: str, to_lane: str, via: str) -> tuple[FoeLane, ...]:
        """The lanes with right of way over the link through ``via`` into ``to_lane`` from
        a lane of ``edge_lane``'s edge (SUMO's next links follow the lanes the route needs:
        the one the ego is on may be another)."""
        if via not in self._foes:
            lanes = self.net.getLane(edge_lane).getEdge().getLanes()
            from_lane = next((ln.getID() for ln in lanes for c in ln.getOutgoing()
                              if c.getViaLaneID() == via), None)  # fmt: skip
            crossing, foes, merging = set(), {}, ""  # none known: as before this test existed
            try:
                for internal in self._chain(via)[0]:
                    crossing.update(api.lane.getInternalFoes(internal))
                if from_lane is not None:
                    foes = dict.fromkeys(api.lane.getFoes(from_lane, to_lane))  # once each
                    # a merge approached fast (a motorway's lanes, an on-ramp) is the
                    # feeders' to handle (SUMO's ramp: its box is limited to 50 km/h)
                    if self.net.getLane(from_lane).getSpeed() > _FREE_MERGE_SPEED:
                        merging = to_lane
            except api.TraCIException:  # SUMO knows no such link
                pass
            lanes = (self._foe_lane(lane, crossing, merging) for lane in foes)
            self._foes[via] = tuple(f for f in lanes if f is not None)
        return self._foes[via]

    def _foe_lane(self, lane_id: str, crossing: set, merging: str) -> FoeLane | None:
        """The foe lane ``lane_id`` with the links of it that cross the ego's (``crossing``:
        the internal lanes that do), but those into ``merging`` (the ego's lane after a
        merge approached fast, or ""); None if it has none. A fast merge is no stop line:
        its cars are feeders, placed in the ego's lane where they enter, and followed (on
        SUMO's ramp, where the main road's link is the minor one, cars at 28 m/s braked
        for a queue standing at the merge and one spun). A turn into a road is given way
        at."""
        lane = self.net.getLane(lane_id)
        if lane_id.startswith(":"):  # a turning car's waiting place inside the box
            if merging in {c.getToLane().getID() for c in lane.getOutgoing()}:
                return None
            return FoeLane(lane_id, False, {}, {lane_id: 0.0}, lane.getLength())
        box, longest, signalised = {}, 0.0, False
        for conn in lane.getOutgoing():
            signalised |= bool(conn.getTLSID())
            if not conn.getViaLaneID() or conn.getToLane().getID() == merging:
                continue
            lanes, length = self._chain(conn.getViaLaneID())
            if crossing.isdisjoint(lanes):
                continue  # a link of the lane that does not cross the ego's
            longest = max(longest, length)
            starts = np.cumsum([0.0] + [self.net.getLane(v).getLength() for v in lanes[:-1]])
            box.update(zip(lanes, starts.tolist(), strict=True))
        approach: dict[str, float] = {}
        frontier = [(lane, 0.0)]  # (lane, [m] from its end to the stop line)
        while frontier:
            ln, offset = frontier.pop()
            if ln.getID() in approach or offset > _APPROACH_REACH:
                continue
            approach[ln.getID()] = start = offset + ln.getLength()
            # the boxes between are left out: a foe before them is taken as that much closer
            frontier += [(b, start) for b in ln.getIncoming() if not b.getID().startswith(":")]
        if not box:
            return None
        return FoeLane(lane_id, signalised, approach, box, longest)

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
                foes = [f for f in self.foes(api, lane, approached, via) if _active(api, f)]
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


def _active(api: ModuleType, foe: FoeLane) -> bool:
    """Whether the foe lane's traffic may move now (at a signal: not all red)."""
    if not foe.signalised:
        return True
    return any(link[5] not in RED_STATES for link in api.lane.getLinks(foe.lane))


def _foe_vehicles(foes: list[FoeLane], det: Detections) -> tuple:
    """(ids, and as arrays: distance of the front to the stop line, speed, crossing,
    length) of the detected vehicles on the foes' approaches or inside the box on their
    links."""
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
