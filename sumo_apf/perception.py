"""What the ego knows about itself and its surroundings at one instant (pure data)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Neighbours:
    """Perceived vehicles; arrays aligned with ``ids``. (x, y) = footprint centre, world frame.

    s, d, lane are the Frenet coordinates on the ego's reference line and the index of
    the lane holding the centre (0 = rightmost); lane -1: the vehicle is on another road
    (not on a lane of the ego's corridor), seen for contacts but not an obstacle in the
    ego's lanes.
    """

    ids: tuple[str, ...]
    x: np.ndarray  # [m]
    y: np.ndarray  # [m]
    yaw: np.ndarray  # [rad]
    speed: np.ndarray  # [m/s]
    accel: np.ndarray  # [m/s^2]
    length: np.ndarray  # [m]
    width: np.ndarray  # [m]
    s: np.ndarray  # [m]
    d: np.ndarray  # [m]
    lane: np.ndarray  # [-]

    def __len__(self) -> int:
        return len(self.ids)

    def on_corridor(self) -> Neighbours:
        """The vehicles on the ego's lanes (what the planner plans against)."""
        keep = self.lane >= 0
        if keep.all():
            return self
        idx = np.flatnonzero(keep)
        return Neighbours(
            tuple(self.ids[i] for i in idx), *(getattr(self, f)[idx] for f in _ARRAYS)
        )

    def extrapolated(self, dt: float) -> Neighbours:
        """Each vehicle moved ``dt`` [s] ahead at constant speed along the road (s) and
        its heading (x, y): SUMO steps longer than the planner's period see the traffic
        where it is now, not where the last SUMO step left it."""
        if dt <= 0.0 or not len(self):
            return self
        step = self.speed * dt
        return dataclasses.replace(
            self, x=self.x + step * np.cos(self.yaw), y=self.y + step * np.sin(self.yaw),
            s=self.s + step,
        )  # fmt: skip

    def joined(self, other: Neighbours) -> Neighbours:
        """These vehicles followed by ``other``'s."""
        if not len(other):
            return self
        if not len(self):
            return other
        return Neighbours(
            self.ids + other.ids,
            *(np.concatenate([getattr(self, f), getattr(other, f)]) for f in _ARRAYS),
        )

    @classmethod
    def empty(cls) -> Neighbours:
        z = np.zeros(0)
        return cls((), z, z, z, z, z, z, z, z, z, np.zeros(0, dtype=int))


_ARRAYS = ("x", "y", "yaw", "speed", "accel", "length", "width", "s", "d", "lane")


@dataclass(frozen=True)
class EgoObservation:
    t: float  # [s] simulation time
    x: float  # [m] centre of gravity, world
    y: float  # [m]
    yaw: float  # [rad]
    speed: float  # [m/s]
    accel: float  # [m/s^2] longitudinal
    s: float  # [m] Frenet
    d: float  # [m]
    lane: int  # [-] lane holding the CG, 0 = rightmost
    yaw_rate: float = 0.0  # [rad/s]
