"""--set KEY=VALUE on the command line and perception.* keys in studies (issue 16 point 1)."""

import argparse
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_apf.cli import build_parser, build_request, parse_sets
from sumo_apf.errors import InputError
from sumo_apf.study import load_study

ROOT = Path(__file__).resolve().parents[1]
CURVE = ROOT / "networks" / "curve.sumocfg"
STRAIGHT = ROOT / "networks" / "straight.sumocfg"


def sumo_apf(*args):
    return subprocess.run([sys.executable, "-m", "sumo_apf.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=300)  # fmt: skip


def test_values_are_toml_scalars_or_bare_strings():
    sets = parse_sets([
        "perception.position_sigma=0.5", "mpc.horizon=30", "perception.occlusion=true",
        "qp.solver=clarabel", 'strategy.passing_sides="right"', "perception.latency=.1",
        "strategy.passing_sides = left,right",
    ])  # fmt: skip
    assert sets == {
        "perception.position_sigma": 0.5, "mpc.horizon": 30, "perception.occlusion": True,
        "qp.solver": "clarabel", "strategy.passing_sides": "left,right",
        "perception.latency": 0.1,
    }  # fmt: skip
    for bad in ("perception.latency", "=1", "perception.latency=", "a.b=[1, 2]"):
        with pytest.raises(InputError, match="--set"):
            parse_sets([bad])


def _request(tmp_path, config, *sets):
    argv = ["run", str(config), "--out", str(tmp_path / "out")]
    for item in sets:
        argv += ["--set", item]
    return build_request(build_parser().parse_args(argv))


def test_set_reaches_the_run_configuration(tmp_path):
    request = _request(tmp_path, CURVE, "perception.position_sigma=0.3",
                       "perception.occlusion=true", "metrics.ssm_ttc_threshold=6")  # fmt: skip
    p = request.config.perception
    assert p.position_sigma == 0.3 and p.occlusion and p.enabled
    assert request.config.metrics.ssm_ttc == 6.0
    assert request.desired_speed_from_sumo  # the SUMO vehicle's own speed, as before
    assert not _request(tmp_path, CURVE, "ego.desired_speed=20").desired_speed_from_sumo


def test_set_applies_after_a_scenarios_config(tmp_path):
    request = _request(tmp_path, ROOT / "scenarios" / "paper_s1.toml",
                       "perception.latency=0.1", "strategy.target_horizon=90")  # fmt: skip
    assert request.config.perception.latency == 0.1
    assert request.config.strategy.target_horizon == 90.0


def test_hazard_map_takes_set_too():
    args = build_parser().parse_args(["hazard-map", str(CURVE), "--set", "apf.step_length=1"])
    assert args.set == ["apf.step_length=1"]
    assert isinstance(args, argparse.Namespace)


@pytest.mark.parametrize(
    ("item", "fragments"),
    [
        ("perception.position_sigma=abc", ("--set", "perception.position_sigma", "number")),
        ("perception.nope=1", ("unknown configuration key 'perception.nope'",)),
        ("perception.occlusion=1", ("perception.occlusion", "true or false")),
        ("perception.miss_probability=1", ("perception.miss_probability", "< 1")),
        ("perception.field_of_view=7", ("perception.field_of_view", "2 pi")),
        ("perception.speed_sigma=-1", ("perception.speed_sigma", ">= 0")),
        ("nonsense", ("--set nonsense", "KEY=VALUE")),
    ],
)
def test_bad_set_is_one_line_and_exit_2(tmp_path, item, fragments):
    out = tmp_path / "out"
    proc = sumo_apf("run", CURVE, "--out", out, "--set", item)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    for f in fragments:
        assert f in lines[0]
    assert not out.exists()  # refused before any folder is made


def test_studies_sweep_perception_keys(tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(
        f'[study]\nname = "p"\nbase = "{STRAIGHT}"\nend = 5.0\n[sweep]\n'
        '"perception.position_sigma" = [0.0, 0.5]\n"perception.occlusion" = [false, true]\n'
        '"perception.latency" = [0.1]\n'
    )
    study = load_study(path)
    assert len(study.runs) == 4 and len({r.run_id for r in study.runs}) == 4
    pairs = {(r.overrides["perception.position_sigma"], r.overrides["perception.occlusion"])
             for r in study.runs}  # fmt: skip
    assert pairs == {(0.0, False), (0.0, True), (0.5, False), (0.5, True)}
    path.write_text(
        f'[study]\nname = "p"\nbase = "{STRAIGHT}"\n[sweep]\n'
        '"perception.miss_probability" = [0.1, 1.5]\n'
    )
    with pytest.raises(InputError, match="perception.miss_probability"):
        load_study(path)
