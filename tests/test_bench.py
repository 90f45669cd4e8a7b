"""tools/bench.py's paired mode: the baseline and the measured checkout run in turn,
repeat by repeat, and the ratios are those of the pairs (no SUMO here: a stand-in run)."""

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import bench  # noqa: E402


def test_paired_runs_alternate_and_their_ratios_are_the_pairs(monkeypatch):
    order = []
    # the host slows down run by run (5 % a run): both checkouts' runs see it alike
    load = iter(1.0 + 0.05 * k for k in range(100))

    def fake_run(config, end, planner, source, *ego):
        order.append(source)
        slow = next(load)
        rtf = (20.0 if source == "new" else 10.0) / slow
        return {"rtf": rtf, "rtf_process": rtf / 2, "rtf_attached": rtf, "rtf_loop": rtf * 2}

    monkeypatch.setattr(bench, "run_once", fake_run)
    results, base = bench.bench([("s1", Path("x"), None)], 4, "new", ("apf",), "old")
    assert order == ["new", "old", "old", "new", "new", "old", "old", "new"]
    # each pair's ratio is 2 within one run's drift, in turn above and below it
    assert base["s1/apf"]["ratio_rtf_attached"] == pytest.approx(2.0, rel=0.01)
    assert base["s1/apf"]["ratio_rtf_attached"] == base["s1/apf"]["ratio_rtf_loop"]
    assert set(results) == set(base) == {"s1/apf"}


def test_no_baseline_runs_the_source_alone(monkeypatch):
    calls = []
    monkeypatch.setattr(bench, "run_once", lambda *a: calls.append(a[3]) or {"rtf": 1.0,
                        "rtf_process": 1.0, "rtf_attached": 1.0, "rtf_loop": 1.0})  # fmt: skip
    results, base = bench.bench([("s1", Path("x"), None)], 3, None, ("apf",))
    assert calls == [None, None, None] and base == {} and results["s1/apf"]["rtf"] == 1.0
