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

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from sumo_apf import metrics
from sumo_apf.config import SimConfig, default_config, periods_in_plant_steps
from sumo_apf.controlled import PLANNERS, TRAFFIC_COLUMNS, TRAJECTORY_COLUMNS
from sumo_apf.errors import InputError, SimulationError
from sumo_apf.fleet import Fleet, Selection
from sumo_apf.outcome import FAILURE_ENDINGS
from sumo_apf.recorder import prepare_out_dir, write_json
from sumo_apf.run_summary import COMPLETE_ENDINGS, RUN_ENDINGS, one_named
from sumo_apf.scenario import ObstacleSpec, SpeedScripts
from sumo_apf.sumo.bridge import CAR_LIKE, ROAD_VEHICLES
from sumo_apf.sumo.network import read_net
from sumo_apf.sumo.session import SumoSession, read_sumocfg
from sumo_apf.sumo.ssm import SSM_FILE, read_ssm, ssm_options
from sumo_apf.sumo.tripinfo import TRIPINFO_FILE, read_tripinfo, tripinfo_options

__all__ = ["PLANNERS", "TRAFFIC_COLUMNS", "TRAJECTORY_COLUMNS", "RunRequest", "run"]

# Columns that hold measured wall-clock times (excluded from reproducibility checks).
TIMING_COLUMNS = (
    "mpc_solve_time", "controller_time", "planner_time", "path_time", "speed_time",
)  # fmt: skip
_DEPART_TIMEOUT = 3600.0  # [s] simulated time to wait for the ego when no end is given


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


def run(request: RunRequest, progress: ProgressFn | None = None) -> dict:
    """Run one co-simulation and write its folder; returns the summary."""
    cfg = request.config
    select = _selection(request)
    sumo_cfg = read_sumocfg(request.sumocfg)
    periods_in_plant_steps(cfg.timing, sumo_cfg.step_length)  # refused before SUMO starts
    net = read_net(sumo_cfg.net_file)
    end = request.end if request.end is not None else sumo_cfg.end
    if end is not None and end <= sumo_cfg.begin:
        raise InputError(f"{request.sumocfg}: end time {end:g} s is not after the begin time "
                         f"{sumo_cfg.begin:g} s (times on SUMO's clock, not durations)")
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
        if select.vtype:
            _check_vtype(api, select.vtype, request.sumocfg)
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


def _check_vtype(api, vtype: str, where) -> None:
    """Refuse an --ego-type the simulation does not define, or whose vehicle class the
    stack does not drive (before anything is written: such a run would drive nobody)."""
    known = api.vehicletype.getIDList()
    if vtype not in known:
        raise InputError(f"{where}: no vType '{vtype}' in the simulation "
                         f"(its vTypes: {', '.join(sorted(known))})")  # fmt: skip
    vclass = api.vehicletype.getVehicleClass(vtype)
    if vclass not in CAR_LIKE:
        raise InputError(f"{where}: vType '{vtype}' is of vClass '{vclass}', which the stack "
                         f"does not drive ({ROAD_VEHICLES})")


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
    single = one_named(fleet)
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


def _run_over(api, fleet: Fleet, t: float, end: float | None) -> str:
    """Why the run is over at ``t`` [s], or "": the named vehicles all finished (a single
    ego's own ending), the end time, or a simulation with no vehicles left to come."""
    select = fleet.select
    if select.named and not fleet.active:
        if one_named(fleet):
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
    if one_named(fleet):
        return (
            "complete" if ended_by in COMPLETE_ENDINGS
            else "failed" if ended_by in FAILURE_ENDINGS else "aborted"
        )  # fmt: skip
    return "complete" if ended_by in RUN_ENDINGS else "aborted"
