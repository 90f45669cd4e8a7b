"""Benchmark of the planners alone: every plan of a run, replayed in process.

A whole run's wall time on a shared machine swings by a third from one run to the next;
a replayed plan's best of several repeats does not. This runs a scenario once, records
what each plan was given (the ego's observation and the perceived traffic), then feeds
the same sequence to fresh planners ``--repeats`` times and keeps each plan's fastest
time. It prints, per scenario and planner: plans, the planner's cost per SUMO step (the
sum of the fastest times over the run's steps) and the per-plan p50 / p90 / p99.

    python tools/bench_plans.py                       # every paper scenario, both planners
    python tools/bench_plans.py --scenarios s2 s4 --planners standard --repeats 7
    python tools/bench_plans.py --source /tmp/base    # another checkout, for before/after
    python tools/bench_plans.py --scenarios --network path/to/road.sumocfg:EGO_ID

Recording and replay happen in the same process, so timings exclude SUMO, perception and
the tracker. A replay plans what the run planned (tests/test_bench_plans.py).
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import io
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ("s1", "s2", "s3", "s4", "s5_1", "s5_2")


@dataclass
class Recording:
    """One run's plans: what the planner was made with and given, and what it planned."""

    planner: type
    args: tuple  # the planner's constructor arguments
    inputs: list  # (ego, traffic) of every plan
    plans: list  # the references it returned
    steps: int  # SUMO steps of the run


def record(
    config: Path, planner: str, end: float | None = None, ego: str | None = None
) -> Recording:
    """Every plan of one run of ``config`` with ``planner`` (to ``end`` [s]; ``ego``
    for a .sumocfg: the vehicle that is the ego)."""
    from sumo_apf import cli, controlled

    cls = controlled.PLANNERS[planner]
    made, inputs, plans = [], [], []
    original_init, original_plan = cls.__init__, cls.plan

    def init(self, *args):
        made.append(args)
        original_init(self, *args)

    def plan(self, ego, traffic):
        inputs.append(copy.deepcopy((ego, traffic)))  # (the run may reuse its buffers)
        plans.append(original_plan(self, ego, traffic))
        return plans[-1]

    cls.__init__, cls.plan = init, plan
    try:
        with tempfile.TemporaryDirectory(prefix="bench-plans-") as tmp:
            args = ["run", str(config), "--out", str(Path(tmp) / "run"), "--planner", planner]
            if end is not None:
                args += ["--end", str(end)]
            if ego is not None:
                args += ["--ego", ego]
            with contextlib.redirect_stdout(io.StringIO()):
                cli.main(args)
            summary = json.loads((Path(tmp) / "run" / "summary.json").read_text())
    finally:
        cls.__init__, cls.plan = original_init, original_plan
    steps = int(summary.get("timing", {}).get("sumo_ticks", len(inputs)))
    return Recording(cls, made[0], inputs, plans, max(steps, 1))


def replay(rec: Recording, repeats: int) -> tuple[np.ndarray, list]:
    """([s] each plan's fastest time over ``repeats`` replays by fresh planners, the
    last replay's references)."""
    best = np.full(len(rec.inputs), np.inf)
    for _ in range(repeats):
        planner, plans = rec.planner(*rec.args), []
        for i, (ego, traffic) in enumerate(rec.inputs):
            t0 = time.perf_counter()
            plans.append(planner.plan(ego, traffic))
            best[i] = min(best[i], time.perf_counter() - t0)
    return best, plans


def measure(scenarios, networks, planners, repeats: int) -> dict:
    """{"name/planner": figures} of the paper scenarios and the (.sumocfg, ego) networks."""
    out = {}
    runs = [(name, ROOT / "scenarios" / f"paper_{name}.toml", None) for name in scenarios]
    runs += [(Path(cfg).stem, Path(cfg), ego) for cfg, ego in networks]
    for name, config, ego in runs:
        for planner in planners:
            rec = record(config, planner, ego=ego)
            ms = 1e3 * replay(rec, repeats)[0]
            out[f"{name}/{planner}"] = {
                "plans": len(rec.inputs),
                "per_step_ms": float(ms.sum()) / rec.steps,
                "p50_ms": float(np.percentile(ms, 50)),
                "p90_ms": float(np.percentile(ms, 90)),
                "p99_ms": float(np.percentile(ms, 99)),
            }
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="*", default=list(SCENARIOS), choices=SCENARIOS)
    ap.add_argument("--planners", nargs="+", default=["apf", "standard"],
                    choices=["apf", "standard", "lane-keep"])  # fmt: skip
    ap.add_argument("--network", action="append", default=[], metavar="CFG[:EGO]",
                    help="also this .sumocfg, ego id EGO (default: ego); repeatable")  # fmt: skip
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--source", type=Path, help="measure the sumo_apf package of this checkout")
    ap.add_argument("--json", type=Path, help="write the figures here")
    args = ap.parse_args(argv)
    if args.repeats < 1:
        ap.error("--repeats must be >= 1")
    networks = []
    for spec in args.network:
        cfg, _, ego = spec.partition(":")
        if not Path(cfg).is_file():
            ap.error(f"--network {spec}: no such file {cfg}")
        networks.append((str(Path(cfg).resolve()), ego or "ego"))
    if args.source is not None:  # the same script on the other checkout's package
        env = dict(os.environ, PYTHONPATH=str(args.source.resolve()))
        cmd = [sys.executable, str(Path(__file__).resolve()), "--scenarios", *args.scenarios,
               "--planners", *args.planners, "--repeats", str(args.repeats)]  # fmt: skip
        for cfg, ego in networks:
            cmd += ["--network", f"{cfg}:{ego}"]
        if args.json is not None:
            cmd += ["--json", str(args.json.resolve())]
        return subprocess.run(cmd, env=env, cwd=args.source).returncode
    results = measure(args.scenarios, networks, args.planners, args.repeats)
    import sumo_apf

    print(f"package: {Path(sumo_apf.__file__).parent}; fastest of {args.repeats} replays")
    width = max(len(key) for key in results)
    print(f"{'':{width}} {'plans':>6} {'ms/step':>8} {'p50':>7} {'p90':>7} {'p99':>7}")
    for key, row in results.items():
        print(f"{key:{width}} {row['plans']:6d} {row['per_step_ms']:8.3f} {row['p50_ms']:7.3f} "
              f"{row['p90_ms']:7.3f} {row['p99_ms']:7.3f}")  # fmt: skip
    if args.json is not None:
        args.json.write_text(json.dumps(results, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
