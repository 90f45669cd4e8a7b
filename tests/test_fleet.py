"""Mixed traffic: a share, a vType or named vehicles of SUMO's traffic driven by the stack."""

from __future__ import annotations

import json
import math
import os
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_apf.cosim import RunRequest, run
from sumo_apf.errors import InputError
from sumo_apf.fleet import Selection

ROOT = Path(__file__).resolve().parent.parent
DENSE = ROOT / "networks" / "curve_dense.sumocfg"


class _Api:
    """Just enough of libsumo for Selection.picks."""

    class vehicle:  # noqa: N801 (the module's name)
        @staticmethod
        def getVehicleClass(vid):  # noqa: N802
            return "rail" if vid.startswith("train") else "passenger"

        @staticmethod
        def getTypeID(vid):  # noqa: N802
            return vid.split(".")[0]


def test_a_share_is_drawn_per_vehicle_from_seed_and_id_alone():
    ids = [f"flow{k % 3}.{k}" for k in range(4000)]
    share = Selection(penetration=0.25, seed=11)
    picked = [v for v in ids if share.picks(_Api, v)]
    # the binomial's 4-sigma band around 1000
    assert abs(len(picked) - 1000) < 4 * math.sqrt(4000 * 0.25 * 0.75)
    # departure order does not matter: the same ids in reverse give the same picks
    assert [v for v in reversed(ids) if share.picks(_Api, v)] == picked[::-1]
    other = Selection(penetration=0.25, seed=12)
    assert {v for v in ids if other.picks(_Api, v)} != set(picked)
    assert not any(share.picks(_Api, f"train.{k}") for k in range(200))  # road vehicles only
    assert not any(Selection(penetration=0.0).picks(_Api, v) for v in ids)
    assert all(Selection(penetration=1.0).picks(_Api, v) for v in ids)


def test_a_selection_is_one_of_ids_vtype_share():
    assert Selection(vtype="flow1").picks(_Api, "flow1.7")
    assert not Selection(vtype="flow1").picks(_Api, "flow2.7")
    with pytest.raises(InputError, match="exactly one"):
        Selection(ids=("a",), penetration=0.5)
    with pytest.raises(InputError, match="exactly one"):
        Selection()
    with pytest.raises(InputError, match=r"\[0, 1\]"):
        Selection(penetration=1.5)


@pytest.fixture(scope="module")
def dense_share(tmp_path_factory):
    out = tmp_path_factory.mktemp("share")
    summary = run(RunRequest(sumocfg=DENSE, out_dir=out, seed=3, end=45.0, penetration=0.15,
                             desired_speed_from_sumo=True))  # fmt: skip
    return summary, out


def test_a_share_run_drives_each_picked_vehicle_with_its_own_log(dense_share):
    summary, out = dense_share
    assert summary["status"] == "complete" and summary["ended_by"] == "end time reached"
    vehicles = summary["vehicles"]
    assert summary["controlled_vehicles"] == len(vehicles) >= 3
    share = Selection(penetration=0.15, seed=3)
    # exactly the vehicles the draw picks among those SUMO inserted (all cars and trucks)
    traj = pd.read_parquet(out / "trajectory.parquet")
    traffic = pd.read_parquet(out / "traffic.parquet")
    inserted = set(traffic["id"]) | set(traj["id"])
    taken = {v["id"] for v in vehicles} | {d["id"] for d in summary["declined"]}
    assert taken == {v for v in inserted if share.picks(_Api, v)}
    assert set(traj["id"]) == {v["id"] for v in vehicles}
    for v in vehicles:
        rows = traj[traj["id"] == v["id"]]
        t = rows["t"].to_numpy()
        assert np.all(np.diff(t) > 0)  # one row per controller tick of this vehicle
        assert t[0] == pytest.approx(v["taken_over_s"], abs=0.05)
        assert v["released_why"] in ("route completed", "end time reached")
        assert v["released_s"] >= t[-1] - 0.05
        # each drives its own route: along its own reference line, near a lane centre
        # outside its lane changes
        assert rows["s"].iloc[-1] - rows["s"].iloc[0] > 10.0
        kept = rows[rows["mode"] != "change"]
        assert np.percentile(np.abs(kept["lane_offset"]), 90) < 0.15
    # the totals are the vehicles' figures combined
    assert summary["distance_m"] == pytest.approx(sum(v["distance_m"] for v in vehicles))
    assert summary["lane_changes"] == sum(v["lane_changes"] for v in vehicles)
    finite = [v["min_ttc_s"] for v in vehicles if v["min_ttc_s"] is not None]
    if finite:
        assert summary["min_ttc_s"] == min(finite)


def test_a_share_run_reads_sumos_trip_figures_back(dense_share):
    summary, out = dense_share
    net = summary["network"]
    assert net["controlled"]["vehicles"] == summary["controlled_vehicles"]
    assert net["all"]["vehicles"] == net["controlled"]["vehicles"] + net["sumo"]["vehicles"]
    # the curve's limit is 80 km/h; traffic moves, and no faster than the limit allows
    assert 5.0 < net["sumo"]["mean_speed_mps"] < 80 / 3.6 * 1.15
    assert 5.0 < net["controlled"]["mean_speed_mps"] < 80 / 3.6 * 1.15
    written = json.loads((out / "summary.json").read_text())
    assert written["network"]["all"]["vehicles"] == net["all"]["vehicles"]


def test_the_same_seed_picks_the_same_vehicles(dense_share, tmp_path):
    summary, _ = dense_share
    again = run(RunRequest(sumocfg=DENSE, out_dir=tmp_path, seed=3, end=20.0, penetration=0.15,
                           desired_speed_from_sumo=True))  # fmt: skip
    first = {v["id"] for v in summary["vehicles"] if v["taken_over_s"] <= 20.0}
    assert {v["id"] for v in again["vehicles"]} == first


def test_named_vehicles_are_each_driven_to_the_end_of_their_route(tmp_path):
    ids = ("cars_right.5", "cars_left.5")
    summary = run(RunRequest(sumocfg=DENSE, out_dir=tmp_path, seed=1, end=200.0, ego_ids=ids,
                             desired_speed_from_sumo=True))  # fmt: skip
    assert summary["ended_by"] == "all named vehicles finished"
    assert {v["id"] for v in summary["vehicles"]} == set(ids)
    for v in summary["vehicles"]:
        assert v["route_completed"], v["released_why"]
        assert v["collisions"] == 0
    assert summary["not_departed"] == []


def test_a_vehicle_whose_route_cannot_be_driven_is_declined_not_fatal(tmp_path):
    # trucks on the dense curve desire up to 80 km/h; a configured 130 km/h is refused
    # for each of them (too fast for the road), and the run goes on without them.
    from sumo_apf.config import default_config, with_overrides

    cfg = with_overrides(default_config(), {"ego.desired_speed": 130 / 3.6})
    summary = run(RunRequest(sumocfg=DENSE, out_dir=tmp_path, seed=2, end=15.0,
                             ego_type="truck", config=cfg))  # fmt: skip
    assert summary["status"] == "complete"
    assert summary["controlled_vehicles"] == 0 and summary["declined_vehicles"] >= 1
    assert all("speed limit" in d["reason"] for d in summary["declined"])
    assert len(pd.read_parquet(tmp_path / "trajectory.parquet")) == 0


def _readme_example() -> str:
    text = (ROOT / "README.md").read_text()
    section = text.split("### Your own TraCI loop", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_traci_example_runs(tmp_path, monkeypatch):
    (tmp_path / "networks").symlink_to(ROOT / "networks")
    monkeypatch.chdir(tmp_path)
    code = _readme_example()
    assert 10 <= len(code.strip().splitlines()) <= 25
    scope: dict = {}
    exec(compile(code, "README.md", "exec"), scope)  # noqa: S102 (the README's own code)
    summary = json.loads((tmp_path / "runs" / "traci-example" / "summary.json").read_text())
    assert summary["controlled_vehicles"] >= 1
    traj = pd.read_parquet(tmp_path / "runs" / "traci-example" / "trajectory.parquet")
    assert set(traj["id"]) == {v["id"] for v in summary["vehicles"]}
    assert os.environ.get("SUMO_APF_NO_TRACI") is None  # ran with plain traci


def test_a_refused_run_leaves_no_folder(tmp_path, capsys):
    from sumo_apf.cli import main

    out = tmp_path / "new" / "run"
    code = main(["run", str(ROOT / "networks" / "curve.sumocfg"), "--ego", "nobody",
                 "--end", "3", "--out", str(out), "--quiet"])  # fmt: skip
    assert code == 2
    assert "ego 'nobody' never departed" in capsys.readouterr().err
    assert not (tmp_path / "new").exists()  # SUMO's trip file is not left behind either


def test_plot_draws_one_driven_vehicle_of_a_share_run(dense_share, tmp_path):
    from sumo_apf.plots import load_run, plot_runs

    summary, out = dense_share
    with pytest.raises(InputError, match="choose one with --vehicle"):
        plot_runs([out], tmp_path / "fig")
    vid = summary["vehicles"][0]["id"]
    one, traj, traffic = load_run(out, vid)
    assert set(traj["id"]) == {vid} and set(traffic["ego_id"]) == {vid}
    assert one["route_edges"] == summary["vehicles"][0]["route_edges"]
    assert one["config"]["vehicle"]["length"] == summary["vehicles"][0]["ego_vehicle"]["length_m"]
    paths = plot_runs([out], tmp_path / "fig", vehicle=vid)
    assert all(p.stat().st_size > 10_000 for p in paths)


def test_network_collisions_take_ours_for_driven_vehicles_and_sumos_for_its_own():
    from sumo_apf.run_summary import network_collisions

    vehicles = [{"id": "a", "taken_over_s": 10.0, "released_s": 50.0}]
    pairs = [{"t": 20.0, "vehicles": ["a", "b"], "at_fault": ["a"]}]
    sumo = [
        {"t": 20.0, "collider": "b", "victim": "a"},  # the pair above, seen by lane: ours
        {"t": 30.0, "collider": "c", "victim": "a"},  # lane-based only: our check saw none
        {"t": 30.0, "collider": "c", "victim": "d"},  # two SUMO vehicles: SUMO's
        {"t": 60.0, "collider": "a", "victim": "e"},  # a was given back at 50 s: SUMO's
    ]
    assert network_collisions(pairs, sumo, vehicles) == 1 + 2
    assert network_collisions([], [], []) == 0
