"""Honest outcomes: has the ego left the road or lost control? (issue 12)

A run whose ego leaves the road or spins has failed, however it goes on: the planner
and tracker were not meant for either, and the figures after it describe a wreck. The
run loop feeds ``OutcomeMonitor.update`` once per tick with plain floats and ends the run
with ``"status": "failed"`` and ``"ended_by"`` set to the reason it returns; the
monitor's ``event`` says where and when (``summary["failure"] = event.to_dict()``).

Rules (``OutcomeParams``, units SI)::

    left the road:  off_road_distance > 2 off_road_lane_share half_lane_width
                    (the CG outside every lane by more than half a lane by default)
                    for longer than off_road_time
    lost control:   |r|    > mu g / v_b + yaw_rate_margin,         or
                    |beta| > l_r mu g / v_b^2 + side_slip_limit,   v_b = max(v, speed_floor)
                    for longer than control_time
    stuck:          speed < stuck_speed for longer than stuck_time (SUMO's time to
                    teleport; the vehicle is given back to SUMO, which may move it on)

Why these bounds: the tyres bound the lateral acceleration v r of steady cornering by
mu g, so |r| <= mu g / v; the rear axle's kinematics give beta = l_r r / v - alpha_r, so
a car whose rear tyres are not past their force peak has |beta| <= l_r mu g / v^2 +
alpha_peak. Past the peak the rear's force falls as its slip grows and the car spins.
The margins (see ``OutcomeParams``) keep recovered slides and fast steering inside.

"How long" is the time since the first tick of an unbroken run of ticks that broke the
rule; a tick within the rule resets it. The first rule to trip is latched.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sumo_apf.config import GRAVITY, OutcomeParams, VehicleParams

LEFT_ROAD = "left the road"
LOST_CONTROL = "lost control"
STUCK = "stuck"
WRECK_ENDINGS = (LEFT_ROAD, LOST_CONTROL)  # a wreck SUMO cannot drive on from: removed
FAILURE_ENDINGS = (*WRECK_ENDINGS, STUCK)  # ended_by values of a run with status "failed"
_EPS_T = 1e-9  # [s] tolerance on "longer than" (clock sums of plant steps)


@dataclass(frozen=True)
class OutcomeEvent:
    """Where and when a run failed; ``value`` broke ``threshold`` from ``since_t`` to ``t``."""

    reason: str  # LEFT_ROAD, LOST_CONTROL or STUCK
    # "off_road_distance" [m], "yaw_rate" [rad/s], "side_slip" [rad] or "standstill" [s]
    quantity: str
    unit: str  # unit of value and threshold: "m", "rad/s", "rad" or "s"
    value: float  # |quantity| at t
    threshold: float  # its bound at t (speed-dependent for the control bounds)
    t: float  # [s] simulation time the run failed
    x: float  # [m] CG, world, at t
    y: float  # [m]
    s: float  # [m] along the reference line, at t
    speed: float  # [m/s] at t
    since_t: float  # [s] first tick of the unbroken run of ticks that broke the rule
    since_x: float  # [m] CG there
    since_y: float  # [m]
    since_s: float  # [m]
    sustain: float  # [s] how long the rule had to be broken (off_road_time / control_time)

    @property
    def duration(self) -> float:
        """[s] how long the rule was broken when the run failed."""
        return self.t - self.since_t

    def to_dict(self) -> dict:
        """The summary's ``failure`` entry (keys with their units, like the summary's)."""
        return {
            "reason": self.reason, "quantity": self.quantity, "unit": self.unit,
            "value": self.value, "threshold": self.threshold, "t_s": self.t, "x_m": self.x,
            "y_m": self.y, "s_m": self.s, "speed_mps": self.speed, "since_t_s": self.since_t,
            "since_x_m": self.since_x, "since_y_m": self.since_y, "since_s_m": self.since_s,
            "duration_s": self.duration, "sustain_s": self.sustain,
        }  # fmt: skip


@dataclass
class _Onset:
    t: float
    x: float
    y: float
    s: float


class OutcomeMonitor:
    """Watches one ego tick by tick; ``update`` returns None or the failure's reason."""

    def __init__(
        self, params: OutcomeParams, vehicle: VehicleParams, check_control: bool = True
    ) -> None:
        """``check_control`` False: only the off-road rule (an ego SUMO drives has no
        plant; its yaw rate from heading differences jumps at junctions)."""
        if not params.speed_floor > 0:
            raise ValueError(f"outcome.speed_floor = {params.speed_floor}: expected > 0")
        if not vehicle.friction > 0:
            raise ValueError(f"vehicle.friction = {vehicle.friction}: expected > 0")
        self.params = params
        self.check_control = check_control
        self._mu_g = vehicle.friction * GRAVITY  # [m/s^2]
        self._lr = vehicle.lr  # [m]
        self._off_road: _Onset | None = None
        self._control: _Onset | None = None
        self._standing: _Onset | None = None
        self._event: OutcomeEvent | None = None

    @property
    def event(self) -> OutcomeEvent | None:
        """The failure, once ``update`` has returned a reason; None before."""
        return self._event

    def figures(self) -> dict | None:
        """``event.to_dict()``, or None while the run has not failed."""
        return self._event.to_dict() if self._event is not None else None

    def yaw_rate_limit(self, speed: float) -> float:
        """[rad/s] |r| above this breaks the control rule at ``speed`` [m/s]."""
        v = max(speed, self.params.speed_floor)
        return self._mu_g / v + self.params.yaw_rate_margin

    def side_slip_limit(self, speed: float) -> float:
        """[rad] |beta| above this breaks the control rule at ``speed`` [m/s]."""
        v = max(speed, self.params.speed_floor)
        return self._lr * self._mu_g / (v * v) + self.params.side_slip_limit

    def update(
        self,
        t: float,
        x: float,
        y: float,
        s: float,
        off_road_distance: float,
        half_lane_width: float,
        yaw_rate: float,
        side_slip: float,
        speed: float,
    ) -> str | None:
        """One tick: t [s] simulation time; x, y [m] CG (world); s [m] along the reference;
        off_road_distance [m] how far the CG lies outside the nearest lane's edge (0 on a
        lane; inf if no lane is known there); half_lane_width [m] that lane's half width;
        yaw_rate [rad/s]; side_slip [rad] beta = atan2(vy, vx); speed [m/s].

        Returns LEFT_ROAD, LOST_CONTROL or STUCK once a rule has been broken for longer
        than its time (and on every later call), else None.
        """
        if self._event is not None:
            return self._event.reason
        values = (t, x, y, s, half_lane_width, yaw_rate, side_slip, speed)
        if not all(math.isfinite(v) for v in values) or math.isnan(off_road_distance):
            raise ValueError(
                f"OutcomeMonitor.update: non-finite input at t = {t} s "
                f"(off_road_distance {off_road_distance}, half_lane_width {half_lane_width}, "
                f"yaw_rate {yaw_rate}, side_slip {side_slip}, speed {speed})"
            )
        p = self.params
        here = _Onset(t, x, y, s)

        off_limit = 2.0 * p.off_road_lane_share * half_lane_width
        if off_road_distance > off_limit:
            self._off_road = self._off_road or here
            if t - self._off_road.t > p.off_road_time + _EPS_T:
                return self._fail(
                    LEFT_ROAD, "off_road_distance", "m", off_road_distance, off_limit, here,
                    speed, self._off_road, p.off_road_time,
                )  # fmt: skip
        else:
            self._off_road = None

        if not self.check_control:
            return None
        if speed < p.stuck_speed:
            self._standing = self._standing or here
            stood = t - self._standing.t
            if stood > p.stuck_time + _EPS_T:
                return self._fail(STUCK, "standstill", "s", stood, p.stuck_time, here, speed,
                                  self._standing, p.stuck_time)  # fmt: skip
        else:
            self._standing = None
        r_limit, b_limit = self.yaw_rate_limit(speed), self.side_slip_limit(speed)
        r_ratio, b_ratio = abs(yaw_rate) / r_limit, abs(side_slip) / b_limit
        if r_ratio > 1.0 or b_ratio > 1.0:
            self._control = self._control or here
            if t - self._control.t > p.control_time + _EPS_T:
                if b_ratio >= r_ratio:  # name the bound broken by the larger share
                    what = ("side_slip", "rad", abs(side_slip), b_limit)
                else:
                    what = ("yaw_rate", "rad/s", abs(yaw_rate), r_limit)
                return self._fail(LOST_CONTROL, *what, here, speed, self._control,
                                  p.control_time)  # fmt: skip
        else:
            self._control = None
        return None

    def _fail(self, reason, quantity, unit, value, threshold, here, speed, onset, sustain):
        self._event = OutcomeEvent(
            reason=reason, quantity=quantity, unit=unit, value=float(value),
            threshold=float(threshold), t=here.t, x=here.x, y=here.y, s=here.s,
            speed=float(speed), since_t=onset.t, since_x=onset.x, since_y=onset.y,
            since_s=onset.s, sustain=sustain,
        )  # fmt: skip
        return reason


def describe(summary: dict) -> str:
    """One line for a failed run's summary: the reason, where and when, and the figure.

    E.g. ``lost control at t = 12.34 s, s = 234.5 m (x = 210.1, y = -3.2 m): side slip
    0.612 rad (35.1 deg) > 0.182 rad for 0.35 s since t = 11.99 s, s = 228.0 m``.
    """
    reason = summary.get("ended_by") or "failed"
    f = summary.get("failure")
    if not isinstance(f, dict):
        return str(reason)

    def num(key: str) -> float:  # JSON null (an infinite distance) or absent -> inf / NaN
        v = f.get(key)
        return (
            float(v) if isinstance(v, int | float) else (math.inf if key == "value" else math.nan)
        )

    name = str(f.get("quantity", "")).replace("_", " ")
    unit = f.get("unit", "")
    value = num("value")
    figure = f"{name} {value:.3g} {unit}"
    if unit == "rad":
        figure += f" ({math.degrees(value):.1f} deg)"
    return (
        f"{reason} at t = {num('t_s'):.2f} s, s = {num('s_m'):.1f} m "
        f"(x = {num('x_m'):.1f}, y = {num('y_m'):.1f} m): {figure} > {num('threshold'):.3g} "
        f"{unit} for {num('duration_s'):.2f} s since t = {num('since_t_s'):.2f} s, "
        f"s = {num('since_s_m'):.1f} m"
    )
