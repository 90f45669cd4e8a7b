"""The speed the road allows ahead: lane limits and curves, approached in time.

Per lane, on a 1 m grid of the reference line's s:

    v_road(s) = min(limit(s) * speed_limit_factor, sqrt(a_lat / |kappa(s)|),
                    steer_rate_share * max_steer_rate / (L |dkappa/ds|))

The last term is the steering's own limit: following a curvature that changes at
dkappa/ds takes a road-wheel rate of about L v dkappa/ds; entering an urban junction's
5 m-radius turn faster than the steering can wind on left the ego 0.8 m wide of it.
Then a backward pass, v(s) <= sqrt(v(s + ds)^2 + 2 a_dec ds), so that at any s the cap
already allows for every slower stretch ahead at the anticipation deceleration a_dec.
The planners take min(desired speed, v(s_ego)) as the speed they aim for, and cap their
reference's speeds by v along it, so a 90 deg turn or a tight ramp is entered at the speed
it allows and the braking for it starts early enough.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_apf.config import RoadParams, VehicleParams
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine

_SPACING = 1.0  # [m] grid of the profile: finer than any curve that matters to a car
_CURVATURE_WINDOW = 5  # [-] grid points: the cap uses the peak curvature within +-this


def steerable_curvature(vehicle: VehicleParams, params: RoadParams) -> float:
    """[1/m] the tightest curvature a path is built with: a share of the car's turn."""
    return params.steer_curvature_share * math.tan(vehicle.max_steer) / vehicle.wheelbase


def _window_max(a: np.ndarray) -> np.ndarray:
    """Each row of ``a`` (n_s, n_lanes) the largest within +-_CURVATURE_WINDOW rows."""
    w = _CURVATURE_WINDOW
    padded = np.pad(a, ((w, w), (0, 0)), mode="edge")
    return np.lib.stride_tricks.sliding_window_view(padded, 2 * w + 1, axis=0).max(axis=-1)


class RoadSpeed:
    def __init__(
        self,
        line: ReferenceLine,
        layout: LaneLayout,
        params: RoadParams,
        vehicle: VehicleParams | None = None,
    ) -> None:
        vehicle = vehicle if vehicle is not None else VehicleParams()
        self.params = params
        s = np.arange(0.0, line.length + _SPACING, _SPACING)
        s[-1] = min(s[-1], line.length)
        kappa = line.curvature(s)
        lanes = np.arange(layout.max_lanes)
        # lane k's own curvature: |kappa| / (1 - kappa d_k), with d_k its offset and kappa
        # signed (> 0 turning left): the lanes on a bend's inside bend tighter
        d = layout.centre(s[:, None], lanes[None, :])
        lane_kappa = np.abs(kappa[:, None]) / np.maximum(1.0 - kappa[:, None] * d, 0.2)
        # A car's footprint spans a few metres: the cap holds over the whole bend
        lane_kappa = _window_max(lane_kappa)
        curve = np.sqrt(params.max_lateral_accel / np.maximum(lane_kappa, 1e-9))
        # |dkappa/ds| over the same window: the steering must wind on over a bend's entry
        rate = _window_max(np.abs(np.gradient(lane_kappa, s, axis=0)))
        steer = params.steer_rate_share * vehicle.max_steer_rate / vehicle.wheelbase
        curve = np.minimum(curve, steer / np.maximum(rate, 1e-9))
        limit = layout.speed_limit(s[:, None], lanes[None, :]) * params.speed_limit_factor
        v2 = np.minimum(curve, limit) ** 2
        # backward pass: v^2(s) <= v^2(s + ds) + 2 a ds, i.e. v^2(s_j) is the least of
        # v^2(s_k) + C_k - C_j over k >= j, C the running sum of 2 a ds: a reversed
        # running minimum (one array pass instead of a loop over the route's metres)
        climb = np.concatenate([[0.0], np.cumsum(2.0 * params.anticipation_decel * np.diff(s))])
        v2 = np.minimum.accumulate((v2 + climb[:, None])[::-1], axis=0)[::-1] - climb[:, None]
        self._s = s
        self._v = np.sqrt(v2)  # (n_s, n_lanes)

    def cap(self, s: np.ndarray | float, lane: int) -> np.ndarray:
        """[m/s] the road's speed cap for ``lane`` at s (clamped to the lanes present)."""
        k = min(max(int(lane), 0), self._v.shape[1] - 1)
        return np.interp(s, self._s, self._v[:, k])

    def desired(self, s: float, lane: int, desired: float) -> float:
        """[m/s] the speed to aim for at s: the ego's desired speed within the road's cap."""
        return float(min(desired, self.cap(s, lane)))
