"""Scenario files: a network, the ego's start, scripted obstacles, optional background traffic.

A scenario (TOML) becomes a SUMO route file and .sumocfg written into the run folder,
plus speed scripts that the co-simulation applies to the obstacles every SUMO step.
Obstacles are real SUMO vehicles: SUMO's traffic sees them, only their speed is ours.

    [scenario]
    network = "../networks/straight.sumocfg"  # relative to this file
    end = 30.0                                # [s] simulated time
    seed = 1                                  # optional, default 42
    planner = "apf"                           # optional: apf | standard | sumo | lane-keep
    background_traffic = false                # optional: keep the network's own flows

    [ego]
    lane = 0                 # start lane, 0 = rightmost
    position = 100.0         # [m] front bumper along the route from its start
    speed_kmh = 70.0         # start speed
    desired_speed_kmh = 70.0 # optional, default = speed_kmh

    [[obstacles]]
    id = "right"             # optional, default obstacle<N>
    lane = 0
    distance = 50.0          # [m] ahead of the ego, front bumper to front bumper
    speed_kmh = 0.0
    length = 4.6             # optional [m]
    width = 1.8              # optional [m]
    [[obstacles.speed_changes]]
    at = 3.0                 # [s] simulation time the change starts
    to_kmh = 35.0
    over = 1.5               # [s] linear ramp duration
    [[obstacles.lane_changes]]
    at = 4.0                 # [s] simulation time the change starts
    to_lane = 1              # target lane, 0 = rightmost
    duration = 3.0           # [s] of the lateral move (0: SUMO's instant change)

    [config]                 # optional dotted-path overrides of sumo_apf.config
    "strategy.target_horizon" = 100.0
"""

from __future__ import annotations

import math
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sumo_apf.config import PLANNER_NAMES, SimConfig, default_config, with_overrides
from sumo_apf.errors import ConfigError, InputError
from sumo_apf.sumo.network import check_speed, read_net, speed_limit
from sumo_apf.sumo.session import parse_xml, read_sumocfg

KMH = 1.0 / 3.6
_OBSTACLE_TYPE = "scripted"
_LANE_REQUEST_MARGIN = 1.0  # [s] a scripted lane-change request outlasts its move by this


@dataclass(frozen=True)
class SpeedChange:
    at: float  # [s]
    to: float  # [m/s]
    over: float  # [s]


@dataclass(frozen=True)
class LaneChange:
    at: float  # [s]
    to_lane: int  # [-]
    duration: float  # [s] of the lateral move


@dataclass(frozen=True)
class ObstacleSpec:
    id: str
    lane: int
    distance: float  # [m] ahead of the ego, front bumpers
    speed: float  # [m/s]
    length: float  # [m]
    width: float  # [m]
    changes: tuple[SpeedChange, ...] = ()
    lane_changes: tuple[LaneChange, ...] = ()

    def speed_at(self, t: float) -> float:
        """[m/s] scripted speed at simulation time t: piecewise-linear ramps."""
        v = self.speed
        for c in self.changes:
            if t <= c.at:
                break
            frac = 1.0 if c.over <= 0 else min((t - c.at) / c.over, 1.0)
            v = v + frac * (c.to - v)
        return v

    @property
    def is_static(self) -> bool:
        return self.speed == 0.0 and not self.changes


@dataclass(frozen=True)
class Scenario:
    path: Path
    network: Path  # the network's .sumocfg
    end: float  # [s]
    seed: int
    planner: str
    background_traffic: bool
    ego_lane: int
    ego_position: float  # [m]
    ego_speed: float  # [m/s]
    desired_speed: float  # [m/s]
    obstacles: tuple[ObstacleSpec, ...]
    config: SimConfig


# -- reading and validating --------------------------------------------------------------

_SCHEMA: dict[str, dict[str, tuple[type, ...]]] = {
    "scenario": {"network": (str,), "end": (int, float), "seed": (int,), "planner": (str,),
                 "background_traffic": (bool,), "name": (str,), "description": (str,)},
    "ego": {"lane": (int,), "position": (int, float), "speed_kmh": (int, float),
            "desired_speed_kmh": (int, float)},
    "obstacles": {"id": (str,), "lane": (int,), "distance": (int, float),
                  "speed_kmh": (int, float), "length": (int, float), "width": (int, float),
                  "speed_changes": (list,), "lane_changes": (list,)},
    "speed_changes": {"at": (int, float), "to_kmh": (int, float), "over": (int, float)},
    "lane_changes": {"at": (int, float), "to_lane": (int,), "duration": (int, float)},
}  # fmt: skip
_REQUIRED = {
    "scenario": ("network", "end"),
    "ego": ("lane", "position", "speed_kmh"),
    "obstacles": ("lane", "distance", "speed_kmh"),
    "speed_changes": ("at", "to_kmh"),
    "lane_changes": ("at", "to_lane"),
}


def _check_table(path: Path, where: str, table: Any, kind: str) -> dict:
    if not isinstance(table, dict):
        raise InputError(f"{path}: [{where}] must be a table")
    schema = _SCHEMA[kind]
    for key, value in table.items():
        if key not in schema:
            raise InputError(
                f"{path}: unknown key '{key}' in [{where}] (known: {', '.join(schema)})"
            )
        types = schema[key]
        if isinstance(value, bool) and bool not in types:
            raise InputError(f"{path}: {where}.{key} = {value!r}: expected a number")
        if not isinstance(value, types):
            expected = " or ".join(t.__name__ for t in types)
            raise InputError(f"{path}: {where}.{key} = {value!r}: expected {expected}")
        if isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"{path}: {where}.{key} = {value!r}: expected a finite number")
    for key in _REQUIRED[kind]:
        if key not in table:
            raise InputError(f"{path}: [{where}] needs '{key}'")
    return table


def _non_negative(path: Path, key: str, value: float) -> float:
    if value < 0:
        raise InputError(f"{path}: {key} = {value}: expected a value >= 0")
    return float(value)


def _lane_changes(path: Path, where: str, raw: list) -> tuple[LaneChange, ...]:
    """An obstacle's scripted lane changes, by start time."""
    out = []
    for j, rc in enumerate(raw):
        key = f"{where}.lane_changes[{j}]"
        c = _check_table(path, key, rc, "lane_changes")
        if c["to_lane"] < 0:
            raise InputError(f"{path}: {key}.to_lane = {c['to_lane']}: expected a lane >= 0")
        out.append(LaneChange(
            _non_negative(path, f"{key}.at", c["at"]), c["to_lane"],
            _non_negative(path, f"{key}.duration", c.get("duration", 0.0)),
        ))  # fmt: skip
    return tuple(sorted(out, key=lambda c: c.at))


def read_toml(path: Path) -> dict:
    """The TOML file's tables; a missing or malformed file is one InputError line."""
    if not path.is_file():
        raise InputError(f"{path}: file does not exist")
    try:
        return tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: malformed TOML ({exc})") from exc


def load_scenario(path: Path) -> Scenario:
    path = Path(path)
    data = read_toml(path)
    known = ("scenario", "ego", "obstacles", "config")
    for key in data:
        if key not in known:
            raise InputError(f"{path}: unknown table [{key}] (known: {', '.join(known)})")
    for key in ("scenario", "ego"):
        if key not in data:
            raise InputError(f"{path}: missing table [{key}]")
    sc = _check_table(path, "scenario", data["scenario"], "scenario")
    ego = _check_table(path, "ego", data["ego"], "ego")
    network = (path.parent / sc["network"]).resolve()
    read_sumocfg(network)  # the network's files exist and parse
    end = float(sc["end"])
    if end <= 0:
        raise InputError(f"{path}: scenario.end = {end}: expected a time > 0 s")
    planner = sc.get("planner", "apf")
    if planner not in PLANNER_NAMES:
        raise InputError(
            f"{path}: scenario.planner = {planner!r}: expected one of {', '.join(PLANNER_NAMES)}"
        )
    ego_speed = _non_negative(path, "ego.speed_kmh", ego["speed_kmh"]) * KMH
    desired = _non_negative(path, "ego.desired_speed_kmh",
                            ego.get("desired_speed_kmh", ego["speed_kmh"])) * KMH  # fmt: skip
    obstacles = []
    raw_obstacles = data.get("obstacles", [])
    if not isinstance(raw_obstacles, list):
        raise InputError(f"{path}: obstacles must be an array of tables [[obstacles]]")
    for i, raw in enumerate(raw_obstacles):
        where = f"obstacles[{i}]"
        ob = _check_table(path, where, raw, "obstacles")
        changes = []
        for j, rc in enumerate(ob.get("speed_changes", [])):
            c = _check_table(path, f"{where}.speed_changes[{j}]", rc, "speed_changes")
            changes.append(SpeedChange(
                _non_negative(path, f"{where}.speed_changes[{j}].at", c["at"]),
                _non_negative(path, f"{where}.speed_changes[{j}].to_kmh", c["to_kmh"]) * KMH,
                _non_negative(path, f"{where}.speed_changes[{j}].over", c.get("over", 0.0)),
            ))  # fmt: skip
        lane_changes = _lane_changes(path, where, ob.get("lane_changes", []))
        obstacles.append(ObstacleSpec(
            id=ob.get("id", f"obstacle{i}"),
            lane=ob["lane"],
            distance=_non_negative(path, f"{where}.distance", ob["distance"]),
            speed=_non_negative(path, f"{where}.speed_kmh", ob["speed_kmh"]) * KMH,
            length=_non_negative(path, f"{where}.length", ob.get("length", 4.6)),
            width=_non_negative(path, f"{where}.width", ob.get("width", 1.8)),
            changes=tuple(sorted(changes, key=lambda c: c.at)),
            lane_changes=lane_changes,
        ))  # fmt: skip
    ids = [o.id for o in obstacles]
    if len(set(ids)) < len(ids) or "ego" in ids:
        raise InputError(f"{path}: obstacle ids must be unique and not 'ego' ({ids})")
    overrides = data.get("config", {})
    if not isinstance(overrides, dict):
        raise InputError(f"{path}: [config] must be a table of dotted keys")
    overrides = {"ego.desired_speed": desired, **overrides}
    try:
        config = with_overrides(default_config(), overrides)
    except ConfigError as exc:
        raise InputError(f"{path}: [config] {exc}") from exc
    return Scenario(
        path=path.resolve(),
        network=network,
        end=end,
        seed=int(sc.get("seed", 42)),
        planner=planner,
        background_traffic=bool(sc.get("background_traffic", False)),
        ego_lane=ego["lane"],
        ego_position=_non_negative(path, "ego.position", ego["position"]),
        ego_speed=ego_speed,
        desired_speed=desired,
        obstacles=tuple(obstacles),
        config=config,
    )


# -- turning it into SUMO input -----------------------------------------------------------


def _ego_route(network: Path) -> list[str]:
    """Edges of the route of the vehicle ``ego`` in the network's route files."""
    for route_file in read_sumocfg(network).route_files:
        root = parse_xml(route_file)
        routes = {r.get("id"): r.get("edges", "").split() for r in root.iter("route")}
        for veh in root.iter("vehicle"):
            if veh.get("id") == "ego":
                inner = veh.find("route")
                return inner.get("edges").split() if inner is not None else routes[veh.get("route")]
    raise InputError(f"{network}: no vehicle 'ego' in its route files to take the route from")


# Obstacles: scripted speed, never change lane on their own.
_SCRIPTED = {"vClass": "passenger", "minGap": "2.5", "maxSpeed": "60", "sigma": "0",
             "color": "yellow", "lcStrategic": "-1", "lcSpeedGain": "0", "lcKeepRight": "0",
             "lcCooperative": "0"}  # fmt: skip


def write_sumo_files(scenario: Scenario, folder: Path) -> Path:
    """Route file and .sumocfg for the scenario in ``folder``; returns the .sumocfg."""
    folder.mkdir(parents=True, exist_ok=True)
    net_cfg = read_sumocfg(scenario.network)
    v = scenario.config.vehicle
    root = ET.Element("routes")
    ET.SubElement(root, "vType", id="scn_ego", vClass="passenger", length=f"{v.length}",
                  width=f"{v.width}", minGap="2.0", maxSpeed="60", sigma="0",
                  color="red")  # fmt: skip
    for ob in scenario.obstacles:
        ET.SubElement(root, "vType", id=f"scn_{ob.id}", length=f"{ob.length}",
                      width=f"{ob.width}", **_SCRIPTED)  # fmt: skip
    net, route = read_net(net_cfg.net_file), _ego_route(scenario.network)
    _check_speeds(scenario, speed_limit(net, route))
    place = _Placer(net, route, scenario.path)
    for ob in scenario.obstacles:
        edges, pos = place(scenario.ego_position + ob.distance, ob.id, ob.lane)
        for c in ob.lane_changes:  # its target lanes exist where it starts
            place(scenario.ego_position + ob.distance, f"{ob.id} lane_changes.to_lane", c.to_lane)
        veh = ET.SubElement(root, "vehicle", id=ob.id, type=f"scn_{ob.id}", depart="0",
                            departLane=str(ob.lane), departPos=f"{pos}",
                            departSpeed=f"{ob.speed}", insertionChecks="none")  # fmt: skip
        ET.SubElement(veh, "route", edges=" ".join(edges))
    edges, pos = place(scenario.ego_position, "ego", scenario.ego_lane)
    # The scenario places every vehicle: SUMO's safe-insertion checks must not delay it.
    veh = ET.SubElement(root, "vehicle", id="ego", type="scn_ego", depart="0",
                        departLane=str(scenario.ego_lane), departPos=f"{pos}",
                        departSpeed=f"{scenario.ego_speed}", insertionChecks="none")  # fmt: skip
    ET.SubElement(veh, "route", edges=" ".join(edges))
    route_files = [_write(root, folder / "scenario.rou.xml")]
    if scenario.background_traffic:
        for i, rf in enumerate(net_cfg.route_files):
            bg = parse_xml(rf)
            for veh in [x for x in bg.iter("vehicle") if x.get("id") == "ego"]:
                bg.remove(veh)
            route_files.append(_write(bg, folder / f"background{i}.rou.xml"))
    cfg = ET.Element("configuration")
    inp = ET.SubElement(cfg, "input")
    ET.SubElement(inp, "net-file", value=str(net_cfg.net_file))
    ET.SubElement(inp, "route-files", value=",".join(route_files))
    tm = ET.SubElement(cfg, "time")
    ET.SubElement(tm, "begin", value="0")
    ET.SubElement(tm, "end", value=f"{scenario.end}")
    ET.SubElement(tm, "step-length", value=f"{net_cfg.step_length}")
    duration = _lane_change_duration(scenario)
    if duration > 0:
        # SUMO's simple continuous lane change: lateral moves take time, not one step
        proc = ET.SubElement(cfg, "processing")
        ET.SubElement(proc, "lanechange.duration", value=f"{duration}")
    out = folder / "scenario.sumocfg"
    _write(cfg, out)
    return out


def _lane_change_duration(scenario: Scenario) -> float:
    """[s] SUMO's global lane-change duration: the longest scripted one (each change sets
    its own lateral speed, ``SpeedScripts``); 0 (instant) when none is scripted."""
    return max((c.duration for ob in scenario.obstacles for c in ob.lane_changes), default=0.0)


def _check_speeds(scenario: Scenario, limit: float) -> None:
    """Every speed the scenario asks for, against the road's limit plus the margin."""
    margin = scenario.config.ego.speed_limit_margin
    where = f"{scenario.path}: "
    check_speed(where + "ego.speed_kmh", scenario.ego_speed, limit, margin)
    check_speed(where + "ego.desired_speed_kmh", scenario.desired_speed, limit, margin)
    for i, ob in enumerate(scenario.obstacles):
        for k, v in enumerate([ob.speed] + [c.to for c in ob.changes]):
            key = "speed_kmh" if k == 0 else f"speed_changes[{k - 1}].to_kmh"
            check_speed(where + f"obstacles[{i}].{key}", v, limit, margin)


class _Placer:
    """Route position [m] -> (remaining route edges, position on the first of them)."""

    def __init__(self, net, edges: list[str], source: Path) -> None:
        self.net, self.edges, self.source = net, edges, source

    def __call__(self, position: float, vid: str, lane: int) -> tuple[list[str], float]:
        for k, eid in enumerate(self.edges):
            edge = self.net.getEdge(eid)
            if position < edge.getLength():
                if lane >= edge.getLaneNumber():
                    raise InputError(
                        f"{self.source}: {vid} lane {lane} does not exist on edge '{eid}' "
                        f"({edge.getLaneNumber()} lanes)"
                    )
                return self.edges[k:], position
            position -= edge.getLength()
        raise InputError(f"{self.source}: {vid} is placed beyond the end of the route")


def _write(root: ET.Element, path: Path) -> str:
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="unicode")
    return path.name


class SpeedScripts:
    """Applies the obstacles' scripted speeds and lane changes each SUMO step (SUMO's own
    control off: lane-change mode 0 still executes TraCI's changeLane requests)."""

    def __init__(self, obstacles: tuple[ObstacleSpec, ...]) -> None:
        self.obstacles = obstacles
        self._taken: set[str] = set()
        self._started: set[tuple[str, int]] = set()  # (obstacle id, lane-change index)

    def apply(self, api, t_next: float) -> None:
        """Set every present obstacle's speed for the step that ends at ``t_next``."""
        present = set(api.vehicle.getIDList())
        for ob in self.obstacles:
            if ob.id not in present:
                continue
            if ob.id not in self._taken:
                api.vehicle.setSpeedMode(ob.id, 0)
                api.vehicle.setLaneChangeMode(ob.id, 0)
                self._taken.add(ob.id)
            api.vehicle.setSpeed(ob.id, ob.speed_at(t_next))
            self._change_lanes(api, ob, t_next)

    def _change_lanes(self, api, ob: ObstacleSpec, t_next: float) -> None:
        """Request each scripted change once its time has come, at the lateral speed
        that crosses one lane in its duration."""
        for k, c in enumerate(ob.lane_changes):
            if t_next < c.at or (ob.id, k) in self._started:
                continue
            self._started.add((ob.id, k))
            if c.duration > 0:
                width = api.lane.getWidth(api.vehicle.getLaneID(ob.id))
                api.vehicle.setMaxSpeedLat(ob.id, width / c.duration)
            # the request holds until the move is done (SUMO drops it after this long)
            api.vehicle.changeLane(ob.id, c.to_lane, c.duration + _LANE_REQUEST_MARGIN)
