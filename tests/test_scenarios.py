"""The paper's scenarios (Section 4) as files: their outcomes, and the format's validation."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_apf.cosim import RunRequest, run
from sumo_apf.errors import InputError
from sumo_apf.scenario import load_scenario, write_sumo_files

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
KMH = 1 / 3.6


def run_scenario(name, tmp_path, planner=None):
    sc = load_scenario(SCENARIOS / f"{name}.toml")
    out = tmp_path / name
    request = RunRequest(
        sumocfg=write_sumo_files(sc, out / "scenario"), out_dir=out, end=sc.end, seed=sc.seed,
        planner=planner or sc.planner, config=sc.config, scripted=sc.obstacles,
    )  # fmt: skip
    summary = run(request)
    traj = pd.read_parquet(out / "trajectory.parquet")
    traffic = pd.read_parquet(out / "traffic.parquet")
    return sc, summary, traj, traffic


def gap_to(traj, traffic, vid, cfg):
    """[m] bumper-to-bumper gap along s from the ego to vehicle ``vid`` at the ego's ticks."""
    other = traffic[traffic["id"] == vid]
    s_other = np.interp(traj["t"], other["t"], other["s"])
    return s_other - 0.5 * other["length"].iloc[0] - (traj["s"] + cfg.vehicle.cg_to_front)


def no_collision(summary):
    assert summary["collisions"] == 0, summary["collision_events"]
    assert summary["sumo_collisions"] == 0, summary["sumo_collision_events"]
    assert summary["solver_failures"] == 0


@pytest.mark.sumo
def test_s1_two_lane_changes_at_nearly_constant_speed(tmp_path):
    _, summary, traj, _ = run_scenario("paper_s1", tmp_path)
    no_collision(summary)
    assert summary["lane_changes"] == 2
    assert traj["speed"].sub(70 * KMH).abs().max() < 1.0 * KMH
    assert traj["lane"].iloc[-1] == 0  # back in the right lane, past both


@pytest.mark.sumo
def test_s2_no_gap_follow_the_right_one_at_50(tmp_path):
    sc, summary, traj, traffic = run_scenario("paper_s2", tmp_path)
    no_collision(summary)
    assert summary["lane_changes"] == 0 and (traj["lane"] == 0).all()
    assert abs(traj["speed"].iloc[-1] - 50 * KMH) < 1 * KMH
    assert (traj["mode"] == "follow").any() and traj["target_id"].iloc[-1] == "right"
    gap = gap_to(traj, traffic, "right", sc.config)
    s_d = sc.config.apf.time_headway * traj["speed"] + sc.config.apf.standstill_distance
    assert abs(gap.iloc[-1] / s_d.iloc[-1] - 1) < 0.1


@pytest.mark.sumo
def test_s3_brake_change_then_follow_at_35(tmp_path):
    sc, summary, traj, traffic = run_scenario("paper_s3", tmp_path)
    no_collision(summary)
    change = traj[traj["mode"] == "change"]
    assert len(change) and summary["lane_changes"] >= 1
    before = traj[traj["t"] < change["t"].iloc[0]]
    assert before["speed"].min() < 67 * KMH  # braked first
    assert abs(traj["speed"].iloc[-1] - 35 * KMH) < 1 * KMH
    lead = traj["target_id"].iloc[-1]
    gap = gap_to(traj, traffic, lead, sc.config).iloc[-1]
    s_d = sc.config.apf.time_headway * traj["speed"].iloc[-1] + sc.config.apf.standstill_distance
    assert gap > 0.9 * s_d  # a safe gap


@pytest.mark.sumo
def test_s4_two_overtakes_then_back_to_desired_speed(tmp_path):
    _, summary, traj, traffic = run_scenario("paper_s4", tmp_path)
    no_collision(summary)
    assert summary["lane_changes"] == 2
    assert (traj["mode"] == "follow").any()
    assert abs(traj["speed"].iloc[-1] - 70 * KMH) < 1 * KMH
    for vid in ("left", "right"):  # both passed
        other = traffic[traffic["id"] == vid]
        assert traj["s"].iloc[-1] > other["s"].iloc[-1]


@pytest.mark.sumo
@pytest.mark.parametrize("name", ["paper_s5_1", "paper_s5_2"])
def test_s5_apf_avoids_without_collision(name, tmp_path):
    _, summary, traj, _ = run_scenario(name, tmp_path)
    no_collision(summary)
    assert summary["lane_changes"] >= 1


# -- the format ---------------------------------------------------------------------------


def _write(tmp_path, text):
    path = tmp_path / "s.toml"
    path.write_text(text)
    return path


GOOD = f"""
[scenario]
network = "{SCENARIOS.parent / "networks" / "straight.sumocfg"}"
end = 10.0
[ego]
lane = 0
position = 50.0
speed_kmh = 70.0
[[obstacles]]
lane = 0
distance = 50.0
speed_kmh = 20.0
"""


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (("end = 10.0", "end = 10.0\nfoo = 1"), "unknown key 'foo' in [scenario]"),
        (("speed_kmh = 20.0", "speed_kmh = 'fast'"), "obstacles[0].speed_kmh = 'fast'"),
        (("distance = 50.0", "distance = -5.0"), "obstacles[0].distance = -5.0"),
        (("end = 10.0", "end = 10.0\nplanner = 'magic'"), "scenario.planner = 'magic'"),
        (("straight.sumocfg", "nowhere.sumocfg"), "nowhere.sumocfg"),
        (("[ego]", "[egoo]"), "unknown table [egoo]"),
        (("end = 10.0", 'end = 10.0\n[config]\n"mpc.horizon" = -3'), "mpc.horizon = -3"),
        (("end = 10.0", 'end = 10.0\n[config]\n"mpc.nope" = 1'), "unknown configuration key"),
        (("lane = 0\ndistance", "lane = 5\ndistance"), "lane 5 does not exist"),
        (
            ("end = 10.0", 'end = 10.0\n[config]\n"timing.controller_dt" = 0.015'),
            "timing.controller_dt = 0.015 s is not a whole multiple of timing.plant_dt",
        ),
        (
            ("end = 10.0", 'end = 10.0\n[config]\n"mpc.q_lateral" = -1.0'),
            "mpc.q_lateral = -1.0: expected a value >= 0",
        ),
        (
            ("speed_kmh = 20.0", "speed_kmh = 130.0"),
            "obstacles[0].speed_kmh = 130.0 km/h exceeds the route's speed limit of 100.0 km/h "
            "by more than ego.speed_limit_margin = 20.0 km/h",
        ),
        (
            ("speed_kmh = 70.0", "speed_kmh = 70.0\ndesired_speed_kmh = 150.0"),
            "ego.desired_speed_kmh = 150.0 km/h exceeds",
        ),
    ],
)
def test_bad_scenarios_are_named_in_one_line(tmp_path, edit, message):
    path = _write(tmp_path, GOOD.replace(*edit, 1))
    with pytest.raises(InputError, match=None) as err:
        write_sumo_files(load_scenario(path), tmp_path / "out")
    assert message in str(err.value) and "\n" not in str(err.value)


def test_cli_reports_a_bad_scenario_with_exit_code_2(tmp_path):
    path = _write(tmp_path, GOOD.replace("end = 10.0", "end = 10.0\nfoo = 1"))
    proc = subprocess.run([sys.executable, "-m", "sumo_apf.cli", "run", str(path)],
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 2 and "unknown key 'foo'" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_scripted_speed_ramps():
    sc = load_scenario(SCENARIOS / "paper_s3.toml")
    left = next(o for o in sc.obstacles if o.id == "left")
    assert left.speed_at(0.0) == pytest.approx(55 * KMH)
    assert left.speed_at(4.75) == pytest.approx(45 * KMH)  # half-way through the 1.5 s ramp
    assert left.speed_at(10.0) == pytest.approx(35 * KMH)


@pytest.mark.sumo
def test_sumo_baseline_drives_the_ego_with_sumos_models(tmp_path):
    _, summary, traj, _ = run_scenario("paper_s4", tmp_path, planner="sumo")
    assert summary["planner"] == "sumo" and summary["status"] == "complete"
    assert (traj["mode"] == "sumo").all() and traj["steer"].isna().all()
    np.testing.assert_allclose(np.diff(traj["t"]), 0.05, atol=1e-9)  # one row per SUMO step
    assert traj["speed"].max() <= 70 * KMH + 0.01  # its desired speed is the scenario's
    assert summary["collisions"] == 0


@pytest.mark.sumo
def test_s5_2_standard_method_is_trapped_brakes_harder_and_overtakes_later(tmp_path):
    """The paper's claim for scenario 5.2, in numbers."""
    _, s_apf, apf, _ = run_scenario("paper_s5_2", tmp_path / "apf")
    _, s_std, std, _ = run_scenario("paper_s5_2", tmp_path / "std", planner="standard")
    no_collision(s_apf)
    no_collision(s_std)

    def crossing(traj):
        return traj.loc[traj["lane"] != traj["lane"].iloc[0], "t"].iloc[0]

    assert -std["accel"].min() > 2.0 * -apf["accel"].min()  # harsher braking
    assert std["speed"].min() < apf["speed"].min() - 5.0  # trapped: far slower
    assert crossing(std) > crossing(apf) + 5.0  # overtakes late
    assert s_std["peak_steer_rate_radps"] > s_apf["peak_steer_rate_radps"]


@pytest.mark.sumo
def test_s5_1_standard_method_also_avoids_both(tmp_path):
    _, summary, traj, _ = run_scenario("paper_s5_1", tmp_path, planner="standard")
    no_collision(summary)
    assert traj["lane"].iloc[-1] == 1
