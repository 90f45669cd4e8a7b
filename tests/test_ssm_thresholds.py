"""--ssm logs every encounter within our TTC horizon (issue 16 point 6)."""

import json
import math
from pathlib import Path

import pytest

from sumo_apf.config import default_config, with_overrides
from sumo_apf.cosim import RunRequest, run
from sumo_apf.scenario import load_scenario, write_sumo_files
from sumo_apf.sumo.ssm import read_ssm, ssm_options

NETWORK = Path(__file__).resolve().parent.parent / "networks" / "straight.sumocfg"

# No metrics override: SUMO's default TTC threshold (3 s) would log nothing of this run,
# whose closest encounter is at ~5 s.
FOLLOWING = """
[scenario]
network = "{network}"
end = 30.0
[ego]
lane = 0
position = 100.0
speed_kmh = 70.0
[config]
"strategy.passing_sides" = "right"   # no lane to pass on: the ego must follow
{extra}
[[obstacles]]
id = "leader"
lane = 0
distance = 45.0
speed_kmh = 60.0
[[obstacles.speed_changes]]
at = 5.0
to_kmh = 20.0
over = 2.0
"""


def test_ssm_threshold_is_our_ttc_horizon_unless_set():
    cfg = default_config()
    opts = ssm_options("ego", Path("/tmp/x"), cfg)
    thresholds = opts[opts.index("--device.ssm.thresholds") + 1].split()
    assert float(thresholds[0]) == cfg.metrics.ttc_2d_horizon == 10.0
    assert float(opts[opts.index("--device.ssm.range") + 1]) == cfg.ego.perception_range
    cfg = with_overrides(cfg, {"metrics.ttc_2d_horizon": 7.0})
    assert float(ssm_options("ego", Path("/tmp/x"), cfg)[5].split()[0]) == 7.0
    cfg = with_overrides(cfg, {"metrics.ssm_ttc_threshold": 4.5})
    assert cfg.metrics.ssm_ttc == 4.5
    assert float(ssm_options("ego", Path("/tmp/x"), cfg)[5].split()[0]) == 4.5


def test_ssm_keys_present_without_any_conflict(tmp_path):
    out = read_ssm(tmp_path / "missing.xml", 10.0)
    assert out["sumo_ssm_conflicts"] == 0 and math.isnan(out["sumo_ssm_min_ttc_s"])
    assert out["sumo_ssm_ttc_threshold_s"] == 10.0


def _run(tmp_path, extra=""):
    path = tmp_path / "follow.toml"
    path.write_text(FOLLOWING.format(network=NETWORK, extra=extra))
    sc = load_scenario(path)
    out = tmp_path / "run"
    request = RunRequest(sumocfg=write_sumo_files(sc, out / "scenario"), out_dir=out,
                         end=sc.end, config=sc.config, scripted=sc.obstacles, ssm=True)  # fmt: skip
    run(request)
    return json.loads((out / "summary.json").read_text())


@pytest.mark.sumo
def test_following_min_ttc_agrees_with_ssm_at_default_thresholds(tmp_path):
    summary = _run(tmp_path)
    assert summary["collisions"] == 0
    assert summary["sumo_ssm_ttc_threshold_s"] == 10.0
    # above SUMO's default 3 s threshold, within our 10 s horizon: logged now
    assert 3.0 < summary["min_ttc_s"] < 10.0
    assert summary["sumo_ssm_conflicts"] >= 1
    assert summary["sumo_ssm_min_ttc_s"] == pytest.approx(summary["min_ttc_s"], abs=0.1)


@pytest.mark.sumo
def test_ssm_threshold_below_the_encounter_logs_none(tmp_path):
    summary = _run(tmp_path, '"metrics.ssm_ttc_threshold" = 2.0')
    assert summary["min_ttc_s"] > 2.0
    assert summary["sumo_ssm_ttc_threshold_s"] == 2.0
    assert summary["sumo_ssm_min_ttc_s"] is None  # no encounter below the threshold
