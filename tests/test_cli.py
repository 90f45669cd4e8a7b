"""The command line as a user meets it: bad input is one line and exit code 2."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

NETWORKS = Path(__file__).resolve().parent.parent / "networks"


def sumo_apf(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "sumo_apf.cli", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
    )


def assert_one_line_error(proc, *fragments):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for f in fragments:
        assert f in lines[0]


def _cfg(tmp_path, net="net.net.xml", routes="r.rou.xml", step="0.05"):
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{net}"/><route-files value="{routes}"/>'
        f'</input><time><step-length value="{step}"/></time></configuration>'
    )
    return cfg


def test_missing_path(tmp_path):
    assert_one_line_error(sumo_apf("run", tmp_path / "nope.sumocfg"), "nope.sumocfg", "not exist")


def test_malformed_sumocfg(tmp_path):
    cfg = tmp_path / "bad.sumocfg"
    cfg.write_text("<configuration><input>")
    assert_one_line_error(sumo_apf("run", cfg), "bad.sumocfg", "malformed XML")


def test_sumocfg_naming_missing_net(tmp_path):
    assert_one_line_error(sumo_apf("run", _cfg(tmp_path)), "net-file 'net.net.xml'", "not exist")


def test_malformed_route_file(tmp_path):
    (tmp_path / "r.rou.xml").write_text("<routes><vehicle id='ego'")
    cfg = _cfg(tmp_path, net=NETWORKS / "curve.net.xml")
    assert_one_line_error(sumo_apf("run", cfg), "r.rou.xml", "malformed XML")


def test_malformed_net_file(tmp_path):
    (tmp_path / "bad.net.xml").write_text("<net><edge id='a'")
    cfg = _cfg(tmp_path, net=tmp_path / "bad.net.xml", routes=NETWORKS / "curve.rou.xml")
    assert_one_line_error(sumo_apf("run", cfg, "--out", tmp_path / "out"), "bad.net.xml",
                          "malformed XML")  # fmt: skip
    assert not (tmp_path / "out" / "summary.json").exists()


def _gzipped(src: Path, dst: Path) -> Path:
    import gzip

    dst.write_bytes(gzip.compress(src.read_bytes()))
    return dst


def test_gzipped_network_and_routes_drive_as_the_plain_files(tmp_path):
    """OSM Web Wizard writes ``osm.net.xml.gz``; SUMO and sumolib read gzip as they read
    plain XML, and so does the run: the same trajectory, float for float."""
    import pandas as pd

    net = _gzipped(NETWORKS / "curve.net.xml", tmp_path / "curve.net.xml.gz")
    routes = _gzipped(NETWORKS / "curve.rou.xml", tmp_path / "curve.rou.xml.gz")
    runs = {}
    for name, cfg in (("plain", NETWORKS / "curve.sumocfg"),
                      ("gzip", _cfg(tmp_path, net=net, routes=routes))):  # fmt: skip
        proc = sumo_apf("run", cfg, "--end", "4", "--out", tmp_path / name)
        assert proc.returncode == 0, proc.stderr
        runs[name] = pd.read_parquet(tmp_path / name / "trajectory.parquet")
    assert len(runs["plain"]) > 50
    wall_clock = ["planner_time", "path_time", "speed_time", "controller_time", "mpc_solve_time"]
    plain, zipped = (runs[k].drop(columns=wall_clock) for k in ("plain", "gzip"))
    pd.testing.assert_frame_equal(zipped, plain)


def test_truncated_gzip_network(tmp_path):
    whole = _gzipped(NETWORKS / "curve.net.xml", tmp_path / "whole.net.xml.gz").read_bytes()
    (tmp_path / "cut.net.xml.gz").write_bytes(whole[: len(whole) // 2])
    cfg = _cfg(tmp_path, net=tmp_path / "cut.net.xml.gz", routes=NETWORKS / "curve.rou.xml")
    assert_one_line_error(sumo_apf("run", cfg, "--out", tmp_path / "out"), "cut.net.xml.gz",
                          "gzip")  # fmt: skip
    assert not (tmp_path / "out").exists()


def test_step_length_not_a_multiple_of_plant_step(tmp_path):
    (tmp_path / "r.rou.xml").write_text("<routes/>")
    cfg = _cfg(tmp_path, net=NETWORKS / "curve.net.xml", step="0.055")
    assert_one_line_error(sumo_apf("run", cfg), "SUMO step length", "plant_dt")


@pytest.mark.sumo
def test_ego_that_never_departs(tmp_path):
    proc = sumo_apf("run", NETWORKS / "straight.sumocfg", "--ego", "ghost", "--end", "5",
                    "--out", tmp_path / "out")  # fmt: skip
    assert_one_line_error(proc, "ego 'ghost' never departed")
    assert not (tmp_path / "out" / "summary.json").exists()


def test_unwritable_output_folder(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    proc = sumo_apf("run", NETWORKS / "straight.sumocfg", "--out", blocker / "sub")
    assert_one_line_error(proc, "cannot be written")


def test_bad_end_time():
    assert_one_line_error(sumo_apf("run", NETWORKS / "straight.sumocfg", "--end", "-3"), "--end")


@pytest.mark.sumo
def test_short_run_prints_summary_and_writes_folder(tmp_path):
    proc = sumo_apf("run", NETWORKS / "straight.sumocfg", "--end", "3", "--out", tmp_path / "o")
    assert proc.returncode == 0, proc.stderr
    assert "collisions" in proc.stdout and "real-time factor" in proc.stdout
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["status"] == "complete" and summary["ended_by"] == "end time reached"
    assert summary["simulated_duration_s"] == pytest.approx(2.9, abs=0.1)
    # the command's process froze its objects and exited: every file is whole
    import pandas as pd

    traj = pd.read_parquet(tmp_path / "o" / "trajectory.parquet")
    assert len(traj) == summary["timing"]["controller_ticks"] > 100
    assert len(pd.read_parquet(tmp_path / "o" / "traffic.parquet").columns) > 5
    assert (tmp_path / "o" / "tripinfo.xml").read_text().rstrip().endswith("</tripinfos>")


@pytest.mark.sumo
def test_hazard_map_draws_a_png(tmp_path):
    out = tmp_path / "map.png"
    proc = sumo_apf("hazard-map", NETWORKS / "curve.sumocfg", "--at", "3", "--out", out)
    assert proc.returncode == 0, proc.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 20_000


def test_stats_prints_one_row_per_run(tmp_path):
    for name, ttc in (("a", 2.5), ("b", None)):
        (tmp_path / name).mkdir()
        summary = {"planner": "apf", "status": "complete", "simulated_duration_s": 10.0,
                   "distance_m": 190.0, "mean_speed_mps": 19.0, "lane_changes": 1,
                   "collisions": 0, "min_ttc_s": ttc, "tet_s": 0.5, "tit_s2": 0.1}  # fmt: skip
        (tmp_path / name / "summary.json").write_text(json.dumps(summary))
    table = sumo_apf("stats", tmp_path / "a", tmp_path / "b")
    assert table.returncode == 0
    lines = table.stdout.strip().splitlines()
    assert lines[0].split()[:3] == ["planner", "status", "sim_s"] and len(lines) == 4
    assert "68.4" in lines[2]  # 19 m/s in km/h
    csv = sumo_apf("stats", tmp_path / "a", tmp_path / "b", "--csv").stdout.splitlines()
    assert csv[0].startswith("run,planner,status") and csv[2].split(",")[8] == ""
    records = json.loads(sumo_apf("stats", tmp_path / "a", "--json").stdout)
    assert records[0]["min_ttc_s"] == 2.5
    assert_one_line_error(sumo_apf("stats", tmp_path / "missing"), "no summary.json")


def _fake_run(monkeypatch, summary):
    import sumo_apf.cosim as cosim

    monkeypatch.setattr(cosim, "run", lambda request, progress=None: summary)


def _summary(status, ended_by, failure=None):
    out = {"status": status, "ended_by": ended_by, "simulated_duration_s": 12.3,
           "distance_m": 240.0, "mean_speed_mps": 19.5, "collisions": 0, "sumo_collisions": 0,
           "teleports": 0, "solver_failures": 0, "lane_changes": 1,
           "peak_tracking_error_m": 0.4, "rms_tracking_error_m": 0.1,
           "peak_lat_accel_mps2": 8.5, "real_time_factor": 3.0}  # fmt: skip
    if failure is not None:
        out["failure"] = failure
    return out


def test_failed_run_exits_1_with_one_line_saying_where_and_when(tmp_path, monkeypatch, capsys):
    from sumo_apf.cli import main
    from sumo_apf.config import OutcomeParams, VehicleParams
    from sumo_apf.outcome import OutcomeMonitor

    mon = OutcomeMonitor(OutcomeParams(), VehicleParams())
    k = 0  # a spin at 20 m/s from t = 11.9 s: side slip 30 deg
    while mon.update(11.9 + 0.05 * k, 200 + k, 4.0, 230 + k, 0.0, 1.6, 0.5, -0.5236, 20.0) is None:
        k += 1
    _fake_run(monkeypatch, _summary("failed", "lost control", mon.figures()))
    code = main(["run", str(NETWORKS / "straight.sumocfg"), "--out", str(tmp_path / "o")])
    out, err = capsys.readouterr()
    assert code == 1
    assert "failed (lost control)" in out and "collisions" in out  # the summary is printed
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err
    assert lines[0].startswith("sumo-apf: run failed: lost control at t = 12.25 s, s = 237.0 m")
    assert "side slip 0.524 rad (30.0 deg) > " in lines[0] and "since t = 11.90 s" in lines[0]


def test_complete_and_aborted_runs_exit_0(tmp_path, monkeypatch, capsys):
    from sumo_apf.cli import main

    for status, ended_by in (("complete", "route completed"), ("aborted", "ego teleported")):
        _fake_run(monkeypatch, _summary(status, ended_by))
        assert (
            main(["run", str(NETWORKS / "straight.sumocfg"), "--out", str(tmp_path / status)]) == 0
        )
        assert capsys.readouterr().err == ""
