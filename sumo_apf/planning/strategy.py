"""The paper's planner: the lane-change strategy of Fig. 5 around GDM and the speed QPs.

Each planning cycle:
1. While a lane change is under way (change flag 1), keep the committed path and only
   re-plan the speed on it; the flag drops when the ego reaches the target lane's centre.
   Not the paper's: if the gap closes before the ego's centre has crossed into the
   target lane, the change is abandoned and the cycle plans anew from step 2 (a forced
   merge only while the ego could still stop to wait before its lane's end).
2. Otherwise pick the target obstacle (TO): the nearest vehicle ahead in the ego's lane,
   within D_t, slower than the desired speed.
3. For each allowed side whose lane exists along the manoeuvre, plan the lane-change
   path by GDM over the road + TO potential (TO static), then the speed on that path
   with the target lane's vehicles as constraints. Feasible, and (not the paper's)
   every target-lane vehicle the ego ends up ahead of can stay behind it braking
   comfortably (``gap_acceptance.py``): commit (flag 1).
4. No TO, or no feasible change: keep the lane, following the leader (car-following
   MPC) or cruising at the desired speed; towards the end of a lane the route leaves,
   driving on at the flow's speed and stopping where a change from standstill still
   fits (``_approach_speed``).

With obstacle prediction (``planner.prediction`` other than "none", not the paper's):
a vehicle predicted to enter a lane within ``planner.horizon`` counts as in it (a cut-in
is a leader before it crosses); a leader is a TO if it will be slower by then (a braking
one); the GDM places the TO where it will be when the ego reaches it; and the speed
QPs predict the others with the mode's accelerations (``sumo_apf.prediction``).
"""

from __future__ import annotations

import bisect
import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from sumo_apf.config import SimConfig
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.apf import HazardField, Obstacle
from sumo_apf.planning.car_following import CarFollowingMpc
from sumo_apf.planning.gap_acceptance import followers_can_stay_behind
from sumo_apf.planning.gdm import GdmPath, plan_path
from sumo_apf.planning.lane_change_speed import LaneChangeSpeedPlanner, OtherVehicles
from sumo_apf.planning.road_hazards import change_length, is_lane_end, is_wall
from sumo_apf.planning.road_speed import RoadSpeed
from sumo_apf.planning.scaffold import PlanningRoad
from sumo_apf.planning.speed_qp import SpeedPlan, SpeedPlanEgo, speed_along
from sumo_apf.prediction import PredictedTraffic, meeting_time, predict
from sumo_apf.profiling import PLAN_STAGES, StageClock
from sumo_apf.reference import PlanInfo, ReferenceTrajectory

_PREDICTION_STEP = 0.1  # [s] time step of the obstacle predictions
# [m] a lane that stops serving the route is checked for presence up to this short of
# that point (where the next section, without it, begins)
_END_SLACK = 1.0
# [m/s] slower than this a vehicle ahead in the target lane stands (as walls do): a change
# must be done before it (``_done_before_a_stop``)
_STANDING_SPEED = 0.5
_STAND_TIME = 2.0  # [s] a committed change that keeps the ego standing this long is given up
_WALL_SLACK = 0.05  # [m] a lane-end wall's clearance stays this short of the ego's room
_CRAWL_SPEED = 1.0  # [m/s] ... or crawling below this


@dataclass(frozen=True)
class Leader:
    index: int  # into the Neighbours arrays
    id: str
    gap: float  # [m] bumper to bumper along s
    speed: float  # [m/s]
    accel: float  # [m/s^2]


@dataclass(frozen=True)
class _Change:
    path: GdmPath
    from_lane: int
    target_lane: int
    target_id: str
    let_pass: tuple[str, ...] = ()  # target-lane followers the ego merges behind
    start_speed: float | None = None  # [m/s] eq 17's v_0, "the initial lane-change speed"


_MAX_LET_PASS = 3  # [-] a forced merge tries the gaps behind up to this many followers
_ENTRY_MARGIN = 0.5  # [m] a merge waiting for its gap stops this far short of the lane
_REACH = 0.3  # [m] a footprint this far into a lane puts the car in it


class ApfPlanner:
    def __init__(self, cfg: SimConfig, line: ReferenceLine, layout: LaneLayout) -> None:
        self.cfg = cfg
        self.road = PlanningRoad(line, layout, cfg.road, cfg.vehicle)
        # a forced merge may match the flow up to the lanes' own limits
        plain = dataclasses.replace(cfg.road, speed_limit_factor=1.0)
        self.road_limit = (
            self.road.speed if plain == cfg.road else RoadSpeed(line, layout, plain, cfg.vehicle)
        )
        speed_ego = SpeedPlanEgo.of(cfg)
        self.lane_change_speed = LaneChangeSpeedPlanner(cfg.speed, speed_ego)
        self.car_following = CarFollowingMpc(cfg.speed, speed_ego)
        self.lane: int | None = None
        self.change: _Change | None = None
        self.settling: GdmPath | None = None  # a completed change's path, until its end
        self.lane_changes = 0  # completed
        self.replans = 0  # committed paths dropped because the ego had left them
        self.failed_try: tuple[str, float] | None = None  # (TO id, t [s]) of a try in vain
        self.prediction = cfg.planner.prediction
        self.clock = StageClock(*PLAN_STAGES)  # [s] wall time of its path and speed parts
        self.predicted: PredictedTraffic | None = None  # this cycle's; None: "none"
        self._path_curvature: tuple[GdmPath, np.ndarray] | None = None  # (_curvature_of)
        self._path_arrivals: tuple | None = None  # (_arrival)
        self._reach: tuple[Neighbours, np.ndarray] | None = None  # (_reaches_into)
        self._standing_since: float | None = None  # [s] a committed change stands (_stands)

    # -- perception helpers -------------------------------------------------------------

    def leader(
        self, ego: EgoObservation, traffic: Neighbours, lane: int, among: np.ndarray | None = None
    ) -> Leader | None:
        """Nearest vehicle ahead whose centre is in ``lane``, within the leader range
        (``among``: of these only, a mask)."""
        if not len(traffic):
            return None
        ahead = self._in_lane(traffic, lane) & (traffic.s > ego.s)
        if among is not None:
            ahead &= among
        if not np.any(ahead):
            return None
        gaps = np.where(ahead, self._gaps_ahead(ego, traffic), np.inf)
        i = int(np.argmin(gaps))
        if gaps[i] > self.cfg.strategy.leader_range:
            return None
        return Leader(i, traffic.ids[i], float(gaps[i]), float(traffic.speed[i]),
                      float(traffic.accel[i]))  # fmt: skip

    def _gaps_ahead(self, ego: EgoObservation, traffic: Neighbours) -> np.ndarray:
        """[m] bumper-to-bumper gap from the ego's front to each vehicle's rear, along s."""
        return traffic.s - ego.s - 0.5 * traffic.length - self.cfg.vehicle.cg_to_front

    def _in_lane(self, traffic: Neighbours, lane: int) -> np.ndarray:
        """Vehicles in ``lane`` now (its centre there, or its footprint ``_REACH`` into
        it: a car across a lane line is in both) or, with prediction, at any time up to
        its horizon."""
        now = (traffic.lane == lane) | self._reaches_into(traffic, lane)
        p = self.predicted
        if p is None or p.lane.shape[0] != len(traffic):
            return now
        return now | np.any(p.lane == lane, axis=1)

    def _reaches_into(self, traffic: Neighbours, lane: int) -> np.ndarray:
        """Vehicles on the ego's road whose footprint reaches ``_REACH`` into ``lane``:
        for every lane at once, once per traffic (a cycle asks for several lanes)."""
        cached = self._reach
        if cached is None or cached[0] is not traffic:
            layout = self.road.layout
            centre, half = layout.centres(traffic.s), 0.5 * layout.widths(traffic.s)
            # NaN where a lane does not exist: compares False
            reach = (traffic.d_hi[:, None] > centre - half + _REACH) & (
                traffic.d_lo[:, None] < centre + half - _REACH
            )
            reach &= (traffic.lane >= 0)[:, None]
            cached = self._reach = (traffic, reach)
        reach = cached[1]
        return reach[:, lane] if 0 <= lane < reach.shape[1] else np.zeros(len(traffic), bool)

    def _predict(self, traffic: Neighbours) -> PredictedTraffic | None:
        if self.prediction == "none":
            return None
        t = np.arange(0.0, self.cfg.planner.horizon + 1e-9, _PREDICTION_STEP)
        return predict(traffic, t, self.prediction, self.road.line, self.road.layout)

    def _predicted_accel(self, accel: np.ndarray) -> np.ndarray:
        """[m/s^2] the others' accelerations as the mode predicts them (cv, lane: 0)."""
        return np.asarray(accel, float) * (1.0 if self.prediction == "ca" else 0.0)

    def _decision_speed(self, leader: Leader) -> float:
        """[m/s] the leader's speed the TO test compares: with prediction, its speed at
        the horizon (a braking leader is slower before its speed shows it)."""
        p = self.predicted
        if p is None or leader.index >= p.v.shape[0]:
            return leader.speed
        return min(leader.speed, float(p.v[leader.index, -1]))

    # -- the cycle ----------------------------------------------------------------------

    def plan(self, ego: EgoObservation, traffic: Neighbours) -> ReferenceTrajectory:
        if self.lane is None:
            self.lane = ego.lane
        self.predicted = self._predict(traffic)
        self._drop_a_path_left_behind(ego)
        if self.change is not None:
            target_d = float(self.road.centre(np.array([ego.s]), self.change.target_lane)[0])
            if abs(ego.d - target_d) < self.cfg.strategy.change_done_tolerance:
                self.lane = self.change.target_lane
                # Keep following the path's own settling tail: switching to the lane centre
                # right away would step the reference by up to the tolerance (a jerk).
                self.settling = self.change.path
                self.change = None
                self.lane_changes += 1
        if self.settling is not None and ego.s >= self.settling.s[-1]:
            self.settling = None
        if self.change is not None:
            with self.clock.section("speed"):
                ref = self._continue_change(ego, traffic)
            if ref is not None:
                return ref

        leader = self.leader(ego, traffic, self.lane)
        desired = self.road.speed.desired(ego.s, self.lane, self.cfg.ego.desired_speed)
        # A lane-end wall is a TO from one change length away, however fast the ego is
        horizon = self.cfg.strategy.target_horizon
        if leader is not None and is_wall(leader.id):
            horizon = max(horizon, change_length(ego.speed, self.cfg.road))
        is_target = (
            leader is not None
            and leader.gap < horizon
            and self._decision_speed(leader) < desired - self.cfg.strategy.slower_margin
        )
        clock = self.clock
        # (a lane end is tried every cycle, so its approach always has the lanes)
        trying = is_target and self._may_try(ego.t, leader.id)
        lanes = self._candidate_lanes(ego, traffic, leader) if trying else []
        if trying:
            for target_lane in lanes:
                if not is_wall(leader.id) and self._blocked_now(ego, traffic, target_lane):
                    continue
                with clock.section("path"):
                    path = self._lane_change_path(ego, traffic, leader, target_lane)
                if path is None:
                    continue
                with clock.section("speed"):
                    if is_wall(leader.id):
                        speed, let_pass = self._merge_speed(ego, traffic, path, target_lane)
                    else:
                        speed, let_pass = self._change_speed(ego, traffic, path, target_lane), ()
                if speed.ok:
                    self.change = _Change(
                        path, self.lane, target_lane, leader.id, let_pass, ego.speed
                    )
                    self.settling = None
                    self._standing_since = None
                    info = PlanInfo(speed.status)
                    return self._reference(ego, path, target_lane, speed, "change", leader.id, info)
            self.failed_try = (leader.id, ego.t)
        with clock.section("speed"):
            if is_target and is_lane_end(leader.id):
                speed = self._approach_speed(ego, traffic, leader, desired, lanes)
            else:
                speed = self._behind_the_wall(ego, traffic, leader, desired)
        mode = "follow" if is_target else "keep"
        info = PlanInfo(speed.status, fallback=not speed.ok)
        target = leader.id if is_target else ""
        return self._reference(ego, self.settling, self.lane, speed, mode, target, info)

    def _may_try(self, t: float, to_id: str) -> bool:
        """Whether to plan changes around the TO ``to_id`` at time t [s]: not within
        ``strategy.retry_interval`` of a try around the same TO that found none (a
        lane's end or stop line is tried every cycle: a merge's gap is short-lived)."""
        if self.failed_try is None or is_wall(to_id):
            return True
        failed_id, failed_t = self.failed_try
        return failed_id != to_id or t - failed_t >= self.cfg.strategy.retry_interval - 1e-9

    def _drop_a_path_left_behind(self, ego: EgoObservation) -> None:
        """An ego further than ``strategy.replan_deviation`` from its committed path (a
        change or a change's settling tail) re-plans from where it is, in the lane it is
        in, as production stacks do: holding a path the ego has left only makes the
        tracker chase it."""
        limit = self.cfg.strategy.replan_deviation
        for path in (p for p in (self.change and self.change.path, self.settling) if p):
            if (
                path.s[0] <= ego.s <= path.s[-1]
                and abs(ego.d - np.interp(ego.s, path.s, path.d)) > limit
            ):
                self.change = None
                self.settling = None
                self.lane = ego.lane
                self.replans += 1
                return

    def _candidate_lanes(self, ego: EgoObservation, traffic: Neighbours, to: Leader) -> list[int]:
        """Lanes to try, in the configured order: they exist along the manoeuvre and are
        worth it (their leader within D_t, if any, is faster than the TO)."""
        lanes, layout = [], self.road.layout
        reach = ego.s + self.cfg.strategy.plan_length
        # the first change's side, and whether it is due within urgency_time (with a
        # further urgency_time for each change still needed before the lane end it serves)
        spacing = max(ego.speed, 5.0) * self.cfg.road.urgency_time
        needed, by = layout.next_change(ego.s, self.lane, spacing)
        urgent = needed != 0 and by - ego.s < spacing
        left = layout.changes_left(ego.s, self.lane)
        for side in self.cfg.strategy.passing_sides.split(","):
            step = 1 if side == "left" else -1
            lane = self.lane + step
            # present along the manoeuvre, or up to where the route leaves it (the middle
            # lane of two changes to an exit need not go on past the exit)
            until = min(reach, float(layout.route_end(ego.s, lane)) - _END_SLACK)
            if not self.road.exists(lane, ego.s, until):
                continue
            if (urgent or is_wall(to.id)) and step * needed <= 0:
                continue  # the route needs the other side: never away from it
            closer = layout.changes_left(ego.s, lane) < left
            if not closer and float(layout.route_end(ego.s, lane)) < reach + change_length(
                ego.speed, self.cfg.road
            ):
                continue  # a lane that ends before a change out of it could finish
            ahead = self.leader(ego, traffic, lane)
            if (
                not is_lane_end(to.id)  # a change away from a lane end is no choice:
                # the target lane's own wall or queue ahead does not make it "not worth it"
                and ahead is not None
                and ahead.gap < self.cfg.strategy.target_horizon
                and ahead.speed < to.speed + self.cfg.strategy.slower_margin
            ):
                continue
            lanes.append(lane)
        return lanes

    def _lane_change_path(self, ego, traffic, leader: Leader, target_lane: int) -> GdmPath | None:
        i = leader.index
        s, d, v = self._to_position(ego, traffic, leader)
        width = float(traffic.width[i])
        if is_wall(leader.id):
            # A wall spans its lane: the path keeps lateral_clearance beyond its line only
            # as far as the ego centred in the target lane can. A 2.4 m truck in a 3.2 m
            # lane keeps 0.4 m: with 0.5 no path fitted and it stood before every lane
            # end for good. (A car's 0.5 m stays: 0 let onramp.0 begin its merge from the
            # end of SUMO's on-ramp into the flow, where it stood across the line for
            # 90 s and 42 cars ran into it; it had waited 32 s for its gap.)
            clearance = self.cfg.apf.lateral_clearance
            room = 0.5 * (float(self.road.layout.width(s, target_lane)) - self.cfg.vehicle.width)
            width -= 2.0 * (clearance - min(clearance, max(room - _WALL_SLACK, 0.0)))
        obstacle = Obstacle(s=s, d=d, length=float(traffic.length[i]), width=width, speed=v)
        field = HazardField(self.cfg.apf, self.road.layout, ego.speed, target_lane, (obstacle,))
        slope = float(np.tan(ego.yaw - self.road.line.heading(ego.s)))
        # d'' of the ego's motion: its path curvature less the road's (small angles)
        bend = ego.yaw_rate / max(ego.speed, 1.0) - float(self.road.line.curvature(ego.s))
        # a lane end: the change is complete where the wall stands (the route leaves the lane)
        settle_by = obstacle.s - 0.5 * obstacle.length if is_lane_end(leader.id) else math.inf
        path = plan_path(field, ego.s, ego.d, self.cfg.vehicle, slope, bend, settle_by)
        if not path.ok:
            return None
        arrival = self._arrival(ego, path, target_lane)
        # A change bent tighter than the car can turn is no path: one planned in a
        # junction's exit moved 3.4 m across within 5 m, and its speed cap (0.1 m/s)
        # held the car standing. The change only (what the speed QP plans on): the
        # settling tail may follow the target lane into a tight junction turn.
        veh = self.cfg.vehicle
        tightest = math.tan(veh.max_steer) / veh.wheelbase
        if np.max(np.abs(self._curvature_of(path)[: arrival + 1])) > tightest:
            return None
        return path if self._done_before_a_stop(ego, traffic, path, arrival, target_lane) else None

    def _to_position(self, ego, traffic, leader: Leader) -> tuple[float, float, float]:
        """(s [m], d [m], v [m/s]) of the TO for the GDM: now (the paper's, "none"), or
        where it will be when the ego, at its speed, reaches it (within the horizon)."""
        i, p = leader.index, self.predicted
        if p is None or i >= p.s.shape[0]:
            return float(traffic.s[i]), float(traffic.d[i]), float(traffic.speed[i])
        t = meeting_time(leader.gap, ego.speed, leader.speed, leader.accel, self.prediction,
                         self.cfg.planner.horizon)  # fmt: skip
        return tuple(float(np.interp(t, p.t, x[i])) for x in (p.s, p.d, p.v))

    def _merge_speed(self, ego, traffic, path: GdmPath, lane: int) -> tuple[SpeedPlan, tuple]:
        """A merge the road forces (the lane ends): the gap ahead of every follower first,
        as the paper's QP chooses it; then the gaps behind the nearest followers, which
        the ego lets pass with the safety rows holding only once it enters the lane.
        Its S_e is a merging driver's (``road.merge_time_headway``), not eq 10's car-
        following gap: a 2 s-headway flow has no gap of 1.5 s ahead and 1.5 s behind; and
        it may speed up to the lane's limit to match the flow it joins."""
        speed = self._change_speed(ego, traffic, path, lane, merge=True)
        if speed.ok:
            return speed, ()
        sel = np.flatnonzero((traffic.lane == lane) & (traffic.s < ego.s))
        followers = [traffic.ids[i] for i in sel[np.argsort(-traffic.s[sel])]]
        enter = self._entry(ego.s, path, lane)
        for k in range(1, min(len(followers), _MAX_LET_PASS) + 1):
            let_pass = tuple(followers[:k])
            speed = self._change_speed(ego, traffic, path, lane, let_pass, enter, merge=True)
            if speed.ok:
                return speed, let_pass
        return speed, ()

    def _entry(self, s: float, path: GdmPath, lane: int) -> float:
        """[m] from s to where the path's footprint enters ``lane`` (0 if it never does):
        its front corner on that side, headed along the path. A change from standstill
        bends sharply, and its nose swings into the lane long before the centre crosses:
        with the footprint held square to the road, a forced merge at 1 m/s was "not yet
        in" with its nose 1.5 m in the lane, where the car it let pass touched it."""
        inside = self.road.touches(path.s, path.d, lane, path.slope) & (path.s >= s)
        return float(path.s[int(np.argmax(inside))] - s) if inside.any() else 0.0

    def _others_in(
        self, ego, traffic: Neighbours, lane: int, let_pass: tuple = ()
    ) -> tuple[np.ndarray, OtherVehicles]:
        """(which of the traffic, as the lane-change QP sees them) the vehicles in ``lane``
        the change keeps S_e from: the ego stays behind those ahead and ``let_pass``."""
        sel = self._in_lane(traffic, lane)
        rel_s = traffic.s[sel] - ego.s
        behind = rel_s >= 0.0
        if let_pass:
            ids = [v for v, keep in zip(traffic.ids, sel, strict=True) if keep]
            behind |= np.array([v in let_pass for v in ids], dtype=bool)
        predicted = self.predicted is not None
        accel = self._predicted_accel(traffic.accel[sel]) if predicted else traffic.accel[sel]
        return sel, OtherVehicles(
            rel_s, traffic.speed[sel], accel, traffic.length[sel], behind, predicted
        )

    def _blocked_now(self, ego, traffic: Neighbours, lane: int) -> bool:
        """Whether a change into ``lane`` around a car is refused whatever its path: a
        vehicle there is within S_e now and out of the first step's reach (``plan``'s
        speed QP on any path would be infeasible; the path, 0.8-2.4 ms, is not planned)."""
        _, others = self._others_in(ego, traffic, lane)
        v_max = self.road.speed.desired(ego.s, lane, self.cfg.ego.desired_speed)
        return self.lane_change_speed.blocked_at_first_step(ego.speed, others, v_max)

    def _change_speed(
        self, ego, traffic, path: GdmPath, target_lane: int, let_pass: tuple = (),
        enter: float = 0.0, merge: bool = False, start_speed: float | None = None,
    ) -> SpeedPlan:  # fmt: skip
        """Eq 17's plan on ``path``; its cost holds to ``start_speed`` [m/s] (the speed the
        committed change began at; None: the ego's, at the first plan), a forced merge
        to the flow's median speed instead."""
        sel, others = self._others_in(ego, traffic, target_lane, let_pass)
        rel_s, behind = others.rel_s, others.stay_behind
        # The safety constraints hold while the change lasts (the paper's N_p = S_p / v):
        # up to where the path reaches the target centre, not along its settling tail.
        end = max(self._arrival(ego, path, target_lane) + 1, 2)
        curvature = self._curvature_of(path)[:end]
        v_max = self.road.speed.desired(ego.s, target_lane, self.cfg.ego.desired_speed)
        v_target = None if start_speed is None else min(start_speed, v_max)
        if merge:  # a merging driver matches the flow it joins, up to the lane's limit
            desired = v_max
            v_max = max(v_max, float(self.road.layout.speed_limit(ego.s, target_lane)))
            near = np.abs(rel_s) < self.cfg.strategy.target_horizon
            if ego.lane == target_lane:
                # Across, the flow it joins is the one ahead (none: its desired speed);
                # the cars behind follow it. Matched to them too, a merge that had
                # crossed at a standstill matched the queue it held up, and both stood
                # for good (SUMO's ramp, seed 10).
                near &= rel_s >= 0.0
                v_target = desired
            if near.any():
                v_target = min(float(np.median(traffic.speed[sel][near])), v_max)
        speed = self.lane_change_speed.plan(
            ego.speed, ego.accel, path.s[:end] - ego.s, curvature, others, v_max,
            enter if let_pass else 0.0,
            (self.cfg.road.merge_time_headway, self.cfg.road.merge_standstill) if merge else None,
            v_target,
        )  # fmt: skip
        if speed.ok and not self._followers_can_stay_behind(
            ego, traffic, sel, behind, path, target_lane, speed
        ):
            return dataclasses.replace(speed, ok=False, status="FollowerGap")
        return speed

    def _arrival(self, ego, path: GdmPath, target_lane: int) -> int:
        """Index of the path's first point ahead at the target centre (within
        ``strategy.change_done_tolerance``: the change is done there); its last if none."""
        cached = self._path_arrivals
        if cached is None or cached[0] is not path or cached[1] != target_lane:
            target_d = self.road.centre(path.s, target_lane)
            at = np.abs(path.d - target_d) < self.cfg.strategy.change_done_tolerance
            # the same in every cycle of a committed change: kept as lists to bisect
            cached = (path, target_lane, path.s.tolist(), np.flatnonzero(at).tolist())
            self._path_arrivals = cached
        _, _, path_s, at = cached
        j = bisect.bisect_left(at, bisect.bisect_right(path_s, ego.s))  # first ahead
        return at[j] if j < len(at) else len(path_s) - 1

    def _done_before_a_stop(
        self, ego, traffic: Neighbours, path: GdmPath, arrival: int, lane: int
    ) -> bool:
        """Whether the change, done at path index ``arrival`` (``_arrival``), is done with
        the ego's front d_0 short of the first standing vehicle, stop line or lane end
        ahead in the target lane. One that is not leaves the ego standing across the lane
        line, and SUMO's drivers in the lane it stands into do not see it (they see it in
        one lane): driven cars waiting across a line at a red light and at a lane end were
        run into at 11 and 13 m/s (a generated spider network, 30 % driven)."""
        sel = (traffic.lane == lane) & (traffic.s > ego.s) & (traffic.speed < _STANDING_SPEED)
        if not sel.any():
            return True
        rear = float(np.min(traffic.s[sel] - 0.5 * traffic.length[sel]))
        front = float(path.s[arrival]) + 0.5 * self.cfg.vehicle.length
        return front + self.cfg.apf.standstill_distance <= rear

    def _curvature_of(self, path: GdmPath) -> np.ndarray:
        """[1/m] the path's curvature in the plane: the same in every cycle of a committed
        change and for every gap a merge weighs (0.3-0.6 ms each time it was recomputed)."""
        cached = self._path_curvature
        if cached is None or cached[0] is not path:
            curvature = path.curvature(self.road.line.curvature(path.s))
            curvature.flags.writeable = False  # shared from cycle to cycle
            cached = self._path_curvature = (path, curvature)
        return cached[1]

    def _followers_can_stay_behind(
        self, ego, traffic, sel, behind, path: GdmPath, lane: int, speed: SpeedPlan
    ) -> bool:
        """The S_e rows hold only while the change lasts: each target-lane vehicle the
        ego ends up ahead of must also be able to stay behind it afterwards with
        comfortable braking (``planning/gap_acceptance.py``), from where the ego's
        footprint enters the lane on."""
        ahead_of = ~behind
        if not ahead_of.any():
            return True
        enter = self._entry(ego.s, path, lane)
        from_k = int(np.searchsorted(speed.s, enter)) if enter > 0.0 else 0
        return followers_can_stay_behind(
            speed.t, speed.s, speed.v, from_k, (traffic.s[sel] - ego.s)[ahead_of],
            traffic.speed[sel][ahead_of], traffic.length[sel][ahead_of],
            self.cfg.vehicle.cg_to_rear, self.cfg.strategy,
        )  # fmt: skip

    def _continue_change(
        self, ego: EgoObservation, traffic: Neighbours
    ) -> ReferenceTrajectory | None:
        """The committed change's speed re-planned; None: the change is abandoned (the
        gap closed before the ego crossed into the target lane) and the cycle plans anew."""
        change = self.change
        # while letting followers pass, the safety rows hold once the ego enters the lane
        enter = self._entry(ego.s, change.path, change.target_lane) if change.let_pass else 0.0
        speed = self._change_speed(
            ego, traffic, change.path, change.target_lane, change.let_pass, enter,
            merge=is_wall(change.target_id), start_speed=change.start_speed,
        )  # fmt: skip
        if not speed.ok and ego.lane == change.from_lane and self._can_wait(ego, traffic):
            # The gap closed before the ego crossed: go back to its lane (and, at a lane
            # end, on to its wall) rather than cut in ahead of a follower that cannot
            # stay behind (LC2013 aborts so too); the cycle may pick another gap.
            self.change = None
            return None
        around_a_car = ego.lane == change.from_lane and not is_wall(change.target_id)
        if around_a_car and self._stands(ego, speed):
            # A change around a car that keeps the ego standing in its lane is given up
            # too (a merge waits for its gap: it is tried again every cycle anyway)
            self.change = None
            self.failed_try = (change.target_id, ego.t)
            return None
        hold = None if speed.ok else self._hold_before_entry(ego, change)
        if hold is not None:
            speed = hold
        elif not speed.ok:
            # The gap closed once the ego crossed: keep the path, follow whoever is nearest
            # ahead.
            # The old lane's leader only while the ego's footprint is still in that lane
            # (a lane-end wall beside an ego that has crossed would hold it stopped).
            lanes = [change.target_lane]
            if self.road.touches(np.array([ego.s]), np.array([ego.d]), change.from_lane)[0]:
                lanes.append(change.from_lane)
            leaders = [self.leader(ego, traffic, lane) for lane in lanes]
            leaders = [ld for ld in leaders if ld is not None]
            nearest = min(leaders, key=lambda ld: ld.gap) if leaders else None
            speed = self._follow_speed(ego, nearest)
            hold = self._hold_at_entry(ego, traffic, change, speed)
            if hold is not None:
                speed = hold
        info = PlanInfo(speed.status, fallback=not speed.ok)
        return self._reference(
            ego, change.path, change.target_lane, speed, "change", change.target_id, info
        )

    def _hold_before_entry(self, ego: EgoObservation, change: _Change) -> SpeedPlan | None:
        """A forced merge past giving up (``_can_wait``) whose gap closed before the ego's
        footprint entered the target lane: wait short of where it enters, if the ego can
        stop there braking at ``speed.lc_max_decel``; None otherwise. Following whoever
        was nearest ahead instead, a car at the end of SUMO's on-ramp crept at 1.4-2.9 m/s
        into the main road's lane, where the truck it had planned to let pass came on at
        27.8 m/s (50 % driven, seed 1). (Going on where the followers could brake
        comfortably for it, it crept in bit by bit, and SUMO's cars, which see it in its
        own lane only, ran into its front.)"""
        if not is_wall(change.target_id) or ego.lane != change.from_lane:
            return None
        enter = self._entry(ego.s, change.path, change.target_lane) - _ENTRY_MARGIN
        return self._stop_within(ego, enter)

    def _hold_at_entry(
        self, ego: EgoObservation, traffic: Neighbours, change: _Change, go: SpeedPlan
    ) -> SpeedPlan | None:
        """A forced merge past giving up that can no longer wait ``_ENTRY_MARGIN`` short of
        its entry (crawling up to it), whose plan ``go`` (following whoever is nearest
        ahead) would put it ahead of a target-lane follower that cannot stay behind it:
        stop short of the entry (halfway from the braking distance) if it still can; None
        otherwise. Going on from 0.4 m short at 0.3 m/s, a merge at the end of SUMO's
        on-ramp drove in 20 m ahead of a car at 11 m/s, which ran into it. (Held whatever
        the followers, egos stood at lane ends for up to 35 s, across the line, where SUMO
        sees them in one lane only, and were run into by their own lanes' cars.)"""
        if not is_wall(change.target_id) or ego.lane != change.from_lane or not go.ok:
            return None
        path, lane = change.path, change.target_lane
        sel, others = self._others_in(ego, traffic, lane)
        # every car behind is a follower here, those it meant to let pass too: ``go``
        # waits for none of them
        if self._followers_can_stay_behind(ego, traffic, sel, others.rel_s >= 0.0, path, lane, go):
            return None
        braking = ego.speed**2 / (2.0 * self.cfg.speed.lc_max_decel)
        return self._stop_within(ego, 0.5 * (braking + self._entry(ego.s, path, lane)))

    def _stop_within(self, ego: EgoObservation, enter: float) -> SpeedPlan | None:
        """A plan that stops ``enter`` [m] ahead if the ego can, braking at
        ``speed.lc_max_decel``; None otherwise."""
        if enter <= 0.0 or ego.speed**2 / (2.0 * self.cfg.speed.lc_max_decel) > enter:
            return None
        # the MPC keeps ds_s to its stop point: put that point ds_s past where to stop
        stop = enter + self.cfg.speed.cf_min_gap
        hold = self.car_following.approach(ego.speed, ego.accel, stop, ego.speed)
        return hold if hold.ok else None

    def _stands(self, ego: EgoObservation, speed: SpeedPlan) -> bool:
        """Whether the committed change has kept the ego standing or crawling for
        ``_STAND_TIME``: the ego and the plan's first second below ``_CRAWL_SPEED``. A plan
        creeping at 0.1 m/s, its speed capped by a path bent around a tight turn, held a
        driven car in a grid junction's exit for a minute, where four of SUMO's cars ran
        into it; one at 0.33 m/s out of a queue behind a standing car took 17 s across the
        line on SUMO's ramp (50 % driven, seed 1), run into by three of SUMO's cars."""
        soon = speed.t <= 1.0
        if ego.speed >= _CRAWL_SPEED or not speed.ok or np.max(speed.v[soon]) >= _CRAWL_SPEED:
            self._standing_since = None
            return False
        if self._standing_since is None:
            self._standing_since = ego.t
        return ego.t - self._standing_since >= _STAND_TIME - 1e-9

    def _approach_speed(
        self, ego, traffic: Neighbours, wall: Leader, desired: float, lanes: list[int]
    ) -> SpeedPlan:
        """No gap yet in the lanes the ego must change to before its lane ends: drive on
        at the speed of their flow beside it (up to the desired speed), so that a gap at
        that speed can be taken (what an acceleration lane is for), slowing at
        ``road.anticipation_decel`` only as far as stopping ``road.lane_end_wait_room``
        before the end needs (there it waits, with room for a change from standstill).
        Following the end as a standing leader instead pulls the ego towards rest and
        stops it d_0 before the end, where no change path fits (SUMO's ramp: it reached
        the end at walking pace and stood there)."""
        near = np.isin(traffic.lane, lanes) & (
            np.abs(traffic.s - ego.s) < self.cfg.strategy.target_horizon
        )
        v_target = min(desired, float(np.median(traffic.speed[near]))) if near.any() else desired
        wait_room, ds_s = self.cfg.road.lane_end_wait_room, self.cfg.speed.cf_min_gap
        room = max(wall.gap - wait_room, 0.0)
        v_target = min(v_target, math.sqrt(2.0 * self.cfg.road.anticipation_decel * room))
        # the MPC keeps ds_s to its stop point: put that point where the ego is to wait
        stop = wall.gap - (wait_room - ds_s)
        return self.car_following.approach(ego.speed, ego.accel, stop, v_target)

    def _can_wait(self, ego: EgoObservation, traffic: Neighbours) -> bool:
        """Whether the committed change may be given up: always, unless the road forces
        it and the ego could no longer stop ``road.lane_end_wait_room`` before its lane's
        end braking at ``speed.lc_max_decel`` (there, with no room for a change from
        standstill, it would wait for ever: past that point a forced merge goes on)."""
        wall = self.change.target_id
        if not is_lane_end(wall) or wall not in traffic.ids:
            return True
        gap = float(self._gaps_ahead(ego, traffic)[traffic.ids.index(wall)])
        stop = ego.speed**2 / (2.0 * self.cfg.speed.lc_max_decel)
        return gap - self.cfg.road.lane_end_wait_room >= stop

    def _behind_the_wall(
        self, ego: EgoObservation, traffic: Neighbours, leader: Leader | None, desired: float
    ) -> SpeedPlan:
        """``_follow_speed`` of the leader, and where the ego's front is already past the
        leader's rear (gap < 0: a car cutting in, beside it, or in a junction) of the
        nearest wall ahead in its lane too (a stop line, a lane end), whichever plan goes
        less far over the horizon: such a leader hid the red light beyond it, and the ego
        followed it through (generated grid and spider networks)."""
        speed = self._follow_speed(ego, leader, desired)
        if leader is None or leader.gap >= 0.0 or is_wall(leader.id):
            return speed
        walls = np.array([is_wall(v) for v in traffic.ids], dtype=bool)
        wall = self.leader(ego, traffic, self.lane, among=walls)
        if wall is None:
            return speed
        behind = self._follow_speed(ego, wall, desired)
        if behind.ok and (not speed.ok or behind.s[-1] < speed.s[-1]):
            return behind
        return speed

    def _follow_speed(
        self, ego: EgoObservation, leader: Leader | None, desired: float | None = None
    ) -> SpeedPlan:
        """Follow ``leader`` (cruise without one) at most at ``desired`` [m/s], by default
        the road's desired speed in the ego's lane."""
        if desired is None:
            desired = self.road.speed.desired(ego.s, self.lane, self.cfg.ego.desired_speed)
        if leader is None:
            return self.car_following.cruise(ego.speed, ego.accel, desired)
        if self.predicted is None:
            return self.car_following.plan(
                ego.speed, ego.accel, leader.gap, leader.speed, leader.accel, desired
            )
        accel = float(self._predicted_accel(np.array([leader.accel]))[0])
        return self.car_following.plan(
            ego.speed, ego.accel, leader.gap, leader.speed, accel, desired, accel_as_given=True
        )

    def _reference(
        self,
        ego: EgoObservation,
        path: GdmPath | None,
        lane: int,
        speed: SpeedPlan,
        mode: str,
        target_id: str,
        info: PlanInfo,
    ) -> ReferenceTrajectory:
        s = self.road.lattice(ego.s, self.cfg.strategy.plan_length)
        v = speed_along(s, ego.s, ego.speed, speed, self.cfg.fallback.brake_decel)
        if path is None and mode != "change":  # on the lane's centre
            return self.road.lane_reference(s, v, lane, mode, target_id, info)
        target_lane = lane if mode == "change" else -1
        cap = self.road_limit if mode == "change" and is_wall(target_id) else None
        if path is None:  # a change whose path was dropped: the lane's centre
            d = self.road.centre(s, lane)
            return self.road.reference(s, d, v, lane, mode, target_id, info, target_lane, cap)
        return self.road.path_reference(s, path, v, lane, mode, target_id, info, target_lane, cap)
