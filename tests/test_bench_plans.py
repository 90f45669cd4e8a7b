"""tools/bench_plans.py times the work a run does: replayed by a fresh planner, the
recorded plans come out as the run planned them, one plan per SUMO step."""

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import bench_plans  # noqa: E402


@pytest.mark.parametrize("planner", ["apf", "standard"])
def test_a_replay_plans_what_the_run_planned(planner):
    rec = bench_plans.record(ROOT / "scenarios" / "paper_s5_1.toml", planner, end=4.0)
    assert len(rec.inputs) == rec.steps >= 70  # the planner's period is the SUMO step
    times, plans = bench_plans.replay(rec, repeats=2)
    assert np.all(times > 0.0) and len(plans) == len(rec.plans)
    for ran, replayed in zip(rec.plans, plans, strict=True):
        for channel in ("s", "d", "x", "y", "speed"):
            np.testing.assert_array_equal(getattr(replayed, channel), getattr(ran, channel))
