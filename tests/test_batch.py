"""Batch runs: runs.parquet, skipping finished runs, failures, timeouts, Dask, group stats."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sumo_apf.batch import run_batch
from sumo_apf.cli import main
from sumo_apf.stats import batch_table, paired_comparison, wilson
from sumo_apf.study import load_study

NETWORKS = Path(__file__).resolve().parents[1] / "networks"
STRAIGHT = NETWORKS / "straight.sumocfg"

pytestmark = pytest.mark.sumo


def tiny(tmp_path: Path, sweep: str = 'seed = [1, 2]\nplanner = ["sumo", "apf"]\n',
         end: float = 5.0, base: Path = STRAIGHT) -> Path:  # fmt: skip
    path = tmp_path / "tiny.toml"
    path.write_text(f'[study]\nname = "tiny"\nbase = "{base}"\nend = {end}\n[sweep]\n{sweep}')
    return path


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("batch")
    study = tiny(tmp)
    out = tmp / "out"
    assert main(["batch", str(study), "--out", str(out), "--workers", "2"]) == 0
    return study, out


def test_batch_writes_complete_rows(done):
    _, out = done
    table = pd.read_parquet(out / "runs.parquet")
    assert len(table) == 4
    assert list(table["status"]) == ["complete"] * 4
    assert set(table["planner"]) == {"sumo", "apf"} and set(table["seed"]) == {1, 2}
    for col in (
        "run_id",
        "scale",
        "reason",
        "wall_s",
        "collisions",
        "min_ttc_s",
        "tet_s",
        "tit_s2",
        "mean_speed_mps",
        "distance_m",
        "lane_changes",
    ):
        assert col in table.columns
    for rid in table["run_id"]:
        summary = json.loads((out / "runs" / rid / "summary.json").read_text())
        assert summary["status"] == "complete"
        assert (out / "runs" / rid / "trajectory.parquet").is_file()
    assert (table["distance_m"] > 50).all()


def test_rerun_skips_completed_runs(done):
    study, out = done
    before = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    table = run_batch(load_study(study), out, workers=2, progress=False)
    after = {p: p.stat().st_mtime_ns for p in (out / "runs").glob("*/summary.json")}
    assert before == after and len(before) == 4
    assert list(table["status"]) == ["complete"] * 4


def test_incomplete_run_is_redone(done, tmp_path):
    study, out = done
    table = pd.read_parquet(out / "runs.parquet")
    rid = table["run_id"].iloc[0]
    summary_path = out / "runs" / rid / "summary.json"
    summary = json.loads(summary_path.read_text())
    summary_path.write_text(json.dumps({**summary, "status": "incomplete"}))
    run_batch(load_study(study), out, workers=1, progress=False)
    assert json.loads(summary_path.read_text())["status"] == "complete"


def test_failing_run_is_recorded_and_others_complete(tmp_path):
    # 50 m/s passes the study's value checks (any speed >= 0 is a valid setting) but the
    # run refuses it: the straight road is limited to 100 km/h (+ 20 km/h margin)
    study = tiny(tmp_path, 'seed = [1]\nplanner = ["apf"]\n"ego.desired_speed" = [19.0, 50.0]\n')
    table = run_batch(load_study(study), tmp_path / "out", workers=2, progress=False)
    by = dict(zip(table["ego.desired_speed"], table["status"], strict=True))
    assert by == {19.0: "complete", 50.0: "failed"}
    reason = table.loc[table["status"] == "failed", "reason"].iloc[0]
    assert "ego.desired_speed = 180.0 km/h exceeds" in reason and "\n" not in reason


def test_ego_that_never_departs_fails_with_its_reason(tmp_path):
    routes = tmp_path / "noego.rou.xml"
    routes.write_text((NETWORKS / "straight.rou.xml").read_text().replace('id="ego"', 'id="x"'))
    cfg = tmp_path / "noego.sumocfg"
    cfg.write_text((NETWORKS / "straight.sumocfg").read_text()
                   .replace("straight.net.xml", str(NETWORKS / "straight.net.xml"))
                   .replace("straight.rou.xml", str(routes)))  # fmt: skip
    table = run_batch(load_study(tiny(tmp_path, 'seed = [1]\nplanner = ["sumo"]\n', base=cfg)),
                      tmp_path / "out", workers=1, progress=False)  # fmt: skip
    assert list(table["status"]) == ["failed"]
    assert "never departed" in table["reason"].iloc[0]


def test_timeout_is_recorded_and_the_batch_goes_on(tmp_path):
    # an apf run with a 2 s limit: its whole route (2.6 km, ~134 s simulated) takes ~6 s
    # of wall clock here at ~22x real time, a margin of 3 (a 60 s end and a 4 s limit,
    # as before, fitted once the tick got faster); the sumo run may or may not fit
    path = tmp_path / "t.toml"
    path.write_text(f'[study]\nbase = "{STRAIGHT}"\nend = 600.0\n[sweep]\nseed = [1]\n'
                    'planner = ["apf", "sumo"]\n')  # fmt: skip
    table = run_batch(load_study(path), tmp_path / "out", workers=1, timeout=2.0,
                      progress=False)  # fmt: skip
    by = dict(zip(table["planner"], table["status"], strict=True))
    assert by["apf"] == "timeout"
    assert "timeout" in table.loc[table["planner"] == "apf", "reason"].iloc[0]
    assert by["sumo"] in ("complete", "timeout")  # SUMO alone may or may not fit 2 s
    assert (tmp_path / "out" / "runs.parquet").is_file()


def test_dask_local_cluster_gives_the_same_rows(done, tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    study, out = done
    local = pd.read_parquet(out / "runs.parquet")
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  dashboard_address=None) as cluster:  # fmt: skip
        table = run_batch(load_study(study), tmp_path / "dask", scheduler=cluster.scheduler_address,
                          timeout=60, progress=False)  # fmt: skip
    assert list(table["run_id"]) == list(local["run_id"])
    assert list(table["status"]) == ["complete"] * 4
    for col in ("collisions", "distance_m", "mean_speed_mps", "lane_changes"):
        np.testing.assert_allclose(table[col], local[col])


# -- faults: a worker killed mid-run, Ctrl-C, a Dask worker lost ---------------------------


def _procs() -> list[tuple[int, int, bytes]]:
    """(pid, parent pid, command line) of every live process, from /proc."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            state, ppid = stat.read_text().rsplit(")", 1)[1].split()[:2]
            cmd = (stat.parent / "cmdline").read_bytes()
        except (OSError, ValueError):
            continue
        if state not in ("Z", "X"):
            out.append((int(stat.parent.name), int(ppid), cmd))
    return out


def _workers_of(parent: int) -> list[int]:
    """The spawned batch workers of ``parent``."""
    return [pid for pid, ppid, cmd in _procs() if ppid == parent and b"spawn_main" in cmd]


def _running(pid: int, rid: str) -> bool:
    """Does worker ``pid`` run ``rid`` now? (its stderr goes to that run's sumo.log)"""
    try:
        return os.readlink(f"/proc/{pid}/fd/2").endswith(f"{rid}/sumo.log")
    except OSError:
        return False


def _alive(pid: int) -> bool:
    return any(p == pid for p, _, _ in _procs())


def _until(predicate, timeout: float = 60.0, every: float = 0.02):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(every)
    raise AssertionError("timed out waiting")


def _summaries(out: Path) -> dict[str, int]:
    """run id -> mtime of its summary.json, for the complete runs."""
    found = {}
    for path in (out / "runs").glob("*/summary.json"):
        if json.loads(path.read_text()).get("status") == "complete":
            found[path.parent.name] = path.stat().st_mtime_ns
    return found


def test_worker_killed_mid_run_is_failed_others_complete_and_rerun_redoes_it(tmp_path):
    study = tiny(tmp_path, 'seed = [1, 2]\nplanner = ["apf", "sumo"]\n', end=20.0)
    victim = next(s for s in load_study(study).runs if s.planner == "apf" and s.seed == 1)
    killed: list[int] = []

    def kill_its_worker() -> None:
        pid = _until(lambda: next((p for p in _workers_of(os.getpid())
                                   if _running(p, victim.run_id)), None))  # fmt: skip
        time.sleep(0.5)  # well into the run (~2.5 s)
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    killer = threading.Thread(target=kill_its_worker, daemon=True)
    killer.start()
    out = tmp_path / "out"
    table = run_batch(load_study(study), out, workers=2, progress=False)
    killer.join(5)
    assert killed
    row = table.set_index("run_id").loc[victim.run_id]
    assert row["status"] == "failed"
    assert row["reason"] == "worker process died mid-run (killed by SIGKILL)"
    failure = json.loads((out / "runs" / victim.run_id / "failure.json").read_text())
    assert failure["reason"] == row["reason"]
    assert (table["status"] == "complete").sum() == 3  # the others, one on a new worker
    before = _summaries(out)
    assert victim.run_id not in before and len(before) == 3
    assert main(["batch", str(study), "--out", str(out), "--workers", "2"]) == 0
    after = _summaries(out)
    assert set(after) == {*before, victim.run_id}
    assert all(after[r] == before[r] for r in before)  # only the killed run was redone
    assert list(pd.read_parquet(out / "runs.parquet")["status"]) == ["complete"] * 4


def test_ctrl_c_stops_the_batch_in_order_and_rerun_resumes(tmp_path):
    # runs long enough (~2 s each here) that the second is still under way when the
    # interrupt comes: at 10 s a fast machine finished it within the 0.3 s below
    study = tiny(tmp_path, 'seed = [1, 2, 3]\nplanner = ["apf"]\n', end=90.0)
    runs = load_study(study).runs
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "sumo_apf.cli", "batch", str(study), "--out", str(out),
           "--workers", "1"]  # fmt: skip
    # its own session: the signal goes to the whole group, as Ctrl-C in a terminal does.
    # SIGINT at its default: a shell starts background jobs with it ignored, and a suite
    # run in the background would hand that on (the batch then rightly runs on).
    def default_sigint() -> None:
        signal.signal(signal.SIGINT, signal.SIG_DFL)

    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=default_sigint)  # fmt: skip
    try:
        done = _until(lambda: _summaries(out))  # the first run is complete ...
        workers = _until(lambda: _workers_of(proc.pid))
        under_way = _until(lambda: next((s.run_id for s in runs for p in workers
                                         if s.run_id not in done and _running(p, s.run_id)),
                                        None))  # fmt: skip
        time.sleep(0.3)  # ... and the second under way
        os.killpg(proc.pid, signal.SIGINT)
        t0 = time.monotonic()
        _, err = proc.communicate(timeout=30)
        assert time.monotonic() - t0 < 10.0  # the interrupted run still writes its logs
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    said = [line for line in err.splitlines() if "interrupted" in line]
    assert len(said) == 1 and said[0].startswith("sumo-apf: batch interrupted: ")
    assert "the same command resumes" in said[0]
    assert not any(_alive(p) for p in workers)
    table = pd.read_parquet(out / "runs.parquet")
    complete = _summaries(out)
    assert set(table.loc[table["status"] == "complete", "run_id"]) == set(complete)
    assert under_way not in complete and 1 <= len(complete) < 3
    assert main(["batch", str(study), "--out", str(out), "--workers", "1"]) == 0
    after = _summaries(out)
    assert len(after) == 3 and all(after[r] == complete[r] for r in complete)


def test_dask_worker_killed_mid_run_is_failed(tmp_path):
    distributed = pytest.importorskip("dask.distributed")
    import dask

    study = tiny(tmp_path, 'seed = [1]\nplanner = ["apf", "sumo"]\n', end=20.0)
    victim = next(s for s in load_study(study).runs if s.planner == "apf")
    orphans: list[int] = []
    out = tmp_path / "out"

    def kill_its_dask_worker() -> None:
        key = victim.run_id.encode()

        def run_process():
            mine = [(p, pp) for p, pp, cmd in _procs() if b"sumo_apf.batch" in cmd and key in cmd]
            return mine[0] if mine else None

        pid, ppid = _until(run_process)
        _until(lambda: (out / "runs" / victim.run_id / "sumo.log").exists())  # simulating
        time.sleep(0.3)
        orphans.append(pid)
        os.kill(ppid, signal.SIGKILL)  # the Dask worker process, not the run process

    # no retry on another worker (the default is 3): the first loss is the run's failure
    no_retry = dask.config.set({"distributed.scheduler.allowed-failures": 0})
    with no_retry, distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                            dashboard_address=None) as cluster:  # fmt: skip
        killer = threading.Thread(target=kill_its_dask_worker, daemon=True)
        killer.start()
        table = run_batch(load_study(study), out, timeout=60, progress=False,
                          scheduler=cluster.scheduler_address)  # fmt: skip
        killer.join(5)
    by = table.set_index("planner")
    assert by.loc["apf", "status"] == "failed"
    assert by.loc["apf", "reason"].startswith("dask worker died mid-run (KilledWorker: ")
    assert "\n" not in by.loc["apf", "reason"]
    assert by.loc["sumo", "status"] == "complete"
    # the run process died with its worker (it would run on, orphaned, for ~2 s more)
    _until(lambda: not _alive(orphans[0]), timeout=1.0)


# -- group statistics on a hand-made runs.parquet ------------------------------------------


def test_wilson_interval_exact():
    lo, hi = wilson(1, 4)
    assert lo == pytest.approx(0.0455872608097, abs=1e-12)
    assert hi == pytest.approx(0.6993581574176, abs=1e-12)
    assert wilson(0, 10)[0] == 0.0
    assert wilson(0, 10)[1] == pytest.approx(0.2775327998629, abs=1e-12)


def _hand_made() -> pd.DataFrame:
    rows = []
    for seed in (1, 2, 3, 4):
        for planner, coll, ttc in (
            ("apf", int(seed == 1), [2.0, None, 4.0, 1.0][seed - 1]),
            ("sumo", 0, [1.0, 3.0, None, 0.5][seed - 1]),
        ):
            rows.append({"run_id": f"{planner}{seed}", "seed": seed, "scale": 1.0,
                         "planner": planner, "status": "complete", "reason": "",
                         "wall_s": 1.0, "collisions": float(coll),
                         "min_ttc_s": np.nan if ttc is None else ttc, "tet_s": 1.0,
                         "tit_s2": 0.5, "mean_speed_mps": 10.0, "distance_m": 500.0,
                         "lane_changes": 1.0})  # fmt: skip
    rows.append({**rows[-1], "run_id": "bad", "seed": 5, "status": "failed", "reason": "x"})
    return pd.DataFrame(rows)


def test_stats_by_planner_on_hand_made_table(tmp_path, capsys):
    table = _hand_made()
    g = batch_table(table, ["planner"])
    apf, sumo = g.loc["apf"], g.loc["sumo"]
    assert (apf["runs"], apf["failed"], sumo["runs"], sumo["failed"]) == (4, 0, 5, 1)
    assert apf["collision_rate"] == 0.25
    assert apf["collision_lo"] == pytest.approx(0.0455872608097, abs=1e-12)
    assert apf["collision_hi"] == pytest.approx(0.6993581574176, abs=1e-12)
    assert sumo["collision_rate"] == 0.0
    assert sumo["collision_hi"] == pytest.approx(0.4898908364546, abs=1e-12)  # 0 of 4
    assert apf["ttc_below_1.5s"] == 0.25 and sumo["ttc_below_1.5s"] == 0.5
    assert apf["min_ttc_q50"] == 2.0 and math.isinf(apf["min_ttc_q95"])
    assert apf["tet_s_per_km"] == 2.0 and apf["lane_changes_per_km"] == 2.0
    assert apf["mean_kmh"] == pytest.approx(36.0)
    p = paired_comparison(table, ["planner"])
    row = p.loc["sumo"]
    # clipped TTC differences sumo - apf: (1-2, 3-10, 10-4, 0.5-1) = (-1, -7, 6, -0.5)
    assert row["pairs"] == 4 and row["d_min_ttc_s"] == pytest.approx(-0.625)
    assert row["d_collision_rate"] == pytest.approx(-0.25)
    half = 3.182446305284263 * np.std([-1, -7, 6, -0.5], ddof=1) / 2
    assert row["d_min_ttc_hi"] == pytest.approx(-0.625 + half)
    # the CLI on a batch folder
    table.to_parquet(tmp_path / "runs.parquet", index=False)
    assert main(["stats", str(tmp_path), "--by", "planner", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [r["planner"] for r in out["groups"]] == ["apf", "sumo"]
    assert out["groups"][0]["collision_lo"] == pytest.approx(0.0455872608097)
    assert main(["stats", str(tmp_path), "--by", "nope"]) == 2
    assert main(["stats", str(tmp_path), "--plot"]) == 0
    assert (tmp_path / "figures" / "min_ttc_cdf.png").is_file()
    assert (tmp_path / "figures" / "collision_rate_vs_demand.png").is_file()


@pytest.mark.sumo
def test_a_worker_that_dies_while_idle_is_replaced_and_its_next_run_done(tmp_path):
    """Killed between runs (out of memory, an operator): the run it was about to get
    goes to a fresh worker; nothing is recorded as failed."""
    import multiprocessing

    from sumo_apf.batch import run_local

    study = load_study(tiny(tmp_path, 'seed = [1, 2]\nplanner = ["sumo"]\n'))
    rows = []

    def kill_the_idle_worker(row):
        rows.append(row)
        if len(rows) == 1:
            for child in multiprocessing.active_children():
                child.kill()
                child.join(5)

    run_local(list(study.runs), tmp_path / "out", 1, None, kill_the_idle_worker)
    assert [r["status"] for r in rows] == ["complete", "complete"]


# -- runs that ended failed (left the road, lost control) or aborted: fake runs ----------


def _fake_summary(status: str, ended_by: str) -> dict:
    """A run's summary as cosim writes it; a failed one with a real OutcomeMonitor event."""
    from sumo_apf.config import OutcomeParams, VehicleParams
    from sumo_apf.outcome import OutcomeMonitor

    summary = {"status": status, "ended_by": ended_by, "planner": "apf", "collisions": 0,
               "distance_m": 321.0, "mean_speed_mps": 19.0, "lane_changes": 1, "tet_s": 0.0,
               "tit_s2": 0.0, "min_ttc_s": None, "wall_time_s": 1.0}  # fmt: skip
    if status == "failed":
        mon = OutcomeMonitor(OutcomeParams(), VehicleParams())
        k = 0  # 20 m/s, the CG 2.5 m beyond the edge of a 3.2 m lane from t = 10 s on
        while mon.update(10 + 0.05 * k, 100 + k, -8.0, 90 + k, 2.5, 1.6, 0.0, 0.0, 20.0) is None:
            k += 1
        summary["failure"] = mon.figures()
    return summary


def test_failed_and_aborted_runs_are_failed_rows_and_count_as_failed(tmp_path, monkeypatch):
    import sumo_apf.cosim as cosim
    from sumo_apf.batch import _summary_if_complete, execute_run, run_dir

    study = load_study(tiny(tmp_path, 'seed = [1, 2, 3]\nplanner = ["apf"]\n'))
    ends = {1: ("complete", "end time reached"), 2: ("failed", "left the road"),
            3: ("aborted", "ego teleported")}  # fmt: skip

    def fake_run(request, progress=None):  # what cosim.run does, without SUMO
        summary = _fake_summary(*ends[request.seed])
        (request.out_dir / "summary.json").write_text(json.dumps(summary))
        return summary

    monkeypatch.setattr(cosim, "run", fake_run)
    out = tmp_path / "out"
    rows = {s.seed: execute_run(s, out) for s in study.runs}
    assert [rows[k]["status"] for k in (1, 2, 3)] == ["complete", "failed", "failed"]
    failed = rows[2]["reason"]
    assert failed.startswith("left the road at t = 11.05 s, s = 111.0 m (x = 121.0, y = -8.0 m)")
    assert "off road distance 2.5 m > 1.6 m for 1.05 s since t = 10.00 s, s = 90.0 m" in failed
    assert rows[3]["reason"] == "run ended 'ego teleported'"
    assert rows[2]["distance_m"] == 321.0  # the failed run's figures are kept in the row
    # only the complete run is skipped when the batch is run again
    done = {s.seed: _summary_if_complete(run_dir(out, s.run_id)) for s in study.runs}
    assert done[1] is not None and done[2] is None and done[3] is None
    g = batch_table(pd.DataFrame([rows[k] for k in (1, 2, 3)]), ["planner"]).loc["apf"]
    assert (g["runs"], g["failed"], g["mean_kmh"]) == (3, 2, pytest.approx(68.4))
