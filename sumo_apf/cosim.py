"""The co-simulation tick: SUMO's traffic and the ego's planner, tracker and plant in step.

Per SUMO step of length T the ego advances T / plant_dt plant steps on its own clock;
the planner runs every planner_dt and the tracker every controller_dt of that clock
(``drivers.PlannedEgo``). Then the ego is written back to SUMO (moveToXY), scripted
obstacles get their speeds, SUMO steps, the neighbours are read and converted to
Frenet, collisions are checked, and the recorder appends the tick.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_apf import __version__, metrics
from sumo_apf.config import SimConfig, default_config, periods_in_plant_steps
from sumo_apf.control.longitudinal import PreviewPi
from sumo_apf.drivers import FrenetTrack, PlannedEgo, SumoEgo
from sumo_apf.errors import InputError, SimulationError
from sumo_apf.geometry.footprint import corners, overlaps
from sumo_apf.outcome import FAILURE_ENDINGS, OutcomeMonitor
from sumo_apf.planning.baseline import StandardPlanner
from sumo_apf.planning.lane_keep import LaneKeepPlanner
from sumo_apf.planning.road_hazards import RED_STATES
from sumo_apf.planning.road_speed import steerable_curvature
from sumo_apf.planning.strategy import ApfPlanner
from sumo_apf.recorder import ColumnLog, write_json, write_parquet
from sumo_apf.scenario import ObstacleSpec, SpeedScripts
from sumo_apf.sensing import make_perception, perception_summary, planner_view
from sumo_apf.sumo.bridge import SumoBridge, sized_like
from sumo_apf.sumo.network import check_speed, read_net, route_geometry
from sumo_apf.sumo.session import SumoSession, read_sumocfg, sumo_version
from sumo_apf.sumo.ssm import SSM_FILE, read_ssm, ssm_options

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
    "width": float,
}  # fmt: skip
# Columns that hold measured wall-clock times (excluded from reproducibility checks).
TIMING_COLUMNS = (
    "mpc_solve_time", "controller_time", "planner_time", "path_time", "speed_time",
)  # fmt: skip
PLANNERS = {"apf": ApfPlanner, "standard": StandardPlanner, "lane-keep": LaneKeepPlanner}

_ROUTE_END_MARGIN = 1.0  # [m] the route counts as completed this close to its end
_REAR_END_OFFSET = 1.5  # [m] a contact from behind within this lateral offset is a rear-end
_LOOP_STAGES = ("ego", "sumo_io", "sumo_step", "perception", "logging", "contacts", "perceived")
_DEPART_TIMEOUT = 3600.0  # [s] simulated time to wait for the ego when no end is given
# [m] shortest route ahead of the ego at departure that is driven: below it a run has
# a handful of ticks (and a route under ~11 m cannot even be fitted with a spline).
_MIN_ROUTE_AHEAD = 20.0
_COMPLETE_ENDINGS = ("route completed", "end time reached")
_FIRST_EDGE_MARGIN = 30.0  # [m] the ego's first projection searches its first edge and this


@dataclass(frozen=True)
class RunRequest:
    sumocfg: Path
    out_dir: Path
    ego_id: str = "ego"
    end: float | None = None  # [s] simulation time to stop at; None: the .sumocfg's or route end
    seed: int = 42
    gui: bool = False
    planner: str = "apf"  # a key of PLANNERS, or "sumo": SUMO drives the ego
    config: SimConfig = field(default_factory=default_config)
    scripted: tuple[ObstacleSpec, ...] = ()  # obstacles whose speed a scenario scripts
    ssm: bool = False  # attach SUMO's SSM device to the ego and add its minima
    # The ego aims for its SUMO vehicle's own desired speed (the route's fastest lane limit
    # x its speedFactor, within its vType's maxSpeed) and takes its speedFactor on every
    # lane's limit; False: ego.desired_speed and road.speed_limit_factor as configured.
    desired_speed_from_sumo: bool = False


ProgressFn = Callable[[float, float, float], None]  # (t [s], s [m], route length [m])


def prepare_out_dir(out_dir: Path) -> None:
    """Create the run folder and drop a stale summary so the folder never looks complete."""
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write-test"
        probe.write_text("")
        probe.unlink()
        (out_dir / "summary.json").unlink(missing_ok=True)
    except OSError as exc:
        raise InputError(f"{out_dir}: output folder cannot be written ({exc.strerror})") from exc


class _SignalPasses:
    """Traffic lights the ego's front bumper passed, with the state it passed them at."""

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


class _CollisionTracker:
    """Onsets of overlap per other vehicle: one event per contact, not per step."""

    def __init__(self) -> None:
        self.active: set[str] = set()
        self.events: list[dict] = []

    def update(self, t: float, touching: dict[str, dict]) -> None:
        for vid, info in touching.items():
            if vid not in self.active:
                self.events.append({"t": t, "other": vid, **info})
        self.active = set(touching)


def run(request: RunRequest, progress: ProgressFn | None = None) -> dict:
    """Run one co-simulation and write its folder; returns the summary."""
    cfg = request.config
    if request.planner not in (*PLANNERS, "sumo"):
        known = ", ".join((*PLANNERS, "sumo"))
        raise InputError(f"unknown planner '{request.planner}' (known: {known})")
    sumo_cfg = read_sumocfg(request.sumocfg)
    periods = periods_in_plant_steps(cfg.timing, sumo_cfg.step_length)
    net = read_net(sumo_cfg.net_file)
    end = request.end if request.end is not None else sumo_cfg.end
    prepare_out_dir(request.out_dir)
    wall_start = time.perf_counter()

    trajectory = ColumnLog(TRAJECTORY_COLUMNS)
    traffic_log = ColumnLog(TRAFFIC_COLUMNS)
    ego_collisions = _CollisionTracker()
    sumo_collisions = _CollisionTracker()
    teleports: list[dict] = []
    removed: list[dict] = []  # perceived vehicles that left without arriving or teleporting
    status = "incomplete"
    ended_by = ""
    info: dict = {}

    scripts = SpeedScripts(request.scripted)
    ssm = ssm_options(request.ego_id, request.out_dir, cfg)
    with SumoSession(sumo_cfg, request.seed, request.gui, ssm if request.ssm else ()) as session:
        api = session.api
        bridge = SumoBridge(api, request.ego_id, cfg.vehicle, cfg.ego.perception_range)
        limit = end if end is not None else sumo_cfg.begin + _DEPART_TIMEOUT
        while not bridge.ego_present():
            if api.simulation.getTime() >= limit or api.simulation.getMinExpectedNumber() == 0:
                raise SimulationError(
                    f"{request.sumocfg}: ego '{request.ego_id}' never departed "
                    f"(simulation ended at t = {api.simulation.getTime():.2f} s)"
                )
            scripts.apply(api, api.simulation.getTime() + sumo_cfg.step_length)
            api.simulationStep()
        vtype = bridge.ego_vtype()
        cfg = dataclasses.replace(cfg, vehicle=sized_like(cfg.vehicle, vtype, request.ego_id))
        bridge.vehicle = cfg.vehicle
        _check_route_ahead(request, cfg, bridge)
        route = route_geometry(
            net, list(api.vehicle.getRoute(request.ego_id)), vtype.vclass,
            steerable_curvature(cfg.vehicle, cfg.road),
        )  # fmt: skip
        if request.desired_speed_from_sumo:
            cfg = _own_speed(cfg, bridge.own_speed(route.speed_limit))
        if request.planner != "sumo":  # SUMO's own ego keeps its own speed limits
            check_speed(f"{request.sumocfg}: ego.desired_speed", cfg.ego.desired_speed,
                        route.speed_limit, cfg.ego.speed_limit_margin)  # fmt: skip
        line, layout, corridor = route.line, route.layout, route.corridor
        bridge.subscribe()
        pose = bridge.ego_pose()
        t0 = api.simulation.getTime()
        frenet = FrenetTrack(line, net.getEdge(route.edge_ids[0]).getLength() + _FIRST_EDGE_MARGIN)
        if request.planner == "sumo":
            ego = SumoEgo(cfg, line, layout, pose, t0, trajectory, bridge, frenet)
        else:
            bridge.take_control()
            planner = PLANNERS[request.planner](cfg, line, layout)
            ego = PlannedEgo(cfg, planner, line, layout, pose, periods, t0, trajectory, frenet)
        info = {
            "depart_time_s": t0,
            "route_edges": list(route.edge_ids),
            "route_length_m": line.length,
            "ego_vehicle": vtype.summary(cfg.vehicle),
            "reference_max_curvature_1pm": steerable_curvature(cfg.vehicle, cfg.road),
            "desired_speed_mps": cfg.ego.desired_speed,
            "desired_speed_from": "SUMO vehicle" if request.desired_speed_from_sumo else "config",
        }
        outcome = OutcomeMonitor(cfg.outcome, cfg.vehicle, check_control=request.planner != "sumo")
        clock = time.perf_counter
        stage = dict.fromkeys(_LOOP_STAGES, 0.0)  # [s] wall-clock sums of the loop's stages
        ticks = 0
        s_now = frenet(pose.x, pose.y)[0]
        traffic = bridge.neighbours(line, layout, corridor, s_now)
        _log_traffic(traffic_log, t0, traffic)  # what the first ticks see, for the metrics
        front = cfg.vehicle.cg_to_front
        signals = bridge.next_signals(s_now + front, cfg.ego.perception_range)
        passed = _SignalPasses()
        sensing = make_perception(cfg, request.seed, line, layout)  # None: SUMO's truth
        try:
            while True:
                c0 = clock()
                seen = planner_view(sensing, api.simulation.getTime(), pose, traffic)
                ego.advance(seen.on_corridor(), signals)
                c1 = clock()
                ego.write_back(bridge)
                scripts.apply(api, api.simulation.getTime() + sumo_cfg.step_length)
                c2 = clock()
                bridge.step()
                c3 = clock()
                t = api.simulation.getTime()
                ticks += 1
                stage["ego"] += c1 - c0
                stage["sumo_io"] += c2 - c1
                stage["sumo_step"] += c3 - c2
                # before the ego check: a teleport may be what took the ego out
                for vid in api.simulation.getStartingTeleportIDList():
                    teleports.append({"t": t, "id": vid})
                if not bridge.ego_present():
                    ended_by = bridge.why_ego_left()
                    break
                ego.observe(bridge, t)
                pose = ego.pose
                c4 = clock()
                perceived = traffic.ids
                s_now, d_now = frenet(pose.x, pose.y)
                traffic = bridge.neighbours(line, layout, corridor, s_now)
                signals = bridge.next_signals(s_now + front, cfg.ego.perception_range)
                passed.update(t, s_now + front, signals)
                c5 = clock()
                _log_traffic(traffic_log, t, traffic)
                c6 = clock()
                _check_contacts(t, pose, s_now, d_now, ego.mode, traffic, cfg, ego_collisions)
                sumo_collisions.update(
                    t, {_other(c, request.ego_id): {"type": c["type"]} for c in bridge.collisions()}
                )
                for vid in bridge.vanished(perceived, traffic.ids):
                    removed.append({"t": t, "id": vid})
                c7 = clock()
                stage["sumo_io"] += c4 - c3
                stage["perception"] += c5 - c4
                stage["logging"] += c6 - c5
                stage["contacts"] += c7 - c6
                stage["perceived"] += len(traffic)
                if progress is not None:
                    progress(t, s_now, line.length)
                failed = outcome.update(
                    t, pose.x, pose.y, s_now, *_road_state(ego, layout, s_now, d_now)
                )
                if failed is not None:
                    ended_by = failed
                    break
                if s_now + cfg.vehicle.cg_to_front >= line.length - _ROUTE_END_MARGIN:
                    ended_by = "route completed"
                    break
                if end is not None and t >= end - 1e-9:
                    ended_by = "end time reached"
                    break
            # The ego taken out of the simulation mid-route: outputs complete, run not.
            status = (
                "complete" if ended_by in _COMPLETE_ENDINGS
                else "failed" if ended_by in FAILURE_ENDINGS else "aborted"
            )  # fmt: skip
        except KeyboardInterrupt:
            ended_by = "interrupted"
            raise
        finally:
            summary = _summary(
                request, cfg, trajectory, status, ended_by, info, ego_collisions,
                sumo_collisions, teleports, removed, ego.failures,
                time.perf_counter() - wall_start, ego.lane_changes,
            )  # fmt: skip
            summary["timing"] = _timing(stage, ego.timing, ticks, trajectory)
            summary.update(passed.summary())
            summary.update(perception_summary(sensing))
            brake = getattr(ego, "emergency", None)
            summary["emergency_brakings"] = brake.activations if brake is not None else 0
            summary["emergency_events"] = brake.events if brake is not None else []
            if outcome.event is not None:
                summary["failure"] = outcome.figures()
            _write_outputs(request.out_dir, trajectory, traffic_log, summary, cfg)
    if request.ssm:  # SUMO writes its SSM file when the simulation closes
        summary.update(read_ssm(request.out_dir / SSM_FILE, cfg.metrics.ssm_ttc))
        write_json(request.out_dir / "summary.json", metrics.json_safe(summary))
    return summary


def _own_speed(cfg: SimConfig, own: tuple[float, float]) -> SimConfig:
    desired, factor = own
    return dataclasses.replace(
        cfg,
        ego=dataclasses.replace(cfg.ego, desired_speed=desired),
        road=dataclasses.replace(cfg.road, speed_limit_factor=factor),
    )


def _road_state(ego, layout, s: float, d: float) -> tuple[float, ...]:
    """(off-road distance [m], half lane width [m], yaw rate, side slip, speed) of the ego
    for the outcome monitor; SUMO's own ego has no plant, so no control figures."""
    lane = layout.nearest_lane_at(s, d)
    half_lane = 0.5 * float(layout.width(s, lane))
    off_road = float(layout.off_road(s, d))
    plant = getattr(ego, "plant", None)
    if plant is None:
        return off_road, half_lane, 0.0, 0.0, ego.pose.speed
    st = plant.state
    return off_road, half_lane, st.yaw_rate, st.slip_angle, st.speed


def _check_route_ahead(request: RunRequest, cfg: SimConfig, bridge: SumoBridge) -> None:
    """Refuse a route too short to drive on: at least _MIN_ROUTE_AHEAD and the tracker's
    speed preview (eq 31) at the departure speed must lie ahead of the ego."""
    ahead = bridge.route_ahead()
    speed = bridge.ego_pose().speed
    preview = PreviewPi(cfg.vehicle, cfg.longitudinal, cfg.timing.controller_dt)
    need = max(_MIN_ROUTE_AHEAD, preview.preview_distance(speed))
    if ahead < need:
        raise SimulationError(
            f"{request.sumocfg}: ego '{request.ego_id}' departs {ahead:.1f} m before the end "
            f"of its route; at least {need:.1f} m of route ahead are needed"
        )


def _timing(stage: dict, ego_stage: dict, ticks: int, trajectory: ColumnLog) -> dict:
    """[s] wall-clock totals per stage of the tick loop (measurements, not results).

    ``ego`` is the ego's whole advance (planner + controller + plant + its logging and
    Frenet projection); ``sumo_io`` the TraCI calls around the step (moveToXY, speeds,
    presence, collisions, teleports); ``perception`` the neighbour read + Frenet;
    ``mpc_solve`` the MPC's update + solve, within ``controller``.
    """
    out = {k: v for k, v in stage.items() if k != "perceived"}
    for k, v in ego_stage.items():
        out[k] = v
    if "logging" in ego_stage:
        out["logging"] = stage["logging"] + ego_stage["logging"]
    solve = trajectory.column("mpc_solve_time")
    out["mpc_solve"] = float(np.nansum(solve)) if len(solve) else 0.0
    out["sumo_ticks"] = ticks
    out["controller_ticks"] = len(trajectory)
    out["mean_perceived"] = stage["perceived"] / ticks if ticks else 0.0
    return out


def _write_outputs(out_dir: Path, trajectory: ColumnLog, traffic_log: ColumnLog,
                   summary: dict, cfg: SimConfig) -> None:  # fmt: skip
    """Metrics into the summary and per-tick columns; then the files, summary last."""
    traj, traffic = trajectory.frame(), traffic_log.frame()
    measured, per_tick = metrics.compute(traj, traffic, cfg.vehicle, cfg.metrics)
    # The live footprint check (every SUMO step, with fault) and the planner's completed
    # changes stay authoritative; the log-based ones go under their own names.
    measured["logged_collisions"] = measured.pop("collisions")
    measured["logged_collision_events"] = measured.pop("collision_events")
    measured["lane_index_changes"] = measured.pop("lane_changes")
    summary.update(measured)
    if summary["lane_changes"] is None:  # planners without a change flag: the lane index's
        summary["lane_changes"] = measured["lane_index_changes"]
    write_parquet(out_dir / "trajectory.parquet", pd.concat([traj, per_tick], axis=1))
    write_parquet(out_dir / "traffic.parquet", traffic)
    write_json(out_dir / "summary.json", metrics.json_safe(summary))


def _other(collision: dict, ego_id: str) -> str:
    return collision["victim"] if collision["collider"] == ego_id else collision["collider"]


def _log_traffic(log: ColumnLog, t: float, traffic) -> None:
    if len(traffic):
        log.extend(
            t=t, id=np.array(traffic.ids, dtype=object), x=traffic.x, y=traffic.y,
            yaw=traffic.yaw, speed=traffic.speed, accel=traffic.accel, s=traffic.s,
            d=traffic.d, lane=traffic.lane, length=traffic.length, width=traffic.width,
        )  # fmt: skip


def _check_contacts(
    t, pose, s, d, mode, traffic, cfg: SimConfig, tracker: _CollisionTracker
) -> None:
    """Our own footprint check of the ego against every perceived vehicle.

    A contact counts as caused by the other vehicle (``ego_at_fault`` false) when it
    came from behind in the ego's lane while the ego was not changing lane.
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
        from_behind = traffic.s[i] < s and abs(traffic.d[i] - d) < _REAR_END_OFFSET
        touching[traffic.ids[i]] = {
            "relative_speed_mps": float(np.hypot(*rel)),
            "ego_mode": mode,
            "ego_at_fault": not (from_behind and mode != "change"),
        }
    tracker.update(t, touching)


def _within_reach(cx: float, cy: float, radius: float, traffic) -> np.ndarray:
    """Indices of the vehicles whose footprint could touch a body of circumradius
    ``radius`` [m] centred at (cx, cy): the broad phase before the footprint test.

    Each rectangle lies inside its circumscribed circle, so centres further apart than
    the two radii cannot overlap; the 1e-6 m slack keeps rounding on the safe side, so
    the footprint test sees every vehicle that could touch (identical results)."""
    reach = radius + 0.5 * np.hypot(traffic.length, traffic.width) + 1e-6
    return np.flatnonzero((traffic.x - cx) ** 2 + (traffic.y - cy) ** 2 <= reach * reach)


def _max_abs(values: np.ndarray) -> float:
    """max |x| ignoring NaN (the sumo ego has no tracking columns); 0 when empty."""
    finite = values[np.isfinite(values)]
    return float(np.max(np.abs(finite))) if finite.size else 0.0


def _summary(
    request, cfg, trajectory: ColumnLog, status, ended_by, info, ego_collisions,
    sumo_collisions, teleports, removed, failures, wall_time, lane_changes,
) -> dict:  # fmt: skip
    """What the run was and how it ended; metrics.compute adds the measured figures."""
    t = trajectory.column("t")
    duration = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    return {
        "status": status,
        "ended_by": ended_by,
        "sumocfg": str(Path(request.sumocfg).resolve()),
        "ego_id": request.ego_id,
        "seed": request.seed,
        "versions": {
            "sumo": sumo_version(),
            "sumo_apf": __version__,
            "clarabel": importlib.metadata.version("clarabel"),
        },
        **info,
        "simulated_duration_s": duration,
        "route_completed": ended_by == "route completed",
        "collisions": len(ego_collisions.events),
        "collision_events": ego_collisions.events,
        "sumo_collisions": len(sumo_collisions.events),
        "sumo_collision_events": sumo_collisions.events,
        "teleports": len(teleports),
        "teleport_events": teleports,
        "ego_teleported": any(e["id"] == request.ego_id for e in teleports),
        "removed_vehicles": len(removed),
        "removed_vehicle_events": removed,
        "solver_failures": int(failures),
        "planner": request.planner,
        "lane_changes": lane_changes,
        "planner_fallbacks": int(np.sum(trajectory.column("plan_fallback"))),
        "peak_lane_offset_m": _max_abs(trajectory.column("lane_offset")),
        "wall_time_s": wall_time,
        "real_time_factor": duration / wall_time if wall_time > 0 else 0.0,
        "config": cfg.to_dict(),
    }
