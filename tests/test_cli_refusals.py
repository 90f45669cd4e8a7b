"""What a new user meets (issue 17.9): refusals are one line and exit 2, leave no folder
of their own behind, never overwrite a run; a batch with no complete run exits 1; the
progress display. ``cosim.run`` is faked (no SUMO) except where the refusal comes first."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

import sumo_apf.cosim as cosim
from sumo_apf.cli import main
from sumo_apf.errors import SimulationError

NETWORKS = Path(__file__).resolve().parent.parent / "networks"
STRAIGHT = NETWORKS / "straight.sumocfg"


def _summary(status: str = "complete") -> dict:
    return {"status": status, "ended_by": "end time reached", "planner": "apf",
            "simulated_duration_s": 5.0, "distance_m": 100.0, "mean_speed_mps": 20.0,
            "collisions": 0, "sumo_collisions": 0, "teleports": 0, "solver_failures": 0,
            "lane_changes": 0, "peak_tracking_error_m": 0.1, "rms_tracking_error_m": 0.05,
            "peak_lat_accel_mps2": 0.5, "real_time_factor": 3.0, "tet_s": 0.0, "tit_s2": 0.0,
            "min_ttc_s": None, "wall_time_s": 1.0}  # fmt: skip


@pytest.fixture
def calls(monkeypatch):
    """Fake cosim.run: records each request, writes a complete run like the real one."""
    seen = []

    def fake_run(request, progress=None):
        seen.append(request)
        cosim.prepare_out_dir(request.out_dir)
        (request.out_dir / "summary.json").write_text(json.dumps(_summary()))
        return _summary()

    monkeypatch.setattr(cosim, "run", fake_run)
    return seen


def refused(capsys, argv, *fragments) -> str:
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:  # argparse's refusals exit from parse_args
        code = exc.code
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code == 2, err
    assert len(lines) == 1 and "Traceback" not in err, err
    for f in fragments:
        assert f in lines[0], lines[0]
    return lines[0]


def _scenario(tmp_path: Path, end: str = "20.0", speed_kmh: float = 70.0) -> Path:
    path = tmp_path / "s.toml"
    path.write_text(f'[scenario]\nnetwork = "{STRAIGHT}"\nend = {end}\n'
                    f"[ego]\nlane = 0\nposition = 100.0\nspeed_kmh = {speed_kmh}\n")  # fmt: skip
    return path


# -- --end nan / inf / negative --------------------------------------------------------------


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "-3", "0"])
def test_end_that_is_not_a_finite_positive_time_is_refused(tmp_path, capsys, calls, value):
    out = tmp_path / "o"
    refused(capsys, ["run", STRAIGHT, f"--end={value}", "--out", out], "--end", "finite time > 0")
    assert calls == [] and not out.exists()


def test_scenario_end_nan_is_refused(tmp_path, capsys, calls):
    refused(capsys, ["run", _scenario(tmp_path, end="nan"), "--out", tmp_path / "o"],
            "scenario.end", "nan")  # fmt: skip
    assert calls == [] and not (tmp_path / "o").exists()


def test_hazard_map_at_and_batch_timeout_nan_are_refused(tmp_path, capsys):
    refused(capsys, ["hazard-map", STRAIGHT, "--at=nan"], "--at")
    refused(capsys, ["batch", tmp_path / "x.toml", "--out", tmp_path / "b", "--timeout=inf"],
            "--timeout")  # fmt: skip


ARGUMENT_ERRORS = [["--penetration", "1.5"], ["--penetration", "x"],
                   ["--ego", "a", "--ego-type", "b"], ["--no-such-flag"]]  # fmt: skip


@pytest.mark.parametrize("argv", ARGUMENT_ERRORS)
def test_argument_errors_are_one_line_not_the_usage(tmp_path, capsys, calls, argv):
    out = tmp_path / "o"
    line = refused(capsys, ["run", STRAIGHT, *argv, "--out", out], "sumo-apf", "error:")
    assert "--help" in line and calls == [] and not out.exists()


@pytest.mark.parametrize(
    ("setting", "fragment"),
    [("speed.dt=0", "speed.dt = 0.0: expected a value > 0"),
     ("speed.horizon=1", "speed.horizon = 1: expected at least 2"),
     ("baseline.horizon=0", "baseline.horizon = 0: expected a value > 0"),
     ("apf.step_length=0", "apf.step_length = 0.0: expected a value > 0"),
     ("apf.min_forward_share=0", "apf.min_forward_share"),
     ("apf.attraction_scale=0", "apf.attraction_scale"),
     ("apf.max_steps=0", "apf.max_steps")],
)  # fmt: skip
def test_settings_the_planners_cannot_run_with_are_refused(tmp_path, capsys, calls, setting,
                                                          fragment):  # fmt: skip
    """A GDM step of 0 or no forward share never reaches its goal; a speed planner with no
    step or one step has no plan (each had run silently, or raised mid-run)."""
    out = tmp_path / "o"
    refused(capsys, ["run", STRAIGHT, "--set", setting, "--out", out], fragment)
    assert calls == [] and not out.exists()


@pytest.mark.parametrize("ego", [",", "", " "])
def test_an_empty_ego_list_is_refused(tmp_path, capsys, calls, ego):
    """``--ego ,`` names no vehicle (it had fallen back to 'ego' without a word)."""
    refused(capsys, ["run", STRAIGHT, "--ego", ego, "--out", tmp_path / "o"], f"--ego {ego!r}")
    assert calls == []


def test_an_ego_type_the_simulation_does_not_define_is_refused(tmp_path, capsys):
    out = tmp_path / "o"  # the real run (SUMO): the vType is looked up before anything
    argv = ["run", NETWORKS / "curve_dense.sumocfg", "--ego-type", "nosuch", "--end", "5",
            "--out", out]  # fmt: skip
    refused(capsys, argv, "no vType 'nosuch'", "car, ego_type, truck")
    assert not out.exists()


@pytest.mark.parametrize("select, says", [
    (["--ego-type", "bike"], "vType 'bike' is of vClass 'bicycle'"),
    (["--ego", "b0"], "ego 'b0' is of vClass 'bicycle'"),
])  # fmt: skip
def test_an_ego_of_a_class_the_stack_does_not_drive_is_refused(tmp_path, capsys, select, says):
    """A bicycle vType: a run would drive none of its vehicles (shares and vTypes take
    road vehicles only), and exited 0 with nobody driven and no word. A bicycle (6 m long,
    past the wheelbase check) or a train named as the ego was driven as a car."""
    (tmp_path / "r.rou.xml").write_text(
        '<routes><vType id="bike" vClass="bicycle" length="6"/>'
        '<route id="r" edges="' + _route_of(NETWORKS / "curve.rou.xml") + '"/>'
        '<vehicle id="b0" type="bike" route="r" depart="0"/></routes>')  # fmt: skip
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NETWORKS / "curve.net.xml"}"/>'
                   '<route-files value="r.rou.xml"/></input></configuration>')  # fmt: skip
    out = tmp_path / "o"
    refused(capsys, ["run", cfg, *select, "--end", "5", "--out", out], says,
            "road vehicles only")  # fmt: skip
    assert not out.exists()


@pytest.mark.parametrize("end, says", [("100", "end time 100 s"), (None, "end time 3500 s")])
def test_an_end_before_the_configurations_begin_is_refused(tmp_path, capsys, end, says):
    """A configuration that begins at 3600 s (a time of day, as OpenStreetMap studies
    do): ``--end 100`` read as a duration had run SUMO not at all and said the ego
    'never departed'."""
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NETWORKS / "curve.net.xml"}"/>'
                   f'<route-files value="{NETWORKS / "curve.rou.xml"}"/></input><time>'
                   '<begin value="3600"/><end value="3500"/></time></configuration>')  # fmt: skip
    out = tmp_path / "o"
    argv = ["run", cfg, "--out", out] + (["--end", end] if end else [])
    refused(capsys, argv, says, "is not after the begin time 3600 s")
    assert not out.exists()


def _route_of(routes: Path) -> str:
    import xml.etree.ElementTree as ET

    root = ET.parse(routes).getroot()
    inner = root.find("vehicle/route")
    return (inner if inner is not None else root.find("route")).get("edges")


# -- a refused run leaves no folder of its own ---------------------------------------------


def _refusing(monkeypatch, extra_file: str | None = None):
    """cosim.run as when the ego never departs: the folder is made, then the run refused."""

    def fake_run(request, progress=None):
        cosim.prepare_out_dir(request.out_dir)
        if extra_file:
            (request.out_dir / extra_file).write_text("<ssm/>")
        raise SimulationError(f"{request.sumocfg}: ego 'ghost' never departed")

    monkeypatch.setattr(cosim, "run", fake_run)


def test_refused_run_removes_the_folders_it_created(tmp_path, capsys, monkeypatch):
    _refusing(monkeypatch)
    out = tmp_path / "new" / "deeper" / "o"
    refused(capsys, ["run", STRAIGHT, "--out", out], "never departed")
    assert not (tmp_path / "new").exists() and tmp_path.is_dir()


def test_refused_scenario_run_removes_its_generated_files(tmp_path, capsys, monkeypatch):
    _refusing(monkeypatch)
    out = tmp_path / "o"
    refused(capsys, ["run", _scenario(tmp_path), "--out", out], "never departed")
    assert not out.exists()


def test_scenario_refused_while_writing_its_files_leaves_no_folder(tmp_path, capsys, calls):
    """The real path: write_sumo_files makes out/scenario/, then refuses the speed."""
    out = tmp_path / "o"
    refused(capsys, ["run", _scenario(tmp_path, speed_kmh=250.0), "--out", out], "speed")
    assert calls == [] and not out.exists()


def test_refused_run_keeps_a_folder_that_existed_or_holds_files(tmp_path, capsys, monkeypatch):
    _refusing(monkeypatch)
    before = tmp_path / "before"
    before.mkdir()
    refused(capsys, ["run", STRAIGHT, "--out", before], "never departed")
    assert before.is_dir()
    (before / "notes.txt").write_text("mine")
    refused(capsys, ["run", _scenario(tmp_path), "--out", before], "never departed")
    assert (before / "notes.txt").read_text() == "mine"
    assert not (before / "scenario").exists()  # the files this run generated do go
    (before / "scenario").mkdir()
    (before / "scenario" / "old.rou.xml").write_text("<routes/>")
    refused(capsys, ["run", _scenario(tmp_path), "--out", before], "never departed")
    assert (before / "scenario" / "old.rou.xml").is_file()  # not this run's folder: kept
    _refusing(monkeypatch, extra_file="ssm.xml")  # something besides the scenario files
    wrote = tmp_path / "wrote"
    refused(capsys, ["run", STRAIGHT, "--out", wrote], "never departed")
    assert (wrote / "ssm.xml").is_file()


# -- --out holding a run -------------------------------------------------------------------


def test_out_holding_a_run_is_refused_unless_overwrite(tmp_path, capsys, calls):
    out = tmp_path / "o"
    out.mkdir()
    (out / "summary.json").write_text('{"status": "complete", "mine": true}')
    refused(capsys, ["run", STRAIGHT, "--out", out], str(out), "--overwrite")
    refused(capsys, ["run", _scenario(tmp_path), "--out", out], "--overwrite")
    assert calls == [] and json.loads((out / "summary.json").read_text())["mine"]
    assert not (out / "scenario").exists()
    assert main(["run", str(STRAIGHT), "--out", str(out), "--overwrite"]) == 0
    assert len(calls) == 1 and "mine" not in json.loads((out / "summary.json").read_text())


# -- --gui without a display ----------------------------------------------------------------


def test_gui_without_a_display_fails_at_once(tmp_path, capsys, calls, monkeypatch):
    monkeypatch.setattr("sys.platform", "linux")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    refused(capsys, ["run", STRAIGHT, "--gui", "--out", tmp_path / "o"], "--gui", "DISPLAY")
    assert calls == [] and not (tmp_path / "o").exists()
    monkeypatch.setenv("WAYLAND_DISPLAY", "wayland-0")
    assert main(["run", str(STRAIGHT), "--gui", "--out", str(tmp_path / "o")]) == 0
    assert calls[0].gui


# -- a batch none of whose runs completed ---------------------------------------------------


def _in_process_batch(monkeypatch, fake_run):
    """Runs the batch's runs in this process (the spawned workers would not see fakes)."""
    import sumo_apf.batch as batch

    def run_local(specs, out_root, workers, timeout, on_row):
        for spec in specs:
            on_row(batch.execute_run(spec, out_root))

    monkeypatch.setattr(batch, "run_local", run_local)
    monkeypatch.setattr(cosim, "run", fake_run)


def _study(tmp_path: Path) -> Path:
    path = tmp_path / "tiny.toml"
    path.write_text(f'[study]\nname = "tiny"\nbase = "{STRAIGHT}"\nend = 5.0\n'
                    '[sweep]\nseed = [1, 2, 3]\nplanner = ["sumo"]\n')  # fmt: skip
    return path


def test_batch_whose_runs_all_fail_exits_1_with_one_line(tmp_path, capsys, monkeypatch):
    def never_departs(request, progress=None):
        raise SimulationError(f"{request.sumocfg}: ego 'ego' never departed")

    _in_process_batch(monkeypatch, never_departs)
    code = main(["batch", str(_study(tmp_path)), "--out", str(tmp_path / "b")])
    out, err = capsys.readouterr()
    assert code == 1
    assert "3 runs: 0 complete, 3 failed" in out
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sumo-apf: batch failed: none of the 3 runs")
    assert "never departed" in lines[0] and "runs.parquet" in lines[0]


def test_batch_with_one_complete_run_exits_0(tmp_path, capsys, monkeypatch):
    def second_completes(request, progress=None):
        if request.seed != 2:
            raise SimulationError("SUMO refused to start")
        (request.out_dir / "summary.json").write_text(json.dumps(_summary()))
        return _summary()

    _in_process_batch(monkeypatch, second_completes)
    assert main(["batch", str(_study(tmp_path)), "--out", str(tmp_path / "b")]) == 0
    assert "1 complete, 2 failed" in capsys.readouterr().out


# -- one progress display -------------------------------------------------------------------


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_run_progress_is_a_bar_on_a_terminal_only():
    from sumo_apf.progress import RunProgress

    for stream, quiet, shown in ((_Terminal(), False, True), (_Terminal(), True, False),
                                 (io.StringIO(), False, False)):  # fmt: skip
        p = RunProgress("straight", quiet=quiet, stream=stream)
        for k in range(11):
            p(0.5 * k, 100.0 * k, 1000.0)
        p.close()
        text = stream.getvalue()
        assert bool(text) == shown
        if shown:  # the last state is drawn on close: all of the route, at t = 5 s
            last = text.strip().split("\r")[-1]
            assert "straight: 100%" in last and "1000/1000 m" in last and "t = 5.0 s" in last


def test_a_run_without_a_bar_does_not_import_tqdm(imports_of):
    code = ("import io; from sumo_apf.progress import RunProgress; "
            "p = RunProgress('x', stream=io.StringIO()); p(0.0, 1.0, 2.0); p.close()")  # fmt: skip
    assert "tqdm" not in imports_of(code)


def test_batch_progress_is_the_same_bar():
    from sumo_apf.batch import BatchProgress

    stream = _Terminal()
    bar = BatchProgress(5, 2, "tiny", stream=stream)
    bar.update({"status": "complete"})
    bar.update({"status": "failed"})
    bar.close()
    last = stream.getvalue().strip().split("\r")[-1]
    assert "tiny:  80%" in last and "4/5 runs" in last and "2 skipped, 1 failed" in last
    quiet = _Terminal()
    BatchProgress(5, 0, "tiny", quiet=True, stream=quiet).close()
    assert quiet.getvalue() == ""


def test_main_in_process_leaves_the_collector_alone(tmp_path, monkeypatch):
    """Only the command (``console_main``, a process of its own) freezes its objects."""
    import gc

    monkeypatch.setattr(cosim, "run", lambda request, progress=None: _summary())
    before = gc.get_freeze_count()
    assert main(["run", str(STRAIGHT), "--out", str(tmp_path / "o"), "--quiet"]) == 0
    assert gc.get_freeze_count() == before


def test_run_gets_the_progress_display(tmp_path, monkeypatch):
    from sumo_apf.progress import RunProgress

    got = []
    monkeypatch.setattr(cosim, "run", lambda request, progress=None: got.append(progress)
                        or _summary())  # fmt: skip
    assert main(["run", str(STRAIGHT), "--out", str(tmp_path / "o"), "--quiet"]) == 0
    assert isinstance(got[0], RunProgress) and got[0].quiet


@pytest.mark.parametrize("argv", [["--help"], ["run", "missing.sumocfg"],
                                  ["run", str(STRAIGHT), "--end", "-1"]])  # fmt: skip
def test_help_and_early_refusals_answer_before_numpy_loads(tmp_path, argv):
    """The command line's top imports are light: ``--help``, a missing file and a bad
    ``--end`` answer in a fresh interpreter without loading numpy, scipy or libsumo
    (about 0.1 s against the ~1 s those take to import)."""
    import subprocess
    import sys

    probe = ("import sys\nfrom sumo_apf.cli import main\ntry:\n    code = main(sys.argv[1:])\n"
             "except SystemExit as e:\n    code = e.code\n"
             "heavy = [m for m in ('numpy', 'scipy', 'libsumo', 'pandas') if m in sys.modules]\n"
             "print('HEAVY', heavy, 'CODE', code)")  # fmt: skip
    out = subprocess.run([sys.executable, "-c", probe, *argv], capture_output=True, text=True,
                         cwd=tmp_path, check=False).stdout  # fmt: skip
    assert out.strip().endswith("HEAVY [] CODE " + ("0" if argv == ["--help"] else "2")), out


def test_a_configurations_end_of_minus_one_is_no_end(tmp_path):
    """SUMO's ``<end value="-1"/>`` means no end: read as a time, every run would be
    refused (or, before the check, ended at once)."""
    from sumo_apf.sumo.session import read_sumocfg

    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(f'<configuration><input><net-file value="{NETWORKS / "curve.net.xml"}"/>'
                   f'<route-files value="{NETWORKS / "curve.rou.xml"}"/></input><time>'
                   '<end value="-1"/></time></configuration>')  # fmt: skip
    assert read_sumocfg(cfg).end is None
