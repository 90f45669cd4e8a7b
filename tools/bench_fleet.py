"""Cost of a SUMO step against the number of vehicles the stack drives (mixed traffic).

Drives every road vehicle of the dense curve (penetration 1.0) through the public plugin
API (``sumo_apf.Fleet`` on libsumo), timing each SUMO step (simulationStep + fleet.step)
and counting the vehicles driven in it, so one run sweeps from 1 vehicle up to the ~60
the road holds. Prints, per band around 1, 10, 30 and 50 driven vehicles: median wall
time per SUMO step and per driven vehicle, the real-time factor of one core and the main
thread's CPU time per step (``time.thread_time``: the main thread's own cost, on a shared
machine whose other jobs stretch the wall time; BLAS worker threads not counted). Steps
in which a vehicle is taken over or released are left out: they build or retire a
stack. And the process's resident memory every 200 steps (with a lower --penetration and a long
--end vehicles come and go: it should stay flat once the road is full).

    python tools/bench_fleet.py [--end 240] [--seed 1] [--penetration 1.0] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psutil

ROOT = Path(__file__).resolve().parent.parent
BANDS = (1, 10, 30, 50)  # driven vehicles: a step counts for a band within +-15 % (+-1)
STAGES = ("ego", "planner", "controller", "plant", "ego_frenet", "logging", "perception",
          "contacts", "sumo_io")  # fmt: skip


def measure(end: float, seed: int, share: float) -> dict:
    import libsumo
    from sumolib import checkBinary

    import sumo_apf

    cfg = ROOT / "networks" / "curve_dense.sumocfg"
    libsumo.start([checkBinary("sumo"), "-c", str(cfg), "--seed", str(seed), "--no-step-log",
                   "true", "--collision.action", "warn", "--end", str(end)])  # fmt: skip
    try:
        out = tempfile.mkdtemp(prefix="bench-fleet-")
        fleet = sumo_apf.Fleet(libsumo, ROOT / "networks" / "curve.net.xml",
                               sumo_apf.Selection(penetration=share, seed=seed),
                               out_dir=out)  # fmt: skip
        step = libsumo.simulation.getDeltaT()
        counts, walls, cpus, rss = [], [], [], []
        process = psutil.Process()
        while libsumo.simulation.getTime() < end - 1e-9:
            before = (len(fleet.vehicles), len(fleet.finished))
            c0, t0 = time.perf_counter(), time.thread_time()
            libsumo.simulationStep()
            fleet.step()
            wall, cpu = time.perf_counter() - c0, time.thread_time() - t0
            # a step with a take-over or release also builds or retires a stack: not a tick
            if (len(fleet.vehicles), len(fleet.finished)) == before:
                walls.append(wall)
                cpus.append(cpu)
                counts.append(len(fleet.active))
            if int(round(libsumo.simulation.getTime() / step)) % 200 == 0:
                rss.append(
                    (
                        libsumo.simulation.getTime(),
                        len(fleet.active),
                        process.memory_info().rss / 2**20,
                    )
                )
        summary = fleet.close()
        shutil.rmtree(out)
    finally:
        libsumo.close()
    timing = summary["timing"]
    # [us] per driven vehicle per SUMO step, each stage's sum over the run; "ego" holds
    # planner, controller, plant, ego_frenet and the ego's share of logging
    per_step = {k: 1e6 * timing[k] / timing["sumo_ticks"] for k in STAGES if k in timing}
    return {"step_s": step, "counts": counts, "walls": walls, "cpus": cpus, "rss_mb": rss,
            "controlled": summary["controlled_vehicles"], "stages_us": per_step}  # fmt: skip


def bands(result: dict) -> list[dict]:
    counts, walls = np.array(result["counts"]), np.array(result["walls"])
    cpus = np.array(result["cpus"])
    rows = []
    for n in BANDS:
        tol = max(1, round(0.15 * n))
        sel = np.abs(counts - n) <= tol
        if not sel.any():
            rows.append({"vehicles": n, "steps": 0})
            continue
        ms = 1e3 * float(np.median(walls[sel]))
        mean_n = float(np.mean(counts[sel]))
        rows.append({
            "vehicles": n, "steps": int(sel.sum()), "ms_per_step": ms,
            "ms_per_vehicle": ms / mean_n, "rtf": 1e3 * result["step_s"] / ms,
            "cpu_ms_per_step": 1e3 * float(np.median(cpus[sel])),
        })  # fmt: skip
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--end", type=float, default=240.0, help="simulated seconds (default 240)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument(
        "--penetration",
        type=float,
        default=1.0,
        help="share driven (default 1: every road vehicle); with a long --end "
        "and a lower share, vehicles come and go: the memory check",
    )
    ap.add_argument("--json", help="also write the figures here")
    args = ap.parse_args(argv)
    result = measure(args.end, args.seed, args.penetration)
    rows = bands(result)
    print(f"dense curve, penetration {args.penetration:g}, {result['controlled']} vehicles over "
          f"{args.end:g} s, SUMO step {1e3 * result['step_s']:.0f} ms")  # fmt: skip
    print(f"{'driven':>7} {'steps':>6} {'ms/step':>8} {'ms/veh':>7} {'RTF':>6} {'cpu ms':>7}")
    for r in rows:
        if r["steps"]:
            print(f"{r['vehicles']:>7} {r['steps']:>6} {r['ms_per_step']:>8.2f} "
                  f"{r['ms_per_vehicle']:>7.2f} {r['rtf']:>6.2f} "
                  f"{r['cpu_ms_per_step']:>7.2f}")  # fmt: skip
        else:
            print(f"{r['vehicles']:>7} {0:>6}  (never that many on the road)")
    print("per driven vehicle and SUMO step [us]:", ", ".join(
        f"{k} {v:.0f}" for k, v in result["stages_us"].items()))  # fmt: skip
    rss = result["rss_mb"]
    if rss:
        every = max(1, len(rss) // 8)
        print("resident memory [MB] (t [s], vehicles driven):", ", ".join(
            f"{mb:.0f} ({t:.0f}, {n})" for t, n, mb in rss[::every]))  # fmt: skip
    if args.json:
        Path(args.json).write_text(
            json.dumps({"bands": rows, "rss_mb": rss, "stages_us": result["stages_us"]}, indent=2)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
