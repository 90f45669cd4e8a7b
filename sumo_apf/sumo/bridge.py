"""The one boundary between SUMO's conventions and the package's.

SUMO: a vehicle's position is its front bumper's centre and its angle is the
navigation angle in degrees, clockwise from north. Package: positions are the
centre of gravity (ego) or the footprint's centre (others), yaw in rad,
counter-clockwise from +x.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from types import ModuleType

import numpy as np

from sumo_apf.config import VehicleParams
from sumo_apf.errors import InputError
from sumo_apf.perception import Detections

# moveToXY's keepRoute bits: 1 maps the vehicle onto the nearest lane of its own route
# (SUMO knows its lane, leader, next light); 2 keeps the exact position given. Without
# bit 2 SUMO (no sublane model) puts the front bumper on the centre line of that lane:
# what every other vehicle sees jumps a lane width in the middle of a lane change, and a
# front bumper past the end of an acceleration lane lands on the main road's lane beside
# it (measured on SUMO's ramp: 3 m; with bit 2 it is off every lane there instead, see
# write_ego). An edge/lane hint does not help: with bit 1 SUMO uses it only among the
# lanes of the edge it already chose as nearest, never on a junction's internal lane.
KEEP_ROUTE_NEAREST_LANE = 1
KEEP_ROUTE_EXACT = 1 | 2
_REROUTING_PERIOD = "device.rerouting.period"


def nav_angle_to_yaw(angle_deg):
    """[rad] yaw CCW from +x of SUMO's navigation angle [deg] (CW from north)."""
    return np.arctan2(np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg)))


def yaw_to_nav_angle(yaw):
    """[deg] SUMO navigation angle in [0, 360) of yaw [rad]."""
    return np.mod(90.0 - np.degrees(yaw), 360.0)


def front_to_point(x_front, y_front, yaw, distance):
    """Point ``distance`` [m] behind the front bumper along the heading."""
    return x_front - distance * np.cos(yaw), y_front - distance * np.sin(yaw)


@dataclass(frozen=True)
class EgoPose:
    x: float  # [m] centre of gravity
    y: float
    yaw: float  # [rad]
    speed: float  # [m/s]


@dataclass(frozen=True)
class SumoVType:
    """What the ego's SUMO vehicle type says about it."""

    type_id: str
    vclass: str
    length: float  # [m]
    width: float  # [m]

    def summary(self, used: VehicleParams) -> dict:
        return {
            "sumo_vtype": self.type_id, "vclass": self.vclass, "length_m": used.length,
            "width_m": used.width, "wheelbase_m": used.lf + used.lr,
            "front_overhang_m": used.front_overhang,
            "other_parameters": "configuration (vehicle.*)",
        }  # fmt: skip


# SUMO vehicle classes the stack drives (a car's dynamics): no rail, two-wheelers, ships
CAR_LIKE = frozenset((
    "passenger", "private", "taxi", "bus", "coach", "delivery", "truck", "trailer",
    "evehicle", "emergency", "authority", "army", "vip", "hov", "custom1", "custom2",
))  # fmt: skip
ROAD_VEHICLES = "road vehicles only: cars, vans, buses, trucks"


def sized_like(vehicle: VehicleParams, vtype: SumoVType, ego_id: str) -> VehicleParams:
    """The configured plant with the SUMO vehicle's length and width (the ego is the
    vehicle SUMO's traffic sees). The body's change of length is shared between the two
    overhangs (the axles stay where the plant has them, centred in a longer or shorter
    body); a body too short for the wheelbase is refused, and so is a vehicle of a class
    the stack does not drive (a train driven so ran along its rails as a car)."""
    if vtype.vclass not in CAR_LIKE:
        raise InputError(f"ego '{ego_id}' is of vClass '{vtype.vclass}', which the stack "
                         f"does not drive ({ROAD_VEHICLES})")  # fmt: skip
    wheelbase = vehicle.lf + vehicle.lr
    if vtype.length <= wheelbase:
        raise InputError(
            f"ego '{ego_id}': SUMO length {vtype.length:.2f} m is not longer than the plant's "
            f"wheelbase {wheelbase:.2f} m (vehicle.lf + vehicle.lr)"
        )
    overhang = vehicle.front_overhang + 0.5 * (vtype.length - vehicle.length)
    overhang = min(max(overhang, 0.0), vtype.length - wheelbase)
    return dataclasses.replace(
        vehicle, length=vtype.length, width=vtype.width, front_overhang=overhang
    )


class SumoBridge:
    """Reads the ego and its neighbours from SUMO and writes the ego back."""

    def __init__(
        self, api: ModuleType, ego_id: str, vehicle: VehicleParams, perception_range: float
    ) -> None:
        self.api = api
        self.ego_id = ego_id
        self.vehicle = vehicle
        self.perception_range = perception_range
        self._rerouting_period: str | None = None  # the device's, while switched off
        tc = api.constants
        self._vars = (
            tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION,
            tc.VAR_LENGTH, tc.VAR_WIDTH, tc.VAR_LANE_ID, tc.VAR_LANEPOSITION,
        )  # fmt: skip
        self._context_domain = tc.CMD_GET_VEHICLE_VARIABLE

    def route_ahead(self, last: str) -> float:
        """[m] from the ego's front bumper to the end of its route's edge ``last``, along
        its route."""
        end = self.api.lane.getLength(f"{last}_0")
        return float(self.api.vehicle.getDrivingDistance(self.ego_id, last, end))

    def subscribe(self) -> None:
        """Read the vehicles within the perception range of the ego every step."""
        self.api.vehicle.subscribeContext(
            self.ego_id, self._context_domain, self.perception_range, list(self._vars)
        )

    def unsubscribe(self) -> None:
        self.api.vehicle.unsubscribeContext(
            self.ego_id, self._context_domain, self.perception_range
        )

    def next_signals(self, front_s: float, reach: float) -> tuple[tuple[str, float, str], ...]:
        """(id, s [m] of the stop line, SUMO link state) of the traffic lights on the ego's
        route within ``reach`` [m] of its front bumper (at ``front_s`` [m] along s)."""
        out = []
        for tls, index, distance, state in self.api.vehicle.getNextTLS(self.ego_id):
            if distance > reach:
                break
            out.append((f"{tls}:{index}", front_s + float(distance), str(state)))
        return tuple(out)

    def own_speed(self, route_limit: float) -> tuple[float, float]:
        """([m/s] desired speed, [-] speed factor) of the ego as SUMO would drive it: its
        speedFactor times the route's fastest limit, within its vType's maxSpeed."""
        veh = self.api.vehicle
        factor = float(veh.getSpeedFactor(self.ego_id))
        limit = route_limit if route_limit > 0 else math.inf
        return min(float(veh.getMaxSpeed(self.ego_id)), limit * factor), factor

    def ego_vtype(self) -> SumoVType:
        veh = self.api.vehicle
        return SumoVType(
            veh.getTypeID(self.ego_id), veh.getVehicleClass(self.ego_id),
            float(veh.getLength(self.ego_id)), float(veh.getWidth(self.ego_id)),
        )  # fmt: skip

    def take_control(self) -> None:
        """Switch off SUMO's speed and lane-change control of the ego; give it our size."""
        veh = self.api.vehicle
        veh.setSpeedMode(self.ego_id, 0)
        veh.setLaneChangeMode(self.ego_id, 0)
        veh.setLength(self.ego_id, self.vehicle.length)
        veh.setWidth(self.ego_id, self.vehicle.width)

    def give_back(self) -> None:
        """SUMO drives the vehicle again: its default speed and lane-change modes and its
        own car-following speed (the size we gave it stays)."""
        veh = self.api.vehicle
        veh.setSpeedMode(self.ego_id, 31)
        veh.setLaneChangeMode(self.ego_id, 1621)
        veh.setSpeed(self.ego_id, -1.0)

    def pin_route(self) -> None:
        """Switch off the ego's rerouting device's periodic rerouting: the run drives the
        route it took over (its geometry is built once). ``unpin_route`` undoes it."""
        veh = self.api.vehicle
        if veh.getParameter(self.ego_id, "has.rerouting.device") == "true":
            self._rerouting_period = veh.getParameter(self.ego_id, _REROUTING_PERIOD)
            veh.setParameter(self.ego_id, _REROUTING_PERIOD, "0")

    def unpin_route(self) -> None:
        if self._rerouting_period is not None:
            self.api.vehicle.setParameter(self.ego_id, _REROUTING_PERIOD, self._rerouting_period)
            self._rerouting_period = None

    def rerouted(self, route: tuple[str, ...]) -> bool:
        """Whether SUMO's route for the ego no longer begins with ``route`` (a rerouter,
        a taxi dispatch: then SUMO had the ego's junction links, and so the drivers that
        give way to it, on another route than the one it drives). One that only goes on
        past its end (racing's rerouters send cars round again) is the same route."""
        return self.api.vehicle.getRoute(self.ego_id)[: len(route)] != route

    def restore_route(self, route: tuple[str, ...]) -> tuple[str, ...] | None:
        """Give SUMO ``route`` back from the ego's edge on: SUMO's route then (the edges
        passed stay in it, so its route index is ``route``'s too), None while the ego is
        on an edge off it (inside a junction: try again next step)."""
        veh = self.api.vehicle
        k = veh.getRouteIndex(self.ego_id)
        if not 0 <= k < len(route) or veh.getRoadID(self.ego_id) != route[k]:
            return None
        veh.setRoute(self.ego_id, route[k:])
        return tuple(veh.getRoute(self.ego_id))

    def ego_pose(self) -> EgoPose:
        """The ego as SUMO placed it (used once, at departure)."""
        veh = self.api.vehicle
        xf, yf = veh.getPosition(self.ego_id)
        yaw = float(nav_angle_to_yaw(veh.getAngle(self.ego_id)))
        x, y = front_to_point(xf, yf, yaw, self.vehicle.cg_to_front)
        return EgoPose(float(x), float(y), yaw, float(veh.getSpeed(self.ego_id)))

    def front_bumper(self, x: float, y: float, yaw: float) -> tuple[float, float]:
        """[m] the front bumper's centre (SUMO's vehicle position) of the CG at x, y."""
        front = self.vehicle.cg_to_front
        return x + front * math.cos(yaw), y + front * math.sin(yaw)

    def write_ego(self, x: float, y: float, yaw: float, speed: float, exact: bool = True) -> None:
        """Place the ego (CG at x, y) for SUMO's next step; SUMO's traffic reacts to it.

        ``exact``: at the given position (``KEEP_ROUTE_EXACT``). False, for a front bumper
        off the road (past the end of an ending lane): there SUMO would take the vehicle
        off every lane, out of its neighbours' view and with an empty context subscription
        of its own, so it is mapped onto the nearest lane of its route instead.
        """
        xf, yf = self.front_bumper(x, y, yaw)
        veh = self.api.vehicle
        veh.setSpeed(self.ego_id, max(speed, 0.0))
        keep = KEEP_ROUTE_EXACT if exact else KEEP_ROUTE_NEAREST_LANE
        veh.moveToXY(self.ego_id, "", -1, xf, yf, float(yaw_to_nav_angle(yaw)), keep)

    def detections(self) -> Detections:
        """The vehicles within the perception range, in the package's conventions (the
        footprint's centre, yaw), with the SUMO lane each is on and its position there
        (``perception.place_on_road`` puts them in the ego's Frenet frame)."""
        results = self.api.vehicle.getContextSubscriptionResults(self.ego_id)
        # Sorted: SUMO's order is not reproducible, and the QPs' row order follows it.
        ids = tuple(sorted(v for v in results if v != self.ego_id))
        if not ids:
            return Detections.empty()
        pos_v, ang_v, spd_v, acc_v, len_v, wid_v, lane_v, lpos_v = self._vars
        rows = [results[v] for v in ids]
        # One pass over the vehicles into one (n, 8) array; then whole-array maths.
        table = np.array(
            [(*r[pos_v][:2], r[ang_v], r[spd_v], r[acc_v], r[len_v], r[wid_v], r[lpos_v])
             for r in rows],
            dtype=float,
        )  # fmt: skip
        yaw = nav_angle_to_yaw(table[:, 2])
        length = table[:, 5].copy()
        x, y = front_to_point(table[:, 0], table[:, 1], yaw, 0.5 * length)
        # The lane position of the front bumper, moved to the footprint's centre
        return Detections(
            ids, x, y, yaw, table[:, 3].copy(), table[:, 4].copy(), length,
            table[:, 6].copy(), tuple(r[lane_v] for r in rows), table[:, 7] - 0.5 * length,
        )  # fmt: skip
