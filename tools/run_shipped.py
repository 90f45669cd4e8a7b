"""Run sumo-apf on any .sumocfg with one of its own vehicles as the ego, and measure it.

    python tools/run_shipped.py CFG[:EGO] [CFG[:EGO] ...] [--shipped NAME[:EGO] ...]
                                [--ego ID] [--planner P] [--end T] [--out DIR]
                                [--format table|csv|json]

EGO defaults to --ego (default ``ego``); a flow's vehicles are ``FLOWID.N`` (the
first is ``FLOWID.0``).  ``--shipped NAME`` finds NAME.sumocfg among the scenarios
shipped with SUMO (``sumo/tools/game/``, e.g. ``ramp:onramp.0``,
``racing:ego``; then anywhere under ``sumo/tools/``).

Each run is ``sumo-apf run CFG --ego EGO --out DIR/<n>-<name>-<ego> [--end T]
[--planner P]`` in a subprocess (libsumo holds one simulation per process; a
crash of one run does not end the others; its stderr is kept in the run folder
as ``run.stderr``).  Then the run folder is read and one row printed per run:

* ``status``, ``ended_by``, ``route_completed`` from summary.json (``error`` and
  the last stderr line when the run left no summary.json);
* ``at_fault``: collision events with ``ego_at_fault`` true, or with a driven vehicle
  in ``at_fault`` (a run of several driven vehicles), of ``collisions``;
* ``dev_p90_m``, ``dev_max_m``: lane-centre deviation outside lane changes,
  measured against the network's OWN lane shapes (sumolib), not the package's
  geometry: for every trajectory row whose ``mode`` is not ``change`` and that is
  not within ``--settle`` (2 s) after a lane change ended (a row in ``change``
  mode followed by one that is not), the distance from the ego's (x, y) to the
  nearest lane centreline among all lanes of the route's edges and the junction-
  internal lanes of the connections between consecutive route edges; ``n_dev``
  is the number of rows measured;
* ``red_lights``: times the ego's front bumper crossed a stop line of a
  signalised connection of its route while the signal showed red (``r``/``u``).
  The signal state is computed from the net's static programs (phase at
  t - offset modulo the cycle); empty when a signal on the route is not static
  (actuated, delay-based: their state cannot be known from the net alone) or a
  program was changed at run time;
* ``out``: the run folder.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import subprocess
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

ROUTE_END_SKIP = 5.0  # [m] of the route's start and end not measured (see measure)
SETTLE_AFTER_CHANGE = 2.0  # [s] rows this long after a lane change ends are not measured
RED_STATES = "ru"  # SUMO link states that forbid passing: red, red-yellow
CHUNK = 256  # trajectory points per vectorised distance block


# ----------------------------------------------------------------------------
# Measurement (no SUMO run needed: a net and a trajectory)


def polyline_distance(points: np.ndarray, polylines: list[np.ndarray]) -> np.ndarray:
    """[m] distance of each point (N x 2) to the nearest of the polylines (each M x 2)."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    segs_a, segs_b = [], []
    for line in polylines:
        line = np.asarray(line, dtype=float)[:, :2]
        if len(line) == 1:
            line = np.vstack([line, line])
        segs_a.append(line[:-1])
        segs_b.append(line[1:])
    if not segs_a or len(points) == 0:
        return np.full(len(points), np.inf)
    a, b = np.vstack(segs_a), np.vstack(segs_b)
    d = b - a
    dd = np.einsum("sk,sk->s", d, d)
    dd_safe = np.where(dd > 0, dd, 1.0)
    out = np.empty(len(points))
    for i in range(0, len(points), CHUNK):
        p = points[i : i + CHUNK]
        rel = p[:, None, :] - a[None, :, :]
        t = np.where(dd > 0, np.einsum("psk,sk->ps", rel, d) / dd_safe, 0.0)
        t = np.clip(t, 0.0, 1.0)
        foot = a[None] + t[..., None] * d[None]
        out[i : i + CHUNK] = np.min(np.linalg.norm(p[:, None, :] - foot, axis=2), axis=1)
    return out


def measured_rows(
    t: np.ndarray, mode: np.ndarray, settle: float = SETTLE_AFTER_CHANGE
) -> np.ndarray:
    """Mask of the rows measured: mode is not 'change' and no lane change ended
    within ``settle`` [s] before the row (a change ends at the first row after a
    run of 'change' rows)."""
    t = np.asarray(t, dtype=float)
    changing = np.asarray([m == "change" for m in mode], dtype=bool)
    ends = np.flatnonzero(changing[:-1] & ~changing[1:]) + 1  # first row after a change
    keep = ~changing
    for k in ends:
        keep &= ~((t >= t[k]) & (t < t[k] + settle))
    return keep


def _chain_internal(net, via_id: str, seen: set[str]) -> list:
    """The internal lane ``via_id`` and the internal lanes it continues through."""
    lanes = []
    while via_id and via_id not in seen:
        seen.add(via_id)
        lane = net.getLane(via_id)
        lanes.append(lane)
        nxt = [c.getViaLaneID() for c in lane.getOutgoing() if c.getViaLaneID()]
        via_id = nxt[0] if nxt else ""
    return lanes


def route_lanes(net, route_edges: list[str], vclass: str | None = None) -> list:
    """Lanes of the route's edges and the internal lanes of every connection between
    consecutive route edges (each once; ``vclass``: only lanes it may use)."""
    lanes, seen = [], set()
    for i, eid in enumerate(route_edges):
        edge = net.getEdge(eid)
        for lane in edge.getLanes():
            if vclass is not None and not lane.allows(vclass):
                continue
            if lane.getID() not in seen:
                seen.add(lane.getID())
                lanes.append(lane)
            if i + 1 < len(route_edges):
                nxt = net.getEdge(route_edges[i + 1])
                for conn in lane.getOutgoing():
                    if conn.getTo() is nxt and conn.getViaLaneID():
                        lanes += _chain_internal(net, conn.getViaLaneID(), seen)
    return lanes


def lane_centre_deviation(
    net, route_edges: list[str], traj, settle: float = SETTLE_AFTER_CHANGE, vclass=None
) -> np.ndarray:
    """[m] distance to the nearest route lane centreline of every measured row.

    ``traj``: a mapping (or DataFrame) with columns t, x, y, mode; ``net`` read with
    ``withInternal=True``."""
    keep = measured_rows(np.asarray(traj["t"]), np.asarray(traj["mode"]), settle)
    pts = np.c_[np.asarray(traj["x"], dtype=float), np.asarray(traj["y"], dtype=float)][keep]
    shapes = [np.asarray(lane.getShape()) for lane in route_lanes(net, route_edges, vclass)]
    return polyline_distance(pts, shapes)


def _static_state(program, t: float) -> str:
    """State of a static program at simulation time t [s] (SUMO switches a phase in
    the step after its end, so a phase owns (start, end])."""
    phases = [(float(p.duration), p.state) for p in program.getPhases()]
    cycle = sum(d for d, _ in phases)
    u = (t - float(program.getOffset()) - 1e-6) % cycle
    for duration, state in phases:
        if u < duration:
            return state
        u -= duration
    return phases[-1][1]


def red_lights_passed(net, route_edges: list[str], traj, front: float) -> int | None:
    """Crossings of a signalised stop line of the route at red (None: not computable).

    ``net`` read with ``withInternal=True, withPrograms=True``; ``front`` [m] from the
    ego's (x, y) (its centre of gravity) to its front bumper along its yaw."""
    t = np.asarray(traj["t"], dtype=float)
    yaw = np.asarray(traj["yaw"], dtype=float)
    bumper = np.c_[
        np.asarray(traj["x"]) + front * np.cos(yaw), np.asarray(traj["y"]) + front * np.sin(yaw)
    ]
    count = 0
    for eid, nid in zip(route_edges, route_edges[1:], strict=False):
        edge, nxt = net.getEdge(eid), net.getEdge(nid)
        conns = [c for lane in edge.getLanes() for c in lane.getOutgoing()
                 if c.getTo() is nxt and c.getTLSID()]  # fmt: skip
        if not conns:
            continue
        programs = net.getTLSSecure(conns[0].getTLSID()).getPrograms()
        if len(programs) != 1 or next(iter(programs.values())).getType() != "static":
            return None
        program = next(iter(programs.values()))
        # The crossing: bumper passes the end of one of edge's lanes (its stop line),
        # within half a lane width of it sideways.
        for conn in conns:
            shape = np.asarray(conn.getFromLane().getShape())
            end, direction = shape[-1], shape[-1] - shape[-2]
            direction = direction / np.linalg.norm(direction)
            rel = bumper - end
            along = rel @ direction
            across = np.abs(rel @ np.array([-direction[1], direction[0]]))
            near = across < 0.5 * conn.getFromLane().getWidth()
            crossed = np.flatnonzero((along[:-1] < 0) & (along[1:] >= 0) & near[1:])
            crossed = [k for k in crossed + 1 if along[k] < 5.0]  # not a jump across
            if crossed:
                state = _static_state(program, float(t[crossed[0]]))
                if state[conn.getTLLinkIndex()] in RED_STATES:
                    count += 1
                break  # one stop line crossed per junction
    return count


# ----------------------------------------------------------------------------
# Running


@dataclass
class Row:
    config: str
    ego: str
    planner: str
    status: str
    ended_by: str
    route_completed: bool | None
    collisions: int | None
    at_fault: int | None
    dev_p90_m: float | None
    dev_max_m: float | None
    n_dev: int
    red_lights: int | None
    out: str


def sumo_tools_dir() -> Path:
    """SUMO's tools/ folder: from the eclipse-sumo wheel, else SUMO_HOME, else sumolib."""
    try:
        import sumo

        return Path(sumo.__file__).resolve().parent / "tools"
    except ImportError:
        pass
    if os.environ.get("SUMO_HOME"):
        return Path(os.environ["SUMO_HOME"]) / "tools"
    import sumolib

    return Path(sumolib.__file__).resolve().parent.parent


def find_shipped(name: str) -> Path:
    tools = sumo_tools_dir()
    for candidate in (
        tools / "game" / f"{name}.sumocfg",
        tools / "game" / name / f"{name}.sumocfg",
    ):
        if candidate.is_file():
            return candidate
    found = sorted(tools.rglob(f"{name}.sumocfg"))
    if not found:
        sys.exit(f"--shipped {name}: no {name}.sumocfg under {tools}")
    return found[0]


def split_target(text: str, default_ego: str) -> tuple[str, str]:
    """'CFG[:EGO]' -> (CFG, EGO); a Windows drive letter is not an ego."""
    head, sep, tail = text.rpartition(":")
    if sep and head and not (len(head) == 1 and head.isalpha()) and "/" not in tail:
        return head, tail
    return text, default_ego


def _front_offset(summary: dict) -> float:
    vehicle = summary.get("config", {}).get("vehicle", {})
    return float(vehicle.get("lf", 1.2)) + float(vehicle.get("front_overhang", 0.95))


def _net_file(sumocfg: Path) -> Path:
    import sumolib

    for option in sumolib.xml.parse(str(sumocfg), "net-file"):
        return (sumocfg.parent / option.value.split(",")[0]).resolve()
    raise ValueError(f"{sumocfg}: no net-file")


def measure(run_dir: Path, sumocfg: Path, ego: str, planner: str) -> Row:
    """A Row from a finished (or failed) run folder."""
    import pandas as pd
    import sumolib

    summary_path = run_dir / "summary.json"
    if not summary_path.is_file():
        stderr = (run_dir / "run.stderr").read_text(encoding="utf-8", errors="replace").strip()
        last = stderr.splitlines()[-1] if stderr else "no summary.json"
        return Row(str(sumocfg), ego, planner, "error", last, None, None, None,
                   None, None, 0, None, str(run_dir))  # fmt: skip
    summary = json.loads(summary_path.read_text(encoding="utf-8"))
    events = summary.get("collision_events", [])
    # one ego's events say ego_at_fault; a fleet's (several driven) list who was at fault
    at_fault = sum(1 for e in events if e.get("ego_at_fault") or e.get("at_fault"))
    p90 = dmax = red = None
    n = 0
    traj_path = run_dir / "trajectory.parquet"
    edges = summary.get("route_edges") or []
    if traj_path.is_file() and edges:
        traj = pd.read_parquet(traj_path)
        if len(traj):
            net_path = _net_file(sumocfg)
            net = sumolib.net.readNet(str(net_path), withInternal=True, withPrograms=True)
            # The ego's CG starts behind the route's first lane (SUMO departs its front
            # bumper there) and ends past the last one: those metres are not lane driving.
            length = summary.get("route_length_m", np.inf)
            inner = (traj["s"] > ROUTE_END_SKIP) & (traj["s"] < length - ROUTE_END_SKIP)
            dev = lane_centre_deviation(net, edges, traj[inner])
            n = int(dev.size)
            if n:
                p90, dmax = float(np.percentile(dev, 90)), float(np.max(dev))
            red = red_lights_passed(net, edges, traj, _front_offset(summary))
    planner = summary.get("planner", planner)
    return Row(str(sumocfg), ego, planner, summary.get("status", "?"), summary.get("ended_by", "?"),
               summary.get("route_completed"), summary.get("collisions"), at_fault,
               p90, dmax, n, red, str(run_dir))  # fmt: skip


def run_one(sumocfg: Path, ego: str, out: Path, planner: str | None, end: float | None) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    # --overwrite: a re-run of the tool replaces its runs (sumo-apf refuses it otherwise)
    cmd = [sys.executable, "-c", "import sys; from sumo_apf.cli import main; sys.exit(main())",
           "run", str(sumocfg), "--ego", ego, "--out", str(out), "--overwrite"]  # fmt: skip
    if planner:
        cmd += ["--planner", planner]
    if end is not None:
        cmd += ["--end", f"{end:g}"]
    with open(out / "run.stderr", "w", encoding="utf-8") as err:
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=err, check=False)
    return out


def _fmt(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return "inf" if math.isinf(value) else f"{value:.3f}"
    return str(value)


def render(rows: list[Row], fmt: str) -> str:
    records = [asdict(r) for r in rows]
    if fmt == "json":
        return json.dumps(records, indent=2)
    if fmt == "csv":
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=list(records[0]) if records else [])
        writer.writeheader()
        writer.writerows({k: _fmt(v) for k, v in r.items()} for r in records)
        return buf.getvalue().rstrip("\n")
    cols = [k for k in (records[0] if records else {}) if k != "out"] + ["out"]
    table = [cols] + [
        [_fmt(r[c]) if c != "config" else Path(r[c]).name for c in cols] for r in records
    ]
    widths = [max(len(row[i]) for row in table) for i in range(len(cols))]
    return "\n".join(
        "  ".join(v.ljust(w) for v, w in zip(row, widths, strict=True)).rstrip() for row in table
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="\n".join(__doc__.splitlines()[2:]),
    )  # fmt: skip
    parser.add_argument("configs", nargs="*", help="CFG[:EGO] .sumocfg files")
    parser.add_argument("--shipped", action="append", default=[], metavar="NAME[:EGO]",
                        help="a scenario shipped with SUMO, e.g. ramp:onramp.0")  # fmt: skip
    parser.add_argument("--ego", default="ego", help="ego id when CFG has no :EGO (default: ego)")
    parser.add_argument("--planner", help="sumo-apf planner (default: the package's)")
    parser.add_argument("--end", type=float, help="simulation time to stop at [s]")
    parser.add_argument(
        "--out", type=Path, default=Path("runs/shipped"), help="folder for the runs"
    )
    parser.add_argument("--format", choices=["table", "csv", "json"], default="table")
    args = parser.parse_args(argv)
    targets = [split_target(c, args.ego) for c in args.configs]
    for spec in args.shipped:
        name, ego = split_target(spec, args.ego)
        targets.append((str(find_shipped(name)), ego))
    if not targets:
        parser.error("give at least one CFG or --shipped NAME")
    rows = []
    for i, (cfg, ego) in enumerate(targets):
        sumocfg = Path(cfg).resolve()
        if not sumocfg.is_file():
            sys.exit(f"{cfg}: file does not exist")
        safe_ego = "".join(ch if ch.isalnum() or ch in "._-" else "_" for ch in ego)
        run_dir = args.out / f"{i:02d}-{sumocfg.stem}-{safe_ego}"
        print(f"[{i + 1}/{len(targets)}] {sumocfg} ego {ego} -> {run_dir}", file=sys.stderr)
        run_one(sumocfg, ego, run_dir, args.planner, args.end)
        rows.append(measure(run_dir, sumocfg, ego, args.planner or "default"))
    print(render(rows, args.format))
    return 0


if __name__ == "__main__":
    sys.exit(main())
