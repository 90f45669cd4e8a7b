"""The simplest planner: keep the current lane at the desired speed.

Its reference follows the lane's centre (a lane that ends merges into its neighbour)
with the speed capped by eq 16, v <= sqrt(mu g / |kappa|), and the road's cap, so a
tight bend is never planned too fast.
"""

from __future__ import annotations

from sumo_apf.config import SimConfig
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.scaffold import PlanningRoad
from sumo_apf.profiling import PLAN_STAGES, StageClock
from sumo_apf.reference import ReferenceTrajectory


class LaneKeepPlanner:
    def __init__(self, cfg: SimConfig, line: ReferenceLine, layout: LaneLayout) -> None:
        self.cfg = cfg
        self.road = PlanningRoad(line, layout, cfg.road, cfg.vehicle)
        self.lane: int | None = None  # the lane being kept, chosen at the first plan
        self.clock = StageClock(*PLAN_STAGES)  # no path or speed QP: stays 0

    def plan(self, ego: EgoObservation, traffic: Neighbours) -> ReferenceTrajectory:
        if self.lane is None:
            self.lane = ego.lane
        s = self.road.lattice(ego.s, self.cfg.ego.lane_keep_preview)
        return self.road.lane_reference(s, self.cfg.ego.desired_speed, self.lane)
