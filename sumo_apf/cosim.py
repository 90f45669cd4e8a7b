"""A co-simulation run: SUMO's traffic with some of its vehicles driven by the paper's stack.

``run`` starts SUMO from a .sumocfg and drives it through a ``Fleet`` (``fleet.py``): per
SUMO step every controlled vehicle advances T / plant_dt plant steps on its own clock,
planning every planner_dt and tracking every controller_dt (``drivers.PlannedEgo``); it
is written back to SUMO (moveToXY), scripted obstacles get their speeds, SUMO steps, and
each controlled vehicle reads its neighbours in its own Frenet frame, checks contacts
and logs the tick. One named vehicle (``--ego``): the run ends with it and its figures
are the summary. Several (named, a vType, a penetration share): the run ends with the
simulation or at its end time, with per-vehicle figures, totals and SUMO's trip figures.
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

from sumo_apf import __version__, metrics
from sumo_apf.config import SimConfig, default_config, periods_in_plant_steps
from sumo_apf.controlled import PLANNERS, TRAFFIC_COLUMNS, TRAJECTORY_COLUMNS
from sumo_apf.errors import InputError, SimulationError
from sumo_apf.fleet import Controlled, Fleet, Selection
from sumo_apf.outcome import FAILURE_ENDINGS
from sumo_apf.recorder import write_json
from sumo_apf.scenario import ObstacleSpec, SpeedScripts
from sumo_apf.sumo.network import read_net
from sumo_apf.sumo.session import SumoSession, read_sumocfg, sumo_version
from sumo_apf.sumo.ssm import SSM_FILE, read_ssm, ssm_options
from sumo_apf.sumo.tripinfo import TRIPINFO_FILE, read_tripinfo, tripinfo_options

__all__ = ["PLANNERS", "TRAFFIC_COLUMNS", "TRAJECTORY_COLUMNS", "RunRequest", "run"]

# Columns that hold measured wall-clock times (excluded from reproducibility checks).
TIMING_COLUMNS = (
    "mpc_solve_time", "controller_time", "planner_time", "path_time", "speed_time",
)  # fmt: skip
_DEPART_TIMEOUT = 3600.0  # [s] simulated time to wait for the ego when no end is given
_COMPLETE_ENDINGS = ("route completed", "end time reached")
# how a run of several controlled vehicles ends normally
_RUN_ENDINGS = ("end time reached", "simulation ended", "all named vehicles finished")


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
    # Several controlled vehicles (mixed traffic): named ids (ego_id is then unused),
    # every vehicle of a vType, or a share of the road vehicles drawn from the seed.
    ego_ids: tuple[str, ...] = ()
    ego_type: str = ""
    penetration: float | None = None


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



def run(request: RunRequest, progress: ProgressFn | None = None) -> dict:
    """Run one co-simulation and write its folder; returns the summary."""
    cfg = request.config
    select = _selection(request)
    sumo_cfg = read_sumocfg(request.sumocfg)
    periods_in_plant_steps(cfg.timing, sumo_cfg.step_length)  # refused before SUMO starts
    net = read_net(sumo_cfg.net_file)
    end = request.end if request.end is not None else sumo_cfg.end
    prepare_out_dir(request.out_dir)
    options = tripinfo_options(request.out_dir)
    if request.ssm:
        options += ssm_options(select.ids, request.out_dir, cfg)
    try:
        summary, fleet = _simulate(request, sumo_cfg, net, select, end, options, progress)
    except InputError:
        if not (request.out_dir / "summary.json").is_file():  # refused: leave no files
            for name in (TRIPINFO_FILE, SSM_FILE):
                (request.out_dir / name).unlink(missing_ok=True)
        raise
    # SUMO writes its trip and SSM files when the simulation closes
    hours = summary["simulated_duration_s"] / 3600.0
    controlled = {r.vid: r.path_length for r in fleet.results}
    network = read_tripinfo(request.out_dir / TRIPINFO_FILE, controlled, hours)
    summary["network"] = network
    for key in ("mean_speed_mps", "time_loss_per_km_s", "throughput_vph"):
        summary[f"network_{key}"] = network["all"][key]  # flat, for a batch's table
    if request.ssm:
        summary.update(read_ssm(request.out_dir / SSM_FILE, cfg.metrics.ssm_ttc,
                                cfg.metrics.ttc_threshold))  # fmt: skip
    write_json(request.out_dir / "summary.json", metrics.json_safe(summary))
    return summary


def _simulate(request: RunRequest, sumo_cfg, net, select: Selection, end, options,
              progress) -> tuple[dict, Fleet]:  # fmt: skip
    """SUMO with the fleet, from the start to the run's end; (summary, fleet)."""
    cfg = request.config
    scripts = SpeedScripts(request.scripted)
    with SumoSession(sumo_cfg, request.seed, request.gui, options) as session:
        api = session.api
        fleet = Fleet(api, net, select, cfg, request.planner, request.seed,
                      str(request.sumocfg), request.desired_speed_from_sumo,
                      request.out_dir)  # fmt: skip
        if select.named:
            _await_first(api, fleet, request, sumo_cfg, end, scripts)
        fleet.observe()  # the take-over of a named vehicle is refused here, nothing written
        status, ended_by = "incomplete", ""
        try:
            ended_by = _drive(api, fleet, sumo_cfg, end, scripts, progress)
            status = _status(fleet, ended_by)
        except KeyboardInterrupt:
            ended_by = "interrupted"
            raise
        finally:
            summary = fleet.close(ended_by, status, request)
    return summary, fleet


def _selection(request: RunRequest) -> Selection:
    if request.penetration is not None:
        return Selection(penetration=request.penetration, seed=request.seed)
    if request.ego_type:
        return Selection(vtype=request.ego_type)
    return Selection(ids=request.ego_ids or (request.ego_id,))


def _await_first(api, fleet: Fleet, request: RunRequest, sumo_cfg, end, scripts) -> None:
    """Step SUMO until the first named vehicle is in the simulation; one that never
    departs is refused (nothing to drive, nothing written)."""
    limit = end if end is not None else sumo_cfg.begin + _DEPART_TIMEOUT
    wanted = set(fleet.select.ids)
    while not wanted.intersection(api.vehicle.getIDList()):
        if api.simulation.getTime() >= limit or api.simulation.getMinExpectedNumber() == 0:
            names = ", ".join(f"'{v}'" for v in fleet.select.ids)
            raise SimulationError(
                f"{request.sumocfg}: ego {names} never departed "
                f"(simulation ended at t = {api.simulation.getTime():.2f} s)"
            )
        scripts.apply(api, api.simulation.getTime() + sumo_cfg.step_length)
        api.simulationStep()


def _drive(api, fleet: Fleet, sumo_cfg, end, scripts, progress) -> str:
    """The tick loop: drive, step SUMO, observe; returns why the run ended."""
    single = _one_named(fleet)
    while True:
        t = float(api.simulation.getTime())
        why = _run_over(api, fleet, t, end)
        if why:
            return why
        fleet.drive()
        scripts.apply(api, t + sumo_cfg.step_length)
        c0 = time.perf_counter()
        _sumo_step(api, fleet)
        fleet.sumo_step_time += time.perf_counter() - c0
        fleet.observe()
        if progress is None:
            continue
        if single and fleet.active:
            v = next(iter(fleet.active.values())).vehicle
            progress(api.simulation.getTime(), v.s, v.line.length)
        elif end is not None:
            progress(api.simulation.getTime(), t - sumo_cfg.begin, end - sumo_cfg.begin)


def _one_named(fleet: Fleet) -> bool:
    return fleet.select.named and len(fleet.select.ids) == 1


def _run_over(api, fleet: Fleet, t: float, end: float | None) -> str:
    """Why the run is over at ``t`` [s], or "": the named vehicles all finished (a single
    ego's own ending), the end time, or a simulation with no vehicles left to come."""
    select = fleet.select
    if select.named and not fleet.active:
        if _one_named(fleet):
            return fleet.finished[-1].released_why
        if set(select.ids) <= {c.vid for c in fleet.finished} or not _more_to_come(api):
            return "all named vehicles finished"
    if end is not None and t >= end - 1e-9:
        return "end time reached"
    if not select.named and not _more_to_come(api):
        return "simulation ended"
    return ""


def _more_to_come(api) -> bool:
    return api.simulation.getMinExpectedNumber() > 0


def _sumo_step(api, fleet: Fleet) -> None:
    """One SUMO step. A TraCI ``remove`` of a controlled vehicle makes the step's update
    of its context subscription fail on the unknown vehicle (the step itself is done):
    that is the vehicle gone (the next observe tells), not an error of the run."""
    try:
        api.simulationStep()
    except api.TraCIException:
        if set(fleet.active) <= set(api.vehicle.getIDList()):
            raise


def _status(fleet: Fleet, ended_by: str) -> str:
    """A single ego: its own ending decides. Several vehicles: the run is complete when
    the simulation ran to its end; a vehicle that failed is a result of the run (counted
    in ``vehicles_failed``), not a failure of it."""
    if _one_named(fleet):
        return (
            "complete" if ended_by in _COMPLETE_ENDINGS
            else "failed" if ended_by in FAILURE_ENDINGS else "aborted"
        )  # fmt: skip
    return "complete" if ended_by in _RUN_ENDINGS else "aborted"


def _vehicle_status(c: Controlled) -> str:
    why = c.released_why
    if why in FAILURE_ENDINGS:
        return "failed"
    return "complete" if why in (*_COMPLETE_ENDINGS, *_RUN_ENDINGS) else "aborted"


def _timing(stages: dict, ego_stage: dict, ticks: int, rows: int, solve: float) -> dict:
    """[s] wall-clock totals per stage of the tick loop (measurements, not results).

    ``ego`` is the vehicles' whole advance (planner + controller + plant + their logging
    and Frenet projection); ``sumo_io`` the TraCI calls around the step (moveToXY,
    speeds); ``perception`` the neighbour read + Frenet; ``mpc_solve`` the MPC's update +
    solve, within ``controller``.
    """
    out = {k: v for k, v in stages.items() if k != "perceived"}
    out.update(ego_stage)
    if "logging" in ego_stage:
        out["logging"] = stages["logging"] + ego_stage["logging"]
    out["mpc_solve"] = solve
    out["sumo_ticks"] = ticks
    out["controller_ticks"] = rows
    out["mean_perceived"] = stages["perceived"] / ticks if ticks else 0.0
    return out


def _fleet_timing(fleet: Fleet) -> dict:
    """The stage sums over every controlled vehicle (``sumo_ticks``: the SUMO steps the
    vehicles were driven, summed over vehicles)."""
    stages: dict[str, float] = {"sumo_step": fleet.sumo_step_time, "perceived": 0.0}
    ego_stage: dict[str, float] = {}
    for r in fleet.results:
        for k, x in r.stage.items():
            stages[k] = stages.get(k, 0.0) + x
        for k, x in r.ego_timing.items():
            ego_stage[k] = ego_stage.get(k, 0.0) + x
    stages.setdefault("logging", 0.0)
    results = fleet.results
    return _timing(stages, ego_stage, sum(r.ticks for r in results),
                   sum(r.rows for r in results), sum(r.mpc_solve for r in results))  # fmt: skip


def _single(fleet: Fleet) -> bool:
    """One named vehicle, driven: the one-ego summary."""
    return _one_named(fleet) and len(fleet.finished) == 1


_SUMMED = ("tet_s", "tit_s2", "distance_m", "lane_changes", "solver_failures",
           "planner_fallbacks", "emergency_brakings", "red_lights_passed", "signals_passed",
           "junction_conflicts", "lane_change_episodes")  # fmt: skip
_MINIMA = ("min_ttc_s", "min_ttc_2d_s", "min_thw_s", "min_gap_m")
_MAXIMA = ("max_drac_mps2", "peak_lat_accel_mps2", "peak_long_jerk_mps3",
           "peak_lat_jerk_mps3", "peak_tracking_error_m", "peak_lane_offset_m")  # fmt: skip


def _totals(vehicles: list[dict]) -> dict:
    """The run's figures over its controlled vehicles: counts summed, extremes of the
    extremes, speeds and tracking errors weighted by each vehicle's controller ticks."""
    out: dict = {}
    for key in _SUMMED:
        out[key] = sum(_num(v.get(key), 0.0) for v in vehicles)
    for key in _MINIMA:
        out[key] = min((_num(v.get(key), math.inf) for v in vehicles), default=math.inf)
    for key in _MAXIMA:
        out[key] = max((_num(v.get(key), 0.0) for v in vehicles), default=0.0)
    ticks = np.array([v["controller_ticks"] for v in vehicles], dtype=float)
    if ticks.sum() > 0:
        speed = np.array([_num(v.get("mean_speed_mps"), 0.0) for v in vehicles])
        rms = np.array([_num(v.get("rms_tracking_error_m"), 0.0) for v in vehicles])
        out["mean_speed_mps"] = float(np.dot(ticks, speed) / ticks.sum())
        out["rms_tracking_error_m"] = float(np.sqrt(np.dot(ticks, rms**2) / ticks.sum()))
    else:
        out["mean_speed_mps"] = out["rms_tracking_error_m"] = math.nan
    return out


def _num(value, default: float) -> float:
    """A figure as a float; None or NaN (no value) as ``default``."""
    if isinstance(value, int | float) and not (isinstance(value, float) and math.isnan(value)):
        return float(value)
    return default


def fleet_summary(fleet: Fleet, status: str, ended_by: str,
                  request: RunRequest | None = None) -> dict:  # fmt: skip
    """What the run was and how it ended, from the released vehicles' results. One
    controlled vehicle: its figures at the top level (the one-ego summary); several: per
    vehicle under ``vehicles`` and the run's totals at the top."""
    wall = time.perf_counter() - fleet.wall_start
    head = {
        "status": status,
        "ended_by": ended_by,
        "sumocfg": str(Path(request.sumocfg).resolve()) if request else fleet.setup.where,
        "seed": request.seed if request else fleet.setup.seed,
        "versions": {"sumo": sumo_version(), "sumo_apf": __version__,
                     "clarabel": importlib.metadata.version("clarabel")},  # fmt: skip
    }
    if _single(fleet):
        out = _one_ego_summary(fleet, head, ended_by, wall)
    else:
        out = _fleet_summary(fleet, head, wall)
    out["timing"] = _fleet_timing(fleet)
    return out


def _one_ego_summary(fleet: Fleet, head: dict, ended_by: str, wall: float) -> dict:
    r = fleet.results[0]
    return {
        **head, "ego_id": r.vid, **r.info,
        "simulated_duration_s": r.duration,
        "route_completed": ended_by == "route completed",
        **r.figures,
        "teleports": len(fleet.teleports), "teleport_events": fleet.teleports,
        "ego_teleported": any(e["id"] == r.vid for e in fleet.teleports),
        "planner": fleet.setup.planner,
        "wall_time_s": wall,
        "real_time_factor": r.duration / wall if wall > 0 else 0.0,
        "config": r.cfg.to_dict(),
    }  # fmt: skip


def _fleet_summary(fleet: Fleet, head: dict, wall: float) -> dict:
    duration = float(fleet.api.simulation.getTime()) - fleet.begin_time
    vehicles = [_vehicle_entry(c) for c in fleet.finished]
    pairs = _pair_collisions(fleet)
    return {
        **head, "planner": fleet.setup.planner, "selection": fleet.select.describe(),
        "simulated_duration_s": duration,
        "controlled_vehicles": len(vehicles),
        "vehicles_failed": sum(e["status"] == "failed" for e in vehicles),
        "vehicles_completed_route": sum(e["route_completed"] for e in vehicles),
        "declined_vehicles": len(fleet.declined), "declined": fleet.declined,
        "not_departed": sorted(set(fleet.select.ids) - {c.vid for c in fleet.finished}),
        **_totals(vehicles),
        "collisions": len(pairs), "collision_events": pairs,
        "sumo_collisions": len(fleet.network_collisions.events),
        "sumo_collision_events": fleet.network_collisions.events,
        "network_collisions": network_collisions(pairs, fleet.network_collisions.events,
                                                 vehicles),  # fmt: skip
        "teleports": len(fleet.teleports), "teleport_events": fleet.teleports,
        "wall_time_s": wall,
        "real_time_factor": duration / wall if wall > 0 else 0.0,
        "vehicles": vehicles,
        "config": fleet.setup.config.to_dict(),
    }  # fmt: skip


def network_collisions(pairs: list[dict], sumo_events: list[dict], vehicles: list[dict]) -> int:
    """Collisions anywhere in the network: our footprint check's for every pair with a
    controlled vehicle, SUMO's own for pairs of SUMO's vehicles. SUMO's check is by lane
    (no sublane model): a controlled vehicle half-way through a lane change is on one lane
    for SUMO, which reports a car in that lane overlapping it along the lane as a
    collision (seen: a car 0.3-0.8 m to the side of a changing controlled truck's rear);
    its reports that involve a controlled vehicle are left to our check of that pair."""
    windows = [(v["id"], v["taken_over_s"], v["released_s"]) for v in vehicles]

    def controlled(vid: str, t: float) -> bool:
        return any(i == vid and a - 1e-9 <= t <= b + 1e-9 for i, a, b in windows)

    sumo_only = [e for e in sumo_events
                 if not (controlled(e["collider"], e["t"]) or controlled(e["victim"], e["t"]))]
    return len(pairs) + len(sumo_only)


def _vehicle_entry(c: Controlled) -> dict:
    r = c.result
    return {
        "id": c.vid, "status": _vehicle_status(c), "taken_over_s": c.taken_over_s,
        "released_s": c.released_s, "released_why": c.released_why,
        "route_completed": c.released_why == "route completed",
        "simulated_duration_s": r.duration, "controller_ticks": r.rows, **r.figures,
        "vehicle_params": dataclasses.asdict(r.cfg.vehicle),  # its own size
    }  # fmt: skip


def _pair_collisions(fleet: Fleet) -> list[dict]:
    """Contacts of controlled vehicles, one per pair and onset (two controlled vehicles
    both see theirs), with the controlled vehicles whose check found them at fault."""
    seen = sorted(((e["t"], r.vid, e) for r in fleet.results
                   for e in r.figures["collision_events"]), key=lambda item: item[:2])  # fmt: skip
    merged: dict[tuple[str, str], dict] = {}
    out = []
    for _, vid, e in seen:
        pair = tuple(sorted((vid, e["other"])))
        last = merged.get(pair)
        if last is not None and e["t"] - last["t"] <= fleet.step_length + 1e-9:
            if e["ego_at_fault"] and vid not in last["at_fault"]:
                last["at_fault"].append(vid)
            continue
        event = {"t": e["t"], "vehicles": list(pair),
                 "relative_speed_mps": e["relative_speed_mps"],
                 "at_fault": [vid] if e["ego_at_fault"] else []}  # fmt: skip
        merged[pair] = event
        out.append(event)
    return out
