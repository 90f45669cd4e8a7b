"""The summary of a run: what it was, how it ended, the controlled vehicles' figures.

One named vehicle: its figures at the top level (the one-ego summary, as before mixed
traffic). Several: each under ``vehicles`` (take-over, release and why, status, figures)
and the run's totals at the top: counts summed, minima of the minima, speeds and
tracking errors weighted by ticks, contacts merged per pair, network collisions.
"""

from __future__ import annotations

import dataclasses
import importlib.metadata
import math
import subprocess
import time
from functools import cache
from pathlib import Path

import numpy as np

from sumo_apf import __version__
from sumo_apf.outcome import FAILURE_ENDINGS
from sumo_apf.sumo.session import sumo_version

# the stack drove its route up to a U-turn (which its reference line cannot follow) and
# gave the vehicle back to SUMO there
U_TURN_ENDING = "route turns back here: given back to SUMO"
COMPLETE_ENDINGS = ("route completed", "end time reached", U_TURN_ENDING)  # a one-ego run's
# how a run of several controlled vehicles ends normally
RUN_ENDINGS = ("end time reached", "simulation ended", "all named vehicles finished")


def one_named(fleet) -> bool:
    return fleet.select.named and len(fleet.select.ids) == 1


def _vehicle_status(c) -> str:
    why = c.released_why
    if why in FAILURE_ENDINGS:
        return "failed"
    return "complete" if why in (*COMPLETE_ENDINGS, *RUN_ENDINGS) else "aborted"


def _timing(stages: dict, ego_stage: dict, ticks: int, rows: int, solve: float) -> dict:
    """[s] wall-clock totals per stage of the tick loop (measurements, not results).

    ``ego`` is the vehicles' whole advance (planner + controller + plant + their logging
    and Frenet projection); ``sumo_io`` the TraCI calls around the step (moveToXY,
    speeds); ``perception`` the neighbour read + Frenet; ``mpc_solve`` the MPC's update +
    solve, within ``controller``. Outside the loop: ``take_over`` (route geometry and
    planner of each vehicle taken over) and ``release`` (its logs' metrics and files).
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


def _fleet_timing(fleet) -> dict:
    """The stage sums over every controlled vehicle (``sumo_ticks``: the SUMO steps the
    vehicles were driven, summed over vehicles)."""
    stages: dict[str, float] = {"sumo_step": fleet.sumo_step_time, "perceived": 0.0,
                                "take_over": fleet.take_over_time,
                                "release": fleet.release_time}  # fmt: skip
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


def _single(fleet) -> bool:
    """One named vehicle, driven: the one-ego summary."""
    return one_named(fleet) and len(fleet.finished) == 1


_SUMMED = ("tet_s", "tit_s2", "distance_m", "lane_changes", "solver_failures",
           "planner_fallbacks", "safety_row_relaxed", "emergency_brakings",
           "red_lights_passed", "signals_passed", "junction_conflicts",
           "lane_change_episodes", "reroutes_undone")  # fmt: skip
_REAL_SUMS = ("tet_s", "tit_s2", "distance_m")
_MINIMA = ("min_ttc_s", "min_ttc_2d_s", "min_thw_s", "min_gap_m")
_MAXIMA = ("max_drac_mps2", "peak_lat_accel_mps2", "peak_long_jerk_mps3",
           "peak_lat_jerk_mps3", "peak_tracking_error_m", "peak_lane_offset_m")  # fmt: skip


def _totals(vehicles: list[dict]) -> dict:
    """The run's figures over its controlled vehicles: counts summed, extremes of the
    extremes, speeds and tracking errors weighted by each vehicle's controller ticks."""
    out: dict = {}
    for key in _SUMMED:
        total = sum(_num(v.get(key), 0.0) for v in vehicles)
        out[key] = total if key in _REAL_SUMS else int(total)  # the counts stay counts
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


def fleet_summary(fleet, status: str, ended_by: str,
                  request=None) -> dict:  # fmt: skip
    """What the run was and how it ended, from the released vehicles' results. One
    controlled vehicle: its figures at the top level (the one-ego summary); several: per
    vehicle under ``vehicles`` and the run's totals at the top."""
    now = time.perf_counter()
    wall = now - fleet.wall_start
    head = {
        "status": status,
        "ended_by": ended_by,
        "sumocfg": str(Path(request.sumocfg).resolve()) if request else fleet.setup.where,
        "seed": request.seed if request else fleet.setup.seed,
        "versions": {"sumo": sumo_version(), "sumo_apf": __version__,
                     "clarabel": importlib.metadata.version("clarabel"),
                     **source_revision()},  # fmt: skip
    }
    if _single(fleet):
        # the ego's run, from its take-over: SUMO's steps before it departs are not its
        # simulated time, so their wall time is not charged to its real-time factor
        driven = now - (fleet.first_take_over_at or fleet.wall_start)
        out = _one_ego_summary(fleet, head, ended_by, driven, wall - driven)
    else:
        out = _fleet_summary(fleet, head, wall)
    out["timing"] = _fleet_timing(fleet)
    return out


@cache
def source_revision() -> dict:
    """{"sumo_apf_commit": hash, "sumo_apf_dirty": bool} when the package runs from a git
    checkout (an editable install: the version alone does not tell two trees apart);
    {} otherwise (an installed wheel, no git)."""
    try:
        # this very tree is tracked (not a wheel's copy in a virtualenv inside some checkout)
        _git("ls-files", "--error-unmatch", "__init__.py")
        commit = _git("rev-parse", "HEAD")
        dirty = bool(_git("status", "--porcelain", "--untracked-files=no", "--", "."))
    except (OSError, subprocess.SubprocessError):
        return {}
    return {"sumo_apf_commit": commit, "sumo_apf_dirty": dirty}


def _git(*args: str) -> str:
    """git's output run in the package's own folder; raises if git fails or is missing."""
    here = Path(__file__).resolve().parent
    return subprocess.run(["git", *args], cwd=here, capture_output=True, text=True,
                          check=True, timeout=10).stdout.strip()  # fmt: skip


def _one_ego_summary(fleet, head: dict, ended_by: str, wall: float, before: float) -> dict:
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
        "wall_time_before_departure_s": before,
        "real_time_factor": r.duration / wall if wall > 0 else 0.0,
        "config": r.cfg.to_dict(),
    }  # fmt: skip


def _fleet_summary(fleet, head: dict, wall: float) -> dict:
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
        "at_fault_collisions": sum(bool(e["at_fault"]) for e in pairs),
        "sumo_collisions": len(fleet.sumo_collisions.events),
        "sumo_collision_events": fleet.sumo_collisions.events,
        "network_collisions": network_collisions(pairs, fleet.sumo_collisions.events,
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


def _vehicle_entry(c) -> dict:
    r = c.result
    return {
        "id": c.vid, "status": _vehicle_status(c), "taken_over_s": c.taken_over_s,
        "released_s": c.released_s, "released_why": c.released_why,
        "route_completed": c.released_why == "route completed",
        "simulated_duration_s": r.duration, "controller_ticks": r.rows, **r.figures,
        "vehicle_params": dataclasses.asdict(r.cfg.vehicle),  # its own size
    }  # fmt: skip


def _pair_collisions(fleet) -> list[dict]:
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
