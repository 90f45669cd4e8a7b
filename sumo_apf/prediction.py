"""Where the perceived vehicles will be: (s, d, v) over a horizon, in the road's Frenet frame.

Modes (``planner.prediction``):

- ``none``: static, every vehicle stays where it is now (the paper's choice for the TO).
- ``cv``: constant velocity: s at its speed, d at its lateral rate (heading vs road).
- ``ca``: constant acceleration along s (a braking car stops, never reverses), d as cv.
- ``lane``: along its lane: s as cv; d relaxes to the centre of the lane it moves into
  (the neighbouring lane its lateral rate points at, else its own lane), at a rate that
  starts at its lateral rate; a car drifting within its lane returns to its centre.

The lateral rate is v sin(yaw - road heading) (small-angle Frenet, straight enough roads)
less the drift of the car's own lane in d (its centre's slope times v): where the
reference line moves over to another lane (an acceleration lane, a lane that ends) a car
keeping its lane has a rate in d that is no lane change. Its offset from its lane's
centre moves at the rest; the centre carries it along s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours
from sumo_apf.planning.speed import predict_constant_accel

MODES = ("none", "cv", "ca", "lane")
MOVING_RATE = 0.2  # [m/s] a lateral rate above this is a lane change under way ("lane")
_RETURN_TIME = 1.0  # [s] time constant of a drifting car's return to its lane's centre
_MIN_SETTLE = 0.3  # [s] bounds of the relaxation time constant (no 1/0, no endless drift)
_MAX_SETTLE = 5.0  # [s]
_MEET_ITERATIONS = 20  # [-] fixed-point steps of the meeting time (contraction v_o / v_e)


@dataclass(frozen=True)
class PredictedTraffic:
    """Arrays (n vehicles, len(t)), aligned with the Neighbours they came from."""

    t: np.ndarray  # [s] (T,) from 0
    s: np.ndarray  # [m]
    d: np.ndarray  # [m]
    v: np.ndarray  # [m/s] speed along s
    lane: np.ndarray  # [-] lane whose centre is nearest the predicted (s, d)


def lateral_rate(traffic: Neighbours, line: ReferenceLine) -> np.ndarray:
    """[m/s] d' of each vehicle: its speed times the sine of its heading off the road's."""
    if not len(traffic):
        return np.zeros(0)
    heading = np.asarray(line.heading(np.clip(traffic.s, 0.0, line.length)), float)
    return traffic.speed * np.sin(traffic.yaw - heading)


def _lane_shift(traffic: Neighbours, s: np.ndarray, layout: LaneLayout) -> np.ndarray:
    """[m] (n, T) how far each vehicle's own lane has moved in d from its s now to s
    (n, T); 0 where the lane is not there at both (it ends or has not begun: no centre
    to follow) and off the road (lane -1)."""
    lane = traffic.lane[:, None]
    s0 = np.broadcast_to(traffic.s[:, None], s.shape)
    here = (lane >= 0) & layout.has_lane(s, lane) & layout.has_lane(s0, lane)
    shift = np.asarray(layout.centre(s, lane), float) - np.asarray(layout.centre(s0, lane), float)
    return np.where(here, shift, 0.0)


def predict(
    traffic: Neighbours, t: np.ndarray, mode: str, line: ReferenceLine, layout: LaneLayout
) -> PredictedTraffic:
    """Each vehicle's (s, d, v, lane) at times ``t`` [s] under ``mode`` (see module doc)."""
    if mode not in MODES:
        raise ValueError(f"prediction mode {mode!r}: expected one of {', '.join(MODES)}")
    t = np.asarray(t, float)
    shape = (len(traffic), t.size)
    v0 = np.maximum(traffic.speed, 0.0)[:, None]
    if mode == "none" or not len(traffic):
        s = np.broadcast_to(traffic.s[:, None], shape).copy()
        d = np.broadcast_to(traffic.d[:, None], shape).copy()
        v = np.broadcast_to(v0, shape).copy()
    else:
        accel = traffic.accel if mode == "ca" else np.zeros(len(traffic))
        disp, v = predict_constant_accel(traffic.speed, accel, t)
        s = traffic.s[:, None] + disp
        # lane-relative: its lane's drift in d over the next metre is no lateral motion
        drift = _lane_shift(traffic, traffic.s[:, None] + 1.0, layout)[:, 0] * traffic.speed
        rate = lateral_rate(traffic, line) - drift
        if mode == "lane":
            d = _along_lane(traffic, rate, t, layout)
        else:
            d = traffic.d[:, None] + rate[:, None] * t[None, :]
        d += _lane_shift(traffic, s, layout)  # carried along by its lane
    lane = layout.nearest_lane(s, d) if len(traffic) else np.zeros(shape, dtype=int)
    return PredictedTraffic(t, s, d, v, np.asarray(lane).reshape(shape))


def _along_lane(
    traffic: Neighbours, rate: np.ndarray, t: np.ndarray, layout: LaneLayout
) -> np.ndarray:
    """[m] d(t) = c + (d0 - c) exp(-t / tau): c the centre of the lane it moves into;
    tau such that the initial rate is its lateral rate (a drifting car: ``_RETURN_TIME``)."""
    moving = np.abs(rate) > MOVING_RATE
    step = np.where(moving, np.sign(rate), 0.0).astype(int)
    lane = np.asarray(layout.clamp_lane(traffic.s, traffic.lane + step), int)
    centre = np.asarray(layout.centre(traffic.s, lane), float)
    offset = traffic.d - centre
    # a car past its target lane's centre (or not moving) just settles on it
    toward = moving & (offset * rate < 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        tau = np.where(toward, -offset / np.where(toward, rate, 1.0), _RETURN_TIME)
    tau = np.clip(tau, _MIN_SETTLE, _MAX_SETTLE)
    return centre[:, None] + offset[:, None] * np.exp(-t[None, :] / tau[:, None])


def meeting_time(
    gap: float, v_ego: float, v_other: float, a_other: float, mode: str, horizon: float
) -> float:
    """[s] when the ego, at v_ego [m/s], reaches a vehicle ``gap`` [m] ahead moving as
    ``mode`` predicts; capped at ``horizon`` [s] (never met: the horizon). "none": 0.

    Fixed point t = (gap + disp(t)) / v_ego: a contraction while the other is slower.
    """
    if mode == "none" or gap <= 0.0:
        return 0.0
    if v_ego <= 0.0:
        return horizon
    accel = a_other if mode == "ca" else 0.0
    t = min(gap / v_ego, horizon)
    for _ in range(_MEET_ITERATIONS):
        disp, _ = predict_constant_accel(np.array([v_other]), np.array([accel]), np.array([t]))
        t_new = min((gap + float(disp[0, 0])) / v_ego, horizon)
        if abs(t_new - t) < 1e-6:
            return t_new
        t = t_new
    return t
