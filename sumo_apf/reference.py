"""The reference trajectory a planner hands to the tracking layer.

Samples along the reference line's arc length s: Frenet offset d, the Cartesian
pose and curvature of the planned path, and the planned speed. The tracker reads it
by s (the lateral MPC at the distances the ego will cover, the preview PI at its
preview distance), so a plan stays valid however far the ego has moved along it.
"""

from __future__ import annotations

from bisect import bisect_right
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from sumo_apf.geometry.refline import ReferenceLine

MODES = ("keep", "change", "follow")


class Gradient:
    """``np.gradient(f, s)`` of several f on one grid s (1-D, >= 2 samples), the grid's
    coefficients computed once: np.gradient's own arithmetic (second order inside, first
    order at the ends; its scalar form where the spacing is exactly uniform), the same
    floats (tests/test_geometry.py)."""

    def __init__(self, s: np.ndarray) -> None:
        dx = np.diff(s)
        self._uniform = bool((dx == dx[0]).all())
        self._first, self._last = (dx[0], dx[0]) if self._uniform else (dx[0], dx[-1])
        if self._uniform:
            self._twice = 2.0 * dx[0]
        else:
            dx1, dx2 = dx[0:-1], dx[1:]
            self._a = -(dx2) / (dx1 * (dx1 + dx2))
            self._b = (dx2 - dx1) / (dx1 * dx2)
            self._c = dx1 / (dx2 * (dx1 + dx2))

    def __call__(self, f: np.ndarray) -> np.ndarray:
        out = np.empty_like(f, dtype=float)
        if self._uniform:
            out[1:-1] = (f[2:] - f[:-2]) / self._twice
        else:
            out[1:-1] = self._a * f[:-2] + self._b * f[1:-1] + self._c * f[2:]
        out[0] = (f[1] - f[0]) / self._first
        out[-1] = (f[-1] - f[-2]) / self._last
        return out


def _unwrap(angle: np.ndarray) -> np.ndarray:
    """``np.unwrap`` of a path's heading: where no step jumps by more than pi (nearly
    every plan) the angles as they are, which is np.unwrap's answer too, in three numpy
    calls instead of a dozen; else np.unwrap itself."""
    if angle.size < 2 or np.abs(np.diff(angle)).max() <= np.pi:
        out = angle + 0.0  # np.unwrap adds its 0 corrections (-0.0 becomes +0.0) ...
        out[:1] = angle[:1]  # ... to every angle but the first
        return out
    return np.unwrap(angle)


@dataclass(frozen=True)
class PlanInfo:
    """What the planner did this cycle, for the logs."""

    speed_status: str = ""  # status of the speed QP whose plan is used
    fallback: bool = False  # True when no speed QP succeeded and a safe default was used


@dataclass(frozen=True)
class ReferenceTrajectory:
    s: np.ndarray  # [m] reference-line arc length, strictly increasing
    d: np.ndarray  # [m] Frenet offset of the path
    x: np.ndarray  # [m] world position of the path
    y: np.ndarray  # [m]
    yaw: np.ndarray  # [rad] path heading, unwrapped along s
    curvature: np.ndarray  # [1/m] path curvature
    speed: np.ndarray  # [m/s] planned speed
    mode: str = "keep"  # one of MODES
    target_id: str = ""  # the planner's target obstacle, "" when none
    info: PlanInfo = PlanInfo()
    target_lane: int = -1  # [-] the lane a change is heading for, -1 when not changing

    @classmethod
    def from_frenet(
        cls,
        line: ReferenceLine,
        s: np.ndarray,
        d: np.ndarray,
        speed: np.ndarray,
        mode: str = "keep",
        target_id: str = "",
        info: PlanInfo | None = None,
        target_lane: int = -1,
    ) -> ReferenceTrajectory:
        """Map a Frenet path (s, d(s)) with speeds onto the road."""
        s = np.asarray(s, float)
        d = np.broadcast_to(np.asarray(d, float), s.shape).copy()
        x, y = line.to_cartesian(s, d)
        gradient = Gradient(s)
        dx, dy = gradient(x), gradient(y)
        ddx, ddy = gradient(dx), gradient(dy)
        yaw = _unwrap(np.arctan2(dy, dx))
        curvature = (dx * ddy - dy * ddx) / np.maximum(np.hypot(dx, dy), 1e-9) ** 3
        speed = np.broadcast_to(np.asarray(speed, float), s.shape).copy()
        return cls(
            s, d, x, y, yaw, curvature, speed, mode, target_id, info or PlanInfo(), target_lane
        )

    @property
    def time(self) -> np.ndarray:
        """[s] planned time to reach each sample from the first, at the planned speeds."""
        ds = np.hypot(np.diff(self.x), np.diff(self.y))
        v = np.maximum(0.5 * (self.speed[1:] + self.speed[:-1]), 0.1)
        return np.concatenate([[0.0], np.cumsum(ds / v)])

    def sample(self, s_query: np.ndarray | float) -> dict[str, np.ndarray]:
        """Linear interpolation of every channel at arc length(s) s (clamped to the ends)."""
        return {
            name: np.interp(s_query, self.s, getattr(self, name))
            for name in ("d", "x", "y", "yaw", "curvature", "speed")
        }

    def sample_channels(self, s_query: np.ndarray, names: tuple[str, ...]) -> list[np.ndarray]:
        """``sample(s_query)[name]`` for the given channels only."""
        return [np.interp(s_query, self.s, getattr(self, name)) for name in names]

    @cached_property
    def _s_list(self) -> list[float]:
        # only s as a list (bisect); the channels are read by ``item``: converting all of
        # them cost more than the few samples a plan's ticks take
        return self.s.tolist()

    def sample_at(self, s_query: float, names: tuple[str, ...]) -> list[float]:
        """Channels at one arc length in plain floats: np.interp's arithmetic, no arrays."""
        s = self._s_list
        n = len(s)
        x = float(s_query)
        if x <= s[0]:
            return [getattr(self, name).item(0) for name in names]
        if x >= s[-1]:
            return [getattr(self, name).item(n - 1) for name in names]
        j = bisect_right(s, x) - 1
        if j >= n - 1:
            j = n - 2
        if s[j] == x:
            return [getattr(self, name).item(j) for name in names]
        s0, s1 = s[j], s[j + 1]
        out = []
        for name in names:
            channel = getattr(self, name)
            f0, f1 = channel.item(j), channel.item(j + 1)
            out.append((f1 - f0) / (s1 - s0) * (x - s0) + f0)
        return out
