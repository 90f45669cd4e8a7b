"""Perception in the co-simulation: the planner sees noisy tracks, the logs stay the truth."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_apf.config import with_overrides
from sumo_apf.cosim import RunRequest, run
from sumo_apf.scenario import load_scenario, write_sumo_files

pytestmark = pytest.mark.sumo
S1 = Path(__file__).resolve().parents[1] / "scenarios" / "paper_s1.toml"
NOISY = {
    "perception.position_sigma": 0.3, "perception.speed_sigma": 0.3,
    "perception.heading_sigma": 0.01, "perception.latency": 0.1,
    "perception.miss_probability": 0.1, "perception.occlusion": True,
}  # fmt: skip


def _run(tmp_path: Path, name: str, overrides: dict, seed: int = 1) -> tuple[dict, pd.DataFrame]:
    sc = load_scenario(S1)
    out = tmp_path / name
    cfg = with_overrides(sc.config, overrides) if overrides else sc.config
    run(RunRequest(sumocfg=write_sumo_files(sc, out / "scenario"), out_dir=out, end=12.0,
                   seed=seed, config=cfg, scripted=sc.obstacles))  # fmt: skip
    return json.loads((out / "summary.json").read_text()), pd.read_parquet(out / "traffic.parquet")


def test_noisy_perception_runs_reports_its_error_and_logs_the_truth(tmp_path):
    off, truth = _run(tmp_path, "off", {})
    on, logged = _run(tmp_path, "on", NOISY)
    again, _ = _run(tmp_path, "again", NOISY)
    assert off["status"] == on["status"] == "complete"
    assert off["perception_enabled"] is False and off["perception_rms_position_error_m"] == 0.0
    assert on["perception_enabled"] is True
    assert 0.0 < on["perception_rms_position_error_m"] < 1.0
    assert on["perception_missed_detections"] > 0 and on["perception_blind_steps"] == 2
    assert on["collisions"] == 0
    # the same seed, the same noise (everything but wall-clock times)
    keys = [k for k in on if k.startswith("perception_")]
    assert {k: on[k] for k in keys} == {k: again[k] for k in keys}
    # traffic.parquet is SUMO's truth: the scripted obstacles are where their script put
    # them, whatever the planner saw
    cols = ["t", "id", "x", "y", "speed"]
    a = truth[cols].sort_values(["t", "id"]).reset_index(drop=True)
    b = logged[cols].sort_values(["t", "id"]).reset_index(drop=True)
    assert len(a) == len(b)
    assert np.allclose(a[["x", "y", "speed"]], b[["x", "y", "speed"]])
