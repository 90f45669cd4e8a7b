"""tools/run_shipped.py's measurements on synthetic cases with known answers (no SUMO
run), and the committed test roads of tests/data/roads/ (each loads in SUMO, its route
file has the ego, its edges have the intended lane counts)."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import sumolib

REPO = Path(__file__).resolve().parent.parent
ROADS = REPO / "tests" / "data" / "roads"
sys.path.insert(0, str(REPO / "tools"))

import build_test_roads  # noqa: E402
import run_shipped  # noqa: E402

CONFIGS = sorted(ROADS.glob("*/*.sumocfg"))


def straight_net() -> sumolib.net.Net:
    """The two-lane straight lane_add_right road's first edge lies along y = -1.75 / -5.25."""
    return sumolib.net.readNet(
        str(ROADS / "lane_add_right" / "lane_add_right.net.xml"), withInternal=True
    )


# ----------------------------------------------------------------------------
# Distances


def test_polyline_distance_known_values():
    line = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    pts = np.array([[5.0, 0.0], [5.0, 0.3], [5.0, -2.0], [12.0, 5.0], [-3.0, 4.0], [13.0, 14.0]])
    got = run_shipped.polyline_distance(pts, [line])
    np.testing.assert_allclose(got, [0.0, 0.3, 2.0, 2.0, 5.0, 5.0], atol=1e-12)


def test_polyline_distance_nearest_of_several():
    a = np.array([[0.0, 0.0], [100.0, 0.0]])
    b = np.array([[0.0, 3.5], [100.0, 3.5]])
    pts = np.array([[50.0, 1.0], [50.0, 3.0], [50.0, 10.0]])
    np.testing.assert_allclose(run_shipped.polyline_distance(pts, [a, b]), [1.0, 0.5, 6.5])


def test_polyline_distance_many_points_chunked():
    line = np.array([[0.0, 0.0], [1000.0, 0.0]])
    x = np.linspace(0, 1000, 3 * run_shipped.CHUNK + 7)
    pts = np.c_[x, np.full_like(x, 0.25)]
    np.testing.assert_allclose(run_shipped.polyline_distance(pts, [line]), 0.25)


# ----------------------------------------------------------------------------
# Rows measured


def test_measured_rows_excludes_changes_and_settling():
    t = np.arange(0.0, 10.0, 0.5)
    mode = np.array(["keep"] * len(t), dtype=object)
    mode[(t >= 3.0) & (t < 4.0)] = "change"  # change ends at t = 4.0
    keep = run_shipped.measured_rows(t, mode, settle=2.0)
    assert not keep[(t >= 3.0) & (t < 6.0)].any()
    assert keep[t < 3.0].all() and keep[t >= 6.0].all()


def test_measured_rows_follow_counts():
    t = np.arange(5) * 1.0
    keep = run_shipped.measured_rows(t, ["keep", "follow", "follow", "keep", "keep"])
    assert keep.all()


# ----------------------------------------------------------------------------
# Lane-centre deviation on a real net's lane shapes


def lane_trajectory(offset: float, modes=None) -> dict:
    """Along lane a_0 of lane_add_right (y = -5.25 from x = 0 to 396), offset left."""
    x = np.linspace(10.0, 390.0, 200)
    return {
        "t": np.arange(len(x)) * 0.1,
        "x": x,
        "y": np.full_like(x, -5.25 + offset),
        "yaw": np.zeros_like(x),
        "mode": modes if modes is not None else ["keep"] * len(x),
    }


@pytest.mark.parametrize("offset", [0.0, 0.3, -0.3, 1.0])
def test_deviation_on_lane_centre(offset):
    dev = run_shipped.lane_centre_deviation(
        straight_net(), ["a", "b", "c"], lane_trajectory(offset)
    )
    assert dev.shape == (200,)
    np.testing.assert_allclose(dev, abs(offset), atol=1e-6)


def test_deviation_between_lanes_is_half_width():
    # Halfway between a_0 (y -5.25) and a_1 (y -1.75): 1.75 m from both.
    dev = run_shipped.lane_centre_deviation(straight_net(), ["a"], lane_trajectory(1.75))
    np.testing.assert_allclose(dev, 1.75, atol=1e-6)


def test_deviation_skips_change_rows():
    modes = ["keep"] * 50 + ["change"] * 50 + ["keep"] * 100
    traj = lane_trajectory(0.3, modes)
    traj["y"][50:100] += 1.0  # whatever happens during the change is not measured
    dev = run_shipped.lane_centre_deviation(straight_net(), ["a"], traj)
    # 50 change rows and 2 s (20 rows at 0.1 s) after the change are left out.
    assert dev.size == 200 - 50 - 20
    np.testing.assert_allclose(dev, 0.3, atol=1e-6)


def test_route_lanes_include_junction_internal_lanes():
    net = straight_net()
    ids = {lane.getID() for lane in run_shipped.route_lanes(net, ["a", "b", "c"])}
    assert {"a_0", "a_1", "b_0", "b_1", "b_2", "c_0", "c_1"} <= ids
    assert any(i.startswith(":n1_") for i in ids) and any(i.startswith(":n2_") for i in ids)


def test_red_light_count_on_static_program():
    net = sumolib.net.readNet(
        str(ROADS / "grid_signals" / "grid_signals.net.xml"), withInternal=True, withPrograms=True
    )
    # Drive straight along lane A1B1_0 across B1's stop line at a chosen time.
    lane = net.getLane("A1B1_0")
    (x1, y1) = lane.getShape()[-1]
    conn = next(c for c in lane.getOutgoing() if c.getTo().getID() == "B1C1")
    program = next(iter(net.getTLSSecure("B1").getPrograms().values()))

    def trajectory(cross_time: float) -> dict:
        t = np.arange(0.0, 10.0, 0.05) + cross_time - 5.0
        x = x1 + 10.0 * (t - cross_time)
        return {"t": t, "x": x, "y": np.full_like(x, y1), "yaw": np.zeros_like(x)}

    states = {
        tc: run_shipped._static_state(program, tc)[conn.getTLLinkIndex()] for tc in (10.0, 60.0)
    }
    got = {tc: run_shipped.red_lights_passed(net, ["A1B1", "B1C1"], trajectory(tc), front=0.0)
           for tc in states}  # fmt: skip
    assert sorted(states.values()) == ["G", "r"]  # one green, one red crossing
    for tc, state in states.items():
        assert got[tc] == (1 if state == "r" else 0)


def test_split_target():
    assert run_shipped.split_target("a/b.sumocfg:onramp.0", "ego") == ("a/b.sumocfg", "onramp.0")
    assert run_shipped.split_target("a/b.sumocfg", "ego") == ("a/b.sumocfg", "ego")


def test_shipped_scenarios_found():
    path = run_shipped.find_shipped("ramp")
    assert path.name == "ramp.sumocfg" and path.is_file()
    assert run_shipped.find_shipped("racing").name == "racing.sumocfg"


# ----------------------------------------------------------------------------
# The committed test roads


def test_every_road_committed():
    built = {cfg.name for road in build_test_roads.ROADS for cfg in road.configs}
    assert {p.stem for p in CONFIGS} == built


@pytest.mark.parametrize("cfg", CONFIGS, ids=lambda p: p.stem)
def test_road_loads_and_has_ego(cfg):
    routes = cfg.parent / ET.parse(cfg).getroot().find("input/route-files").get("value")
    root = ET.parse(routes).getroot()
    assert root.find("vehicle[@id='ego']") is not None
    ego_route = root.find("vehicle[@id='ego']").get("route")
    edges = root.find(f"route[@id='{ego_route}']").get("edges").split()
    net_file = cfg.parent / ET.parse(cfg).getroot().find("input/net-file").get("value")
    net = sumolib.net.readNet(str(net_file))
    road = next(r for r in build_test_roads.ROADS if r.name == cfg.parent.name)
    for eid in edges:
        assert net.getEdge(eid).getLaneNumber() == road.lanes[eid], eid
    result = subprocess.run(
        [sumolib.checkBinary("sumo"), "-c", str(cfg), "--end", "3", "--no-step-log", "true"],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert "Error" not in result.stderr


def test_a_fleet_runs_at_fault_contacts_are_counted(tmp_path):
    """A run of several driven vehicles lists who was at fault in each event; one ego's
    says ``ego_at_fault``. Both count (a fleet's at-fault contact had read as none)."""
    import json

    events = [{"t": 1.0, "vehicles": ["a", "b"], "at_fault": ["a"]},
              {"t": 2.0, "vehicles": ["a", "c"], "at_fault": []},
              {"t": 3.0, "other": "d", "ego_at_fault": True}]  # fmt: skip
    (tmp_path / "summary.json").write_text(json.dumps(
        {"status": "complete", "ended_by": "end time reached", "collisions": 3,
         "collision_events": events}))  # fmt: skip
    row = run_shipped.measure(tmp_path, tmp_path / "none.sumocfg", "a", "apf")
    assert (row.collisions, row.at_fault) == (3, 2)
