"""Acceptance in real co-simulation: the ego drives the bundled routes through SUMO traffic."""

import importlib.metadata
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import sumo_apf
from sumo_apf.config import VehicleParams
from sumo_apf.cosim import TIMING_COLUMNS, TRAFFIC_COLUMNS, TRAJECTORY_COLUMNS, RunRequest, run
from sumo_apf.metrics import PER_TICK_COLUMNS

NETWORKS = Path(__file__).resolve().parent.parent / "networks"
pytestmark = pytest.mark.sumo


def _run(tmp_path_factory, network, **kw):
    out = tmp_path_factory.mktemp(network)
    summary = run(RunRequest(sumocfg=NETWORKS / f"{network}.sumocfg", out_dir=out, seed=7, **kw))
    return summary, pd.read_parquet(out / "trajectory.parquet"), out


@pytest.fixture(scope="module")
def curve_run(tmp_path_factory):
    return _run(tmp_path_factory, "curve")


@pytest.fixture(scope="module")
def s_curve_run(tmp_path_factory):
    return _run(tmp_path_factory, "s_curve")


@pytest.mark.parametrize("which", ["curve_run", "s_curve_run"])
def test_drives_whole_route_in_lane_at_70_kmh(which, request):
    summary, traj, _ = request.getfixturevalue(which)
    assert summary["status"] == "complete"
    assert summary["route_completed"], summary["ended_by"]
    assert summary["collisions"] == 0 and summary["sumo_collisions"] == 0
    assert summary["teleports"] == 0
    assert summary["solver_failures"] == 0
    assert traj["mpc_ok"].all()
    # centre within 0.15 m of its lane's centreline everywhere, bends included
    assert traj["lane_offset"].abs().max() < 0.15
    assert (traj["lane"] == 0).all()
    assert traj["speed"].sub(70 / 3.6).abs().max() < 0.5
    # the bends were really driven: heading turned as the road does
    assert np.ptp(np.unwrap(traj["yaw"])) > np.radians(75)


def test_outputs_are_complete_and_typed(curve_run):
    summary, traj, out = curve_run
    assert list(traj.columns) == ["id", *TRAJECTORY_COLUMNS, *PER_TICK_COLUMNS]
    traffic = pd.read_parquet(out / "traffic.parquet")
    assert list(traffic.columns) == ["ego_id", *TRAFFIC_COLUMNS]
    assert len(traffic) > 0 and traffic["id"].str.startswith("left").any()
    assert not traj[list(TRAJECTORY_COLUMNS)].isna().any().any()
    # one row per controller tick (20 ms)
    np.testing.assert_allclose(np.diff(traj["t"]), 0.02, atol=1e-9)
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk["versions"]["sumo"] == "1.28.0"
    assert on_disk["distance_m"] > 2000
    for key in ("min_ttc_s", "tet_s", "tit_s2", "min_thw_s", "max_drac_mps2", "min_gap_m",
                "peak_steer_rate_radps", "peak_long_jerk_mps3", "travel_time_s"):  # fmt: skip
        assert key in on_disk
    assert not list(out.glob(".*.tmp"))


CHASER_ROUTES = """<routes>
    <vType id="ego_type" length="4.85" width="1.85" minGap="2.0" maxSpeed="40" sigma="0"/>
    <vType id="chaser" length="4.6" width="1.8" minGap="2.5" maxSpeed="30" sigma="0" tau="1.0"
           lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>
    <route id="main" edges="approach turn_in turn_out exit_a exit_b"/>
    <vehicle id="chaser" type="chaser" route="main" depart="0" departLane="0" departPos="10"
             departSpeed="27"/>
    <vehicle id="ego" type="ego_type" route="main" depart="0" departLane="0" departPos="120"
             departSpeed="19.44"/>
</routes>"""


def test_traffic_reacts_to_ego(tmp_path):
    """A faster car behind the ego, not allowed to change lane, brakes and follows it."""
    (tmp_path / "chase.rou.xml").write_text(CHASER_ROUTES)
    (tmp_path / "chase.sumocfg").write_text(
        f'<configuration><input><net-file value="{NETWORKS / "curve.net.xml"}"/>'
        '<route-files value="chase.rou.xml"/></input>'
        '<time><step-length value="0.05"/><end value="40"/></time></configuration>'
    )
    summary = run(RunRequest(sumocfg=tmp_path / "chase.sumocfg", out_dir=tmp_path / "out"))
    assert summary["collisions"] == 0 and summary["sumo_collisions"] == 0
    traj = pd.read_parquet(tmp_path / "out" / "trajectory.parquet")
    traffic = pd.read_parquet(tmp_path / "out" / "traffic.parquet")
    chaser = traffic[traffic["id"] == "chaser"]
    ego_s = np.interp(chaser["t"], traj["t"], traj["s"])
    ego = VehicleParams()
    ego_rear = ego_s - ego.cg_to_rear
    gap = ego_rear - (chaser["s"] + 0.5 * 4.6)
    assert gap.min() > 2.0  # never closer than its minGap
    assert chaser["speed"].iloc[0] > 25.0
    late = chaser[chaser["t"] > 30.0]
    assert late["speed"].sub(70 / 3.6).abs().max() < 0.5  # settled behind the ego


# Summary keys that are measurements of the machine, not results of the run.
WALL_CLOCK_KEYS = ("wall_time_s", "wall_time_before_departure_s", "real_time_factor", "timing")


def test_same_seed_gives_identical_outputs(tmp_path_factory):
    """Dense random traffic (SUMO's seeded flows and driver noise) around the ego."""
    runs = [_run(tmp_path_factory, "curve_dense", end=132.0) for _ in range(2)]
    (a, b) = (traj.drop(columns=list(TIMING_COLUMNS)) for _, traj, _ in runs)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    traffic = [pd.read_parquet(out / "traffic.parquet") for *_, out in runs]
    assert len(traffic[0]) > 0
    pd.testing.assert_frame_equal(*traffic, check_exact=True)
    # the traffic the first ticks plan with is logged too: no gap-less first rows
    assert traffic[0]["t"].min() == a["t"].min()
    assert np.isfinite(a["gap_m"].iloc[0])
    # The summaries as written, apart from wall-clock figures, are identical too.
    summaries = [json.loads((out / "summary.json").read_text()) for *_, out in runs]
    assert set(WALL_CLOCK_KEYS) <= set(summaries[0])
    for summary in summaries:
        for key in WALL_CLOCK_KEYS:
            del summary[key]
    assert summaries[0] == summaries[1]
    assert summaries[0]["seed"] == 7
    versions = summaries[0]["versions"]
    assert versions["sumo"] == importlib.metadata.version("eclipse-sumo")
    assert versions["sumo_apf"] == sumo_apf.__version__
    assert versions["clarabel"] == importlib.metadata.version("clarabel")
