"""One SUMO vehicle driven by the paper's stack (or left to SUMO, the ``sumo`` baseline).

A ``ControlledVehicle`` is made when its vehicle is taken over: it reads the vehicle's
vType and route, builds (or reuses) the reference line of that route, subscribes to the
vehicles around it and switches SUMO's own control off. Then, once per SUMO step:

- ``observe`` (after the step): is it still there, its neighbours in its own Frenet
  frame, the lights ahead, contacts, and whether it failed or completed its route;
- ``control`` (before the next step): perception, planner, tracker and plant over the
  step, and the pose written back to SUMO.

``release`` gives the vehicle back to SUMO (or removes it, when it left the road or lost
control); ``result`` is its summary and logs. The ``Fleet`` decides who is taken over.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from functools import cached_property
from types import ModuleType

import numpy as np
import pandas as pd

from sumo_apf import metrics
from sumo_apf.config import SimConfig, periods_in_plant_steps
from sumo_apf.control.longitudinal import PreviewPi
from sumo_apf.drivers import FrenetTrack, PlannedEgo, SumoEgo, at_route_end
from sumo_apf.errors import SimulationError
from sumo_apf.geometry.footprint import corners, overlaps
from sumo_apf.outcome import WRECK_ENDINGS, OutcomeMonitor
from sumo_apf.perception import place_on_road
from sumo_apf.planning.baseline import StandardPlanner
from sumo_apf.planning.lane_keep import LaneKeepPlanner
from sumo_apf.planning.road_hazards import RED_STATES
from sumo_apf.planning.road_speed import steerable_curvature
from sumo_apf.planning.strategy import ApfPlanner
from sumo_apf.profiling import StageClock
from sumo_apf.recorder import ColumnLog
from sumo_apf.run_summary import U_TURN_ENDING
from sumo_apf.sensing import make_perception, perception_summary, planner_view
from sumo_apf.sumo.bridge import SumoBridge, sized_like
from sumo_apf.sumo.junctions import JunctionFoes
from sumo_apf.sumo.network import RouteGeometry, before_u_turn, check_speed, route_geometry

TRAJECTORY_COLUMNS = {
    "t": float, "x": float, "y": float, "yaw": float, "speed": float, "vx": float,
    "vy": float, "accel": float, "lat_accel": float, "yaw_rate": float, "s": float,
    "d": float, "lane": np.int64, "lane_offset": float, "steer": float,
    "steer_cmd": float, "force": float, "force_cmd": float, "ref_x": float,
    "ref_y": float, "ref_yaw": float, "ref_d": float, "ref_speed": float,
    "lateral_error": float, "heading_error": float, "speed_error": float,
    "mode": object, "target_id": object, "plan_target_lane": np.int64,
    "mpc_status": object, "mpc_ok": bool,
    "mpc_iterations": np.int64, "mpc_solve_time": float, "controller_time": float,
    "planner_time": float, "path_time": float, "speed_time": float, "speed_status": object,
    "plan_fallback": bool, "emergency": bool,
}  # fmt: skip
TRAFFIC_COLUMNS = {
    "t": float, "id": object, "x": float, "y": float, "yaw": float, "speed": float,
    "accel": float, "s": float, "d": float, "lane": np.int64, "length": float,
    "width": float, "entering": bool,
}  # fmt: skip
PLANNERS = {"apf": ApfPlanner, "standard": StandardPlanner, "lane-keep": LaneKeepPlanner}

_REAR_END_OFFSET = 1.5  # [m] a contact from behind within this lateral offset is a rear-end
# [m/s] lateral speeds within this of each other: neither moved into the other more
_LATERAL_NOISE = 0.1
_SAME_WAY = math.cos(math.radians(45.0))  # headings within 45 degrees: one follows the other
# [m] shortest route ahead of the vehicle at take-over that is driven: below it a run has
# a handful of ticks (and a route under ~11 m cannot even be fitted with a spline).
_MIN_ROUTE_AHEAD = 20.0
_FIRST_EDGE_MARGIN = 30.0  # [m] the first projection searches the first edge and this
STAGES = ("ego", "sumo_io", "perception", "logging", "contacts")


@dataclass(frozen=True)
class StepView:
    """What SUMO reports once per step, read once for every controlled vehicle."""

    t: float  # [s]
    present: frozenset[str]
    arrived: frozenset[str]
    teleported: tuple[str, ...]  # vehicles whose teleport started this step
    collisions: tuple  # SUMO's collision objects of this step

    @classmethod
    def read(cls, api: ModuleType) -> StepView:
        sim = api.simulation
        return cls(
            float(sim.getTime()), frozenset(api.vehicle.getIDList()),
            frozenset(sim.getArrivedIDList()), tuple(sim.getStartingTeleportIDList()),
            tuple(sim.getCollisions()),
        )  # fmt: skip


@dataclass
class DriveSetup:
    """What every controlled vehicle of a run shares; routes are built once per route."""

    config: SimConfig
    planner: str  # a key of PLANNERS, or "sumo"
    net: object  # sumolib net
    seed: int
    where: str  # names the run in messages (its .sumocfg)
    desired_speed_from_sumo: bool = False
    # (edges, vclass, curvature, width, U-turn edge) -> RouteGeometry
    routes: dict = field(default_factory=dict)

    @cached_property
    def junctions(self) -> JunctionFoes:
        """Who gives way to whom, read from the network as the vehicles need it."""
        return JunctionFoes(self.net)

    def route(self, edges: tuple[str, ...], vclass: str, curvature: float, width: float,
              turn_to: str = "") -> RouteGeometry:  # fmt: skip
        key = (edges, vclass, curvature, width, turn_to)
        if key not in self.routes:
            self.routes[key] = route_geometry(self.net, list(edges), vclass, curvature, width,
                                              turn_to)  # fmt: skip
        return self.routes[key]


class SignalPasses:
    """Traffic lights the front bumper passed, with the state it passed them at."""

    _NEAR = 15.0  # [m] a signal gone from the list within this of the front was passed

    def __init__(self) -> None:
        self.last: dict[str, tuple[float, str]] = {}  # id -> (distance ahead, state)
        self.events: list[dict] = []

    def update(self, t: float, front_s: float, signals: tuple) -> None:
        now = {sid: (s - front_s, state) for sid, s, state in signals}
        for sid, (ahead, state) in self.last.items():
            if sid not in now and ahead < self._NEAR:
                self.events.append({"t": t, "signal": sid, "state": state})
        self.last = now

    def summary(self) -> dict:
        red = [e for e in self.events if e["state"] in RED_STATES]
        return {"signals_passed": len(self.events), "red_lights_passed": len(red),
                "red_light_events": red}  # fmt: skip


class CollisionTracker:
    """Onsets of overlap per key (the other vehicle, or a pair): one event per contact,
    not per step; ``key`` names the key in the events (None: left out)."""

    def __init__(self, key: str | None = "other") -> None:
        self.key = key
        self.active: set = set()
        self.events: list[dict] = []

    def update(self, t: float, touching: dict) -> None:
        for k, info in touching.items():
            if k not in self.active:
                self.events.append({"t": t, **({self.key: k} if self.key else {}), **info})
        self.active = set(touching)


@dataclass
class VehicleResult:
    """What a released vehicle leaves behind: its figures and logs (the planner, tracker
    and plant are gone with it)."""

    vid: str
    cfg: SimConfig  # its own: sized like its SUMO vehicle, its own desired speed
    info: dict
    figures: dict  # ControlledVehicle.figures() and the log-based metrics
    trajectory: pd.DataFrame | None  # with the per-tick metrics and an ``id`` column
    traffic: pd.DataFrame | None  # with an ``ego_id`` column; None once written out
    stage: dict  # [s] wall-clock sums of the loop's stages, and of the ego's own
    ego_timing: dict
    ticks: int  # SUMO steps observed
    rows: int  # controller ticks logged
    mpc_solve: float  # [s]
    duration: float  # [s] first to last logged tick
    path_length: float  # [m] driven by its centre of gravity


class ControlledVehicle:
    """One vehicle of the simulation driven by ``setup.planner``; see the module doc."""

    def __init__(self, api: ModuleType, vid: str, setup: DriveSetup, perception_seed: int,
                 step_length: float) -> None:  # fmt: skip
        cfg = setup.config
        self.vid = vid
        self.api = api
        self.periods = periods_in_plant_steps(cfg.timing, step_length)
        self.bridge = bridge = SumoBridge(api, vid, cfg.vehicle, cfg.ego.perception_range)
        vtype = bridge.ego_vtype()
        cfg = dataclasses.replace(cfg, vehicle=sized_like(cfg.vehicle, vtype, vid))
        bridge.vehicle = cfg.vehicle
        self._route = full_route = tuple(api.vehicle.getRoute(vid))  # SUMO's, as it should be
        self.reroutes: list[dict] = []  # SUMO's changes of it, undone
        edges, self.turns_back_at = before_u_turn(setup.net, full_route)
        self.turn_to = full_route[len(edges)] if self.turns_back_at else ""
        self._check_route_ahead(setup.where, cfg, edges[-1])
        curvature = steerable_curvature(cfg.vehicle, cfg.road)
        route = setup.route(edges, vtype.vclass, curvature, cfg.vehicle.width, self.turn_to)
        if setup.desired_speed_from_sumo:
            cfg = _own_speed(cfg, bridge.own_speed(route.speed_limit))
        # SUMO's own speed (its speedFactor on the limits) and SUMO's own driving need no
        # check: only a configured desired speed can be implausible for the road
        if setup.planner != "sumo" and not setup.desired_speed_from_sumo:
            check_speed(f"{setup.where}: ego.desired_speed", cfg.ego.desired_speed,
                        route.speed_limit, cfg.ego.speed_limit_margin)  # fmt: skip
        self.cfg = cfg
        self.route = route
        line, layout = route.line, route.layout
        bridge.subscribe()
        pose = bridge.ego_pose()
        self.t0 = t0 = float(api.simulation.getTime())
        self.frenet = FrenetTrack(
            line, setup.net.getEdge(route.edge_ids[0]).getLength() + _FIRST_EDGE_MARGIN
        )
        self.trajectory = ColumnLog(TRAJECTORY_COLUMNS)
        self.traffic_log = ColumnLog(TRAFFIC_COLUMNS)
        if setup.planner == "sumo":
            self.ego = SumoEgo(cfg, line, layout, pose, t0, self.trajectory, bridge, self.frenet)
        else:
            bridge.take_control()
            planner = PLANNERS[setup.planner](cfg, line, layout)
            self.ego = PlannedEgo(cfg, planner, line, layout, pose, self.periods, t0,
                                  self.trajectory, self.frenet)  # fmt: skip
        self.info = {
            "depart_time_s": t0,
            "route_edges": list(route.edge_ids),  # those driven: up to a U-turn, if any
            "u_turn_junction": self.turns_back_at or None,
            "u_turn_edge": self.turn_to or None,  # the edge it turns back onto
            "route_length_m": line.length,
            "ego_vehicle": vtype.summary(cfg.vehicle),
            "reference_max_curvature_1pm": curvature,
            "desired_speed_mps": cfg.ego.desired_speed,
            "desired_speed_from": "SUMO vehicle" if setup.desired_speed_from_sumo else "config",
        }
        self.outcome = OutcomeMonitor(cfg.outcome, cfg.vehicle,
                                      check_control=setup.planner != "sumo")  # fmt: skip
        self.contacts = CollisionTracker()  # our footprint check, with fault
        self.sumo_contacts = CollisionTracker()  # SUMO's own reports
        self.removed: list[dict] = []  # perceived vehicles gone without arriving/teleporting
        self.clock = StageClock(*STAGES)  # [s] wall-clock sums of the loop's stages
        self.perceived = 0  # vehicles perceived, summed over SUMO steps
        self.ticks = 0
        self.pose = pose
        self.s, self.d = self.frenet(pose.x, pose.y)
        det = bridge.detections()
        self.traffic = place_on_road(det, line, layout, route.corridor, self.s)
        self._log_traffic(t0)  # what the first ticks see, for the metrics
        self._t_observed = t0  # [s] when self.traffic and self.d were read
        self._front = cfg.vehicle.cg_to_front
        self.signals = bridge.next_signals(self.s + self._front, cfg.ego.perception_range)
        self.junctions = setup.junctions if setup.planner != "sumo" else None
        self.yields = self._yields(det, pose.speed)
        self.passed = SignalPasses()
        self.sensing = make_perception(cfg, perception_seed, line, layout)  # None: truth
        bridge.pin_route()  # last: a vehicle refused above is SUMO's as it was

    def _yields(self, det, speed: float) -> tuple:
        """The links ahead where the ego must give way now (``sumo/junctions.py``)."""
        if self.junctions is None:  # SUMO drives: its own junction model
            return ()
        cfg = self.cfg
        return self.junctions.stop_lines(
            self.api, self.vid, self.s + self._front, speed, det, cfg.vehicle.length, cfg.road,
            cfg.ego.perception_range, cfg.ego.desired_speed,
        )

    def _check_route_ahead(self, where: str, cfg: SimConfig, last_edge: str) -> None:
        """Refuse a route too short to drive on: at least _MIN_ROUTE_AHEAD and the
        tracker's speed preview (eq 31) at the departure speed must lie ahead, to the end
        of ``last_edge`` (the route's last, or the one before a U-turn)."""
        ahead = self.bridge.route_ahead(last_edge)
        speed = self.bridge.ego_pose().speed
        preview = PreviewPi(cfg.vehicle, cfg.longitudinal, cfg.timing.controller_dt)
        need = max(_MIN_ROUTE_AHEAD, preview.preview_distance(speed))
        if ahead < need:
            end = f"a U-turn at junction '{self.turns_back_at}'" if self.turns_back_at else (
                "the end of its route")  # fmt: skip
            raise SimulationError(
                f"{where}: ego '{self.vid}' departs {ahead:.1f} m before {end}; "
                f"at least {need:.1f} m of route ahead are needed"
            )

    @property
    def line(self):
        return self.route.line

    def control(self) -> None:
        """Drive over the coming SUMO step and write the pose back (before the step)."""
        clock = self.clock
        clock.start()
        seen = planner_view(self.sensing, self.api.simulation.getTime(), self.pose, self.traffic)
        stop_lines = tuple(sorted(self.signals + self.yields, key=lambda line: line[1]))
        self.ego.advance(seen.on_corridor(), stop_lines)
        clock.lap("ego")
        self.ego.write_back(self.bridge)
        clock.lap("sumo_io")

    def observe(self, step: StepView) -> str | None:
        """Read the vehicle's world after a SUMO step; the reason it ends, or None."""
        t = step.t
        self.ticks += 1
        if self.vid not in step.present:
            return self._why_gone(step)
        clock = self.clock
        clock.start()
        self.ego.observe(self.bridge, t)
        self.pose = pose = self.ego.pose
        if self.bridge.rerouted(self._route):
            self._undo_reroute(t)
        clock.lap("sumo_io")
        before = (self._t_observed, self.s, self.d, self.traffic)  # for the contact check
        self._t_observed = t
        perceived = self.traffic.ids
        route = self.route
        self.s, self.d = s, d = self.frenet(pose.x, pose.y)
        det = self.bridge.detections()
        self.traffic = place_on_road(det, route.line, route.layout, route.corridor, s)
        self.signals = self.bridge.next_signals(s + self._front, self.cfg.ego.perception_range)
        self.passed.update(t, s + self._front, self.signals)
        self.yields = self._yields(det, pose.speed)
        clock.lap("perception")
        self._log_traffic(t)
        clock.lap("logging")
        check_contacts(t, pose, s, d, self.ego.mode, self.traffic, self.cfg, self.contacts,
                       before, self.ego.target_lane)  # fmt: skip
        self.sumo_contacts.update(t, {
            _other(c, self.vid): {"type": c.type} for c in step.collisions
            if self.vid in (c.collider, c.victim)
        })  # fmt: skip
        gone = set(perceived).difference(self.traffic.ids)
        if gone:
            accounted = step.present | step.arrived | set(step.teleported)
            self.removed.extend({"t": t, "id": v} for v in sorted(gone - accounted))
        clock.lap("contacts")
        self.perceived += len(self.traffic)
        failed = self.outcome.update(t, pose.x, pose.y, s, *self._road_state())
        if failed is not None:
            return failed
        if at_route_end(route.line, s + self._front):
            return U_TURN_ENDING if self.turns_back_at else "route completed"
        return None

    def _why_gone(self, step: StepView) -> str:
        """A teleport first: one past the end of the route also lists the vehicle as
        arrived, but it did not drive there (a jam behind a stopped car on the last edge)."""
        if self.vid in step.teleported:
            return "ego teleported by SUMO"
        if self.vid in step.arrived:
            return "route completed"
        return "ego removed from the simulation"

    def _road_state(self) -> tuple[float, ...]:
        """(off-road distance [m], half lane width [m], yaw rate, side slip, speed) for
        the outcome monitor; SUMO's own driving has no plant, so no control figures."""
        layout, s, d = self.route.layout, self.s, self.d
        lane = layout.nearest_lane_at(s, d)
        half_lane = 0.5 * layout.width_at(s, lane)
        off_road = layout.off_road_at(s, d)
        plant = getattr(self.ego, "plant", None)
        if plant is None:
            return off_road, half_lane, 0.0, 0.0, self.ego.pose.speed
        st = plant.state
        return off_road, half_lane, st.yaw_rate, st.slip_angle, st.speed

    def _undo_reroute(self, t: float) -> None:
        """Put back the route the vehicle drives where SUMO changed it (logged once)."""
        if not self.reroutes or self.reroutes[-1]["restored"]:
            route = self.api.vehicle.getRoute(self.vid)
            self.reroutes.append({"t": t, "sumo_route": list(route), "restored": False})
        restored = self.bridge.restore_route(self._route)
        if restored is not None:
            self._route = restored
            self.reroutes[-1]["restored"] = True

    def release(self, ended_by: str, present: bool) -> None:
        """Give a vehicle still in the simulation back to SUMO: its own speed and lane
        choice from here on. One that left the road or lost control is removed (a wreck
        SUMO cannot drive on from); a stuck one is given back."""
        if present:
            self.bridge.unpin_route()
        if not present or self.ego.mode == "sumo":
            return
        self.bridge.unsubscribe()
        if ended_by in WRECK_ENDINGS:
            self.api.vehicle.remove(self.vid)
            return
        self.bridge.give_back()

    def _log_traffic(self, t: float) -> None:
        traffic = self.traffic
        if len(traffic):
            self.traffic_log.extend(
                t=t, id=np.array(traffic.ids, dtype=object), x=traffic.x, y=traffic.y,
                yaw=traffic.yaw, speed=traffic.speed, accel=traffic.accel, s=traffic.s,
                d=traffic.d, lane=traffic.lane, length=traffic.length, width=traffic.width,
                entering=traffic.entering,
            )  # fmt: skip

    def finish(self) -> VehicleResult:
        """The figures and logs of a released vehicle (its log-based metrics computed)."""
        traj, traffic = self.trajectory.frame(), self.traffic_log.frame()
        measured, per_tick = metrics.compute(traj, traffic, self.cfg.vehicle, self.cfg.metrics)
        traj = pd.concat([traj, per_tick], axis=1)
        traj.insert(0, "id", pd.Categorical([self.vid] * len(traj)))
        traffic.insert(0, "ego_id", pd.Categorical([self.vid] * len(traffic)))
        figures = self.figures()
        merge_measured(figures, measured)
        t = self.trajectory.column("t")
        x, y = self.trajectory.column("x"), self.trajectory.column("y")
        solve = self.trajectory.column("mpc_solve_time")
        return VehicleResult(
            self.vid, self.cfg, self.info, figures, traj, traffic,
            {**self.clock.totals, "perceived": float(self.perceived)},
            dict(self.ego.timing), self.ticks, len(self.trajectory),
            float(np.nansum(solve)) if len(solve) else 0.0,
            float(t[-1] - t[0]) if len(t) > 1 else 0.0,
            float(np.hypot(np.diff(x), np.diff(y)).sum()),
        )  # fmt: skip

    def figures(self) -> dict:
        """What the controlled vehicle did, apart from the log-based metrics."""
        brake = getattr(self.ego, "emergency", None)
        out = {
            **self.info,
            "collisions": len(self.contacts.events),
            "at_fault_collisions": sum(bool(e["ego_at_fault"]) for e in self.contacts.events),
            "collision_events": self.contacts.events,
            "sumo_collisions": len(self.sumo_contacts.events),
            "sumo_collision_events": self.sumo_contacts.events,
            "reroutes_undone": len(self.reroutes),
            "reroute_events": self.reroutes,
            "removed_vehicles": len(self.removed),
            "removed_vehicle_events": self.removed,
            "solver_failures": int(self.ego.failures),
            "lane_changes": self.ego.lane_changes,
            "planner_fallbacks": int(np.sum(self.trajectory.column("plan_fallback"))),
            "safety_row_relaxed": int(getattr(self.ego, "safety_relaxed", 0)),
            "peak_lane_offset_m": _max_abs(self.trajectory.column("lane_offset")),
            **self.passed.summary(),
            **perception_summary(self.sensing),
            "emergency_brakings": brake.activations if brake is not None else 0,
            "emergency_events": brake.events if brake is not None else [],
        }
        if self.outcome.event is not None:
            out["failure"] = self.outcome.figures()
        return out


def merge_measured(into: dict, measured: dict) -> None:
    """The log-based figures; the live footprint check (every SUMO step, with fault) and
    the planner's completed changes stay authoritative, the log-based ones get own names."""
    measured = dict(measured)
    measured["logged_collisions"] = measured.pop("collisions")
    measured["logged_collision_events"] = measured.pop("collision_events")
    measured["lane_index_changes"] = measured.pop("lane_changes")
    into.update(measured)
    if into.get("lane_changes") is None:  # planners without a change flag: the lane index's
        into["lane_changes"] = measured["lane_index_changes"]


def _own_speed(cfg: SimConfig, own: tuple[float, float]) -> SimConfig:
    desired, factor = own
    return dataclasses.replace(
        cfg,
        ego=dataclasses.replace(cfg.ego, desired_speed=desired),
        road=dataclasses.replace(cfg.road, speed_limit_factor=factor),
    )


def _other(collision, vid: str) -> str:
    return collision.victim if collision.collider == vid else collision.collider


def _max_abs(values: np.ndarray) -> float:
    """max |x| ignoring NaN (SUMO's driving has no tracking columns); 0 when empty."""
    finite = values[np.isfinite(values)]
    return float(np.max(np.abs(finite))) if finite.size else 0.0


def check_contacts(t, pose, s, d, mode, traffic, cfg: SimConfig, tracker: CollisionTracker,
                   before: tuple | None = None, target_lane: int = -1) -> None:  # fmt: skip
    """Our own footprint check of the vehicle against every perceived one.

    A contact counts as caused by the other vehicle (``ego_at_fault`` false) when
    - it came from behind (in line, or with its centre behind the ego's rear, headed
      the same way) while the ego kept its lane, or while the ego changed out of the
      other's lane (``target_lane``: the lane a change heads for; -1, not known, counts
      as into it). SUMO's drivers see a driven car in one lane only: one drove into the
      rear of an ego pulling out of its turn lane, as soon as SUMO counted the ego in
      the lane it pulled into;
    - or the other, headed the same way on the ego's road and beside it the step before,
      moved sideways into the ego: its lateral speed towards the ego, over that step,
      more than the ego's towards it (by ``_LATERAL_NOISE``). ``before``: (t [s], s [m],
      d [m], traffic) of the step before (None: not used). Crossing traffic is the
      ego's fault (who had the right of way is not known here).
      SUMO's drivers change lanes in one step by default: one jumped into the lane a
      changing ego was leaving, onto its rear corner.
    """
    v = cfg.vehicle
    shift = v.cg_to_front - 0.5 * v.length  # CG -> footprint centre, along the heading
    cx, cy = pose.x + shift * math.cos(pose.yaw), pose.y + shift * math.sin(pose.yaw)
    near = _within_reach(cx, cy, 0.5 * math.hypot(v.length, v.width), traffic)
    if not near.size:
        tracker.update(t, {})
        return
    ego = corners(cx, cy, pose.yaw, v.length, v.width)
    others = corners(traffic.x[near], traffic.y[near], traffic.yaw[near],
                     traffic.length[near], traffic.width[near])  # fmt: skip
    hit = near[overlaps(ego, others)]
    touching = {}
    for i in hit:
        rel = np.array([math.cos(pose.yaw), math.sin(pose.yaw)]) * pose.speed
        rel -= np.array([math.cos(traffic.yaw[i]), math.sin(traffic.yaw[i])]) * traffic.speed[i]
        same_way = math.cos(traffic.yaw[i] - pose.yaw) > _SAME_WAY
        from_behind = traffic.s[i] < s and abs(traffic.d[i] - d) < _REAR_END_OFFSET
        # changing out of the lane of a car that follows in it (on the ego's road), its
        # centre behind the ego's rear bumper
        other_lane = traffic.lane[i]
        leaving = (mode == "change" and target_lane >= 0 and other_lane >= 0
                   and other_lane != target_lane and same_way
                   and traffic.s[i] < s - v.cg_to_rear)  # fmt: skip
        rear_ended = (from_behind and mode != "change") or leaving
        beside = same_way and _moved_into(before, traffic, i, t, s, d, v.length)
        touching[traffic.ids[i]] = {
            "relative_speed_mps": float(np.hypot(*rel)),
            "ego_mode": mode,
            "ego_at_fault": not (rear_ended or beside),
        }
    tracker.update(t, touching)


def _moved_into(before: tuple | None, traffic, i: int, t: float, s: float, d: float,
                length: float) -> bool:  # fmt: skip
    """Whether traffic vehicle i, on the ego's road and beside it (overlapping along s)
    the step before (``before``: t, s, d, traffic then), came sideways towards the ego (at
    s, d [m], time t [s]) faster than the ego went towards it. Not for a car joining
    from another road (its d is where it will be) nor one ahead or behind (a rear-end:
    which side it came from is then a matter of centimetres)."""
    if before is None:
        return False
    t0, s0, d0, previous = before
    vid = traffic.ids[i]
    if not t > t0 or vid not in previous.ids or traffic.lane[i] < 0:
        return False
    j = previous.ids.index(vid)
    if previous.lane[j] < 0 or previous.entering[j] or traffic.entering[i]:
        return False
    if abs(previous.s[j] - s0) >= 0.5 * (length + previous.length[j]):
        return False
    dt = t - t0
    other_rate = (traffic.d[i] - previous.d[j]) / dt
    side = math.copysign(1.0, (previous.d[j] - d0) or (traffic.d[i] - d))  # where it came from
    return -side * other_rate > max(side * (d - d0) / dt, 0.0) + _LATERAL_NOISE


def _within_reach(cx: float, cy: float, radius: float, traffic) -> np.ndarray:
    """Indices of the vehicles whose footprint could touch a body of circumradius
    ``radius`` [m] centred at (cx, cy): the broad phase before the footprint test.

    Each rectangle lies inside its circumscribed circle, so centres further apart than
    the two radii cannot overlap; the 1e-6 m slack keeps rounding on the safe side, so
    the footprint test sees every vehicle that could touch (identical results)."""
    reach = radius + 0.5 * np.hypot(traffic.length, traffic.width) + 1e-6
    return np.flatnonzero((traffic.x - cx) ** 2 + (traffic.y - cy) ** 2 <= reach * reach)
