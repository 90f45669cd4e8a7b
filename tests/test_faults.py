"""Faults during a single run: Ctrl-C, vehicles removed or teleported by SUMO, routes too
short to drive, a road with one lane. Each leaves a clear outcome and consistent outputs.

Removals are injected through the scenario speed scripts, the one hook cosim.run calls
before every SUMO step with the TraCI api (monkeypatched; no test-only code in the package).
Teleports are SUMO's own: a short ``time-to-teleport`` behind a stopped car.
"""

import fcntl
import json
import os
import pty
import re
import signal
import struct
import subprocess
import sys
import termios
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumolib

import sumo_apf.cosim as cosim
from sumo_apf.config import VehicleParams
from sumo_apf.cosim import RunRequest, run
from sumo_apf.scenario import SpeedScripts, load_scenario, write_sumo_files

REPO = Path(__file__).resolve().parent.parent
NETWORKS = REPO / "networks"
pytestmark = pytest.mark.sumo
KMH = 1 / 3.6
EGO = VehicleParams()


def sumo_apf(*args, **kw):
    return subprocess.run([sys.executable, "-m", "sumo_apf.cli", *map(str, args)],
                          capture_output=True, text=True, timeout=300, cwd=REPO, **kw)  # fmt: skip


def build_net(folder: Path, edges: list[tuple[str, float, int]]) -> Path:
    """A straight one-way road of the given (edge id, length [m], lanes) joined at junctions."""
    folder.mkdir(parents=True, exist_ok=True)
    xs = np.concatenate([[0.0], np.cumsum([length for _, length, _ in edges])])
    kind = ["dead_end", *["priority"] * (len(edges) - 1), "dead_end"]
    nodes = [f'<node id="n{i}" x="{x}" y="0" type="{kind[i]}"/>' for i, x in enumerate(xs)]
    edge_xml = [f'<edge id="{eid}" from="n{i}" to="n{i + 1}" numLanes="{lanes}" width="4" '
                f'speed="27.78" spreadType="center"/>'
                for i, (eid, _, lanes) in enumerate(edges)]  # fmt: skip
    (folder / "n.nod.xml").write_text("<nodes>" + "".join(nodes) + "</nodes>")
    (folder / "n.edg.xml").write_text("<edges>" + "".join(edge_xml) + "</edges>")
    net = folder / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "--node-files", "n.nod.xml",
                    "--edge-files", "n.edg.xml", "-o", net.name, "--no-turnarounds", "true"],
                   cwd=folder, check=True, capture_output=True)  # fmt: skip
    return net


def write_cfg(folder: Path, net: Path, vehicles: str, extra: str = "", step: float = 0.05) -> Path:
    """A .sumocfg on ``net`` with the vehicles' XML in its route file, SUMO steps of
    ``step`` [s]."""
    (folder / "r.rou.xml").write_text(
        '<routes><vType id="ego_type" vClass="passenger" length="4.85" width="1.85" '
        'minGap="2.0" maxSpeed="40" sigma="0"/><vType id="car" length="4.6" width="1.8" '
        f'minGap="2.5" sigma="0"/>{vehicles}</routes>'
    )
    cfg = folder / "c.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{net}"/><route-files value="r.rou.xml"/>'
        f'</input><time><step-length value="{step}"/></time>{extra}</configuration>'
    )
    return cfg


def read_outputs(out: Path):
    summary = json.loads((out / "summary.json").read_text())
    traj = pd.read_parquet(out / "trajectory.parquet")
    traffic = pd.read_parquet(out / "traffic.parquet")
    assert not list(out.glob(".*.tmp"))
    return summary, traj, traffic


def assert_consistent(summary, traj):
    """The summary describes the trajectory that is on disk."""
    assert summary["simulated_duration_s"] == pytest.approx(np.ptp(traj["t"]), abs=1e-9)
    assert summary["distance_m"] > 0
    assert not traj[["x", "y", "speed", "s", "d"]].isna().any().any()
    np.testing.assert_allclose(np.diff(traj["t"]), 0.02, atol=1e-9)


# -- 1. Ctrl-C -----------------------------------------------------------------------------


def _read_pty(fd: int, until=None) -> str:
    """What the process wrote to the pseudo-terminal: up to ``until(text)`` or its end."""
    text = ""
    while until is None or not until(text):
        try:
            chunk = os.read(fd, 4096)
        except OSError:  # EIO: the process closed its end
            break
        if not chunk:
            break
        text += chunk.decode(errors="replace")
    return text


def _last_t(text: str) -> float:
    """[s] the simulation time the progress bar (``t = 12.3 s``) last showed."""
    found = re.findall(r"t = +([0-9.]+) s", text)
    return float(found[-1]) if found else -1.0


def test_ctrl_c_exits_130_and_leaves_a_folder_marked_interrupted(tmp_path):
    out = tmp_path / "run"
    # stderr on a pseudo-terminal: the progress bar is drawn on terminals only
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 120, 0, 0))  # a new pty: 0x0
    proc = subprocess.Popen(
        [sys.executable, "-m", "sumo_apf.cli", "run", NETWORKS / "straight.sumocfg",
         "--end", "1000", "--out", out],
        stdout=subprocess.PIPE, stderr=slave, text=True, cwd=REPO,
        # A shell without job control starts background jobs with SIGINT ignored.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )  # fmt: skip
    os.close(slave)
    shown = _read_pty(master, until=lambda text: _last_t(text) > 5.0)
    last_t = _last_t(shown)
    assert last_t > 5.0, shown
    proc.send_signal(signal.SIGINT)
    proc.communicate(timeout=60)
    rest = _read_pty(master)
    os.close(master)
    assert proc.returncode == 130
    assert "Traceback" not in rest
    last_t = max(last_t, _last_t(rest))
    lines = [ln for ln in re.split(r"[\r\n]+", rest) if ln.strip() and "t = " not in ln]
    assert len(lines) == 1 and "interrupted" in lines[0], rest

    summary, traj, traffic = read_outputs(out)
    assert summary["status"] == "incomplete" and summary["ended_by"] == "interrupted"
    assert not summary["route_completed"]
    assert_consistent(summary, traj)
    # Rows up to the interrupt: up to the last progress line (printed to 0.1 s) at least,
    # and far from the route's end.
    assert last_t - 0.1 <= traj["t"].max() < last_t + 10.0
    assert traj["s"].max() < 0.5 * summary["route_length_m"]
    assert list(traffic.columns) == ["ego_id", *cosim.TRAFFIC_COLUMNS]
    assert (traffic["t"] <= traj["t"].max()).all()


# -- 2. vehicles removed or teleported mid-run ------------------------------------------------


def _remove_at(monkeypatch, vid: str, t_remove: float):
    """Make the speed scripts remove vehicle ``vid`` through TraCI before the step to t_remove."""

    class Removing(SpeedScripts):
        def apply(self, api, t_next):
            super().apply(api, t_next)
            if abs(t_next - t_remove) < 1e-6:
                api.vehicle.remove(vid)

    monkeypatch.setattr(cosim, "SpeedScripts", Removing)


def _run_s2(tmp_path, end=6.0):
    """Paper scenario 2 (two 50 km/h obstacles ahead, the ego follows the right one)."""
    sc = load_scenario(REPO / "scenarios" / "paper_s2.toml")
    out = tmp_path / "run"
    run(RunRequest(sumocfg=write_sumo_files(sc, out / "scenario"), out_dir=out, end=end,
                   seed=sc.seed, config=sc.config, scripted=sc.obstacles))  # fmt: skip
    return read_outputs(out)


def test_ego_removed_mid_run_ends_it_aborted_with_complete_outputs(tmp_path, monkeypatch):
    _remove_at(monkeypatch, "ego", 3.0)
    summary, traj, traffic = _run_s2(tmp_path)
    assert summary["status"] == "aborted"
    assert summary["ended_by"] == "ego removed from the simulation"
    assert not summary["route_completed"]
    assert_consistent(summary, traj)
    assert traj["t"].max() == pytest.approx(3.0, abs=0.05)
    assert traffic["t"].max() == pytest.approx(2.95, abs=1e-9)  # the last step with the ego
    assert summary["collisions"] == 0 and summary["removed_vehicles"] == 0


def test_neighbour_removed_mid_run_is_recorded_and_the_ego_drives_on(tmp_path, monkeypatch):
    _remove_at(monkeypatch, "right", 3.0)
    summary, traj, traffic = _run_s2(tmp_path)
    assert summary["status"] == "complete" and summary["ended_by"] == "end time reached"
    assert summary["removed_vehicles"] == 1
    assert summary["removed_vehicle_events"] == [{"t": pytest.approx(3.0), "id": "right"}]
    assert summary["teleports"] == 0
    assert_consistent(summary, traj)
    assert traffic.loc[traffic["id"] == "right", "t"].max() < 3.0
    assert traffic.loc[traffic["id"] == "left", "t"].max() == pytest.approx(6.0)
    # It followed 'right'; with the lane ahead free it speeds up again.
    before, after = traj[traj["t"] < 3.0], traj[traj["t"] > 3.1]
    assert (before["target_id"].iloc[-20:] == "right").all()
    assert (after["target_id"] != "right").all()
    assert after["speed"].iloc[-1] > before["speed"].iloc[-1] + 1.0


@pytest.fixture(scope="module")
def teleport_run(tmp_path_factory):
    """One lane; a car waits behind a stopped one and is teleported by SUMO after 2 s,
    then the ego stops behind it too and is teleported the same way."""
    folder = tmp_path_factory.mktemp("teleport")
    net = build_net(folder, [("e1", 500.0, 1), ("e2", 500.0, 1)])
    vehicles = """
        <route id="main" edges="e1 e2"/>
        <vehicle id="blocker" type="car" route="main" depart="0" departPos="300">
            <stop lane="e1_0" endPos="305" duration="1000"/></vehicle>
        <vehicle id="queued" type="car" route="main" depart="0" departPos="285"/>
        <vehicle id="ego" type="ego_type" route="main" depart="0" departPos="180"
                 departSpeed="10"/>"""
    cfg = write_cfg(folder, net, vehicles, '<processing><time-to-teleport value="2"/></processing>')
    run(RunRequest(sumocfg=cfg, out_dir=folder / "out", end=20.0))
    return read_outputs(folder / "out")


def test_neighbour_teleported_by_sumo_is_recorded_not_counted_as_removed(teleport_run):
    summary, traj, traffic = teleport_run
    queued = [e for e in summary["teleport_events"] if e["id"] == "queued"]
    assert len(queued) == 1 and 2.0 < queued[0]["t"] < 10.0  # 2 s after it stopped
    assert summary["removed_vehicles"] == 0
    seen = traffic[traffic["id"] == "queued"]
    assert seen["t"].min() < queued[0]["t"]  # it was perceived before it jumped ahead


def test_ego_teleported_by_sumo_is_recorded_and_the_run_goes_on(teleport_run):
    summary, traj, traffic = teleport_run
    assert summary["status"] == "complete" and summary["ended_by"] == "end time reached"
    assert summary["ego_teleported"]
    ego_tp = [e["t"] for e in summary["teleport_events"] if e["id"] == "ego"]
    assert ego_tp and min(ego_tp) > 10.0
    assert_consistent(summary, traj)
    # The plant is the truth: SUMO's jump is undone by the next moveToXY, the ego never jumps.
    step = np.hypot(np.diff(traj["x"]), np.diff(traj["y"]))
    assert step.max() < 40.0 * 0.02
    # It stands behind the blocker, without touching it.
    blocker = traffic[traffic["id"] == "blocker"]
    gap = blocker["s"].iloc[-1] - 2.3 - (traj["s"].iloc[-1] + EGO.cg_to_front)
    assert 0.5 < gap < 10.0 and traj["speed"].iloc[-1] < 0.1
    assert summary["collisions"] == 0 and summary["sumo_collisions"] == 0


def test_ego_teleported_past_the_end_of_its_route_is_not_a_completed_route(tmp_path):
    """On the last edge a jam teleport takes the ego off its route: SUMO lists it as
    arrived as well, but it never drove there."""
    net = build_net(tmp_path, [("e", 1000.0, 1)])
    vehicles = """
        <vehicle id="blocker" type="car" depart="0" departPos="300"><route edges="e"/>
            <stop lane="e_0" endPos="305" duration="1000"/></vehicle>
        <vehicle id="ego" type="ego_type" depart="0" departPos="180" departSpeed="10">
            <route edges="e"/></vehicle>"""
    teleport_after_2s = '<processing><time-to-teleport value="2"/></processing>'
    cfg = write_cfg(tmp_path, net, vehicles, teleport_after_2s)
    summary = run(RunRequest(sumocfg=cfg, out_dir=tmp_path / "out", end=40.0))
    assert summary["status"] == "aborted", summary["ended_by"]
    assert summary["ended_by"] == "ego teleported by SUMO"
    assert summary["ego_teleported"] and not summary["route_completed"]
    _, traj, _ = read_outputs(tmp_path / "out")
    assert traj["s"].iloc[-1] < 400.0  # it stopped behind the blocker, far from the end


# -- 3. routes too short to drive ----------------------------------------------------------


def test_route_too_short_is_one_line_and_exit_2(tmp_path):
    net = build_net(tmp_path, [("e", 12.0, 2)])
    cfg = write_cfg(tmp_path, net, '<vehicle id="ego" type="ego_type" depart="0" '
                    'departPos="6" departSpeed="19.44"><route edges="e"/></vehicle>')  # fmt: skip
    proc = sumo_apf("run", cfg, "--out", tmp_path / "out")
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    assert "ego 'ego' departs 6.0 m before the end of its route" in lines[0]
    assert "at least 20.0 m" in lines[0]
    assert not (tmp_path / "out" / "summary.json").exists()


@pytest.mark.parametrize("step", [0.05, 1.0])
def test_short_route_is_driven_to_its_end(tmp_path, step):
    net = build_net(tmp_path, [("e", 80.0, 2)])
    cfg = write_cfg(tmp_path, net, '<vehicle id="ego" type="ego_type" depart="0" '
                    'departPos="10" departSpeed="19.44"><route edges="e"/></vehicle>',
                    step=step)  # fmt: skip
    summary = run(RunRequest(sumocfg=cfg, out_dir=tmp_path / "out"))
    assert summary["status"] == "complete" and summary["ended_by"] == "route completed"
    _, traj, _ = read_outputs(tmp_path / "out")
    assert_consistent(summary, traj)
    front = traj["s"].iloc[-1] + EGO.cg_to_front
    assert summary["route_length_m"] - 2.0 < front <= summary["route_length_m"]
    # it arrives where the road ends, within a controller tick, also in the middle of a
    # 1 s step (SUMO takes it off there; it had driven on up to 19 m into nowhere)
    assert traj["x"].iloc[-1] + EGO.cg_to_front <= 80.0 + 19.44 * 0.02
    assert summary["solver_failures"] == 0 and traj["lane_offset"].abs().max() < 0.05


def test_an_ego_that_stands_too_long_is_stuck(tmp_path):
    """A one-lane road blocked for good by a stopped car: the ego stops behind it; after
    outcome.stuck_time at rest the run ends, failed, "stuck" (without an end time and a
    gap that never comes it had run on for ever)."""
    import dataclasses

    from sumo_apf.config import default_config

    net = build_net(tmp_path, [("e", 600.0, 1)])
    cfg = write_cfg(tmp_path, net, '<vehicle id="ego" type="ego_type" depart="0" departPos="10" '
                    'departSpeed="15"><route edges="e"/></vehicle><vehicle id="blocker" '
                    'type="car" depart="0" departPos="200"><route edges="e"/><stop lane="e_0" '
                    'endPos="200" duration="100000"/></vehicle>', step=0.5)  # fmt: skip
    config = default_config()
    config = dataclasses.replace(config, outcome=dataclasses.replace(config.outcome,
                                                                    stuck_time=20.0))  # fmt: skip
    summary = run(RunRequest(sumocfg=cfg, out_dir=tmp_path / "out", config=config))
    assert summary["status"] == "failed" and summary["ended_by"] == "stuck"
    f = summary["failure"]
    assert f["quantity"] == "standstill" and 20.0 < f["duration_s"] < 21.0
    assert f["s_m"] < 200.0 - 4.6  # behind the blocker
    assert summary["simulated_duration_s"] < 60.0


# -- 4. a single-lane road ---------------------------------------------------------------------


def test_single_lane_road_follows_a_slower_leader(tmp_path):
    net = build_net(tmp_path, [("e1", 500.0, 1), ("e2", 500.0, 1)])
    write_cfg(tmp_path, net, '<vehicle id="ego" type="ego_type" depart="0">'
              '<route edges="e1 e2"/></vehicle>')  # fmt: skip
    (tmp_path / "follow.toml").write_text(
        '[scenario]\nnetwork = "c.sumocfg"\nend = 20.0\n'
        "[ego]\nlane = 0\nposition = 50.0\nspeed_kmh = 70.0\n"
        '[[obstacles]]\nid = "leader"\nlane = 0\ndistance = 50.0\nspeed_kmh = 50.0\n'
    )
    sc = load_scenario(tmp_path / "follow.toml")
    out = tmp_path / "out"
    run(RunRequest(sumocfg=write_sumo_files(sc, out / "scenario"), out_dir=out, end=sc.end,
                   config=sc.config, scripted=sc.obstacles))  # fmt: skip
    summary, traj, _ = read_outputs(out)
    assert summary["status"] == "complete" and summary["ended_by"] == "end time reached"
    assert_consistent(summary, traj)
    # No lane change attempted: there is no other lane.
    assert (traj["mode"] != "change").all() and (traj["plan_target_lane"] == -1).all()
    assert summary["lane_changes"] == 0 and (traj["lane"] == 0).all()
    assert traj["lane_offset"].abs().max() < 0.05
    assert summary["collisions"] == 0 and summary["sumo_collisions"] == 0
    assert summary["solver_failures"] == 0 and summary["planner_fallbacks"] == 0
    # It follows the leader at a positive gap and ends at the leader's speed.
    assert (traj["target_id"].iloc[100:] == "leader").all()
    assert traj["gap_m"].min() > 20.0
    assert abs(traj["speed"].iloc[-1] - 50 * KMH) < 0.5 * KMH


@pytest.mark.sumo
def test_desired_speed_far_above_the_road_limit_is_refused(tmp_path):
    """straight.sumocfg is limited to 100 km/h; the margin allows 120 km/h."""
    from sumo_apf.config import default_config, with_overrides
    from sumo_apf.errors import InputError

    cfg = with_overrides(default_config(), {"ego.desired_speed": 150.0 / 3.6})
    out = tmp_path / "out"
    with pytest.raises(InputError) as err:
        run(RunRequest(NETWORKS / "straight.sumocfg", out, end=5.0, config=cfg))
    message = str(err.value)
    assert "ego.desired_speed = 150.0 km/h exceeds the route's speed limit of 100.0 km/h" in message
    assert "\n" not in message
    assert not (out / "summary.json").exists()
    ok = with_overrides(default_config(), {"ego.desired_speed": 115.0 / 3.6})
    summary = run(RunRequest(NETWORKS / "straight.sumocfg", tmp_path / "ok", end=2.0, config=ok))
    assert summary["status"] == "complete"
