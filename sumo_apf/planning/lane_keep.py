"""The simplest planner: keep the current lane at the desired speed.

It stands in for the paper's planner (issue 3 plugs that in behind the same
``plan`` method) and caps the speed by the anti-slip bound of eq 16,
v <= sqrt(mu g / |kappa|), so a tight bend is never planned too fast.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from sumo_apf.config import GRAVITY, SimConfig
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.road_speed import RoadSpeed
from sumo_apf.reference import ReferenceTrajectory

_SAMPLE_SPACING = 1.0  # [m] along s; finer than any lane shape feature that matters here


def anti_slip_speed(curvature: np.ndarray, friction: float) -> np.ndarray:
    """[m/s] eq 16: the highest speed whose lateral acceleration stays within mu g."""
    return np.sqrt(friction * GRAVITY / np.maximum(np.abs(curvature), 1e-9))


class LaneKeepPlanner:
    def __init__(self, cfg: SimConfig, line: ReferenceLine, layout: LaneLayout) -> None:
        self.cfg = cfg
        self.line = line
        self.layout = layout
        self.road = RoadSpeed(line, layout, cfg.road, cfg.vehicle)
        self.lane: int | None = None  # the lane being kept, chosen at the first plan

    def plan(self, ego: EgoObservation, traffic: Neighbours) -> ReferenceTrajectory:
        if self.lane is None:
            self.lane = ego.lane
        back = 10.0  # [m] behind the ego, so the tracker can interpolate around it
        s = np.arange(ego.s - back, ego.s + self.cfg.ego.lane_keep_preview, _SAMPLE_SPACING)
        s = s[(s >= 0.0) & (s <= self.line.length)]
        if s.size < 2:
            s = np.array([max(ego.s - 1.0, 0.0), min(ego.s + 1.0, self.line.length)])
        d = self.layout.centre(s, self.lane)  # a lane that ends merges into its neighbour
        ref = ReferenceTrajectory.from_frenet(self.line, s, d, self.cfg.ego.desired_speed)
        limit = np.minimum(
            anti_slip_speed(ref.curvature, self.cfg.vehicle.friction), self.road.cap(s, self.lane)
        )
        return dataclasses.replace(ref, speed=np.minimum(ref.speed, limit))
