"""The plugin: the paper's stack drives a selection of a running SUMO simulation's vehicles.

Works on the ``traci`` or ``libsumo`` module of the user's own script::

    fleet = Fleet(traci, "my.net.xml", Selection(penetration=0.2, seed=7))
    while traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()
        fleet.step()
    summary = fleet.close("my_run")      # trajectory.parquet, traffic.parquet, summary.json

``step`` (once after each ``simulationStep``) reads what SUMO reports once for all
vehicles, lets each controlled vehicle observe the step, releases the ones that finished
(route completed, arrived, teleported, removed, failed), takes over the newly inserted
ones the selection picks, and drives every controlled vehicle over the coming step
(moveToXY: SUMO applies it in the next ``simulationStep``). The CLI's run loop is built
on the same class (``cosim.run``).

Who is taken over (``Selection``): named ids; every vehicle of a vType; or a share of the
vehicles SUMO inserts, each drawn once at its departure from (seed, id) alone, so the
same seed picks the same vehicles whatever else changes. Shares and vTypes take road
vehicles only (``CAR_LIKE`` classes: no rail, two-wheelers or pedestrians), and a vehicle
whose route cannot be driven by the stack (too short, or a road the reference line cannot
follow) is left to SUMO and listed under ``declined`` with the reason.
"""

from __future__ import annotations

import random
import time
import zlib
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import pandas as pd

from sumo_apf import metrics
from sumo_apf.config import SimConfig, default_config, periods_in_plant_steps
from sumo_apf.controlled import (
    PLANNERS,
    TRAFFIC_COLUMNS,
    TRAJECTORY_COLUMNS,
    CollisionTracker,
    ControlledVehicle,
    DriveSetup,
    StepView,
    VehicleResult,
)
from sumo_apf.errors import InputError, SimulationError
from sumo_apf.recorder import ParquetAppender, prepare_out_dir, write_json
from sumo_apf.run_summary import fleet_summary
from sumo_apf.sumo.bridge import CAR_LIKE
from sumo_apf.sumo.network import read_net


@dataclass(frozen=True)
class Selection:
    """Which vehicles the stack drives: ``ids``, or every vehicle of ``vtype``, or a
    ``penetration`` share [0, 1] of all road vehicles (drawn from ``seed`` and the id)."""

    ids: tuple[str, ...] = ()
    vtype: str = ""
    penetration: float | None = None
    seed: int = 0

    def __post_init__(self) -> None:
        given = sum((bool(self.ids), bool(self.vtype), self.penetration is not None))
        if given != 1:
            raise InputError("select vehicles by exactly one of: ids, vtype, penetration")
        if self.penetration is not None and not 0.0 <= self.penetration <= 1.0:
            raise InputError(f"penetration {self.penetration}: expected a share in [0, 1]")

    @property
    def named(self) -> bool:
        return bool(self.ids)

    def picks(self, api: ModuleType, vid: str) -> bool:
        if self.ids:
            return vid in self.ids
        if api.vehicle.getVehicleClass(vid) not in CAR_LIKE:
            return False
        if self.vtype:
            return api.vehicle.getTypeID(vid) == self.vtype
        # one draw per vehicle from (seed, id): independent of departure order
        return random.Random(f"{self.seed}/{vid}").random() < self.penetration

    def describe(self) -> dict:
        if self.ids:
            return {"ids": list(self.ids)}
        if self.vtype:
            return {"vtype": self.vtype}
        return {"penetration": self.penetration, "seed": self.seed}


@dataclass
class Controlled:
    """A controlled vehicle with its take-over and release: ``vehicle`` while driven,
    ``result`` once released."""

    vid: str
    vehicle: ControlledVehicle | None
    taken_over_s: float
    released_s: float | None = None
    released_why: str = ""
    result: VehicleResult | None = None


class Fleet:
    """The paper's stack on a selection of the vehicles of a running simulation."""

    def __init__(
        self,
        api: ModuleType,
        net,
        select: Selection,
        config: SimConfig | None = None,
        planner: str = "apf",
        seed: int = 42,
        where: str = "",
        desired_speed_from_sumo: bool = True,
        out_dir: str | Path | None = None,
    ) -> None:
        """``net``: the ``.net.xml`` path or a sumolib net; ``seed`` seeds perception
        noise; ``where`` names the run in messages; ``desired_speed_from_sumo``: each
        vehicle aims for its own SUMO desired speed (False: ``ego.desired_speed``);
        ``out_dir``: the run folder, written by ``close`` (each released vehicle's logs
        go there as it is released, so memory stays flat over a long run)."""
        if planner not in (*PLANNERS, "sumo"):
            known = ", ".join((*PLANNERS, "sumo"))
            raise InputError(f"unknown planner '{planner}' (known: {known})")
        config = config if config is not None else default_config()
        self.step_length = float(api.simulation.getDeltaT())
        periods_in_plant_steps(config.timing, self.step_length)  # refuses a bad timing now
        net = read_net(Path(net)) if isinstance(net, str | Path) else net
        self.api = api
        self.select = select
        self.setup = DriveSetup(config, planner, net, seed, where or "fleet",
                                desired_speed_from_sumo)  # fmt: skip
        self.active: dict[str, Controlled] = {}
        self.finished: list[Controlled] = []
        self.declined: list[dict] = []
        self._considered: set[str] = set()
        # SUMO's collision reports between any two vehicles, a pair counted once
        self.sumo_collisions = CollisionTracker(key=None)
        self.teleports: list[dict] = []
        self.sumo_step_time = 0.0  # [s] wall clock in simulationStep, when the loop times it
        # [s] wall clock of the take-overs (route geometry, planner) and the releases (the
        # logs' metrics, their parquet rows): a run's start-up and wind-down
        self.take_over_time = self.release_time = 0.0
        self.first_take_over_at: float | None = None  # [s] perf_counter, the first began
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self._logs: tuple[ParquetAppender, ParquetAppender] | None = None
        if self.out_dir is not None:
            prepare_out_dir(self.out_dir)
            self._logs = (
                ParquetAppender(self.out_dir / "trajectory.parquet", empty_trajectory()),
                ParquetAppender(self.out_dir / "traffic.parquet", empty_traffic()),
            )
        self.begin_time = float(api.simulation.getTime())  # [s] when the fleet was attached
        self.wall_start = time.perf_counter()

    @property
    def results(self) -> list[VehicleResult]:
        """The released vehicles' results, in release order."""
        return [c.result for c in self.finished]

    @property
    def vehicles(self) -> list[Controlled]:
        """Every vehicle taken over so far, released ones first."""
        return [*self.finished, *self.active.values()]

    def step(self) -> None:
        """Once after each ``simulationStep``: ``observe`` then ``drive``."""
        self.observe()
        self.drive()

    def observe(self) -> None:
        """What the last SUMO step did: releases and take-overs."""
        view = StepView.read(self.api)
        self.teleports.extend({"t": view.t, "id": v} for v in view.teleported)
        self.sumo_collisions.update(view.t, {
            tuple(sorted((c.collider, c.victim))):
            {"collider": c.collider, "victim": c.victim, "type": c.type}
            for c in view.collisions
        })  # fmt: skip
        for vid, c in list(self.active.items()):
            why = c.vehicle.observe(view)
            if why is not None:
                self._release(c, view.t, why, vid in view.present)
        for vid in sorted(view.present - self._considered):
            self._considered.add(vid)
            if self.select.picks(self.api, vid):
                self._take_over(vid, view.t)

    def drive(self) -> None:
        """Every controlled vehicle over the coming SUMO step, written back to SUMO."""
        for c in self.active.values():
            c.vehicle.control()

    def _take_over(self, vid: str, t: float) -> None:
        seed = self.setup.seed if self.select.named else _vehicle_seed(self.setup.seed, vid)
        began = time.perf_counter()
        try:
            vehicle = ControlledVehicle(self.api, vid, self.setup, seed, self.step_length)
        except (InputError, SimulationError) as exc:
            if self.select.named:  # asked for by name: the run cannot be what was asked
                raise
            self.declined.append({"t": t, "id": vid, "reason": str(exc)})
            return
        finally:
            self.take_over_time += time.perf_counter() - began
        if self.first_take_over_at is None:
            self.first_take_over_at = began
        self.active[vid] = Controlled(vid, vehicle, t)

    def _release(self, c: Controlled, t: float, why: str, present: bool) -> None:
        began = time.perf_counter()
        c.vehicle.release(why, present)
        c.released_s, c.released_why = t, why
        c.result, c.vehicle = c.vehicle.finish(), None  # its planner and plant go
        if self._logs is not None:  # its logs to disk now, not at the end
            self._logs[0].append(c.result.trajectory)
            self._logs[1].append(c.result.traffic)
            c.result.trajectory = c.result.traffic = None
        self.finished.append(self.active.pop(c.vid))
        self.release_time += time.perf_counter() - began

    def release(self, vid: str, why: str = "released by the caller") -> None:
        """Give ``vid`` back to SUMO now (its logs and figures stay)."""
        c = self.active.get(vid)
        if c is None:
            raise InputError(f"vehicle '{vid}' is not driven by this fleet")
        self._release(c, float(self.api.simulation.getTime()), why, True)

    def release_all(self, why: str) -> None:
        t = float(self.api.simulation.getTime())
        present = set(self.api.vehicle.getIDList())
        for c in list(self.active.values()):
            self._release(c, t, why, c.vid in present)

    def close(self, why: str = "end of run", status: str = "complete", request=None) -> dict:
        """Release every vehicle still driven, write the run folder (with ``out_dir``):
        trajectory.parquet, traffic.parquet, then summary.json; returns the summary."""
        self.release_all(why)
        summary = fleet_summary(self, status, why, request)
        if self._logs is not None:
            for log in self._logs:
                log.close()
            write_json(self.out_dir / "summary.json", metrics.json_safe(summary))
        return summary


def _vehicle_seed(seed: int, vid: str) -> int:
    """A perception seed per vehicle: the run's seed and the id (stable across runs)."""
    return (seed * 1_000_003 + zlib.crc32(vid.encode())) % 2**32


def empty_trajectory() -> pd.DataFrame:
    cols = {"id": object, **TRAJECTORY_COLUMNS}
    frame = pd.DataFrame({c: pd.Series(dtype=dt) for c, dt in cols.items()})
    for c in metrics.PER_TICK_COLUMNS:
        frame[c] = pd.Series(dtype=float)
    return frame


def empty_traffic() -> pd.DataFrame:
    cols = {"ego_id": object, **TRAFFIC_COLUMNS}
    return pd.DataFrame({c: pd.Series(dtype=dt) for c, dt in cols.items()})
