"""Run a study's runs in parallel: a local pool of spawned worker processes, or Dask.

Process model (local): N long-lived worker processes, started with the "spawn" method
(libsumo holds one simulation per process and does not survive fork). Each worker runs
one simulation at a time, sent over a pipe; the parent waits on the pipes and the
processes' sentinels with a deadline per run. A run past its wall-clock timeout, or a
worker that dies (a crash in SUMO), is recorded (``timeout`` / ``failed`` with the
reason), its worker is killed and replaced, and the other runs go on. An exception
inside a run is recorded as ``failed`` with its one-line message, and so is a run that
ended ``aborted`` or ``failed`` (left the road, lost control: the reason says where and
when, ``sumo_apf.outcome.describe``). The worker lives on, its memory flat over any
number of runs (a full garbage collection after each run).
Ctrl-C is the parent's alone (the workers ignore SIGINT): it kills the local runs under
way, writes runs.parquet with the finished ones and raises ``BatchInterrupted``. On a
Dask cluster it closes the client; tasks already running there finish or time out on
their own (a resumed batch skips the ones that completed). A worker that dies while
idle is replaced and its next run handed to the new one.

With a Dask scheduler each run is one task keyed ``sumo-apf-<run id>`` (a key the
scheduler already holds is not computed again), and the task runs the simulation in a
fresh subprocess (``python -m sumo_apf.batch``) with the timeout, so a hung libsumo can be
killed there too; that subprocess dies with its Dask worker. A Dask worker lost mid-run
is the scheduler's to retry (``distributed.scheduler.allowed-failures``); after that the
run is ``failed`` ("dask worker died mid-run (KilledWorker: ...)").

Outputs: ``DIR/runs/<id>/`` as for ``sumo-apf run`` (summary.json written last) and
``DIR/runs.parquet``, one row per run, rewritten atomically after every finished run.
A run whose summary.json says ``complete`` is skipped on a re-run; others are redone.
"""

from __future__ import annotations

import contextlib
import ctypes
import gc
import json
import multiprocessing
import os
import signal
import subprocess
import sys
import threading
import time
import traceback
from multiprocessing.connection import wait
from pathlib import Path
from typing import Any

import pandas as pd

from sumo_apf.study import RunSpec, Study, write_scaled_sumocfg

# summary.json keys copied into runs.parquet (all numbers; None -> NaN)
METRICS = (
    "collisions", "at_fault_collisions", "sumo_collisions", "min_ttc_s", "tet_s", "tit_s2",
    "min_ttc_2d_s", "min_thw_s", "max_drac_mps2", "mean_speed_mps", "distance_m", "lane_changes",
    "simulated_duration_s", "teleports", "solver_failures", "planner_fallbacks",
    "safety_row_relaxed", "peak_lat_accel_mps2", "rms_tracking_error_m", "emergency_brakings",
    "red_lights_passed", "perception_rms_position_error_m", "perception_rms_speed_error_mps",
    "perception_missed_detections", "controlled_vehicles", "vehicles_failed",
    "network_mean_speed_mps", "network_time_loss_per_km_s", "network_throughput_vph",
    "sumo_ssm_min_ttc_s", "sumo_ssm_conflicts", "sumo_ssm_short_ttc_conflicts",
    "network_collisions",
)  # fmt: skip
STATUSES = ("complete", "failed", "timeout")
RUNS_FILE = "runs.parquet"
_PARENT_ENV = "SUMO_APF_BATCH_PARENT"  # pid of the process that started a Dask run process
_PR_SET_PDEATHSIG = 1  # <sys/prctl.h>


# -- one run (inside a worker) --------------------------------------------------------------


def run_dir(out_root: Path, rid: str) -> Path:
    return Path(out_root) / "runs" / rid


def _summary_if_complete(folder: Path) -> dict | None:
    try:
        summary = json.loads((folder / "summary.json").read_text())
    except (OSError, json.JSONDecodeError):
        return None
    return summary if summary.get("status") == "complete" else None


def _row(spec: RunSpec, status: str, reason: str, wall: float, summary: dict | None) -> dict:
    row: dict[str, Any] = {"run_id": spec.run_id, **spec.sweep_values(), "status": status,
                           "reason": reason, "wall_s": wall}  # fmt: skip
    for key in METRICS:
        value = (summary or {}).get(key)
        row[key] = float(value) if isinstance(value, int | float) else float("nan")
    row["rss_mb"] = _rss_mb() if status == "complete" else float("nan")
    return row


def _rss_mb() -> float:
    """The current process's resident set size [MB]."""
    import psutil

    return psutil.Process().memory_info().rss / 2**20


def execute_run(spec: RunSpec | dict, out_root: str | Path) -> dict:
    """Run one simulation in this process; a failure becomes a row, never an exception.

    The run's garbage is collected before the row (and its ``rss_mb``) is made: a run
    leaves reference cycles behind (sumolib's network graph, ~1.3 MB per read of even
    the bundled networks, edges, nodes, lanes and connections pointing at each other)
    that only a full collection frees, and in a long-lived worker with ~100 000 live
    objects Python runs one only every few dozen runs: its RSS rose ~1.5 MB per run
    between them and kept the high-water mark (~235 -> 330 MB over 200 short runs).
    """
    spec = RunSpec.from_dict(spec) if isinstance(spec, dict) else spec
    wall0 = time.perf_counter()
    status, reason, summary = _execute(spec, run_dir(out_root, spec.run_id))
    wall = time.perf_counter() - wall0
    gc.collect()
    return _row(spec, status, reason, wall, summary)


def _execute(spec: RunSpec, folder: Path) -> tuple[str, str, dict | None]:
    """(status, reason, summary) of one run in ``folder``; failures recorded there."""
    from sumo_apf.config import with_overrides
    from sumo_apf.cosim import RunRequest, run
    from sumo_apf.scenario import load_scenario, write_sumo_files

    try:
        base = Path(spec.base)
        folder.mkdir(parents=True, exist_ok=True)
        (folder / "summary.json").unlink(missing_ok=True)
        (folder / "failure.json").unlink(missing_ok=True)
        (folder / "spec.json").write_text(json.dumps(spec.to_dict(), indent=2))
        scripted = ()
        if base.suffix == ".toml":
            scenario = load_scenario(base)
            cfg = scenario.config
            sumocfg = write_sumo_files(scenario, folder / "scenario")
            scripted = scenario.obstacles
        else:
            from sumo_apf.config import default_config

            cfg = default_config()
            sumocfg = base
        sumocfg = write_scaled_sumocfg(sumocfg, spec.scale, folder / "sumo", spec.ego_id)
        if spec.overrides:
            cfg = with_overrides(cfg, spec.overrides)
        own_speed = base.suffix != ".toml" and "ego.desired_speed" not in spec.overrides
        request = RunRequest(sumocfg=sumocfg, out_dir=folder, ego_id=spec.ego_id,
                             end=spec.end, seed=spec.seed, planner=spec.planner, config=cfg,
                             scripted=scripted, desired_speed_from_sumo=own_speed,
                             penetration=spec.penetration, ssm=spec.ssm)  # fmt: skip
        with _StderrTo(folder / "sumo.log"):
            summary = run(request)
    except Exception as exc:  # noqa: BLE001 - every failure is recorded, the batch goes on
        reason = f"{type(exc).__name__}: {exc}".splitlines()[0]
        _write_failure(folder, "failed", reason, traceback.format_exc())
        return "failed", reason, None
    if summary.get("status") == "failed":  # left the road / lost control: where and when
        from sumo_apf.outcome import describe

        return "failed", describe(summary), summary
    if summary.get("status") != "complete":  # aborted (the ego taken out mid-route) or any other
        return "failed", f"run ended {summary.get('ended_by')!r}", summary
    return "complete", "", summary


class _StderrTo:
    """Send this process's stderr (SUMO's warnings) to a file while a run lasts."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def __enter__(self):
        sys.stderr.flush()
        self.saved = os.dup(2)
        self.file = open(self.path, "w")  # noqa: SIM115
        os.dup2(self.file.fileno(), 2)
        return self

    def __exit__(self, *exc) -> None:
        sys.stderr.flush()
        os.dup2(self.saved, 2)
        os.close(self.saved)
        self.file.close()


def _write_failure(folder: Path, status: str, reason: str, detail: str = "") -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        tmp = folder / "failure.json.tmp"
        tmp.write_text(json.dumps({"status": status, "reason": reason, "detail": detail}))
        os.replace(tmp, folder / "failure.json")
    except OSError:
        pass


def _worker_main(conn) -> None:
    """A pool worker: run the specs it is sent, one at a time, until it gets None."""
    import warnings

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    warnings.filterwarnings("ignore")
    frozen = False
    while True:
        try:
            job = conn.recv()
        except EOFError:
            return
        if job is None:
            return
        spec, out_root = job
        conn.send(execute_run(spec, out_root))
        if not frozen:
            # What lives after the first run (modules, their caches) lives for good:
            # frozen, the full collection after each run visits only what runs leave
            # instead of every object the worker holds.
            gc.freeze()
            frozen = True


# -- the local pool -------------------------------------------------------------------------


@contextlib.contextmanager
def _sigint_ignored():
    """Start children with SIGINT ignored (inherited, and Python keeps it so).

    Ctrl-C in a terminal reaches the whole process group: a worker would die of it
    with a traceback, mid-import or mid-run, while the parent stops the batch in order
    (kills the runs under way, keeps runs.parquet). A Ctrl-C in the few milliseconds of
    a process start is lost.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _how_it_ended(exitcode: int | None) -> str:
    """``killed by SIGKILL`` for a negative exit code (a signal), else ``exit code N``."""
    if exitcode is not None and exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exit code {exitcode}"


class _Worker:
    def __init__(self, ctx) -> None:
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker_main, args=(child,), daemon=True)
        with _sigint_ignored():
            self.process.start()
        child.close()
        self.spec: RunSpec | None = None
        self.started = 0.0
        self.runs_done = 0

    def send(self, spec: RunSpec, out_root: Path) -> None:
        self.spec, self.started = spec, time.perf_counter()
        self.conn.send((spec.to_dict(), str(out_root)))

    def exitcode(self) -> int | None:
        """The exit code of a worker that died (its pipe may close before it is reaped)."""
        self.process.join(2)
        return self.process.exitcode

    def kill(self) -> None:
        self.process.kill()
        self.process.join(5)
        self.conn.close()

    def stop(self) -> None:
        with contextlib.suppress(OSError):
            self.conn.send(None)
        self.process.join(5)
        if self.process.is_alive():
            self.process.kill()
            self.process.join(5)
        self.conn.close()


def _sent(worker: _Worker, spec: RunSpec, out_root: Path) -> bool:
    """Hand ``spec`` to ``worker``; False if its pipe is broken (the worker is gone)."""
    try:
        worker.send(spec, out_root)
    except OSError:
        return False
    return True


def run_local(specs: list[RunSpec], out_root: Path, workers: int, timeout: float | None,
              on_row) -> None:  # fmt: skip
    """Run ``specs`` on ``workers`` spawned processes; ``on_row(row)`` after each."""
    ctx = multiprocessing.get_context("spawn")
    queue = list(specs)
    pool = [_Worker(ctx) for _ in range(min(workers, len(queue)))]
    idle = list(pool)
    busy: list[_Worker] = []
    try:
        while queue or busy:
            while idle and queue:
                w = idle.pop()
                if not w.process.is_alive() or not _sent(w, queue[0], out_root):
                    # died while idle (killed, out of memory): its run goes to a new one
                    w.kill()
                    pool.remove(w)
                    w = _Worker(ctx)
                    pool.append(w)
                    idle.append(w)
                    continue
                queue.pop(0)
                busy.append(w)
            now = time.perf_counter()
            wait_for = None
            if timeout is not None:
                wait_for = max(0.0, min(w.started + timeout - now for w in busy))
            ready = set(wait([x for w in busy for x in (w.conn, w.process.sentinel)],
                             timeout=wait_for))  # fmt: skip
            now = time.perf_counter()
            for w in list(busy):
                spec = w.spec
                row = None
                if w.conn in ready:
                    try:
                        row = w.conn.recv()
                    except (EOFError, OSError):
                        row = None
                    if row is not None:
                        busy.remove(w)
                        w.runs_done += 1
                        idle.append(w)
                        on_row(row)
                        continue
                if w.process.sentinel in ready or w.conn in ready:  # died mid-run
                    reason = f"worker process died mid-run ({_how_it_ended(w.exitcode())})"
                    status = "failed"
                elif timeout is not None and now - w.started >= timeout:
                    reason = f"no result within the {timeout:g} s wall-clock timeout"
                    status = "timeout"
                else:
                    continue
                w.kill()
                busy.remove(w)
                _write_failure(run_dir(out_root, spec.run_id), status, reason)
                on_row(_row(spec, status, reason, now - w.started, None))
                pool.remove(w)
                if queue:
                    nw = _Worker(ctx)
                    pool.append(nw)
                    idle.append(nw)
    finally:
        for w in pool:
            if w in busy:  # interrupted mid-run: nothing to wait for
                w.kill()
            else:
                w.stop()


# -- Dask ----------------------------------------------------------------------------------


def execute_run_isolated(spec: dict, out_root: str, timeout: float | None) -> dict:
    """A Dask task: the run in a fresh subprocess, killed after ``timeout`` seconds."""
    s = RunSpec.from_dict(spec)
    folder = run_dir(out_root, s.run_id)
    folder.mkdir(parents=True, exist_ok=True)
    result = folder / "row.json"
    result.unlink(missing_ok=True)
    wall0 = time.perf_counter()
    cmd = [sys.executable, "-m", "sumo_apf.batch", json.dumps(spec), str(out_root), str(result)]
    env = {**os.environ, _PARENT_ENV: str(os.getpid())}
    try:
        proc = subprocess.run(cmd, timeout=timeout, capture_output=True, text=True, env=env)
    except subprocess.TimeoutExpired:
        reason = f"no result within the {timeout:g} s wall-clock timeout"
        _write_failure(folder, "timeout", reason)
        return _row(s, "timeout", reason, time.perf_counter() - wall0, None)
    try:
        return json.loads(result.read_text())
    except (OSError, json.JSONDecodeError):
        tail = (proc.stderr or "").strip().splitlines()[-1:] or [""]
        reason = f"run process died mid-run ({_how_it_ended(proc.returncode)}) {tail[0]}".strip()
        _write_failure(folder, "failed", reason, proc.stderr or "")
        return _row(s, "failed", reason, time.perf_counter() - wall0, None)


def run_dask(specs: list[RunSpec], out_root: Path, address: str, timeout: float | None,
             on_row) -> None:  # fmt: skip
    from dask.distributed import Client, as_completed

    with Client(address) as client:
        futures = [
            client.submit(
                execute_run_isolated,
                s.to_dict(),
                str(out_root),
                timeout,
                key=f"sumo-apf-{s.run_id}",
                pure=False,
                retries=0,
            )  # fmt: skip
            for s in specs
        ]
        by_key = {f.key: s for f, s in zip(futures, specs, strict=True)}
        for future in as_completed(futures):
            try:
                row = future.result()
            except Exception as exc:  # noqa: BLE001 - a lost worker, a killed task
                s = by_key[future.key]
                row = _row(s, "failed", _dask_reason(exc), float("nan"), None)
                _write_failure(run_dir(out_root, s.run_id), "failed", row["reason"])
            on_row(row)
            future.release()


def _dask_reason(exc: Exception) -> str:
    """One line: KilledWorker (the scheduler saw the task's workers die; it retries on
    another worker up to ``distributed.scheduler.allowed-failures`` times first)."""
    text = str(exc).strip()
    first = text.split(". ")[0].splitlines()[0] if text else ""
    killed = type(exc).__name__ == "KilledWorker"
    what = "dask worker died mid-run" if killed else "dask task failed"
    return f"{what} ({type(exc).__name__}: {first})"


# -- the batch ------------------------------------------------------------------------------


class BatchProgress:
    """``done / total``, failures, elapsed and ETA: the shared tqdm bar (``sumo_apf.progress``),
    on a terminal only. Skipped runs (complete before) count as done but not in the rate."""

    def __init__(self, total: int, skipped: int, desc: str = "runs", quiet: bool = False,
                 stream=None) -> None:  # fmt: skip
        from sumo_apf.progress import progress_bar

        self.failed = 0
        self.bar = progress_bar(total, "runs", desc, initial=skipped, quiet=quiet, stream=stream)
        self.bar.set_postfix_str(f"{skipped} skipped, 0 failed", refresh=False)
        self.skipped = skipped

    def update(self, row: dict) -> None:
        self.failed += row["status"] != "complete"
        self.bar.set_postfix_str(f"{self.skipped} skipped, {self.failed} failed", refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


class BatchInterrupted(KeyboardInterrupt):
    """Ctrl-C during a batch, after the runs under way were stopped and runs.parquet written."""

    def __init__(self, table: pd.DataFrame, total: int, path: Path) -> None:
        self.table, self.total, self.path = table, total, path
        done = int((table["status"] == "complete").sum()) if len(table) else 0
        super().__init__(f"{done} of {total} runs complete in {path}; the runs under way "
                         "were stopped; the same command resumes")  # fmt: skip


def write_table(rows: list[dict], path: Path) -> pd.DataFrame:
    table = pd.DataFrame(rows)
    tmp = path.with_name(path.name + ".tmp")
    table.to_parquet(tmp, index=False)
    os.replace(tmp, path)
    return table


def run_batch(study: Study, out_root: Path, workers: int | None = None,
              scheduler: str | None = None, timeout: float | None = None,
              progress: bool = True) -> pd.DataFrame:  # fmt: skip
    """Run every run of ``study`` not yet complete in ``out_root``; returns runs.parquet."""
    out_root = Path(out_root).resolve()
    (out_root / "runs").mkdir(parents=True, exist_ok=True)
    (out_root / "study.toml").write_bytes(study.path.read_bytes())
    rows: dict[str, dict] = {}
    todo: list[RunSpec] = []
    for spec in study.runs:
        summary = _summary_if_complete(run_dir(out_root, spec.run_id))
        if summary is not None:
            wall = summary.get("wall_time_s") or float("nan")  # (+ SUMO's before departure)
            wall += summary.get("wall_time_before_departure_s", 0.0)
            rows[spec.run_id] = _row(spec, "complete", "", float(wall), summary)
            rows[spec.run_id]["rss_mb"] = float("nan")
        else:
            todo.append(spec)
    order = [s.run_id for s in study.runs]
    path = out_root / RUNS_FILE

    def table() -> pd.DataFrame:
        return write_table([rows[r] for r in order if r in rows], path)

    bar = BatchProgress(len(study.runs), len(study.runs) - len(todo), study.name,
                        quiet=not progress)  # fmt: skip

    def on_row(row: dict) -> None:
        rows[row["run_id"]] = row
        bar.update(row)
        table()

    interrupted = False
    try:
        if todo:
            if scheduler:
                run_dask(todo, out_root, scheduler, timeout, on_row)
            else:
                run_local(todo, out_root, workers or os.cpu_count() or 1, timeout, on_row)
    except KeyboardInterrupt:  # the workers are stopped by now; the table is written below
        interrupted = True
    finally:
        bar.close()
        result = table()
    if interrupted:
        raise BatchInterrupted(result, len(study.runs), path)
    return result


def _die_with_parent() -> None:
    """Linux: SIGKILL this run process when the Dask worker thread that started it ends.

    A Dask worker killed mid-run would otherwise leave its simulation running and
    writing into the run folder while the scheduler retries the run elsewhere.
    """
    parent = os.environ.get(_PARENT_ENV)
    if parent is None or not sys.platform.startswith("linux"):
        return
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() != int(parent):  # the parent died before prctl
        os._exit(1)


def _main(argv: list[str]) -> int:
    """``python -m sumo_apf.batch SPEC_JSON OUT_ROOT ROW_JSON``: one run (Dask's subprocess)."""
    import warnings

    _die_with_parent()
    warnings.filterwarnings("ignore")
    spec, out_root, row_path = json.loads(argv[0]), argv[1], Path(argv[2])
    row = execute_run(spec, out_root)
    tmp = row_path.with_name(row_path.name + ".tmp")
    tmp.write_text(json.dumps(row))
    os.replace(tmp, row_path)
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
