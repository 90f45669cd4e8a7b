"""Command line: ``sumo-apf run CONFIG.sumocfg [--out DIR] [--ego ID] [--end S] [--seed N]``,
``sumo-apf batch STUDY.toml --out DIR``, ``sumo-apf stats``, ``plot``, ``hazard-map``.

Bad input is one line on stderr and exit code 2 (a time that is not a finite number > 0,
``--gui`` without a display, ``--out`` holding a run unless ``--overwrite``); a refused run
leaves no folder it created empty behind. Ctrl-C leaves the run marked incomplete and
exits 130. A run that failed (``"status": "failed"``: the ego left the road or lost
control) prints its summary, then one line on stderr naming the reason, where and when,
and exits 1; so does a batch none of whose runs completed. Progress: one tqdm bar on
stderr for ``run`` and ``batch``, on a terminal only, none with ``--quiet``.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import shutil
import sys
import time
from pathlib import Path

# only light modules at the top: --help and bad arguments answer before numpy and scipy load
from sumo_apf.config import PLANNER_NAMES
from sumo_apf.errors import InputError


def _default_out(config: Path, seed: int) -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    return Path("runs") / f"{config.stem}-seed{seed}-{stamp}"


def _at_fault(summary: dict) -> str:
    """' (N at fault)' after a count of contacts, if there were any."""
    return f" ({summary['at_fault_collisions']} at fault)" if summary["collisions"] else ""


def _print_summary(summary: dict, out_dir: Path) -> None:
    rows = [
        ("status", f"{summary['status']} ({summary['ended_by']})"),
        ("simulated", f"{summary['simulated_duration_s']:.1f} s"),
        ("distance", f"{summary['distance_m']:.0f} m"),
        ("mean speed", f"{3.6 * summary['mean_speed_mps']:.1f} km/h"),
        ("collisions (ego / SUMO)", f"{summary['collisions']}{_at_fault(summary)} / "
                                    f"{summary['sumo_collisions']}"),
        ("teleports", str(summary["teleports"])),
        ("solver failures", str(summary["solver_failures"])),
        ("lane changes", str(summary["lane_changes"])),
        ("tracking error peak / RMS", f"{summary['peak_tracking_error_m']:.3f} / "
                                      f"{summary['rms_tracking_error_m']:.3f} m"),
        ("peak |lateral accel|", f"{summary['peak_lat_accel_mps2']:.2f} m/s^2"),
        ("real-time factor", f"{summary['real_time_factor']:.1f} x"),
        ("output", str(out_dir)),
    ]  # fmt: skip
    if "controlled_vehicles" in summary:  # several vehicles: who, and what the network did
        rows.insert(1, ("controlled vehicles", f"{summary['controlled_vehicles']} "
                        f"({summary['vehicles_failed']} failed, "
                        f"{summary['declined_vehicles']} declined)"))  # fmt: skip
        rows[5] = ("collisions (ours / SUMO's)", f"{summary['collisions']}{_at_fault(summary)}"
                   f" / {summary['sumo_collisions']}")  # fmt: skip
    network = summary.get("network", {}).get("all")
    if network and network["vehicles"]:
        rows.insert(-1, ("network mean speed", f"{3.6 * network['mean_speed_mps']:.1f} km/h "
                         f"({network['vehicles']} vehicles, {network['arrived']} arrived)"))
    width = max(len(k) for k, _ in rows)
    for key, value in rows:
        print(f"{key:<{width}}  {value}")


def _share(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"{text}: expected a share in [0, 1]")
    return value


def _positive_time(value: float | None, flag: str) -> None:
    """Refuse a time that is not a finite number > 0 (argparse's float takes nan and inf)."""
    if value is not None and not (math.isfinite(value) and value > 0):
        raise InputError(f"{flag} {value}: expected a finite time > 0 s")


def parse_sets(items: list[str] | None) -> dict:
    """``--set KEY=VALUE`` options as dotted-path overrides; each VALUE a TOML scalar
    (number, true / false, quoted string) or, if it is none, the bare text as a string."""
    import tomllib

    out: dict = {}
    for item in items or ():
        key, sep, raw = item.partition("=")
        key, raw = key.strip(), raw.strip()
        if not sep or not key or not raw:
            raise InputError(f"--set {item}: expected KEY=VALUE, e.g. perception.latency=0.1")
        try:
            value = tomllib.loads(f"v = {raw}")["v"]
        except tomllib.TOMLDecodeError:
            try:
                value = float(raw)  # what TOML does not take but Python does: .5, 5., inf
            except ValueError:
                value = raw
        if isinstance(value, list | dict):
            raise InputError(f"--set {item}: expected one value (a number, true / false "
                             "or a string)")  # fmt: skip
        out[key] = value
    return out


def _configured(base, sets: dict, where: str):
    """``base`` with the --set overrides; one line naming the option on a bad one."""
    from sumo_apf.config import with_overrides
    from sumo_apf.errors import ConfigError

    if not sets:
        return base
    try:
        return with_overrides(base, sets)
    except ConfigError as exc:
        raise ConfigError(f"{where}: {exc}") from exc


def _out_of(args: argparse.Namespace, config: Path, scenario) -> Path:
    seed = args.seed if args.seed is not None else (scenario.seed if scenario else 42)
    return Path(args.out) if args.out else _default_out(config, seed)


def _load_input(args: argparse.Namespace, end: float | None):
    """(config path, scenario or None, end, out folder), checked; nothing written yet."""
    config = Path(args.config)
    if not config.exists():
        raise InputError(f"{config}: file does not exist")
    end = end if end is not None else args.end
    _positive_time(end, "--end")
    from sumo_apf.config import default_config
    from sumo_apf.scenario import load_scenario

    scenario = load_scenario(config) if config.suffix == ".toml" else None
    if scenario is not None and end is None:
        _positive_time(scenario.end, f"{config}: scenario.end =")  # TOML has nan and inf too
    sets = parse_sets(getattr(args, "set", None))
    if sets:  # refused here, before any folder is made
        _configured(scenario.config if scenario else default_config(), sets, "--set")
    return config, scenario, end, _out_of(args, config, scenario)


def build_request(args: argparse.Namespace, end: float | None = None, loaded=None):
    """RunRequest from a .sumocfg or a scenario .toml and the command-line options.

    ``loaded``: ``_load_input``'s result when the caller already has it.
    """
    from sumo_apf.config import default_config
    from sumo_apf.cosim import RunRequest
    from sumo_apf.scenario import write_sumo_files

    config, scenario, end, out = loaded if loaded is not None else _load_input(args, end)
    sets = parse_sets(getattr(args, "set", None))
    if scenario is not None:
        return RunRequest(
            sumocfg=write_sumo_files(scenario, out / "scenario"),
            out_dir=out,
            end=end if end is not None else scenario.end,
            seed=args.seed if args.seed is not None else scenario.seed,
            gui=args.gui,
            planner=args.planner or scenario.planner,
            config=_configured(scenario.config, sets, "--set"),
            scripted=scenario.obstacles,
            ssm=getattr(args, "ssm", False),
            ego_type=getattr(args, "ego_type", None) or "",
            penetration=getattr(args, "penetration", None),
        )
    ids = tuple(v.strip() for v in (args.ego if args.ego is not None else "ego").split(",")
                if v.strip())  # fmt: skip
    if not ids:
        raise InputError(f"--ego {args.ego!r}: expected a vehicle id, or several: ID,ID,...")
    return RunRequest(
        sumocfg=config,
        out_dir=out,
        ego_id=ids[0] if len(ids) == 1 else "ego",
        ego_ids=ids if len(ids) > 1 else (),
        ego_type=getattr(args, "ego_type", None) or "",
        penetration=getattr(args, "penetration", None),
        end=end,
        seed=args.seed if args.seed is not None else 42,
        gui=args.gui,
        planner=args.planner or "apf",
        config=_configured(default_config(), sets, "--set"),
        # as in a batch: a desired speed given is kept, not taken from the SUMO vehicle
        desired_speed_from_sumo="ego.desired_speed" not in sets,
        ssm=getattr(args, "ssm", False),
    )


def _check_display() -> None:
    """sumo-gui without a display would fail only after traci's ~60 s of connection retries."""
    if sys.platform.startswith("linux") and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise InputError("--gui: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); "
                         "run without --gui, or under xvfb-run")  # fmt: skip


def _new_dirs(out: Path) -> list[Path]:
    """The folders that writing into ``out`` would create, deepest first."""
    new = []
    path = out.absolute()
    while not path.exists() and path != path.parent:
        new.append(path)
        path = path.parent
    return new


def _remove_refused(new_dirs: list[Path]) -> None:
    """After a refused run: remove the folders it created (``_new_dirs(out / "scenario")``)
    and left empty; the scenario files, if it made their folder, are its own and go first.
    A folder that existed before, or holds anything else, stays."""
    if new_dirs and new_dirs[0].is_dir():
        shutil.rmtree(new_dirs[0], ignore_errors=True)  # the generated route file and .sumocfg
    for folder in new_dirs[1:]:
        try:
            folder.rmdir()  # only if empty
        except OSError:
            return


def _cmd_run(args: argparse.Namespace) -> int:
    if args.gui:
        _check_display()
    loaded = _load_input(args, None)
    out = loaded[3]
    if (out / "summary.json").is_file() and not args.overwrite:
        raise InputError(f"{out}: already holds a run (summary.json); choose another --out, "
                         "or pass --overwrite to replace it")  # fmt: skip
    from sumo_apf.cosim import run
    from sumo_apf.progress import RunProgress

    new_dirs = _new_dirs(out / "scenario")  # a scenario's files go there
    progress = RunProgress(Path(args.config).stem, quiet=args.quiet)
    if _own_process:
        # what is loaded by now (numpy, scipy, pandas, the network) lives until the
        # process ends: the run's full collections need not visit it (one took ~60 ms
        # of a paper scenario's run, two ~110 ms of the dense curve's)
        gc.freeze()
    try:
        request = build_request(args, loaded=loaded)
        summary = run(request, progress)
    except InputError:
        _remove_refused(new_dirs)
        raise
    finally:
        progress.close()
    _print_summary(summary, request.out_dir)
    if summary.get("status") == "failed":
        from sumo_apf.outcome import describe

        print(f"sumo-apf: run failed: {describe(summary)}", file=sys.stderr)
        return 1
    return 0


def _cmd_hazard_map(args: argparse.Namespace) -> int:
    import tempfile

    from sumo_apf.cosim import run
    from sumo_apf.plots import hazard_map

    _positive_time(args.at, "--at")
    config = Path(args.config)
    out = Path(args.out) if args.out else Path(f"{config.stem}-hazard-{args.at:g}s.png")
    with tempfile.TemporaryDirectory(prefix="sumo-apf-hazard-") as tmp:
        args = argparse.Namespace(**{**vars(args), "out": tmp, "gui": False, "planner": None})
        request = build_request(args, end=args.at)
        run(request)
        _, drawn, _ = hazard_map(Path(tmp), request.config, out)
    print(out)
    print(f"t = {drawn.t:.2f} s, {drawn.mode}: {drawn.note}")
    return 0


def _cmd_plot(args: argparse.Namespace) -> int:
    from sumo_apf.plots import animate_run, plot_runs

    runs = [Path(r) for r in args.runs]
    out = Path(args.out) if args.out else runs[0] / "figures"
    for path in plot_runs(runs, out, fmt=args.format, labels=args.labels, vehicle=args.vehicle):
        print(path)
    if args.animate:
        print(animate_run(runs[0], out / "run.gif", vehicle=args.vehicle))
    return 0


def _cmd_stats(args: argparse.Namespace) -> int:
    from sumo_apf.stats import is_batch_dir, run_table

    if len(args.runs) == 1 and is_batch_dir(Path(args.runs[0])):
        return _batch_stats(args)
    if args.by or args.plot:
        raise InputError("--by and --plot need a batch folder (one with runs.parquet)")
    table = run_table([Path(r) for r in args.runs])
    if args.csv:
        print(table.to_csv(), end="")
    elif args.json:
        print(table.reset_index().to_json(orient="records", indent=2))
    else:
        print(table.to_string(float_format=lambda v: f"{v:.3g}", na_rep="-"))
    return 0


def _batch_stats(args: argparse.Namespace) -> int:
    import json

    from sumo_apf.stats import (
        NO_CONFLICT_NOTE,
        batch_table,
        paired_comparison,
        paired_penetration,
        plot_batch,
        read_batch,
        sweep_columns,
    )  # fmt: skip

    folder = Path(args.runs[0])
    table = read_batch(folder)
    if args.by:
        by = [c.strip() for c in args.by.split(",") if c.strip()]
    else:
        by = [c for c in ("planner", "scale") if c in sweep_columns(table)]
    groups = batch_table(table, by)
    paired = paired_comparison(table, by)
    shares = paired_penetration(table)
    if args.csv:
        print(groups.to_csv(), end="")
        for extra in (paired, shares):
            if len(extra):
                print()
                print(extra.to_csv(), end="")
    elif args.json:
        print(json.dumps({
            "by": by, "note": NO_CONFLICT_NOTE,
            "groups": json.loads(groups.reset_index().to_json(orient="records")),
            "paired": json.loads(paired.reset_index().to_json(orient="records"))
            if len(paired) else [],
            "paired_penetration": json.loads(shares.reset_index().to_json(orient="records"))
            if len(shares) else [],
        }, indent=2))  # fmt: skip
    else:
        fmt = lambda v: f"{v:.3g}"  # noqa: E731
        print(groups.to_string(float_format=fmt, na_rep="-"))
        if len(paired):
            print()
            print("paired (same seeds and demand), difference to the first planner:")
            print(paired.to_string(float_format=fmt, na_rep="-"))
        if len(shares):
            print()
            print("paired (same seeds), the network against the lowest penetration:")
            print(shares.to_string(float_format=fmt, na_rep="-"))
        print()
        print(f"note: {NO_CONFLICT_NOTE}")
    if args.plot:
        for path in plot_batch(table, by, folder / "figures"):
            print(path, file=sys.stderr)
    return 0


def _cmd_batch(args: argparse.Namespace) -> int:
    from sumo_apf.batch import BatchInterrupted, run_batch
    from sumo_apf.study import load_study

    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers {args.workers}: expected at least 1")
    _positive_time(args.timeout, "--timeout")
    out = Path(args.out)
    try:
        study = load_study(Path(args.study))
        table = run_batch(study, out, workers=args.workers, scheduler=args.scheduler,
                          timeout=args.timeout, progress=not args.quiet)  # fmt: skip
    except BatchInterrupted as exc:  # not main()'s message: that one is for a single run
        print(f"sumo-apf: batch interrupted: {exc}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print("sumo-apf: batch interrupted before any run started", file=sys.stderr)
        return 130
    counts = table["status"].value_counts().to_dict()
    print(f"{study.name}: {len(table)} runs: "
          + ", ".join(f"{counts.get(k, 0)} {k}" for k in ("complete", "failed", "timeout"))
          + f"; {out / 'runs.parquet'}")  # fmt: skip
    if len(table) and not (table["status"] == "complete").any():
        first = table["reason"].iloc[0]
        print(f"sumo-apf: batch failed: none of the {len(table)} runs completed "
              f"(first: {first}); reasons in {out / 'runs.parquet'}", file=sys.stderr)  # fmt: skip
        return 1
    return 0


class _OneLineParser(argparse.ArgumentParser):
    """argparse's refusals in one line (not the usage first), exit code 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="sumo-apf",
        description="Co-simulate the structured-road APF planner and MPC tracker in SUMO traffic.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("run", help="run one co-simulation")
    p.add_argument("config", help="a SUMO .sumocfg or a scenario .toml")
    p.add_argument("--out", help="output folder (default: runs/<name>-seed<N>-<time>)")
    who = p.add_mutually_exclusive_group()
    who.add_argument("--ego", help="id of the vehicle the stack drives, or several: ID,ID,... "
                     "(default: ego)")
    who.add_argument("--ego-type", metavar="VTYPE",
                     help="drive every vehicle of this SUMO vType")
    who.add_argument("--penetration", type=_share, metavar="SHARE",
                     help="drive this share (0..1) of the road vehicles SUMO inserts, "
                     "each drawn at its departure from the seed")
    p.add_argument("--end", type=float, help="simulation time to stop at [s]")
    p.add_argument("--seed", type=int, help="SUMO random seed (default: the scenario's, or 42)")
    p.add_argument("--gui", action="store_true", help="use sumo-gui through traci")
    p.add_argument("--overwrite", action="store_true",
                   help="replace the run already in --out (refused without it)")  # fmt: skip
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--set", action="append", metavar="KEY=VALUE",
        help="a configuration value by dotted path, as in a scenario's [config] "
        "(repeatable), e.g. --set perception.position_sigma=0.5",
    )  # fmt: skip
    p.add_argument(
        "--ssm", action="store_true",
        help="attach SUMO's SSM device to the ego (TTC, DRAC, PET) and add its minima",
    )  # fmt: skip
    p.add_argument(
        "--planner",
        choices=PLANNER_NAMES,
        help="apf: the paper's planner (default); standard: the paper's comparison method; "
        "sumo: SUMO drives the ego; lane-keep: keep the lane at the desired speed",
    )
    p.set_defaults(func=_cmd_run)

    h = sub.add_parser("hazard-map", help="draw the APF hazard map at a moment of a run")
    h.add_argument("config", help="a SUMO .sumocfg or a scenario .toml")
    h.add_argument("--at", type=float, default=10.0, help="simulation time [s] (default 10)")
    h.add_argument("--out", help="PNG file (default: <name>-hazard-<t>s.png)")
    h.add_argument("--ego", default="ego", help="id of the ego vehicle (default: ego)")
    h.add_argument("--seed", type=int, help="SUMO random seed (default: the scenario's, or 42)")
    h.add_argument(
        "--set", action="append", metavar="KEY=VALUE",
        help="a configuration value by dotted path, as in a scenario's [config] "
        "(repeatable), e.g. --set perception.position_sigma=0.5",
    )  # fmt: skip
    h.set_defaults(func=_cmd_hazard_map)

    f = sub.add_parser("plot", help="draw a run's figures (several runs overlay)")
    f.add_argument("runs", nargs="+", help="run folders (the first is solid, others dashed)")
    f.add_argument("--out", help="output folder (default: FIRST_RUN/figures)")
    f.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    f.add_argument("--labels", nargs="+", help="legend label per run (default: folder names)")
    f.add_argument("--animate", action="store_true", help="also a GIF of the first run")
    f.add_argument("--vehicle", metavar="ID",
                   help="of runs that drove several vehicles: the one to draw")
    f.set_defaults(func=_cmd_plot)

    st = sub.add_parser(
        "stats", help="one row of main metrics per run folder, or per group of a batch folder"
    )
    st.add_argument("runs", nargs="+", help="run folders, or one batch folder (runs.parquet)")
    fmt = st.add_mutually_exclusive_group()
    fmt.add_argument("--csv", action="store_true", help="CSV instead of a table")
    fmt.add_argument("--json", action="store_true", help="JSON records instead of a table")
    st.add_argument("--by", help="batch folder: group by these swept values, comma-separated "
                    "(default: planner,scale)")  # fmt: skip
    st.add_argument(
        "--plot",
        action="store_true",
        help="batch folder: min-TTC CDF and collision rate vs demand in DIR/figures",
    )
    st.set_defaults(func=_cmd_stats)

    b = sub.add_parser("batch", help="run a study (a sweep of runs) in parallel")
    b.add_argument("study", help="a study .toml")
    b.add_argument("--out", required=True, help="output folder (runs/<id>/ and runs.parquet)")
    b.add_argument("--workers", type=int, help="local worker processes (default: one per core)")
    b.add_argument("--scheduler", help="address of a Dask distributed scheduler")
    b.add_argument("--timeout", type=float, help="wall-clock limit per run [s] (default: none)")
    b.add_argument("--quiet", action="store_true", help="no progress bar")
    b.set_defaults(func=_cmd_batch)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except InputError as exc:
        print(f"sumo-apf: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sumo-apf: interrupted; the run folder holds an incomplete run", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `sumo-apf run ... | head`: the reader left; the run is written
        # the interpreter's flush of stdout at exit would raise again: point it at devnull
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141  # 128 + SIGPIPE, as a shell reports a command a closed pipe stopped


_own_process = False  # main() runs as the command, in a process of its own


def console_main() -> int:
    """The ``sumo-apf`` command: ``main`` in a process of its own. Its objects are
    frozen before it exits: the interpreter's exit would collect them all, several
    times over (~0.3 s of a paper scenario's ~1.8 s process); the run's files and SUMO
    are closed by then. In-process callers of ``main`` (tests, scripts) keep theirs."""
    global _own_process
    _own_process = True
    code = main()
    gc.freeze()
    return code


if __name__ == "__main__":
    sys.exit(console_main())
