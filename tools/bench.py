"""Benchmark of the co-simulation: real-time factor, per-tick stage costs, latencies.

    python tools/bench.py                        # all paper scenarios + the dense curve run
    python tools/bench.py --planners apf --no-floor   # the APF planner alone
    python tools/bench.py --scenarios s1 s3 --repeats 5
    python tools/bench.py --no-dense --source /tmp/base   # another checkout (before/after)
    python tools/bench.py --baseline /tmp/base            # paired with another checkout
    python tools/bench.py --no-dense --scenarios s1 --scaling   # + 10 / 50 / 200 vehicles
    python tools/bench.py --scenarios --no-dense --qp-floor    # QP solvers alone, recorded QPs
    python tools/bench.py --scenarios s4 --roads      # + the real networks (their own egos)
    python tools/bench.py --scenarios --no-dense --perception 30 50 100 200   # micro-bench
    python tools/bench.py --scenarios --no-dense --fleet 60   # 1, 10, 30, 50 driven vehicles

Each configuration runs ``--repeats`` times with each of ``--planners`` (the APF and the
standard planner) and as often with ``--planner sumo`` (SUMO alone drives the ego: the
floor), each run in its own ``python -m sumo_apf.cli run`` process. Printed figures are
medians over the repeats:

* RTF: simulated s per wall s: of the whole process (interpreter start and imports
  included), as summary.json's ``real_time_factor`` (the ego's run from its take-over:
  route geometry, planner build and output files included, the process start and SUMO's
  steps before the ego departs not), the same with those steps (``attached``: the
  figure before the take-over began the clock, which ``--baseline`` compares), and over
  the tick loop alone (``loop``);
* per SUMO step (50 ms), the wall time [ms] of each stage from summary.json's
  ``timing``: SUMO step, SUMO I/O (moveToXY, speeds, presence, collisions),
  perception (neighbour read + Frenet), ego Frenet projection, planner, controller
  (of which MPC QP update + solve), plant, logging, contact check;
* per run [ms], outside the loop: the take-over (route geometry and planner build) and
  the release (the logs' metrics and parquet rows) of the vehicle;
* latencies [ms] from trajectory.parquet: planner p50 / p99 at the planning ticks
  (``planner_time``; its path / speed parts from ``path_time``, ``speed_time``),
  controller and MPC solve p50 / p99 over all controller ticks.

``--baseline DIR`` runs another checkout in turn with the measured one, repeat by
repeat (which goes first alternates): a shared host's load swings by a third between
minutes, so figures measured minutes apart do not compare; paired runs do. It prints
each configuration's RTFs before and after and the median of the pairs' ratios.

``--roads`` adds real networks (``ROADS``: an on-ramp merge and SUMO's shipped ramp,
each with its own ego); ``--network CFG[:EGO]`` any other. ``--perception N ...`` times
perception (``SumoBridge.detections`` + ``place_on_road`` on a synthetic context-
subscription result) and the contact check with N vehicles on a real corridor, in
process. ``--fleet END`` runs ``tools/bench_fleet.py`` in process: the cost of a SUMO step
with 1, 10, 30 and 50 vehicles driven by the stack.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
DENSE = ("dense", ROOT / "networks" / "curve_dense.sumocfg", 200.0)
ACCEL_LANE = ROOT / "tests" / "data" / "roads" / "accel_lane_exit" / "accel_lane.sumocfg"


def _shipped_ramp() -> Path:
    import sumo

    return Path(sumo.__file__).parent / "tools" / "game" / "ramp.sumocfg"


ROADS = (("accel_lane", lambda: ACCEL_LANE, "ego"), ("ramp", _shipped_ramp, "highway1.0"))
STAGES = (
    ("sumo_step", "SUMO step"), ("sumo_io", "SUMO I/O"), ("perception", "perception"),
    ("ego_frenet", "ego Frenet"), ("planner", "planner"), ("controller", "controller"),
    ("mpc_solve", " of which MPC QP"), ("plant", "plant"), ("logging", "logging"),
    ("contacts", "contacts"),
)  # fmt: skip


def machine() -> str:
    cpu = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{platform.platform()} | CPU {cpu} | {os.cpu_count()} cores | "
        f"python {platform.python_version()} | numpy {np.__version__}"
    )


def run_once(
    config: Path, end: float | None, planner: str, source: Path | None, ego: str | None = None
) -> dict:
    """One run in a fresh process; its summary, timing and latency figures."""
    with tempfile.TemporaryDirectory(prefix="bench-") as tmp:
        out = Path(tmp) / "run"
        cmd = [sys.executable, "-m", "sumo_apf.cli", "run", str(config), "--out", str(out)]
        if end is not None:
            cmd += ["--end", str(end)]
        if ego is not None:
            cmd += ["--ego", ego]
        if planner != "apf":
            cmd += ["--planner", planner]
        env = dict(os.environ)
        if source is not None:
            env["PYTHONPATH"] = f"{source}{os.pathsep}{env.get('PYTHONPATH', '')}"
        # cwd first on sys.path (python -m): run in the checkout being measured
        began = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=source or ROOT)
        process_wall = time.perf_counter() - began
        if proc.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr[-2000:]}")
        summary = json.loads((out / "summary.json").read_text())
        traj = pd.read_parquet(out / "trajectory.parquet")
    timing = summary.get("timing", {})
    ticks = max(int(timing.get("sumo_ticks", 0)), 1)
    sim = summary["simulated_duration_s"]
    # the run's wall from SUMO's start, its steps before the ego departs included (as
    # real_time_factor was before it began at the take-over): comparable across the two
    before = summary.get("wall_time_before_departure_s", 0.0)
    row = {"rtf": summary["real_time_factor"], "sim_s": sim, "step_s": sim / ticks,
           "rtf_process": sim / process_wall,
           "rtf_attached": sim / (summary["wall_time_s"] + before)}  # fmt: skip
    loop = sum(timing.get(k, 0.0) for k in ("ego", "sumo_io", "sumo_step", "perception",
                                            "logging", "contacts"))  # fmt: skip
    row["rtf_loop"] = sim / loop if loop > 0 else float("nan")
    for key, _ in STAGES:
        row[key] = 1e3 * timing[key] / ticks if key in timing else float("nan")
    row["perceived"] = timing.get("mean_perceived", float("nan"))
    for key in ("take_over", "release"):  # once a vehicle, outside the loop
        row[f"{key}_ms"] = 1e3 * timing[key] if key in timing else float("nan")

    def pct(values, q):
        v = np.asarray(values, dtype=float)
        v = v[np.isfinite(v)]
        return 1e3 * float(np.percentile(v, q)) if v.size else float("nan")

    planning = traj[traj["planner_time"] > 0]
    for col, name in (("planner_time", "plan"), ("path_time", "path"), ("speed_time", "speed")):
        row[f"{name}_p50"] = pct(planning[col], 50)
        row[f"{name}_p99"] = pct(planning[col], 99)
    for col, name in (("controller_time", "ctrl"), ("mpc_solve_time", "mpc")):
        row[f"{name}_p50"] = pct(traj[col], 50)
        row[f"{name}_p99"] = pct(traj[col], 99)
    return row


def bench(configs, repeats: int, source: Path | None, planners: tuple[str, ...],
          baseline: Path | None = None) -> tuple[dict, dict]:  # fmt: skip
    """(medians of ``source``'s runs, of ``baseline``'s) per "config/planner"; with a
    baseline each repeat runs both, one after the other (in turn first), so the two see
    the same load of a shared host, and the baseline's entries hold the median of the
    pairs' ratios too (``ratio_<figure>``: source / baseline)."""
    results, base_results = {}, {}
    for name, config, end, *ego in configs:
        for planner in planners:
            rows, base_rows = [], []
            for i in range(repeats):
                order = [(source, rows), (baseline, base_rows)] if baseline is not None else [
                    (source, rows)]  # fmt: skip
                for src, into in order[:: 1 if i % 2 == 0 else -1]:
                    into.append(run_once(config, end, planner, src, *ego))
                    tag = "" if into is rows else " (baseline)"
                    print(f"  {name:8s} {planner:8s} run {i + 1}/{repeats}{tag}: "
                          f"RTF {into[-1]['rtf']:.1f}", file=sys.stderr, flush=True)  # fmt: skip
            key = f"{name}/{planner}"
            results[key] = pd.DataFrame(rows).median().to_dict()
            if base_rows:
                new, old = pd.DataFrame(rows), pd.DataFrame(base_rows)
                base_results[key] = old.median().to_dict()
                for fig in RTF_FIGURES:
                    base_results[key][f"ratio_{fig}"] = float((new[fig] / old[fig]).median())
    return results, base_results


def scaling(counts=(10, 50, 200), cycles: int = 200) -> dict[int, dict]:
    """[ms] per-tick cost against the number of perceived vehicles, in process.

    Synthetic traffic on the straight paper road (random s ahead / behind within 150 m,
    both lanes, 15-25 m/s): the neighbours' Frenet projection (``to_frenet`` + lane, as
    ``place_on_road``) and one APF planning cycle, medians over ``cycles``.
    """

    from sumo_apf.config import default_config
    from sumo_apf.perception import EgoObservation, Neighbours
    from sumo_apf.planning.strategy import ApfPlanner
    from sumo_apf.sumo.network import read_net, route_geometry
    from sumo_apf.sumo.session import read_sumocfg

    cfg = default_config()
    sumo_cfg = read_sumocfg(ROOT / "networks" / "straight.sumocfg")
    route = route_geometry(read_net(sumo_cfg.net_file), ["s1", "s2", "s3", "s4", "s5"])
    line, layout = route.line, route.layout
    rng = np.random.default_rng(0)
    out = {}
    for n in counts:
        s = 400.0 + rng.uniform(-150.0, 150.0, n)
        lane = rng.integers(0, 2, n)
        d = np.take_along_axis(layout.centres(s), lane[:, None], -1)[:, 0]
        x, y = line.to_cartesian(s, d)
        yaw = line.heading(s)
        frenet, plan = [], []
        for _ in range(cycles):
            t0 = time.perf_counter()
            s_n, d_n = line.to_frenet(x, y)
            lane_n = layout.nearest_lane(s_n, d_n)
            t1 = time.perf_counter()
            traffic = Neighbours(
                tuple(f"v{i}" for i in range(n)), x, y, yaw, rng.uniform(15, 25, n),
                np.zeros(n), np.full(n, 4.5), np.full(n, 1.8), s_n, d_n, lane_n,
            )  # fmt: skip
            planner = ApfPlanner(cfg, line, layout)
            ex, ey = (float(v) for v in line.to_cartesian(400.0, 0.0))
            ego = EgoObservation(0.0, ex, ey, float(line.heading(400.0)), 19.4, 0.0, 400.0,
                                 0.0, 0)  # fmt: skip
            t2 = time.perf_counter()
            planner.plan(ego, traffic)
            t3 = time.perf_counter()
            frenet.append(t1 - t0)
            plan.append(t3 - t2)
        out[n] = {"frenet_ms": 1e3 * float(np.median(frenet)),
                  "plan_ms": 1e3 * float(np.median(plan))}  # fmt: skip
    return out


def _synthetic_context(n: int, rng) -> tuple:
    """A context-subscription result of ``n`` vehicles around an ego on the on-ramp
    merge's corridor (``ACCEL_LANE``'s route): 9 in 10 on corridor lanes (feeders
    included), the rest on the exit; SUMO's front-bumper positions and navigation angles
    from the lanes' shapes. Returns (constants, result dict, ego pose, line, layout,
    corridor, ego s)."""
    import libsumo
    from sumolib.geomhelper import positionAtShapeOffset, rotationAtShapeOffset

    from sumo_apf.sumo.bridge import EgoPose, yaw_to_nav_angle
    from sumo_apf.sumo.network import read_net, route_geometry
    from sumo_apf.sumo.session import read_sumocfg

    net = read_net(read_sumocfg(ACCEL_LANE).net_file)
    route = route_geometry(net, ["ramp", "m1", "m2", "m3", "m4"])
    corridor = route.corridor
    others = [ln for e in net.getEdges() for ln in e.getLanes()
              if ln.getID() not in corridor]  # fmt: skip
    lanes = [net.getLane(lid) for lid in sorted(corridor.lane_ids()) if not lid.startswith(":")]
    tc = libsumo.constants
    results = {}
    for i in range(n):
        lane = lanes[rng.integers(len(lanes))] if rng.random() < 0.9 or not others else (
            others[rng.integers(len(others))])  # fmt: skip
        pos = float(rng.uniform(0.0, lane.getLength()))
        shape = lane.getShape()
        x, y = positionAtShapeOffset(shape, pos)
        angle = 90.0 - float(np.degrees(rotationAtShapeOffset(shape, pos)))
        results[f"v{i:03d}"] = {
            tc.VAR_POSITION: (x, y), tc.VAR_ANGLE: angle % 360.0,
            tc.VAR_SPEED: float(rng.uniform(10, 30)), tc.VAR_ACCELERATION: 0.0,
            tc.VAR_LENGTH: 4.6, tc.VAR_WIDTH: 1.8, tc.VAR_LANE_ID: lane.getID(),
            tc.VAR_LANEPOSITION: pos,
        }  # fmt: skip
    s_ego = 0.5 * route.line.length
    ex, ey = (float(v) for v in route.line.to_cartesian(s_ego, 0.0))
    yaw = float(route.line.heading(s_ego))
    results["ego"] = {tc.VAR_POSITION: (ex, ey), tc.VAR_ANGLE: float(yaw_to_nav_angle(yaw))}
    pose = EgoPose(ex, ey, yaw, 20.0)
    return tc, results, pose, route.line, route.layout, corridor, s_ego


def perception_bench(counts=(30, 50, 100, 200), cycles: int = 300) -> dict[int, dict]:
    """[ms] per SUMO step of perception (``detections`` + ``place_on_road`` on the corridor) and
    the contact check (``controlled.check_contacts``) against the number of vehicles in range,
    on synthetic traffic (``_synthetic_context``); medians over ``cycles``."""
    from types import SimpleNamespace

    from sumo_apf import controlled
    from sumo_apf.config import default_config
    from sumo_apf.perception import place_on_road
    from sumo_apf.sumo.bridge import SumoBridge

    cfg = default_config()
    rng = np.random.default_rng(0)
    out = {}
    for n in counts:
        tc, results, pose, line, layout, corridor, s_ego = _synthetic_context(n, rng)
        api = SimpleNamespace(
            constants=tc,
            vehicle=SimpleNamespace(getContextSubscriptionResults=lambda _, r=results: r),
        )
        bridge = SumoBridge(api, "ego", cfg.vehicle, cfg.ego.perception_range)
        tracker = controlled.CollisionTracker()
        per, con = [], []
        for k in range(cycles):
            t0 = time.perf_counter()
            traffic = place_on_road(bridge.detections(), line, layout, corridor, s_ego)
            t1 = time.perf_counter()
            controlled.check_contacts(0.05 * k, pose, s_ego, 0.0, "keep", traffic, cfg, tracker)
            t2 = time.perf_counter()
            per.append(t1 - t0)
            con.append(t2 - t1)
        out[n] = {"perception_ms": 1e3 * float(np.median(per)),
                  "contacts_ms": 1e3 * float(np.median(con)),
                  "on_corridor": int(np.sum(traffic.lane >= 0))}  # fmt: skip
    return out


def qp_floor(repeats: int = 5) -> dict[str, dict]:
    """[ms] each solver alone on the project's recorded QPs (tests/data/qps_*.npz): one
    persistent solver per owner and solver (``qp.make_qp``, the owner's clarabel
    settings), fed the recorded data as in a run; median update + solve (for DAQP with
    the elimination of the equalities and any clarabel fallback), and DAQP's fallbacks.

    Per simulated second the ego solves 1 / controller_dt MPCs and 1 / planner_dt speed
    QPs (the car-following MPC, or the lane-change QP during a change), so these times
    bound the real-time factor whatever the Python around them costs.
    """
    import scipy.sparse as sp

    from sumo_apf.control import mpc
    from sumo_apf.planning import speed_qp
    from sumo_apf.qp import SOLVERS, make_qp

    settings = {"LateralMpc": mpc.solver_settings, "CarFollowingMpc": speed_qp.solver_settings,
                "LaneChangeSpeedPlanner": speed_qp.solver_settings}  # fmt: skip
    out = {}
    for owner, make in settings.items():
        z = dict(np.load(ROOT / "tests" / "data" / f"qps_{owner}.npz"))  # in memory
        shape_P, shape_A = tuple(z["shape_P"]), tuple(z["shape_A"])
        P = sp.csc_matrix((z["P_built"], z["P_indices"], z["P_indptr"]), shape=shape_P)
        A = sp.csc_matrix((z["A_built"], z["A_indices"], z["A_indptr"]), shape=shape_A)
        row = {"n": shape_P[0], "m": shape_A[0]}
        for solver in SOLVERS:
            qp = make_qp(solver, P, A, int(z["n_eq"]), make())
            times, fallbacks = [], 0
            for _ in range(repeats):
                for k in range(len(z["q"])):
                    res = qp.solve(z["q"][k], z["b"][k], z["P_data"][k], z["A_data"][k])
                    times.append(res.solve_time)
                    fallbacks += res.fallback
            row[f"{solver}_ms"] = 1e3 * float(np.median(times))
            row[f"{solver}_fallbacks"] = fallbacks / repeats
        out[owner] = row
    return out


RTF_FIGURES = ("rtf_process", "rtf_attached", "rtf_loop")  # the paired comparison's


def print_comparison(results: dict[str, dict], base: dict[str, dict], baseline: Path) -> None:
    """Each configuration's real-time factors, baseline -> source, and the median of the
    paired runs' ratios."""
    print(f"against {baseline} (paired runs): RTF baseline -> this, median ratio of pairs")
    names = ("with process start", "run, SUMO's start on", "tick loop")
    print(f"{'':22s}" + "".join(n.rjust(24) for n in names))
    for key, old in base.items():
        cells = [f"{old[f]:.1f} -> {results[key][f]:.1f} (x{old[f'ratio_{f}']:.2f})"
                 for f in RTF_FIGURES]  # fmt: skip
        print(f"  {key:20s}" + "".join(c.rjust(24) for c in cells))


def print_table(results: dict[str, dict]) -> None:
    cols = list(results)
    width = max(12, *(len(c) + 1 for c in cols))

    def line(label, key, fmt="{:.3f}"):
        vals = []
        for c in cols:
            v = results[c].get(key, float("nan"))
            vals.append(("-" if not np.isfinite(v) else fmt.format(v)).rjust(width))
        print(f"{label:28s}" + "".join(vals))

    print(f"{'':28s}" + "".join(c.rjust(width) for c in cols))
    line("simulated [s]", "sim_s", "{:.1f}")
    line("RTF, with process start [x]", "rtf_process", "{:.1f}")
    line("RTF, whole run [x]", "rtf", "{:.1f}")
    line("  with SUMO's steps before", "rtf_attached", "{:.1f}")
    line("RTF, tick loop [x]", "rtf_loop", "{:.1f}")
    line("perceived vehicles (mean)", "perceived", "{:.1f}")
    line("SUMO step length [s]", "step_s", "{:.2f}")
    print("per SUMO step [ms]")
    for key, label in STAGES:
        line(f"  {label}", key)
    print("per run [ms]")
    line("  take-over (route, planner)", "take_over_ms", "{:.1f}")
    line("  release (metrics, files)", "release_ms", "{:.1f}")
    print("latency [ms]")
    for key, label in (("plan", "planner"), ("path", " path (GDM)"), ("speed", " speed QPs"),
                       ("ctrl", "controller"), ("mpc", " MPC QP")):  # fmt: skip
        line(f"  {label} p50", f"{key}_p50")
        line(f"  {label} p99", f"{key}_p99")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios", nargs="*", default=None,
                    help="paper scenario names (s1 s2 ... s5_2); default: all")  # fmt: skip
    ap.add_argument("--no-dense", action="store_true", help="skip the dense curve run")
    ap.add_argument("--dense-end", type=float, default=DENSE[2], help="[s] end of the dense run")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--planners", nargs="+", default=["apf", "standard"],
                    choices=["apf", "standard", "lane-keep"],
                    help="planners to run (default: apf standard)")  # fmt: skip
    ap.add_argument("--no-floor", action="store_true", help="skip the --planner sumo runs")
    ap.add_argument("--source", type=Path, default=None,
                    help="benchmark the sumo_apf package of another checkout")  # fmt: skip
    ap.add_argument("--baseline", type=Path, default=None,
                    help="another checkout run in turn with the source, repeat by repeat "
                    "(the same host load for both): RTFs and their paired ratios")  # fmt: skip
    ap.add_argument("--scaling", action="store_true",
                    help="also time perception + one planning cycle with 10 / 50 / 200 "
                    "synthetic vehicles (in process)")  # fmt: skip
    ap.add_argument("--qp-floor", action="store_true",
                    help="also time each QP solver alone on the recorded QPs")  # fmt: skip
    ap.add_argument(
        "--roads",
        action="store_true",
        help="also bench the real networks (on-ramp merge, SUMO's shipped ramp)",
    )
    ap.add_argument(
        "--network",
        action="append",
        default=[],
        metavar="CFG[:EGO]",
        help="also bench this .sumocfg with its ego (default id: ego); repeatable",
    )
    ap.add_argument(
        "--perception",
        nargs="+",
        type=int,
        default=None,
        metavar="N",
        help="also time perception + contact check with N synthetic vehicles "
        "on a real corridor (in process)",
    )
    ap.add_argument("--fleet", type=float, default=None, metavar="END",
                    help="also the mixed-traffic cost: 1, 10, 30 and 50 driven vehicles "
                    "of the dense curve over END simulated s (tools/bench_fleet.py)")  # fmt: skip
    ap.add_argument("--json", type=Path, default=None, help="write the medians here")
    args = ap.parse_args(argv)
    baseline = args.baseline.resolve() if args.baseline else None
    if baseline is not None and not (baseline / "sumo_apf").is_dir():
        print(f"bench: --baseline {baseline}: no sumo_apf package there", file=sys.stderr)
        return 2

    paper = sorted((ROOT / "scenarios").glob("paper_s*.toml"))
    if args.scenarios is not None:
        wanted = {f"paper_{n}" if not n.startswith("paper_") else n for n in args.scenarios}
        paper = [p for p in paper if p.stem in wanted]
    configs = [(p.stem.removeprefix("paper_"), p, None) for p in paper]
    if not args.no_dense:
        configs.append((DENSE[0], DENSE[1], args.dense_end))
    if args.roads:
        configs += [(name, where(), None, ego) for name, where, ego in ROADS]
    for spec in args.network:
        cfg_path, _, ego = spec.partition(":")
        configs.append((Path(cfg_path).stem, Path(cfg_path).resolve(), None, ego or "ego"))
    print(f"machine: {machine()}")
    src = args.source.resolve() if args.source else ROOT
    args.source = src if args.source else None
    sys.path.insert(0, str(src))  # the in-process modes measure that checkout too
    print(f"source: {src}; medians over {args.repeats} repeats")
    planners = (*args.planners, *(() if args.no_floor else ("sumo",)))
    results, base_results = bench(configs, args.repeats, args.source, planners, baseline)
    if results:
        print_table(results)
    if base_results:
        print_comparison(results, base_results, baseline)
    if args.scaling:
        print("perceived vehicles -> perception (Frenet + lane) [ms], one planning cycle [ms]")
        for n, row in scaling().items():
            print(f"  {n:4d}: {row['frenet_ms']:.3f}, {row['plan_ms']:.3f}")
    if args.perception:
        print("vehicles in range -> perception, contacts, sum [ms per SUMO step] (on corridor)")
        for n, row in perception_bench(tuple(args.perception)).items():
            both = row["perception_ms"] + row["contacts_ms"]
            print(f"  {n:4d}: {row['perception_ms']:.3f}, {row['contacts_ms']:.3f}, "
                  f"{both:.3f}  ({row['on_corridor']})")  # fmt: skip
    if args.qp_floor:
        from sumo_apf.config import TimingParams

        timing = TimingParams()
        floor = qp_floor()
        print("each solver alone on the recorded QPs [ms] (median update + solve), n x m")
        for owner, row in floor.items():
            print(f"  {owner:24s} daqp {row['daqp_ms']:.3f} "
                  f"({row['daqp_fallbacks']:.0f} fallbacks), clarabel "
                  f"{row['clarabel_ms']:.3f}   {row['n']} x {row['m']}")  # fmt: skip
        for solver in ("daqp", "clarabel"):
            per_s = (floor["LateralMpc"][f"{solver}_ms"] / timing.controller_dt
                     + floor["CarFollowingMpc"][f"{solver}_ms"] / timing.planner_dt)  # fmt: skip
            print(f"  {solver}: QPs alone per simulated second {per_s:.1f} ms -> at most "
                  f"{1e3 / per_s:.0f}x real time before SUMO and any Python")  # fmt: skip
    if args.fleet is not None:
        from bench_fleet import main as fleet  # tools/, beside this file

        fleet(["--end", str(args.fleet)])
    if args.json:
        args.json.write_text(json.dumps({"machine": machine(), "results": results,
                                         "baseline": base_results}, indent=2))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
