"""Benchmark of ``sumo-apf batch`` (not a test): throughput 2 workers vs 1, and worker memory.

    python tools/bench_batch.py [--only throughput|memory] [--runs 8] [--repeat 3]
                                [--base networks/curve_dense.sumocfg] [--planner apf]
                                [--end 180] [--memory-runs 200] [--memory-end 5]

1. Throughput: ``--runs`` realistic runs (by default the density study's: the dense
   curve, the paper's planner, end 180 s, so the ego drives 60 s, ~8 s of wall time
   each), distinct seeds, on 1 and on 2 local workers, ``--repeat`` trials each,
   alternating 1, 2, 1, 2, ... in fresh output folders so that a change of the machine's
   load hits both alike. Prints runs/min per trial, the medians, and their ratio
   (target >= 1.7x on 2 cores). Also: the CPU ceiling (how much more a pure Python loop
   gets done in 2 processes than in 1, on this machine and its load right now), and the
   overhead per trial outside the runs (worker start-up, the parent, the tail of the
   last run): trial wall minus the runs' own wall times divided among the workers.
2. Memory: ``--memory-runs`` consecutive short runs (``--memory-end`` s on the straight
   road, same planner) on ONE worker; its RSS after each run (``rss_mb`` of
   runs.parquet). After a warm-up of 20 runs (imports and first-use caches settle) the
   least-squares slope must be < 0.05 MB/run and the highest RSS within 10 MB of the
   first post-warm-up runs. Why these limits: 0.05 MB/run is 500 MB per worker over a
   10 000-run study, tolerable, and sits ten times above what a fixed worker shows
   (~0.01 MB/run, pymalloc noise) and ten times below the cyclic-garbage growth it
   guards against (0.2-1.5 MB/run); the 10 MB bound catches a sawtooth (garbage freed
   only by the occasional full collection, +60-100 MB peaks) that a slope can miss.

The load average is printed before and after: the ratio is only meaningful on a quiet
machine.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sumo_apf.batch import run_batch  # noqa: E402
from sumo_apf.study import load_study  # noqa: E402

WARM_UP = 20  # runs before the memory slope is measured
FLAT_SLOPE = 0.05  # [MB/run]
FLAT_RISE = 10.0  # [MB] highest RSS after warm-up above its first 10 runs' median


def study_file(folder: Path, base: Path, runs: int, end: float, planner: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "bench.toml"
    path.write_text(f'[study]\nname = "bench"\nbase = "{base.resolve()}"\nend = {end}\n'
                    f'[sweep]\nseed = {{ start = 1, count = {runs} }}\n'
                    f'planner = ["{planner}"]\n')  # fmt: skip
    return path


def _spin(seconds: float) -> int:
    n, stop = 0, time.perf_counter() + seconds
    while time.perf_counter() < stop:
        n += 1
    return n


def cpu_ceiling(seconds: float = 2.0) -> float:
    """Work done by 2 busy processes over that of 1, in the same time."""
    ctx = multiprocessing.get_context("spawn")
    with ctx.Pool(2) as pool:
        pool.map(_spin, [0.1, 0.1])  # started and warm
        one = pool.map(_spin, [seconds])[0]
        two = sum(pool.map(_spin, [seconds, seconds]))
    return two / one


def trial(study, workers: int, out: Path) -> dict:
    t0 = time.perf_counter()
    table = run_batch(study, out, workers=workers, progress=False)
    wall = time.perf_counter() - t0
    if not (table["status"] == "complete").all():
        raise SystemExit(f"bench runs failed:\n{table[['run_id', 'status', 'reason']]}")
    runs_wall = float(table["wall_s"].sum())
    return {"wall": wall, "per_min": 60 * len(table) / wall, "run_s": runs_wall / len(table),
            "overhead": wall - runs_wall / workers}  # fmt: skip


def throughput(args, tmp: Path) -> None:
    study = load_study(study_file(tmp / "tp", Path(args.base), args.runs, args.end, args.planner))
    print(f"throughput: {args.runs} runs of {Path(args.base).name}, planner {args.planner}, "
          f"end {args.end:g} s, {args.repeat} trials per worker count")  # fmt: skip
    print(f"  CPU ceiling (pure Python, 2 processes / 1): {cpu_ceiling():.2f}x")
    results: dict[int, list[dict]] = {1: [], 2: []}
    for i in range(args.repeat):
        for workers in (1, 2):
            r = trial(study, workers, tmp / f"w{workers}-{i}")
            results[workers].append(r)
            print(f"  trial {i + 1}, {workers} worker(s): {r['wall']:6.1f} s  "
                  f"{r['per_min']:5.2f} runs/min  (run {r['run_s']:.2f} s on average, "
                  f"overhead {r['overhead']:.1f} s)", flush=True)  # fmt: skip
    med = {w: statistics.median(r["per_min"] for r in rs) for w, rs in results.items()}
    print(f"  median: 1 worker {med[1]:.2f} runs/min, 2 workers {med[2]:.2f} runs/min")
    ratio = med[2] / med[1]
    print(f"  ratio 2 / 1 workers: {ratio:.2f}x (target >= 1.7x): "
          f"{'MET' if ratio >= 1.7 else 'NOT MET'}")  # fmt: skip


def memory(args, tmp: Path) -> None:
    base = ROOT / "networks" / "straight.sumocfg"
    folder = tmp / "mem"
    study = load_study(study_file(folder, base, args.memory_runs, args.memory_end, args.planner))
    t0 = time.perf_counter()
    table = run_batch(study, folder / "out", workers=1, progress=False)
    wall = time.perf_counter() - t0
    if not (table["status"] == "complete").all():
        raise SystemExit(f"memory runs failed:\n{table[['run_id', 'status', 'reason']]}")
    rss = table["rss_mb"].to_numpy(dtype=float)
    after = rss[WARM_UP:]
    slope = float(np.polyfit(np.arange(len(after)), after, 1)[0])
    rise = float(after.max() - np.median(after[:10]))
    flat = slope < FLAT_SLOPE and rise < FLAT_RISE
    print(f"memory: {len(rss)} consecutive {args.memory_end:g} s runs ({args.planner}, "
          f"straight road) on one worker, {wall:.0f} s")  # fmt: skip
    marks = [0, WARM_UP, len(rss) // 2, len(rss) - 1]
    print("  RSS after run " + ", ".join(f"{i + 1}: {rss[i]:.1f}" for i in marks) + " MB")
    print(f"  after {WARM_UP} warm-up runs: slope {slope:+.4f} MB/run, highest "
          f"{rise:+.1f} MB above the start")  # fmt: skip
    print(f"  verdict: {'FLAT' if flat else 'GROWING'} (flat: slope < {FLAT_SLOPE} MB/run "
          f"and highest < {FLAT_RISE:g} MB above the start)")  # fmt: skip


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=["throughput", "memory"])
    ap.add_argument("--runs", type=int, default=8, help="runs per throughput trial")
    ap.add_argument("--repeat", type=int, default=3, help="trials per worker count")
    ap.add_argument("--base", default=str(ROOT / "networks" / "curve_dense.sumocfg"))
    ap.add_argument("--planner", default="apf")
    ap.add_argument("--end", type=float, default=180.0, help="[s] throughput runs' end")
    ap.add_argument("--memory-runs", type=int, default=200)
    ap.add_argument("--memory-end", type=float, default=5.0, help="[s] memory runs' end")
    args = ap.parse_args()
    if args.memory_runs < WARM_UP + 10:
        ap.error(f"--memory-runs must be at least {WARM_UP + 10}")
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())} "
          f"({os.cpu_count()} cores)")  # fmt: skip
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as d:
        if args.only != "memory":
            throughput(args, Path(d))
        if args.only != "throughput":
            memory(args, Path(d))
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
