"""What the road asks, in SUMO: a merge from an acceleration lane into 1800 veh/h, an exit
reached from the left lane, red lights stopped at (the test roads of tests/data/roads)."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_apf.cosim import RunRequest, run

ROADS = Path(__file__).parent / "data" / "roads"
pytestmark = pytest.mark.sumo


def _run(tmp_path, cfg: str, ego: str = "ego"):
    out = tmp_path / "out"
    summary = run(RunRequest(sumocfg=ROADS / cfg, out_dir=out, ego_id=ego,
                             desired_speed_from_sumo=True))  # fmt: skip
    return summary, pd.read_parquet(out / "trajectory.parquet")


def _completed_without_fault(summary):
    assert summary["status"] == "complete" and summary["route_completed"], summary["ended_by"]
    assert not [e for e in summary["collision_events"] if e["ego_at_fault"]]


def test_on_ramp_merges_at_the_flows_speed_before_the_acceleration_lane_ends(tmp_path):
    summary, traj = _run(tmp_path, "accel_lane_exit/accel_lane.sumocfg")
    _completed_without_fault(summary)
    merges = [e for e in summary["lane_change_events"] if e["target_id"].startswith("lane-end")]
    assert len(merges) == 1
    merge = merges[0]
    # it sped up toward the main flow (~25 m/s) rather than braking behind the lane end
    assert merge["speed_end_mps"] > merge["speed_start_mps"] > 15.0
    assert merge["peak_lat_accel_mps2"] < 2.5
    assert merge["min_gap_behind_m"] > 5.0 and merge["min_gap_ahead_m"] > 5.0
    during = traj[(traj["t"] >= merge["t_start_s"]) & (traj["t"] <= merge["t_end_s"])]
    assert during["speed"].min() > 15.0  # never held up behind the lane's end
    assert summary["emergency_brakings"] == 0


def test_exit_is_reached_from_the_left_lane(tmp_path):
    summary, traj = _run(tmp_path, "accel_lane_exit/exit.sumocfg")
    _completed_without_fault(summary)
    assert summary["route_edges"][-1] == "off"
    lanes = traj["lane"].to_numpy()
    assert lanes[0] == lanes.max() >= lanes[-1] + 2  # from the left lane, two changes right
    assert np.all(np.diff(lanes) <= 0)  # never away from the exit


def test_an_exit_two_changes_away_where_the_line_bends_off_is_taken(tmp_path):
    """A hand-built highway (tests/data/exit_two_changes) at SUMO steps of 1 s, in
    traffic: the exit ego departs in the left lane and needs two changes right onto a
    deceleration lane, where the reference line bends off onto the ramp. Its path into
    the middle lane settled past that lane's end, in the exit lane's centre 3.2 m over,
    so no change was ever planned: it stood 64 s before the diverge for good, the
    middle lane free beside it."""
    out = tmp_path / "out"
    summary = run(RunRequest(sumocfg=Path(__file__).parent / "data" / "exit_two_changes" /
                             "hw.sumocfg", out_dir=out, ego_id="fexit.2", end=150.0,
                             desired_speed_from_sumo=True))  # fmt: skip
    _completed_without_fault(summary)
    assert summary["route_edges"][-1] == "ramp_out" and summary["lane_changes"] == 2


def test_red_lights_are_stop_lines(tmp_path):
    summary, traj = _run(tmp_path, "grid_signals/grid_signals.sumocfg")
    _completed_without_fault(summary)
    assert summary["signals_passed"] >= 3
    assert summary["red_lights_passed"] == 0
    stopped = traj["speed"].to_numpy() < 0.3
    assert np.count_nonzero(stopped) * 0.02 > 5.0  # it waited at a red


def test_lanes_that_need_changes_agree_with_sumos_best_lanes():
    """SUMO's getBestLanes on the exit route: the lane it calls best (offset 0) is the one
    we say needs the fewest changes, and the offsets between lanes agree. (SUMO takes the
    diverging connection into the deceleration lane as no change at all, so its counts
    are ours less that one change.)"""
    import libsumo
    import sumolib

    from sumo_apf.sumo.network import read_net, route_geometry

    cfg = ROADS / "accel_lane_exit/exit.sumocfg"
    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(cfg), "--no-step-log", "true"])
    try:
        while "ego" not in libsumo.vehicle.getIDList():
            libsumo.simulationStep()
        best = libsumo.vehicle.getBestLanes("ego")
        route = list(libsumo.vehicle.getRoute("ego"))
    finally:
        libsumo.close()
    geo = route_geometry(read_net(ROADS / "accel_lane_exit/accel_lane_exit.net.xml"), route)
    ours, theirs = [], []
    for lane_id, _length, _occupation, offset, _allowed, _next in best:
        (st,) = geo.corridor.stretches(lane_id)
        ours.append(geo.layout.changes_needed(float(st.s[0]) + 5.0, st.lane))
        theirs.append(offset)
    assert len(ours) == 2
    assert np.argmin(np.abs(ours)) == theirs.index(0)
    assert np.diff(ours).tolist() == np.diff(theirs).tolist()


@pytest.mark.parametrize("step", [0.2, 1.0])
def test_shipped_step_lengths_drive_the_same_road(tmp_path, step):
    """SUMO steps of 0.2 and 1 s (as shipped scenarios use): the ego keeps its own
    10/20/50 ms clock and completes the lane-add road in its lane like at 0.05 s."""
    src = ROADS / "lane_add_right"
    cfg = tmp_path / "s.sumocfg"
    cfg.write_text(
        (src / "lane_add_right.sumocfg").read_text()
        .replace('value="lane_add_right.', f'value="{src}/lane_add_right.')
        .replace('<step-length value="0.05"/>', f'<step-length value="{step}"/>')
    )  # fmt: skip
    out = tmp_path / "out"
    summary = run(RunRequest(sumocfg=cfg, out_dir=out, desired_speed_from_sumo=True))
    _completed_without_fault(summary)
    traj = pd.read_parquet(out / "trajectory.parquet")
    assert np.all(np.diff(traj["t"]) == pytest.approx(0.02))  # the tracker's own ticks
    assert traj["lane_offset"].abs().max() < 0.1
    assert summary["timing"]["sumo_ticks"] == pytest.approx(len(traj) * 0.02 / step, abs=2)


def test_a_run_that_leaves_the_road_fails_and_says_where(tmp_path):
    """A steering stop of 0.003 rad cannot hold the curve's 350 m bend (0.008 rad): the ego
    leaves the road, and the run ends failed with exit code 1 instead of complete."""
    networks = Path(__file__).parent.parent / "networks"
    out = tmp_path / "out"
    proc = subprocess.run(
        [sys.executable, "-c", "import sys; from sumo_apf.cli import main; sys.exit(main())",
         "run", str(networks / "curve.sumocfg"), "--out", str(out), "--quiet",
         "--set", "vehicle.max_steer=0.003"],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert proc.returncode == 1, proc.stderr
    assert "left the road" in proc.stderr.splitlines()[-1]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "failed" and summary["ended_by"] == "left the road"
    failure = summary["failure"]
    assert failure["value"] > failure["threshold"] and failure["duration_s"] > 1.0
    assert not summary["route_completed"]


def test_meeting_oncoming_cars_on_a_narrow_two_way_street(tmp_path):
    """OSM's lanes=1 both ways: lanes 1.6 m apart, narrower than two cars. Centred in its
    lane the ego met every oncoming car 0.2 m deep; it keeps right instead and passes
    three of them (SUMO's, centred in theirs) untouched, its route completed."""
    from test_route_geometry import _two_way_street

    net = _two_way_street(tmp_path, 1.6)
    (tmp_path / "r.rou.xml").write_text(
        '<routes><vType id="car" length="4.6" width="1.8"/>'
        '<vehicle id="ego" type="car" depart="0" departSpeed="10"><route edges="ab bc"/></vehicle>'
        + "".join(f'<vehicle id="on{i}" type="car" depart="{3 * i}" departSpeed="10">'
                  '<route edges="cb ba"/></vehicle>' for i in range(3))
        + "</routes>")  # fmt: skip
    (tmp_path / "c.sumocfg").write_text(
        f'<configuration><input><net-file value="{net}"/><route-files value="r.rou.xml"/>'
        '</input><time><step-length value="0.1"/></time></configuration>')  # fmt: skip
    summary = run(RunRequest(sumocfg=tmp_path / "c.sumocfg", out_dir=tmp_path / "out",
                             desired_speed_from_sumo=True))  # fmt: skip
    _completed_without_fault(summary)
    assert summary["collisions"] == 0
    traffic = pd.read_parquet(tmp_path / "out" / "traffic.parquet")
    assert set(traffic["id"].astype(str)) >= {"on0", "on1", "on2"}  # all three were met


@pytest.mark.parametrize("ego", ["5", "15"])
def test_an_osm_town_with_narrow_two_way_streets(tmp_path, ego):
    """tests/data/osm_streets (``tools/build_osm_streets.py``): a synthetic extract
    converted as OSM Web Wizard does (gzipped network, trips, turnarounds everywhere),
    its residential streets tagged lanes=1 for both directions. These two of its
    vehicles met two oncoming cars each head-on at 25-28 m/s while centred in their
    1.6 m lanes; keeping right, they complete their routes untouched."""
    summary = run(RunRequest(sumocfg=ROADS.parent / "osm_streets" / "osm.sumocfg",
                             out_dir=tmp_path / "out", ego_id=ego,
                             desired_speed_from_sumo=True))  # fmt: skip
    _completed_without_fault(summary)
    assert summary["collisions"] == 0


def _along_x(tmp_path, nodes: dict[str, float], edges: str, routes: str, step: float):
    """Network (nodes at x, netconvert's defaults), routes and tmp_path/c.sumocfg at
    ``step`` [s]; returns the network's path."""
    import sumolib

    (tmp_path / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="{k}" x="{x}" y="0"/>' for k, x in nodes.items()) + "</nodes>")  # fmt: skip
    (tmp_path / "n.edg.xml").write_text(f"<edges>{edges}</edges>")
    net = tmp_path / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(net)],
                   check=True, capture_output=True)  # fmt: skip
    (tmp_path / "r.rou.xml").write_text(f"<routes>{routes}</routes>")
    (tmp_path / "c.sumocfg").write_text(
        f'<configuration><input><net-file value="{net}"/><route-files value="r.rou.xml"/>'
        f'</input><time><step-length value="{step}"/></time></configuration>')  # fmt: skip
    return net


def test_a_u_turn_is_handed_to_sumo_at_its_turning_speed(tmp_path, capfd):
    """A 3-lane street driven to its end and back (AB BC CB BA); netconvert builds the
    turnaround from the left lane only. The ego, departing in the right lane, is handed
    to SUMO at the turn at SUMO's turning speed, and SUMO takes it from there without
    an emergency stop: before, it arrived at its desired 31 m/s, and SUMO stopped it at
    31 m/s^2 for want of a connection."""
    import sumolib

    edges = "".join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="3" speed="33"/>'
                    for a, b in ("AB", "BC", "CB", "BA"))  # fmt: skip
    net = _along_x(tmp_path, {"A": 0.0, "B": 600.0, "C": 1200.0}, edges,
                   '<vehicle id="ego" depart="0" departLane="0" departSpeed="max">'
                   '<route edges="AB BC CB BA"/></vehicle>', 0.2)  # fmt: skip
    summary = run(RunRequest(sumocfg=tmp_path / "c.sumocfg", out_dir=tmp_path / "out",
                             desired_speed_from_sumo=True))  # fmt: skip
    assert summary["ended_by"] == "route turns back here: given back to SUMO"
    assert summary["u_turn_edge"] == "CB"
    built = sumolib.net.readNet(str(net), withInternal=True)
    (link,) = [c for c in built.getEdge("BC").getLane(2).getOutgoing()
               if c.getTo().getID() == "CB"]  # fmt: skip
    turn_speed = built.getLane(link.getViaLaneID()).getSpeed()
    traj = pd.read_parquet(tmp_path / "out" / "trajectory.parquet")
    assert traj["speed"].max() > 25.0  # it drove at its own speed before the turn
    assert traj["speed"].iloc[-1] <= turn_speed + 0.5
    assert "emergency" not in capfd.readouterr().err  # SUMO's own warnings


def test_a_truck_leaves_two_ending_lanes(tmp_path):
    """3 -> 2 -> 1 lanes, a 2.4 m wide truck (SUMO's default) departing in the right lane,
    alone. A lane end's wall spans its lane; the change path had to keep the lateral
    clearance beyond its line too, which a 2.4 m body centred in the 3.2 m lane beside
    it never does: the truck stood before the first lane end for good."""
    _along_x(tmp_path, {"A": 0.0, "B": 500.0, "C": 900.0, "D": 1400.0},
             '<edge id="e1" from="A" to="B" numLanes="3" speed="19.4"/>'
             '<edge id="e2" from="B" to="C" numLanes="2" speed="19.4"/>'
             '<edge id="e3" from="C" to="D" numLanes="1" speed="19.4"/>',
             '<vType id="truck" vClass="truck" length="12" maxSpeed="25"/>'
             '<vehicle id="ego" type="truck" depart="0" departLane="0" departSpeed="max">'
             '<route edges="e1 e2 e3"/></vehicle>', 0.5)  # fmt: skip
    summary = run(RunRequest(sumocfg=tmp_path / "c.sumocfg", out_dir=tmp_path / "out",
                             end=150.0, desired_speed_from_sumo=True))  # fmt: skip
    _completed_without_fault(summary)
    assert summary["ego_vehicle"]["width_m"] == pytest.approx(2.4)  # sized as SUMO's truck
    assert summary["lane_changes"] == 2


def test_an_ego_on_the_minor_road_gives_way_to_a_platoon(tmp_path):
    """A platoon on the major road (10 cars 1.2 s apart) reaches the junction with the ego:
    it stops before the junction and crosses behind the last car, as SUMO's own driver
    does (arrived 55.0 s); no car of the platoon brakes for it. Driven through without
    giving way it crossed 0.5 s (2-D TTC) before a car that braked at 9 m/s^2."""
    summary, traj = _run(tmp_path, "priority_cross/priority_cross.sumocfg")
    _completed_without_fault(summary)
    assert summary["collisions"] == 0 and summary["junction_conflicts"] == 0
    stood = traj[traj["speed"] < 0.3]
    assert len(stood) * 0.02 > 3.0  # it waited
    assert stood["x"].max() < -5.0  # before the junction box (the crossing is at x = 0)
    assert traj["ttc_2d_s"].min() > 2.0
    traffic = pd.read_parquet(tmp_path / "out" / "traffic.parquet")
    platoon = traffic[traffic["id"].astype(str).str.startswith("platoon")]
    assert platoon["id"].nunique() == 10
    assert platoon["accel"].min() > -4.6  # none brakes harder than it would anyway
    assert traj["t"].max() < 60.0  # crossed once the platoon had passed


def test_a_turn_drawn_tighter_than_the_car_steers_is_cut_not_run_wide(tmp_path):
    """SUMO draws the crossing's ~100 deg right turn at r ~ 3 m in its middle, tighter
    than the car's 4.1 m; a car waits in the oncoming lane at the junction. The reference
    line rounds the turn on its inside (geometry/smoothing.py, room), so the tracker
    follows it within 0.3 m and passes the waiting car. Drawn as SUMO has it, the car
    ran 1.0 m wide at the steering's stop for 4.8 s and hit the waiting car."""
    summary, traj = _run(tmp_path, "sharp_turn/sharp_turn.sumocfg")
    _completed_without_fault(summary)
    assert summary["collisions"] == 0
    assert summary["peak_tracking_error_m"] < 0.3
    at_stop = traj["steer"].abs() >= 0.99 * summary["config"]["vehicle"]["max_steer"]
    assert at_stop.sum() * 0.02 < 2.0  # [s] the steering is not held at its stop
