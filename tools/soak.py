"""Soak run (not a test): 30 simulated minutes of the APF ego in dense traffic on the curve.

    python tools/soak.py [--minutes 30] [--seed 1] [--sample 60] [--warmup 5] [--out DIR]

``networks/curve_dense.sumocfg`` fills the curve with dense mixed traffic (~17 vehicles
per km and lane); its ego enters at t = 120 s and reaches the end of the 2.5 km route
about 130 s later. One route is far shorter than 30 minutes of driving, so the soak
chains runs in this one process, as a batch worker does: run i is curve_dense with seed
SEED + i, until the ego has driven ``--minutes`` simulated minutes in total (the 120 s
of SUMO-only warm-up before each departure are not counted).

Prints one line per run (seed, simulated seconds driven, how it ended, contacts, RSS),
the RSS every ``--sample`` simulated seconds of driving (psutil's RSS, VmRSS on Linux:
Python, libsumo and SUMO's traffic together), the totals, the collisions caused by the
ego (``ego_at_fault``), and a verdict on memory flatness: the least-squares slope of the
RSS in MB per simulated minute after ``--warmup`` minutes, over the samples taken after
each run (its logs written and freed: the baseline a leak would raise) and over all
samples (these also see each run's logs grow while it lasts). Beside the RSS after each
run it counts the Python heap's allocated blocks (``sys.getallocatedblocks``): flat
blocks under a rising RSS put the growth in native memory (SUMO, Arrow, the allocator).
"""

from __future__ import annotations

import argparse
import gc
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psutil

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sumo_apf.cosim import RunRequest, run  # noqa: E402

SUMOCFG = ROOT / "networks" / "curve_dense.sumocfg"
# [MB per simulated minute] at most this slope counts as flat: 7.5 MB over 30 minutes.
FLAT_SLOPE = 0.25


def rss_mb() -> float:
    """[MB] resident set size of this process now."""
    return psutil.Process().memory_info().rss / 2**20


class Sampler:
    """RSS every ``every`` simulated seconds of driving, summed over the chained runs."""

    def __init__(self, every: float) -> None:
        self.every = every
        self.driven = 0.0  # [s] in finished runs
        self.samples: list[tuple[float, float]] = []  # (driven [min], RSS [MB])
        self._depart: float | None = None
        self._next = 0.0

    def start_run(self) -> None:
        self._depart = None

    def __call__(self, t: float, s: float, length: float) -> None:
        if self._depart is None:
            self._depart = t
        driven = self.driven + t - self._depart
        if driven >= self._next:
            self.samples.append((driven / 60.0, rss_mb()))
            print(f"  {driven:7.0f} s driven   RSS {self.samples[-1][1]:7.1f} MB", flush=True)
            self._next += self.every


def slope(points: list[tuple[float, float]], after: float) -> float:
    """[MB per simulated minute] least-squares slope of the points after ``after`` minutes."""
    pts = np.array([p for p in points if p[0] >= after])
    if len(pts) < 3:
        return float("nan")
    return float(np.polyfit(pts[:, 0], pts[:, 1], 1)[0])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=30.0, help="simulated minutes driven")
    ap.add_argument("--seed", type=int, default=1, help="seed of the first run")
    ap.add_argument("--sample", type=float, default=60.0, help="RSS every N simulated s")
    ap.add_argument("--warmup", type=float, default=5.0, help="minutes left out of the slope")
    ap.add_argument("--out", help="keep the run folders here (default: a temporary folder)")
    args = ap.parse_args()

    sampler = Sampler(args.sample)
    after_run: list[tuple[float, float]] = []
    blocks: list[tuple[float, float]] = []  # (driven [min], Python's allocated blocks)
    contacts = at_fault = sumo_contacts = teleports = 0
    not_complete = []
    wall0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="soak-") as tmp:
        root = Path(args.out) if args.out else Path(tmp)
        print(f"soak: {SUMOCFG.name}, APF planner, {args.minutes:g} simulated minutes driven")
        i = 0
        while sampler.driven < 60.0 * args.minutes:
            seed = args.seed + i
            sampler.start_run()
            summary = run(RunRequest(sumocfg=SUMOCFG, out_dir=root / f"run{i:02d}-seed{seed}",
                                     seed=seed), sampler)  # fmt: skip
            sampler.driven += summary["simulated_duration_s"]
            events = summary["collision_events"]
            faults = sum(bool(e["ego_at_fault"]) for e in events)
            contacts += len(events)
            at_fault += faults
            sumo_contacts += summary["sumo_collisions"]
            teleports += summary["teleports"]
            ended = f"{summary['status']} ({summary['ended_by']})"
            if summary["status"] != "complete" or not summary["route_completed"]:
                not_complete.append((seed, ended))
            n_contacts = len(events)
            del summary, events
            gc.collect()
            after_run.append((sampler.driven / 60.0, rss_mb()))
            blocks.append((sampler.driven / 60.0, float(sys.getallocatedblocks())))
            print(f"run {i:2d} seed {seed:3d}: {ended}, {sampler.driven:5.0f} s driven in "
                  f"total, contacts {n_contacts} ({faults} ego-caused), "
                  f"RSS after it {after_run[-1][1]:.1f} MB, Python blocks {blocks[-1][1]:.0f}",
                  flush=True)  # fmt: skip
            i += 1
    wall = time.perf_counter() - wall0

    post, every = slope(after_run, args.warmup), slope(sampler.samples, args.warmup)
    print()
    print(f"simulated: {sampler.driven:.0f} s driven by the ego ({sampler.driven / 60:.1f} min) "
          f"in {i} chained runs, {wall:.0f} s wall")  # fmt: skip
    print(f"collisions caused by the ego: {at_fault} (contacts in total: {contacts}, "
          f"SUMO-reported: {sumo_contacts}); teleports: {teleports}")  # fmt: skip
    if not_complete:
        print(f"runs that did not complete their route: {not_complete}")
    rss = [m for _, m in sampler.samples]
    settled = [m for t, m in after_run if t >= args.warmup] or [m for _, m in after_run]
    print(f"RSS: first sample {rss[0]:.1f} MB, last {rss[-1]:.1f} MB, peak {max(rss):.1f} MB; "
          f"after each run past warm-up {min(settled):.1f} to {max(settled):.1f} MB")  # fmt: skip
    print(f"Python allocated blocks after each run: first {blocks[0][1]:.0f}, last "
          f"{blocks[-1][1]:.0f}, {slope(blocks, args.warmup):+.0f} per simulated minute "
          f"after {args.warmup:g} min")  # fmt: skip
    flat = abs(post) <= FLAT_SLOPE
    verdict = "FLAT" if flat else "GROWING" if np.isfinite(post) else "TOO FEW SAMPLES"
    print(f"memory: {verdict}: {post:+.3f} MB per simulated minute "
          f"after {args.warmup:g} min over the after-run samples ({every:+.3f} over all "
          f"samples; flat means |slope| <= {FLAT_SLOPE} MB/min)")  # fmt: skip
    return 0 if flat and at_fault == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
