"""Emergency braking below the planner (an AEB layer; not in the paper).

Every tracker tick, each vehicle ahead whose footprint overlaps the ego's path (its d
range, ``Neighbours.d_lo`` to ``d_hi``, within half the ego's width plus a margin of the
d the ego's plan has where the vehicle is: a car the planned lane change passes is not
in the way) is checked: the
deceleration that stops the closing before the gap falls to ``stop_gap``,

    a_req = (v - v_o)^2 / (2 (gap - stop_gap))    (closing, v > v_o),

and the time to collision gap / (v - v_o). When a_req exceeds what the planner brakes
comfortably (``trigger_decel``) or the TTC falls below ``trigger_ttc``, the layer takes
the longitudinal command and brakes at the friction limit; it lets go when a_req is back
below ``release_decel`` and the TTC above the trigger, or the ego has stopped. The
planner's speed QPs brake up to 3-5 m/s^2; a stopped car appearing close at speed needs
more, and without this layer the ego eased off at ~3 m/s^2 and hit it.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_apf.config import GRAVITY, EmergencyParams, VehicleParams
from sumo_apf.geometry import PLAIN_FLOAT_MAX
from sumo_apf.perception import Neighbours


class EmergencyBrake:
    def __init__(self, params: EmergencyParams, vehicle: VehicleParams) -> None:
        self.params = params
        self.vehicle = vehicle
        # [N] the friction limit of the whole car, within the brakes' own limit
        self.brake_force = min(vehicle.max_brake_force, vehicle.friction * GRAVITY * vehicle.mass)
        self.active = False
        self.activations = 0  # [-] times the layer took over
        self.events: list[dict] = []
        # (traffic, path s, path d) -> (in-path mask, rear bumper s): both stay the same
        # from one plan to the next, while the tracker ticks several times
        self._plan_key: tuple | None = None
        self._plan_parts: tuple[np.ndarray, np.ndarray] | None = None

    def required_decel(
        self, s: float, d: float, speed: float, traffic: Neighbours, path=None
    ) -> tuple[float, float, str]:
        """(a_req [m/s^2], TTC [s], id) of the most demanding vehicle ahead in the ego's path;
        (0, inf, "") when nothing ahead is closing. ``path``: (s, d) arrays of the plan
        (None: the ego keeps its d)."""
        if not len(traffic):
            return 0.0, math.inf, ""
        v = self.vehicle
        in_path, rear = self._in_path(d, traffic, path)
        if len(traffic) <= PLAIN_FLOAT_MAX:
            return self._most_demanding(s, speed, traffic, in_path, rear)
        gap = rear - (s + v.cg_to_front)
        closing = speed - traffic.speed
        sel = in_path & (gap > -0.5 * v.length) & (closing > 0.0)
        if not np.any(sel):
            return 0.0, math.inf, ""
        p = self.params
        room = np.maximum(gap[sel] - p.stop_gap, 0.01)
        a_req = closing[sel] ** 2 / (2.0 * room)
        ttc = np.maximum(gap[sel], 0.0) / closing[sel]
        k = int(np.argmax(a_req))
        return float(a_req[k]), float(np.min(ttc)), traffic.ids[int(np.flatnonzero(sel)[k])]

    def _most_demanding(
        self, s: float, speed: float, traffic: Neighbours, in_path: np.ndarray, rear: np.ndarray
    ) -> tuple[float, float, str]:
        """``required_decel`` for a tick's few vehicles in plain floats: the same
        arithmetic, the first of equal demands (np.argmax's)."""
        v, p = self.vehicle, self.params
        front, overlap = s + v.cg_to_front, -0.5 * v.length
        a_best, ttc_min, who = -1.0, math.inf, ""
        for i, inside, r, other in zip(
            range(len(rear)), in_path.tolist(), rear.tolist(), traffic.speed.tolist(), strict=True
        ):
            gap, closing = r - front, speed - other
            if not (inside and gap > overlap and closing > 0.0):
                continue
            a_req = closing * closing / (2.0 * max(gap - p.stop_gap, 0.01))
            ttc_min = min(ttc_min, max(gap, 0.0) / closing)
            if a_req > a_best:
                a_best, who = a_req, traffic.ids[i]
        return (a_best, ttc_min, who) if a_best >= 0.0 else (0.0, math.inf, "")

    def _in_path(self, d: float, traffic: Neighbours, path) -> tuple[np.ndarray, np.ndarray]:
        """(which vehicles overlap the ego's path, their rear bumpers' s [m])."""
        key = self._plan_key
        if (
            path is not None
            and key is not None
            and (key[0] is traffic and key[1] is path[0] and key[2] is path[1])
        ):
            return self._plan_parts
        reach = 0.5 * self.vehicle.width + self.params.lateral_margin
        d_there = d if path is None else np.interp(traffic.s, path[0], path[1])
        in_path = (traffic.d_lo < d_there + reach) & (traffic.d_hi > d_there - reach)
        parts = (in_path, traffic.s - 0.5 * traffic.length)
        if path is not None:  # held (not copied): the objects are the key
            self._plan_key, self._plan_parts = (traffic, path[0], path[1]), parts
        return parts

    def update(
        self, t: float, s: float, d: float, speed: float, traffic: Neighbours, path=None
    ) -> bool:
        """Whether the layer brakes this tick (and the activation bookkeeping)."""
        p = self.params
        a_req, ttc, who = self.required_decel(s, d, speed, traffic, path)
        if not self.active:
            if a_req > p.trigger_decel or ttc < p.trigger_ttc:
                self.active = True
                self.activations += 1
                self.events.append({"t": t, "s": s, "speed_mps": speed, "other": who,
                                    "required_decel_mps2": a_req, "ttc_s": ttc})  # fmt: skip
        elif speed < p.stop_speed or (a_req < p.release_decel and ttc > p.trigger_ttc):
            self.active = False
        return self.active
