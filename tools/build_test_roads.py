"""Build the test roads of tests/data/roads/ (awkward SUMO topologies for the ego).

    python tools/build_test_roads.py [--out DIR] [--only NAME ...] [--no-check]

Each road NAME gets a folder DIR/NAME/ (default tests/data/roads/NAME/) with
NAME.net.xml (netconvert from plain-XML nodes/edges/connections, or netgenerate),
NAME.rou.xml (a vehicle ``ego`` plus light background traffic that departs after it
and is slower, or crosses its path) and NAME.sumocfg.  accel_lane_exit has two
configurations instead: accel_lane.sumocfg/.rou.xml (ego on the on-ramp, 1800 veh/h
on the mainline) and exit.sumocfg/.rou.xml (ego in the left mainline lane, leaving
by the exit ramp).

Unless --no-check, every road is then checked: the lane count of every edge the
ego's route uses is what the road intends (read back with sumolib), and a plain
``sumo -c CFG`` run (SUMO driving everything, the ego included) must end without
errors or teleports, with the ego departed and arrived.

Roads (lane width 3.5 m; 0 = rightmost lane, as in SUMO):

* lane_add_right  motorway 2 -> 3 -> 2 lanes: a lane is added on the right for 300 m
                  and dropped again; the dropped lane merges (zipper) into the next.
* lane_drop_left  3 -> 2 lanes, the LEFT lane is dropped (right road edges aligned).
* polyline_corners  2 lanes, a coarse polyline with 20 deg corners, no smoothing.
* ring_two_laps   a ring of radius 150 m in four edges; the ego enters by a spur,
                  drives two full laps and leaves by another spur a quarter further.
* lefthand        2-lane S-curve built with netconvert --lefthand.
* grid_turns      netgenerate 3x3 grid, priority junctions, route with right and left turns.
* accel_lane_exit  on-ramp joining by a 250 m acceleration lane that ends, exit ramp
                  leaving from a 150 m deceleration lane further on.
* grid_signals    netgenerate 3x3 grid with traffic lights at the nine crossings.
* spider_signals  netgenerate spider (5 arms, 3 circles) with traffic lights.
* priority_cross  a one-lane minor road crossing a major one (priority junction), a
                  platoon on the major road arriving with the ego.
* sharp_turn      a crossing of two-way streets (3.2 m lanes) with a right turn of ~100
                  deg that SUMO draws tighter than a car can steer; a car waits in the
                  oncoming lane at the junction.
"""

from __future__ import annotations

import argparse
import math
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import sumolib

REPO = Path(__file__).resolve().parent.parent
OUT = REPO / "tests" / "data" / "roads"

LANE_WIDTH = 3.5  # [m]
STEP_LENGTH = 0.05  # [s]
EGO_DESIRED = 19.44  # [m/s] the package's default desired speed (70 km/h)
END_MARGIN = 40.0  # [s] after the ego would arrive at its cruise speed
SIGNAL_ALLOWANCE = 45.0  # [s] per traffic light on the ego's route (a red phase)

NETCONVERT_OPTIONS = [
    "--offset.disable-normalization", "true",  # keep our coordinates
    "--no-turnarounds", "true",
    "--geometry.remove", "false",  # never merge our edges or drop shape points
    "--geometry.avoid-overlap", "false",
    "--junctions.corner-detail", "5",
    "--junctions.internal-link-detail", "5",
]  # fmt: skip

NETGENERATE_OPTIONS = [
    "--default.lanenumber", "2",
    "--default.lanewidth", str(LANE_WIDTH),
    "--default.speed", "13.89",
    "--no-turnarounds", "true",
]  # fmt: skip

VTYPES = """\
    <vType id="ego_type" vClass="passenger" length="4.85" width="1.85" minGap="2.0" maxSpeed="40" color="red" carFollowModel="Krauss" sigma="0"/>
    <vType id="slow" vClass="passenger" length="4.6" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" tau="1.0" speedFactor="normc(0.6,0.04,0.52,0.66)" color="cyan"/>
    <vType id="car" vClass="passenger" length="4.6" width="1.8" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" tau="1.0" speedFactor="normc(1.0,0.08,0.8,1.15)" color="yellow"/>
"""  # noqa: E501


# ----------------------------------------------------------------------------
# Plain-XML helpers


def xy(points) -> str:
    return " ".join(f"{x:.3f},{y:.3f}" for x, y in points)


def arc(cx: float, cy: float, r: float, a0: float, a1: float, step: float = 3.0) -> list:
    """Points on a circle from angle a0 to a1 [deg] (counter-clockwise if a1 > a0)."""
    n = max(2, math.ceil(abs(math.radians(a1 - a0)) * r / step))
    return [
        (cx + r * math.cos(math.radians(a0 + (a1 - a0) * i / n)),
         cy + r * math.sin(math.radians(a0 + (a1 - a0) * i / n)))
        for i in range(n + 1)
    ]  # fmt: skip


def nodes_xml(nodes: dict[str, tuple[float, float, str]]) -> str:
    lines = [
        f'    <node id="{n}" x="{x:.3f}" y="{y:.3f}" type="{t}"/>' for n, (x, y, t) in nodes.items()
    ]
    return "<nodes>\n" + "\n".join(lines) + "\n</nodes>\n"


def edge(eid: str, frm: str, to: str, lanes: int, speed: float, shape=None, **extra) -> str:
    attrs = {"id": eid, "from": frm, "to": to, "numLanes": lanes, "speed": speed,
             "width": LANE_WIDTH, "priority": extra.pop("priority", 2), **extra}  # fmt: skip
    if shape is not None:
        attrs["shape"] = xy(shape)
    return "    <edge " + " ".join(f'{k}="{v}"' for k, v in attrs.items()) + "/>"


def edges_xml(edges: list[str]) -> str:
    return "<edges>\n" + "\n".join(edges) + "\n</edges>\n"


def connections_xml(conns: list[tuple[str, int, str, int]]) -> str:
    lines = [
        f'    <connection from="{a}" fromLane="{i}" to="{b}" toLane="{j}"/>' for a, i, b, j in conns
    ]
    return "<connections>\n" + "\n".join(lines) + "\n</connections>\n"


def run(cmd: list[str], cwd: Path, what: str) -> None:
    result = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{what} failed:\n{result.stdout}\n{result.stderr}")
    warnings = [ln for ln in result.stderr.splitlines() if ln.strip()]
    for ln in warnings:
        print(f"  {what}: {ln}", file=sys.stderr)


def netconvert(name: str, work: Path, files: dict[str, str], *options: str) -> None:
    """Write the plain-XML files into ``work`` and build NAME.net.xml there."""
    args = []
    for suffix, text in files.items():
        (work / f"{name}.{suffix}.xml").write_text(text, encoding="utf-8")
        flag = {"nod": "--node-files", "edg": "--edge-files", "con": "--connection-files"}
        args += [flag[suffix], f"{name}.{suffix}.xml"]
    cmd = [sumolib.checkBinary("netconvert"), *args, "--output-file", f"{name}.net.xml"]
    run([*cmd, *NETCONVERT_OPTIONS, *options], work, f"netconvert {name}")


def netgenerate(name: str, work: Path, *options: str) -> None:
    cmd = [sumolib.checkBinary("netgenerate"), *options, *NETGENERATE_OPTIONS]
    run([*cmd, "--output-file", f"{name}.net.xml"], work, f"netgenerate {name}")


# ----------------------------------------------------------------------------
# Routes and configuration


@dataclass(frozen=True)
class Config:
    """One .sumocfg of a road and what its route file holds."""

    name: str  # file stem of the .sumocfg and .rou.xml
    ego_route: tuple[str, ...]
    ego_lane: int
    ego_speed: float  # [m/s] depart speed
    traffic: str  # <route>/<flow>/<vehicle> lines for the background
    signals: int = 0  # traffic lights the ego passes (for the end time)


@dataclass(frozen=True)
class Road:
    name: str
    build: Callable[[str, Path], None]  # (name, work folder) -> NAME.net.xml in it
    configs: tuple[Config, ...]
    lanes: dict[str, int] = field(default_factory=dict)  # intended lane count per edge


def route_length(net: sumolib.net.Net, edges: tuple[str, ...]) -> float:
    return sum(net.getEdge(e).getLength() for e in edges)


def ego_cruise(net: sumolib.net.Net, edges: tuple[str, ...]) -> tuple[float, float]:
    """(speedFactor, cruise speed [m/s]) so a SUMO-driven ego cruises near 70 km/h
    but never above the route's lowest limit."""
    limit = min(net.getEdge(e).getSpeed() for e in edges)
    top = max(net.getEdge(e).getSpeed() for e in edges)
    cruise = min(EGO_DESIRED, limit)
    return cruise / top, cruise


def write_config(folder: Path, net_name: str, cfg: Config, net: sumolib.net.Net) -> None:
    factor, cruise = ego_cruise(net, cfg.ego_route)
    length = route_length(net, cfg.ego_route)
    end = math.ceil(1.2 * length / cruise + END_MARGIN + SIGNAL_ALLOWANCE * cfg.signals)
    header = f"<!-- Generated by tools/build_test_roads.py ({net_name}); do not edit. -->"
    rou = f"""<?xml version="1.0" encoding="UTF-8"?>
{header}
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
{VTYPES}    <route id="ego_route" edges="{" ".join(cfg.ego_route)}"/>
    <vehicle id="ego" type="ego_type" route="ego_route" depart="0" departLane="{cfg.ego_lane}" departPos="20" departSpeed="{cfg.ego_speed:g}" speedFactor="{factor:.4f}"/>
{cfg.traffic}</routes>
"""  # noqa: E501
    sumocfg = f"""<?xml version="1.0" encoding="UTF-8"?>
{header}
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="{net_name}.net.xml"/>
        <route-files value="{cfg.name}.rou.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{end}"/>
        <step-length value="{STEP_LENGTH}"/>
    </time>
</configuration>
"""  # noqa: E501
    (folder / f"{cfg.name}.rou.xml").write_text(rou, encoding="utf-8")
    (folder / f"{cfg.name}.sumocfg").write_text(sumocfg, encoding="utf-8")
    print(
        f"  {cfg.name}.sumocfg: ego route {' '.join(cfg.ego_route)} ({length:.0f} m), end {end} s"
    )


def flow(fid: str, vtype: str, route: str, begin: float, end: float, veh_h: float, lane) -> str:
    """A flow with exponential headways of mean 3600 / veh_h [s]."""
    return (
        f'    <flow id="{fid}" type="{vtype}" route="{route}" begin="{begin:g}" end="{end:g}" '
        f'period="exp({veh_h / 3600:.4f})" departLane="{lane}" departPos="base" '
        f'departSpeed="desired"/>\n'
    )


def route(rid: str, edges: str) -> str:
    return f'    <route id="{rid}" edges="{edges}"/>\n'


# Background that never blocks the ego: it departs after it from the route's start and
# is slower (type "slow", at most 0.66 of the limit, the ego cruises faster).
def followers(
    edges: str, lanes: list[int], begin: float = 4.0, veh_h: float = 240, duration: float = 120
) -> str:
    text = route("bg_route", edges)
    for lane in lanes:
        text += flow(f"follow_lane{lane}", "slow", "bg_route", begin, begin + duration, veh_h, lane)
    return text


# ----------------------------------------------------------------------------
# The roads


def build_lane_add_right(name: str, work: Path) -> None:
    # spreadType right (default): the shape is the road's left border, so the left
    # lanes line up and the extra lane of b is added on the right.
    nodes = {"n0": (0, 0, "priority"), "n1": (400, 0, "priority"),
             "n2": (700, 0, "zipper"), "n3": (1100, 0, "dead_end")}  # fmt: skip
    edges = [edge("a", "n0", "n1", 2, 27.8), edge("b", "n1", "n2", 3, 27.8),
             edge("c", "n2", "n3", 2, 27.8)]  # fmt: skip
    # a_0 feeds the through lane b_1 and the added lane b_0; at n2 the added lane
    # b_0 merges with b_1 into c_0.
    conns = [("a", 0, "b", 0), ("a", 0, "b", 1), ("a", 1, "b", 2),
             ("b", 0, "c", 0), ("b", 1, "c", 0), ("b", 2, "c", 1)]  # fmt: skip
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges),
                            "con": connections_xml(conns)})  # fmt: skip


def build_lane_drop_left(name: str, work: Path) -> None:
    # Three lanes of a, right border at y = -10.5 (shape = left border at y = 0);
    # b's shape is one lane further right so that the right borders line up and
    # the left lane is the one that ends.
    nodes = {"n0": (0, 0, "priority"), "n1": (400, -1.75, "zipper"),
             "n2": (900, -3.5, "dead_end")}  # fmt: skip
    edges = [edge("a", "n0", "n1", 3, 27.8, [(0, 0), (400, 0)]),
             edge("b", "n1", "n2", 2, 27.8, [(400, -3.5), (900, -3.5)])]  # fmt: skip
    conns = [("a", 0, "b", 0), ("a", 1, "b", 1), ("a", 2, "b", 1)]
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges),
                            "con": connections_xml(conns)})  # fmt: skip


POLYLINE_HEADINGS = (0, 20, 40, 20, 0, -20, 0)  # [deg] of successive 100 m segments


def polyline_points() -> list[tuple[float, float]]:
    pts = [(0.0, 0.0)]
    for h in POLYLINE_HEADINGS:
        x, y = pts[-1]
        pts.append((x + 100 * math.cos(math.radians(h)), y + 100 * math.sin(math.radians(h))))
    return pts


def build_polyline_corners(name: str, work: Path) -> None:
    pts = polyline_points()
    # Two edges (a junction in the middle of the 40 deg segment's end corner), each a
    # straight-segment polyline; netconvert keeps the corners as they are.
    k = 3
    nodes = {"n0": (*pts[0], "priority"), "n1": (*pts[k], "priority"),
             "n2": (*pts[-1], "dead_end")}  # fmt: skip
    edges = [edge("p1", "n0", "n1", 2, 16.67, pts[: k + 1]),
             edge("p2", "n1", "n2", 2, 16.67, pts[k:])]  # fmt: skip
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges)})


RING_R = 150.0  # [m]
RING_C = (300.0, 300.0)


def ring_point(angle: float) -> tuple[float, float]:
    return (RING_C[0] + RING_R * math.cos(math.radians(angle)),
            RING_C[1] + RING_R * math.sin(math.radians(angle)))  # fmt: skip


def build_ring_two_laps(name: str, work: Path) -> None:
    # Counter-clockwise ring r0..r3 between nodes at 0, 90, 180, 270 deg.  The entry
    # spur joins at n0 (0 deg) from outside at 30 deg to the ring; the exit spur
    # leaves at n1 (90 deg) outwards at 30 deg.  spreadType center: the shape is the
    # middle of the two lanes.
    n = {f"n{i}": ring_point(90 * i) for i in range(4)}
    x0, y0 = n["n0"]
    x1, y1 = n["n1"]
    start = (x0 + 150 * math.cos(math.radians(-60)), y0 + 150 * math.sin(math.radians(-60)))
    end = (x1 + 150 * math.cos(math.radians(150)), y1 + 150 * math.sin(math.radians(150)))
    nodes = {k: (*p, "priority") for k, p in n.items()}
    nodes |= {"start": (*start, "dead_end"), "end": (*end, "dead_end")}
    edges = [
        edge(f"r{i}", f"n{i}", f"n{(i + 1) % 4}", 2, 16.67,
             arc(*RING_C, RING_R, 90 * i, 90 * i + 90), spreadType="center", priority=3)
        for i in range(4)
    ]  # fmt: skip
    edges += [edge("in", "start", "n0", 2, 16.67, spreadType="center", priority=1),
              edge("out", "n1", "end", 2, 16.67, spreadType="center", priority=1)]  # fmt: skip
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges)})


def build_lefthand(name: str, work: Path) -> None:
    # Straight 100 m, left arc R 200 m over 60 deg, right arc R 200 m over 60 deg,
    # straight 100 m: an S-curve, one edge per piece.
    r = 200.0
    s1 = [(0.0, 0.0), (100.0, 0.0)]
    a1 = arc(100.0, r, r, -90, -30)  # centre above: turning left
    ex, ey = a1[-1]
    # Heading there is 60 deg; the right arc's centre lies r to its right (at -30 deg).
    c2 = (ex + r * math.cos(math.radians(-30)), ey + r * math.sin(math.radians(-30)))
    a2 = arc(*c2, r, 150, 90)  # clockwise: turning right
    fx, fy = a2[-1]
    s2 = [(fx, fy), (fx + 100.0, fy)]
    pieces = [s1, a1, a2, s2]
    ends = [s1[0]] + [p[-1] for p in pieces]
    nodes = {
        f"n{i}": (*p, "priority" if 0 < i < len(ends) - 1 else "dead_end")
        for i, p in enumerate(ends)
    }
    edges = [edge(f"e{i}", f"n{i}", f"n{i + 1}", 2, 22.22, p) for i, p in enumerate(pieces)]
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges)}, "--lefthand", "true")


GRID = ["--grid", "--grid.number", "3", "--grid.length", "200", "--grid.attach-length", "100"]
GRID_CROSSINGS = [f"{c}{i}" for c in "ABC" for i in range(3)]


def build_grid_turns(name: str, work: Path) -> None:
    netgenerate(name, work, *GRID, "--default-junction-type", "priority")


def build_grid_signals(name: str, work: Path) -> None:
    netgenerate(name, work, *GRID, "--default-junction-type", "priority",
                "--tls.set", ",".join(GRID_CROSSINGS))  # fmt: skip


def build_spider_signals(name: str, work: Path) -> None:
    netgenerate(name, work, "--spider", "--spider.arm-number", "5", "--spider.circle-number", "3",
                "--spider.space-radius", "100", "--spider.omit-center", "true",
                "--default-junction-type", "traffic_light")  # fmt: skip


def build_accel_lane_exit(name: str, work: Path) -> None:
    # Mainline along +x, shape = left border at y = 0 (lanes to the right of it):
    #   m0 (2 lanes, 400 m) -> J1 -> m1 (3 lanes, 250 m; lane 0 = acceleration lane)
    #   -> J2 (the acceleration lane ends, no successor) -> m2 (2 lanes, 250 m)
    #   -> J3 -> m3 (3 lanes, 150 m; lane 0 = deceleration lane) -> J4
    #   -> m4 (2 lanes, 300 m) and off (1 lane, exit ramp, from m3's lane 0).
    # The on-ramp `ramp` (1 lane, 220 m) ends at J1 in line with lane 0 of m1.
    w = LANE_WIDTH
    nodes = {"n0": (0, 0, "priority"), "J1": (400, -w, "priority"), "J2": (650, 0, "priority"),
             "J3": (900, 0, "priority"), "J4": (1050, -w, "priority"), "n5": (1350, 0, "dead_end"),
             "r0": (190, -70, "dead_end"), "x1": (1260, -75, "dead_end")}  # fmt: skip
    ramp = [(190, -70), (300, -2 * w - 12), (360, -2 * w - 2), (400, -2 * w)]
    off = [(1050, -2 * w), (1090, -2 * w - 2), (1150, -2 * w - 12), (1260, -75)]
    edges = [
        edge("m0", "n0", "J1", 2, 27.8, [(0, 0), (400, 0)], priority=3),
        edge("m1", "J1", "J2", 3, 27.8, [(400, 0), (650, 0)], priority=3),
        edge("m2", "J2", "J3", 2, 27.8, [(650, 0), (900, 0)], priority=3),
        edge("m3", "J3", "J4", 3, 27.8, [(900, 0), (1050, 0)], priority=3),
        edge("m4", "J4", "n5", 2, 27.8, [(1050, 0), (1350, 0)], priority=3),
        edge("ramp", "r0", "J1", 1, 22.22, ramp, priority=1),
        edge("off", "J4", "x1", 1, 22.22, off, priority=1),
    ]
    conns = [("m0", 0, "m1", 1), ("m0", 1, "m1", 2), ("ramp", 0, "m1", 0),
             ("m1", 1, "m2", 0), ("m1", 2, "m2", 1),
             ("m2", 0, "m3", 0), ("m2", 0, "m3", 1), ("m2", 1, "m3", 2),
             ("m3", 0, "off", 0), ("m3", 1, "m4", 0), ("m3", 2, "m4", 1)]  # fmt: skip
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges),
                            "con": connections_xml(conns)})  # fmt: skip


def build_priority_cross(name: str, work: Path) -> None:
    # A minor road (west-east) crosses a major one (south-north) at a priority junction;
    # straight on only, so no car of the major road enters the ego's.
    nodes = {"W": (-340, 0, "priority"), "C": (0, 0, "priority"), "E": (200, 0, "priority"),
             "S": (0, -300, "priority"), "N": (0, 200, "priority")}  # fmt: skip
    edges = [edge("WC", "W", "C", 1, 13.89, priority=1), edge("CE", "C", "E", 1, 13.89, priority=1),
             edge("SC", "S", "C", 1, 13.89, priority=3), edge("CN", "C", "N", 1, 13.89, priority=3)]
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges),
                            "con": connections_xml([("WC", 0, "CE", 0), ("SC", 0, "CN", 0)])})


def build_sharp_turn(name: str, work: Path) -> None:
    # A crossing of two-way streets (one 3.2 m lane each way) whose south arm leaves at
    # -115 deg: west to south is a right turn of ~100 deg on a 9 m internal lane, drawn
    # tighter in its middle than a car can steer (the lanes and corners of a netgenerate
    # random network; there cars drove out of such turns into the oncoming lane).
    a = math.radians(-115.0)
    ends = {"W": (-200, 0), "S": (200 * math.cos(a), 200 * math.sin(a)), "E": (200, 0),
            "N": (0, 200)}  # fmt: skip
    nodes = {"C": (0, 0, "priority"), **{n: (x, y, "dead_end") for n, (x, y) in ends.items()}}
    edges = []
    for n in ends:
        edges += [edge(f"{n}C", n, "C", 1, 13.89, width=3.2),
                  edge(f"C{n}", "C", n, 1, 13.89, width=3.2)]  # fmt: skip
    netconvert(name, work, {"nod": nodes_xml(nodes), "edg": edges_xml(edges)})


MAIN = "m0 m1 m2 m3 m4"
RING_LAP = ("r0", "r1", "r2", "r3")

ROADS = (
    Road("lane_add_right", build_lane_add_right,
         (Config("lane_add_right", ("a", "b", "c"), 0, 20.0,
                 followers("a b c", [0, 1])
                 + flow("late_right", "slow", "bg_route", 10, 60, 120, 0)),),
         {"a": 2, "b": 3, "c": 2}),
    Road("lane_drop_left", build_lane_drop_left,
         (Config("lane_drop_left", ("a", "b"), 1, 20.0, followers("a b", [0, 1, 2])),),
         {"a": 3, "b": 2}),
    Road("polyline_corners", build_polyline_corners,
         (Config("polyline_corners", ("p1", "p2"), 0, 15.0, followers("p1 p2", [0, 1])),),
         {"p1": 2, "p2": 2}),
    # Background on the ring leaves it a quarter lap after entering and stops coming
    # early, so the ego on its second lap never catches up with it.
    Road("ring_two_laps", build_ring_two_laps,
         (Config("ring_two_laps", ("in", *RING_LAP, *RING_LAP, "r0", "out"), 0, 15.0,
                 followers("in r0 out", [0, 1], veh_h=300, duration=12)),),
         {"in": 2, "out": 2, "r0": 2, "r1": 2, "r2": 2, "r3": 2}),
    Road("lefthand", build_lefthand,
         (Config("lefthand", ("e0", "e1", "e2", "e3"), 0, 15.0, followers("e0 e1 e2 e3", [0, 1])),),
         {"e0": 2, "e1": 2, "e2": 2, "e3": 2}),
    # Ego: east on row 1, right turn at B1 (south), left turn at B0 (east), straight on.
    # Cross traffic: north-south through column B and west-east on row 0.
    Road("grid_turns", build_grid_turns,
         (Config("grid_turns", ("left1A1", "A1B1", "B1B0", "B0C0", "C0right0"), 0, 12.0,
                 route("north", "bottom1B0 B0B1 B1B2 B2top1")
                 + route("south", "top1B2 B2B1 B1B0 B0bottom1")
                 + route("west", "right0C0 C0B0 B0A0 A0left0")
                 + flow("cross_north", "car", "north", 0, 120, 180, "best")
                 + flow("cross_south", "car", "south", 0, 120, 180, "best")
                 + flow("cross_west", "car", "west", 0, 120, 120, "best")),),
         {"left1A1": 2, "A1B1": 2, "B1B0": 2, "B0C0": 2, "C0right0": 2}),
    Road("accel_lane_exit", build_accel_lane_exit,
         (Config("accel_lane", ("ramp", "m1", "m2", "m3", "m4"), 0, 18.0,
                 route("main", MAIN) + route("main_exit", "m0 m1 m2 m3 off")
                 + flow("main_right", "car", "main", 0, 120, 800, 0)
                 + flow("main_left", "car", "main", 0, 120, 800, 1)
                 + flow("main_exit", "car", "main_exit", 0, 120, 200, 0)),
          Config("exit", ("m0", "m1", "m2", "m3", "off"), 1, 20.0,
                 followers(MAIN, [0, 1]) + route("ramp_route", "ramp m1 m2 m3 m4")
                 + flow("onramp", "slow", "ramp_route", 4, 124, 180, 0))),
         {"m0": 2, "m1": 3, "m2": 2, "m3": 3, "m4": 2, "ramp": 1, "off": 1}),
    # Ego: east on the minor road; a platoon on the major road (9 cars 1.2 s apart, at
    # its limit) reaches the junction just after the ego would: the ego gives way.
    Road("priority_cross", build_priority_cross,
         (Config("priority_cross", ("WC", "CE"), 0, 13.0,
                 route("major", "SC CN")
                 + '    <flow id="platoon" type="ego_type" route="major" begin="0" end="11" '
                   'period="1.2" departPos="base" departSpeed="max"/>\n', signals=1),),
         {"WC": 1, "CE": 1, "SC": 1, "CN": 1}),
    # Ego: east, then the sharp right turn; a car stands in the oncoming lane at the
    # junction (as a car waiting to turn left does) the whole time the ego turns.
    Road("sharp_turn", build_sharp_turn,
         (Config("sharp_turn", ("WC", "CS"), 0, 10.0,
                 route("back", "SC CW")
                 + '    <vehicle id="waiting" type="car" route="back" depart="0" departPos="150">'
                   '<stop lane="SC_0" endPos="-0.5" duration="300"/></vehicle>\n'),),
         {"WC": 1, "CS": 1, "SC": 1, "CW": 1}),
    # Ego: east on row 1 through A1 and B1, left at C1, right at C2: four signals.
    Road("grid_signals", build_grid_signals,
         (Config("grid_signals", ("left1A1", "A1B1", "B1C1", "C1C2", "C2right2"), 0, 12.0,
                 route("north", "bottom1B0 B0B1 B1B2 B2top1")
                 + route("south", "top2C2 C2C1 C1C0 C0bottom2")
                 + route("west", "right2C2 C2B2 B2A2 A2left2")
                 + flow("cross_north", "car", "north", 0, 150, 150, "best")
                 + flow("cross_south", "car", "south", 0, 150, 150, "best")
                 + flow("cross_west", "car", "west", 0, 150, 120, "best"), signals=4),),
         {"left1A1": 2, "A1B1": 2, "B1C1": 2, "C1C2": 2, "C2right2": 2}),
    # Ego: inwards on arm 1, right onto the inner circle at B1, right out along arm 2
    # at B2: four signals (C1, B1, B2, C2).
    Road("spider_signals", build_spider_signals,
         (Config("spider_signals", ("D1C1", "C1B1", "B1B2", "B2C2", "C2D2"), 0, 12.0,
                 route("ring2", "C5C1 C1C2 C2C3")
                 + route("arm3", "D3C3 C3B3 B3B2 B2C2 C2D2")
                 + flow("cross_ring", "car", "ring2", 0, 150, 150, "best")
                 + flow("cross_arm", "car", "arm3", 0, 150, 150, "best"), signals=4),),
         {"D1C1": 2, "C1B1": 2, "B1B2": 2, "B2C2": 2, "C2D2": 2}),
)  # fmt: skip


# ----------------------------------------------------------------------------
# Checks


def check_lanes(road: Road, net: sumolib.net.Net) -> list[str]:
    problems = []
    for eid, lanes in road.lanes.items():
        got = net.getEdge(eid).getLaneNumber()
        if got != lanes:
            problems.append(f"edge {eid}: {got} lanes, intended {lanes}")
    return problems


def check_in_sumo(folder: Path, cfg: Config) -> list[str]:
    """Plain SUMO run: no errors, no teleports, the ego departs and arrives."""
    with tempfile.TemporaryDirectory() as tmp:
        tripinfo = Path(tmp) / "tripinfo.xml"
        cmd = [sumolib.checkBinary("sumo"), "-c", f"{cfg.name}.sumocfg", "--no-step-log", "true",
               "--tripinfo-output", str(tripinfo), "--duration-log.statistics", "true"]  # fmt: skip
        result = subprocess.run(cmd, cwd=folder, capture_output=True, text=True)
        problems = []
        if result.returncode != 0:
            problems.append(f"sumo exit code {result.returncode}: {result.stderr.strip()}")
            return problems
        for line in result.stderr.splitlines():
            if re.search(r"error|teleport|collision", line, re.IGNORECASE):
                problems.append(line.strip())
        ego = ET.parse(tripinfo).getroot().find("tripinfo[@id='ego']")
        if ego is None:
            problems.append("ego did not arrive before the end")
        else:
            print(f"    sumo: ego arrived at {float(ego.get('arrival')):.1f} s, "
                  f"waited {float(ego.get('waitingTime')):.1f} s, "
                  f"{ego.get('rerouteNo')} reroutes")  # fmt: skip
        m = re.search(r"Teleports: (\d+)", result.stdout)
        if m and int(m.group(1)) > 0:
            problems.append(f"{m.group(1)} teleports")
        return problems


def build_road(road: Road, out: Path, check: bool) -> list[str]:
    folder = out / road.name
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        road.build(road.name, work)
        shutil.copyfile(work / f"{road.name}.net.xml", folder / f"{road.name}.net.xml")
    net = sumolib.net.readNet(str(folder / f"{road.name}.net.xml"), withInternal=True)
    lanes = ", ".join(f"{e}:{net.getEdge(e).getLaneNumber()}" for e in road.lanes)
    print(f"{road.name}: lanes per edge {lanes}")
    for cfg in road.configs:
        write_config(folder, road.name, cfg, net)
    problems = check_lanes(road, net)
    if check:
        for cfg in road.configs:
            problems += [f"{cfg.name}: {p}" for p in check_in_sumo(folder, cfg)]
    return [f"{road.name}: {p}" for p in problems]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=OUT, help="output folder")
    parser.add_argument("--only", nargs="+", choices=[r.name for r in ROADS], help="roads to build")
    parser.add_argument("--no-check", action="store_true", help="skip the lane and SUMO checks")
    args = parser.parse_args(argv)
    problems = []
    for road in ROADS:
        if args.only and road.name not in args.only:
            continue
        problems += build_road(road, args.out.resolve(), not args.no_check)
    for p in problems:
        print(f"PROBLEM {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
