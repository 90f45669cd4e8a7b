"""Figures (matplotlib lives here only)."""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.animation import PillowWriter  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from sumo_apf.config import SimConfig, default_config  # noqa: E402
from sumo_apf.errors import InputError  # noqa: E402
from sumo_apf.geometry.footprint import corners  # noqa: E402
from sumo_apf.perception import Neighbours  # noqa: E402
from sumo_apf.planning.apf import HazardField, Obstacle  # noqa: E402
from sumo_apf.planning.road_hazards import (  # noqa: E402
    WALL_PREFIX,
    is_signal,
    is_wall,
    lane_end_walls,
)
from sumo_apf.sumo.network import RouteGeometry, read_net, route_geometry  # noqa: E402
from sumo_apf.sumo.session import read_sumocfg  # noqa: E402


def load_run(run_dir: Path, vehicle: str | None = None) -> tuple[dict, pd.DataFrame, pd.DataFrame]:
    """summary, trajectory and traffic of a finished run folder; of a run that drove
    several vehicles, those of ``vehicle`` (its entry under ``vehicles`` as the summary)."""
    summary_path = run_dir / "summary.json"
    if not summary_path.is_file():
        raise InputError(f"{run_dir}: not a finished run (no summary.json)")
    summary = json.loads(summary_path.read_text())
    traj = pd.read_parquet(run_dir / "trajectory.parquet")
    traffic = pd.read_parquet(run_dir / "traffic.parquet")
    if "vehicles" not in summary:
        return summary, traj, traffic
    ids = [v["id"] for v in summary["vehicles"]]
    if vehicle is None and len(ids) != 1:
        shown = ", ".join(ids[:5]) + (", ..." if len(ids) > 5 else "")
        raise InputError(f"{run_dir}: the run drove {len(ids)} vehicles; choose one with "
                         f"--vehicle ID ({shown})")  # fmt: skip
    vehicle = vehicle if vehicle is not None else ids[0]
    if vehicle not in ids:
        raise InputError(f"{run_dir}: vehicle '{vehicle}' was not driven in this run")
    entry = next(v for v in summary["vehicles"] if v["id"] == vehicle)
    config = {**summary.get("config", {}), "vehicle": entry["vehicle_params"]}
    one = {**{k: v for k, v in summary.items() if k != "vehicles"}, **entry, "config": config,
           "ego_id": vehicle}  # fmt: skip
    return (one, traj[traj["id"].astype(str) == vehicle].reset_index(drop=True),
            traffic[traffic["ego_id"].astype(str) == vehicle].reset_index(drop=True))


def run_geometry(summary: dict) -> RouteGeometry:
    """The run's own reference line and lanes (the s and d of its logs are on it)."""
    net = read_net(read_sumocfg(Path(summary["sumocfg"])).net_file)
    vclass = summary.get("ego_vehicle", {}).get("vclass", "passenger")
    kappa = summary.get("reference_max_curvature_1pm", np.inf)
    width = summary.get("config", {}).get("vehicle", {}).get("width", 0.0)
    turn_to = summary.get("u_turn_edge") or ""
    return route_geometry(net, summary["route_edges"], vclass, kappa, width, turn_to)


@dataclass(frozen=True)
class PlannerField:
    """The hazard field the paper's planner builds at one logged tick (Fig. 5's lane-change
    field: the road, the target lane's attraction and the target obstacle alone)."""

    field: HazardField
    t: float  # [s] the tick
    mode: str  # the planner's mode at the tick ("keep", "follow", "change")
    target_id: str  # the target obstacle in the field, "" when the road's potential alone
    note: str  # how the field was rebuilt, for the title

    @property
    def target_lane(self) -> int:
        return self.field.target_lane

    @property
    def obstacle(self) -> Obstacle | None:
        return self.field.obstacles[0] if self.field.obstacles else None


def planner_field(
    cfg: SimConfig, geo: RouteGeometry, ego: pd.Series, traffic: pd.DataFrame
) -> PlannerField:
    """Rebuild ``HazardField(cfg.apf, layout, ego speed, target lane, (TO,))`` as
    ``ApfPlanner._lane_change_path`` builds it, from one trajectory row ``ego`` (its ``mode``,
    ``target_id``, ``plan_target_lane``) and ``traffic``, the logged vehicles at that instant.

    Target lane: ``plan_target_lane`` while changing; with a TO but no feasible change
    ("follow"), the first lane the strategy tries (``_target_lane_tried``). The TO: the
    logged vehicle ``target_id``, or a lane-end wall rebuilt from the layout as
    ``road_hazards.lane_end_walls`` places it. Without a TO ("keep"), or with one the logs
    cannot place (a stop line, a vehicle not logged), the road's potential alone, with the
    ego's lane as the attracting one: the planner builds no field then, the note says so.
    """
    mode, tid = str(ego["mode"]), str(ego["target_id"] or "")
    lane, speed, s = int(ego["lane"]), float(ego["speed"]), float(ego["s"])
    road_only = HazardField(cfg.apf, geo.layout, speed, max(lane, 0), ())
    if not tid:
        return PlannerField(road_only, float(ego["t"]), mode, "",
                            "no target obstacle: the road's potential only")  # fmt: skip
    obstacle = _target_obstacle(cfg, geo, tid, s, speed, traffic)
    if obstacle is None:
        why = "a stop line, not logged" if is_signal(tid) else "not in the traffic log"
        note = f"target obstacle {tid} ({why}): the road's potential only"
        return PlannerField(road_only, float(ego["t"]), mode, "", note)
    if mode == "change":
        target, how = int(ego["plan_target_lane"]), "changing to"
    else:
        target, how = _target_lane_tried(cfg, geo, s, lane, tid), "no feasible change to"
        if target is None:
            target, how = lane, "no lane to change to; own lane"
    note = f"{how} lane {target}, target obstacle {tid}"
    if cfg.planner.prediction != "none":
        note += f" (drawn where it is; the planner's {cfg.planner.prediction} prediction moves it)"
    field = HazardField(cfg.apf, geo.layout, speed, target, (obstacle,))
    return PlannerField(field, float(ego["t"]), mode, tid, note)


def _target_obstacle(cfg, geo: RouteGeometry, tid: str, s: float, speed: float,
                     traffic: pd.DataFrame) -> Obstacle | None:  # fmt: skip
    """The TO as the planner's field holds it (a vehicle at its logged place, a lane-end
    wall where the planner places it); None where the logs cannot place it."""
    if tid.startswith(WALL_PREFIX):
        walls = lane_end_walls(geo.line, geo.layout, s, speed, Neighbours.empty(), cfg.road,
                               cfg.ego.perception_range)  # fmt: skip
        rows = [i for i, w in enumerate(walls.ids) if w == tid]
        if not rows:
            return None
        i = rows[0]
        return Obstacle(s=float(walls.s[i]), d=float(walls.d[i]), length=float(walls.length[i]),
                        width=float(walls.width[i]), speed=0.0)  # fmt: skip
    if is_wall(tid):
        return None
    row = traffic[traffic["id"].astype(str) == tid]
    if row.empty:
        return None
    r = row.iloc[0]
    return Obstacle(s=float(r["s"]), d=float(r["d"]), length=float(r["length"]),
                    width=float(r["width"]), speed=float(r["speed"]))  # fmt: skip


def _target_lane_tried(cfg, geo: RouteGeometry, s: float, lane: int, tid: str) -> int | None:
    """The first lane ``ApfPlanner._candidate_lanes`` tries: in ``passing_sides`` order, one
    that exists along the manoeuvre and, away from a lane-end wall, the side the route
    needs (its traffic checks are left out: a lane they skip would show the field anyway)."""
    layout = geo.layout
    reach = np.linspace(s, min(s + cfg.strategy.plan_length, geo.line.length), 20)
    needed, _ = layout.next_change(s, lane)
    for side in cfg.strategy.passing_sides.split(","):
        step = 1 if side == "left" else -1
        k = lane + step
        if k < 0 or not np.all(layout.has_lane(reach, k)):
            continue
        if is_wall(tid) and step * needed <= 0:
            continue
        return k
    return None


@dataclass(frozen=True)
class HazardGrid:
    """P_U of a ``PlannerField`` sampled on an (s, d) grid, as the hazard map draws it."""

    s: np.ndarray  # [m] (n_d, n_s)
    d: np.ndarray  # [m]
    potential: np.ndarray  # [-]
    on_road: np.ndarray  # bool


def hazard_grid(pf: PlannerField, geo: RouteGeometry, s_lo: float, s_hi: float,
                n_s: int = 400, n_d: int = 120) -> HazardGrid:  # fmt: skip
    """The field on the road between s_lo and s_hi [m], 0.5 m past both edges."""
    s = np.linspace(max(s_lo, 0.0), min(s_hi, geo.line.length), n_s)
    right = float(np.min(geo.layout.right_edge(s)))
    left = float(np.max(geo.layout.left_edge(s)))
    d = np.linspace(right - 0.5, left + 0.5, n_d)
    S, D = np.meshgrid(s, d)
    return HazardGrid(S, D, pf.field.potential(S, D), geo.layout.on_road(S, D))


def _tick(traj: pd.DataFrame, t: float | None) -> pd.Series:
    """The trajectory row at the last tick at or before t (the run's last without t)."""
    if t is None:
        return traj.iloc[-1]
    before = traj[traj["t"] <= t + 1e-9]
    if before.empty:
        raise InputError(f"t = {t:g} s: the run's trajectory starts at {traj['t'].iloc[0]:g} s")
    return before.iloc[-1]


def _traffic_at(traffic: pd.DataFrame, t: float) -> pd.DataFrame:
    """The logged vehicles of the last SUMO step at or before t (what the plan saw)."""
    if traffic.empty:
        return traffic
    times = traffic["t"].to_numpy()
    before = times[times <= t + 1e-9]
    when = before.max() if len(before) else times.min()
    return traffic[traffic["t"] == when]


def hazard_map(
    run_dir: Path, cfg: SimConfig, out: Path, ahead: float = 150.0, t: float | None = None
):
    """The paper's Fig. 3 at an instant of a run (its last tick at or before ``t``; the last
    without): the planner's own P_U (``planner_field``) over the road ahead of the ego.
    Returns (the PNG, the PlannerField, the HazardGrid drawn)."""
    summary, traj, traffic = load_run(run_dir)
    if traj.empty:
        raise InputError(f"{run_dir}: the run has no trajectory rows")
    geo = run_geometry(summary)
    ego = _tick(traj, t)
    now = _traffic_at(traffic, float(ego["t"]))
    pf = planner_field(cfg, geo, ego, now)
    s_lo, s_hi = ego["s"] - 30.0, ego["s"] + ahead
    now = now[(now["s"] > s_lo) & (now["s"] < s_hi)]
    grid = hazard_grid(pf, geo, s_lo, s_hi)
    S, D, P = grid.s, grid.d, grid.potential
    X, Y = geo.line.to_cartesian(S, D)
    # Colour range from the road itself: the wall beyond the edges would wash it out.
    vmax = float(np.percentile(P[grid.on_road], 99.5))
    aspect = np.clip(np.ptp(Y) / max(np.ptp(X), 1e-9), 0.12, 1.5)

    fig, (ax_f, ax_c) = plt.subplots(
        2, 1, figsize=(11, 4.5 + 9 * aspect), height_ratios=[1, max(2.2 * aspect, 0.5)],
        layout="constrained",
    )  # fmt: skip
    style = {"shading": "auto", "cmap": "viridis", "vmin": 0.0, "vmax": vmax}
    mesh = ax_f.pcolormesh(S - ego["s"], D, P, **style)
    ax_f.set_xlabel("s - s_ego [m]")
    ax_f.set_ylabel("d [m]")
    ax_f.set_title(f"The planner's hazard field P_U at t = {pf.t:.2f} s ({pf.mode}): {pf.note}")
    s_row = S[0]
    ax_f.plot(s_row - ego["s"], pf.field.target_centre(s_row), color="white", ls="--", lw=0.8,
              label=f"target lane {pf.target_lane} centre")  # fmt: skip
    for r in now.itertuples():
        colour = "orange" if str(r.id) == pf.target_id else "white"
        ax_f.add_patch(_box(r.s - ego["s"], r.d, r.length, r.width, colour))
    o = pf.obstacle
    if o is not None and is_wall(pf.target_id):
        ax_f.add_patch(_box(o.s - ego["s"], o.d, o.length, o.width, "orange"))
    ax_f.add_patch(_box(0.0, ego["d"], cfg.vehicle.length, cfg.vehicle.width, "red"))
    ax_f.legend(loc="upper right", fontsize="small")

    ax_c.pcolormesh(X, Y, P, **style)
    for r in now.itertuples():
        colour = "orange" if str(r.id) == pf.target_id else "white"
        ax_c.add_patch(Polygon(corners(r.x, r.y, r.yaw, r.length, r.width), color=colour))
    shift = cfg.vehicle.cg_to_front - 0.5 * cfg.vehicle.length
    ex = ego["x"] + shift * np.cos(ego["yaw"])
    ey = ego["y"] + shift * np.sin(ego["yaw"])
    ax_c.add_patch(
        Polygon(corners(ex, ey, ego["yaw"], cfg.vehicle.length, cfg.vehicle.width), color="red")
    )
    ax_c.set_aspect("equal")
    ax_c.set_xlabel("x [m]")
    ax_c.set_ylabel("y [m]")
    ax_c.set_title("The same field on the road (network coordinates); ego red, target obstacle "
                   "orange")  # fmt: skip
    fig.colorbar(mesh, ax=[ax_f, ax_c], label="potential P_U [-]", shrink=0.8)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out, pf, grid


def _box(s: float, d: float, length: float, width: float, color: str) -> Polygon:
    return Polygon(corners(s, d, 0.0, length, width), closed=True, fill=False, ec=color, lw=1.5)


# --- Run figures (the paper's Figs. 8-13): paths, distance, speed, steering ------------------

FORMATS = ("png", "svg", "pdf")
MAX_OTHERS = 6  # other vehicles drawn per run: the ones that came closest to the ego
SNAPSHOTS = 6  # evenly spaced numbered instants on the path figure (start and end included)
MAX_SNAPSHOTS = 8  # at most this many, events (lane changes, collisions) included
EVENT_SPACING = 2.0  # [s] events closer than this to a chosen instant are not numbered
EGO_COLOUR = "tab:red"
_PALETTE = ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink",
            "tab:olive", "tab:cyan", "tab:gray")  # fmt: skip
_RUN_STYLES = ("-", "--", ":", "-.")
_KMH = 3.6


@dataclass
class _Run:
    """One run folder, ready to draw; ``traj`` gains the ego footprint centre ``fx, fy``."""

    label: str
    summary: dict
    traj: pd.DataFrame
    traffic: pd.DataFrame  # ``id`` as str, sorted by (t, id)
    geo: RouteGeometry
    length: float  # [m] ego footprint
    width: float
    others: list[str] = field(default_factory=list)  # relevant vehicles, closest first

    @property
    def tolerance(self) -> float:
        """[s] how far from an instant a traffic sample may be to count as at that instant."""
        steps = np.diff(np.unique(self.traffic["t"].to_numpy()))
        return max(0.2, 0.6 * float(np.median(steps))) if len(steps) else 0.2

    def track(self, vid: str) -> pd.DataFrame:
        return self.traffic[self.traffic["id"] == vid]


def _ego_dims(summary: dict) -> tuple[float, float, float]:
    """[m] ego length, width and CG -> footprint-centre shift along the heading."""
    v = default_config().vehicle
    dims = {**dataclasses.asdict(v), **summary.get("config", {}).get("vehicle", {})}
    shift = dims["lf"] + dims["front_overhang"] - 0.5 * dims["length"]
    return dims["length"], dims["width"], shift


def _load(run_dir: Path, label: str, geo_cache: dict, vehicle: str | None = None) -> _Run:
    summary, traj, traffic = load_run(run_dir, vehicle)
    if traj.empty:
        raise InputError(f"{run_dir}: the run has no trajectory rows")
    key = (summary.get("sumocfg"), tuple(summary.get("route_edges", ())))
    if key not in geo_cache:
        try:
            geo_cache[key] = run_geometry(summary)
        except (InputError, KeyError) as exc:
            where = (
                "" if Path(str(key[0])).is_absolute() else " (relative to where the run started)"
            )
            raise InputError(f"{run_dir}: cannot rebuild the run's road{where}: {exc}") from exc
    length, width, shift = _ego_dims(summary)
    traj = traj.sort_values("t", kind="stable").reset_index(drop=True)
    traj["fx"] = traj["x"] + shift * np.cos(traj["yaw"])
    traj["fy"] = traj["y"] + shift * np.sin(traj["yaw"])
    traffic = traffic.assign(id=traffic["id"].astype(str))
    traffic = traffic.sort_values(["t", "id"], kind="stable").reset_index(drop=True)
    run = _Run(label, summary, traj, traffic, geo_cache[key], length, width)
    run.others = _closest(run, MAX_OTHERS)
    return run


def _closest(run: _Run, n: int) -> list[str]:
    """Ids of the ``n`` vehicles whose footprint centre came closest to the ego's."""
    tr = run.traffic
    if tr.empty:
        return []
    ex = np.interp(tr["t"], run.traj["t"], run.traj["fx"])
    ey = np.interp(tr["t"], run.traj["t"], run.traj["fy"])
    dist = pd.Series(np.hypot(tr["x"] - ex, tr["y"] - ey)).groupby(tr["id"].to_numpy()).min()
    return list(dist.sort_values(kind="stable").index[:n])


def _events(run: _Run) -> list[float]:
    """[s] the start and end of each lane change (planner mode "change") and each collision."""
    t = run.traj["t"].to_numpy()
    changing = (run.traj["mode"].astype(str) == "change").to_numpy()
    changes = t[np.flatnonzero(np.diff(changing.astype(int))) + 1]
    return [*changes, *(e["t"] for e in run.summary.get("collision_events", []))]


def _snapshot_times(runs: list[_Run]) -> np.ndarray:
    """[s] the numbered instants: the first run's start and end and the events of every run
    (first run first, at least EVENT_SPACING apart), then the inner ones of SNAPSHOTS evenly
    spaced instants unless within 1/(2 SNAPSHOTS) of the run of another; MAX_SNAPSHOTS at most."""
    t = runs[0].traj["t"].to_numpy()
    even_gap = (t[-1] - t[0]) / (2 * SNAPSHOTS)
    chosen: list[float] = []
    must = [t[0], t[-1], *(e for r in runs for e in _events(r))]
    evenly = np.linspace(t[0], t[-1], SNAPSHOTS)[1:-1]
    stages = (
        (must, MAX_SNAPSHOTS, min(EVENT_SPACING, even_gap)),
        (evenly, MAX_SNAPSHOTS, even_gap),
    )
    for candidates, limit, gap in stages:
        for c in candidates:
            if len(chosen) < limit and all(abs(c - x) >= gap for x in chosen):
                chosen.append(float(c))
    return np.sort(chosen)


def _colour_map(runs: list[_Run]) -> dict[str, str]:
    ids = list(dict.fromkeys(vid for run in runs for vid in run.others))
    return {vid: _PALETTE[i % len(_PALETTE)] for i, vid in enumerate(ids)}


def _gaps(t, *values, factor: float = 3.0):
    """NaN rows where a track has a hole (the vehicle left perception), so lines break."""
    t = np.asarray(t, float)
    dt = np.diff(t)
    if not len(dt):
        return (t, *(np.asarray(v, float) for v in values))
    cut = np.flatnonzero(dt > max(factor * np.median(dt), 0.5)) + 1
    return tuple(np.insert(np.asarray(v, float), cut, np.nan) for v in (t, *values))


def _style(i: int) -> str:
    return _RUN_STYLES[i % len(_RUN_STYLES)]


def _title(runs: list[_Run], what: str) -> str:
    return f"{what} — {' vs '.join(r.label for r in runs)}"


def _legend(ax, runs: list[_Run], colours: dict[str, str], extra=(), ego=True) -> None:
    """Colour = vehicle, line style = run (one entry per run when several are overlaid)."""
    name = runs[0].summary.get("ego_id", "ego") if runs else "ego"  # a fleet's vehicle: its id
    handles = [Line2D([], [], color=EGO_COLOUR, label=name)] if ego else []
    handles += list(extra)
    shown = list(dict.fromkeys(v for r in runs for v in r.others))
    handles += [Line2D([], [], color=colours[v], label=v) for v in shown]
    if len(runs) > 1:
        handles += [_run_handle(i, r, "black") for i, r in enumerate(runs)]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")


def _run_handle(i: int, run: _Run, colour: str) -> Line2D:
    return Line2D([], [], color=colour, ls=_style(i), label=run.label)


def _mark_times(ax, times: np.ndarray) -> None:
    """Light vertical lines at the numbered snapshot instants, numbered at the top."""
    for k, t in enumerate(times, 1):
        ax.axvline(t, color="0.55", lw=0.8, ls=":", zorder=0)
        ax.annotate(
            str(k),
            (t, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(0, 2),
            textcoords="offset points",
            ha="center",
            va="bottom",
            fontsize=7,
            color="0.4",
        )


def _road(ax, geo: RouteGeometry, s_lo: float, s_hi: float, frenet: bool) -> None:
    """Road edges (solid) and lane lines (dashed) between s_lo and s_hi."""
    s = np.linspace(s_lo, s_hi, int(min(max(s_hi - s_lo, 2.0), 4000)))
    lines = geo.layout.lane_lines(s)
    lo, hi = geo.layout.lowest_lane(s), geo.layout.highest_lane(s) + 1
    for j in range(lines.shape[1]):
        edge, inner = (j == lo) | (j == hi), (j > lo) & (j < hi)
        for mask, ls, lw in ((edge, "-", 1.2), (inner, "--", 0.8)):
            d = np.where(mask, lines[:, j], np.nan)
            if np.all(np.isnan(d)):
                continue
            xy = (s, d) if frenet else geo.line.to_cartesian(s, d)
            ax.plot(*xy, color="0.45", ls=ls, lw=lw, zorder=1)


def _at(frame: pd.DataFrame, t: float, tol: float) -> pd.DataFrame:
    """The rows of the sample time nearest t (empty when none is within tol)."""
    if frame.empty:
        return frame
    times = frame["t"].to_numpy()
    k = int(np.clip(np.searchsorted(times, t), 1, len(times) - 1)) if len(times) > 1 else 0
    if len(times) > 1 and abs(times[k - 1] - t) <= abs(times[k] - t):
        k -= 1
    if abs(times[k] - t) > tol:
        return frame.iloc[:0]
    return frame[frame["t"] == times[k]]


def _footprints(run: _Run, t: float, ids, frenet: bool):
    """(ids, corners) of the ego ("ego") and of the vehicles ``ids`` at instant t, in network
    coordinates or, with ``frenet``, in (s, d) with the yaw relative to the road's heading."""
    ego = _at(run.traj, t, 0.1)
    others = _at(run.traffic, t, run.tolerance)
    others = others[others["id"].isin(list(ids))]
    x = np.concatenate([ego["fx"], others["x"]])
    y = np.concatenate([ego["fy"], others["y"]])
    yaw = np.concatenate([ego["yaw"], others["yaw"]])
    length = np.concatenate([np.full(len(ego), run.length), others["length"]])
    width = np.concatenate([np.full(len(ego), run.width), others["width"]])
    if frenet and len(x):
        s, d = run.geo.line.to_frenet(x, y)
        x, y, yaw = s, d, yaw - run.geo.line.heading(s)
    ids = ["ego"] * len(ego) + list(others["id"])
    return ids, corners(x, y, yaw, length, width)


def _snapshots(ax, run: _Run, i: int, times, colours, frenet: bool) -> None:
    """Numbered footprints: the same number for every vehicle at the same instant.

    The ego's number sits below its box, the others' above; a vehicle that has not moved
    between instants gets one box numbered "2,3,4"; later runs number the ego only.
    """
    placed: dict[str, list[tuple[np.ndarray, list[int]]]] = {}
    for k, t in enumerate(times, 1):
        if not run.traj["t"].iloc[0] - 0.1 <= t <= run.traj["t"].iloc[-1] + 0.1:
            continue
        ids, boxes = _footprints(run, t, run.others, frenet)
        for vid, box in zip(ids, boxes, strict=True):
            same = [p for p in placed.setdefault(vid, []) if np.allclose(p[0], box, atol=0.3)]
            if same:
                same[0][1].append(k)
                continue
            placed[vid].append((box, [k]))
            colour = EGO_COLOUR if vid == "ego" else colours[vid]
            fill = colour if i == 0 else "none"
            patch = Polygon(box, closed=True, fc=fill, ec=colour, ls=_style(i), lw=1.0, zorder=3)
            ax.add_patch(patch)
    for vid, boxes in placed.items():
        if i > 0 and vid != "ego":
            continue
        colour = EGO_COLOUR if vid == "ego" else colours[vid]
        below = vid == "ego"
        for box, ks in boxes:
            anchor = (box[:, 0].mean(), box[:, 1].min() if below else box[:, 1].max())
            ax.annotate(
                ",".join(map(str, ks)),
                anchor,
                xytext=(0, -2 if below else 2),
                textcoords="offset points",
                ha="center",
                va="top" if below else "bottom",
                fontsize=8,
                color=colour,
                fontweight="bold",
                zorder=4,
            )


def _s_range(runs: list[_Run]) -> tuple[float, float]:
    """[m] the stretch of road to draw: where the egos and their relevant vehicles were."""
    s: list[float] = []
    for r in runs:
        s += [r.traj["s"].min(), r.traj["s"].max()]
        near = r.traffic[r.traffic["id"].isin(r.others)]["s"]
        if len(near):
            s += [near.min(), near.max()]
    length = runs[0].geo.line.length
    return max(min(s) - 10.0, 0.0), min(max(s) + 10.0, length)


def _roads(runs: list[_Run]) -> list[tuple[RouteGeometry, float, float]]:
    """Each road the runs drove (runs on one road share its geometry) and its stretch to draw."""
    geos = {id(r.geo): r.geo for r in runs}.values()
    return [(g, *_s_range([r for r in runs if r.geo is g])) for g in geos]


def _paths_figure(runs: list[_Run], colours: dict, times: np.ndarray):
    roads = _roads(runs)
    s_lo, s_hi = min(r[1] for r in roads), max(r[2] for r in roads)
    cx, cy = np.hstack([g.line.to_cartesian(np.linspace(lo, hi, 200), 0.0) for g, lo, hi in roads])
    # [in] the overview's height: equal aspect, capped so that a long road stays an overview
    xy_height = float(np.clip(9.0 * np.ptp(cy) / max(np.ptp(cx), 1.0), 1.2, 5.0))
    fig, (ax_xy, ax_sd) = plt.subplots(
        2,
        1,
        figsize=(12, 4.4 + xy_height),
        height_ratios=[xy_height, 3.0],
        layout="constrained",
    )
    for ax, frenet in ((ax_xy, False), (ax_sd, True)):
        for geo, lo, hi in roads:
            _road(ax, geo, lo, hi, frenet)
        for i, run in enumerate(runs):
            cols = ("t", "s", "d") if frenet else ("t", "x", "y")
            for vid in run.others:
                _, a, b = _gaps(*(run.track(vid)[c] for c in cols))
                ax.plot(a, b, color=colours[vid], ls=_style(i), lw=1.2, zorder=2)
            ego = run.traj[["s", "d"] if frenet else ["fx", "fy"]].to_numpy().T
            ax.plot(*ego, color=EGO_COLOUR, ls=_style(i), lw=1.8, zorder=2)
            _snapshots(ax, run, i, times, colours, frenet)
    ax_xy.set_aspect("equal", adjustable="datalim")
    ax_xy.set_title(_title(runs, "Paths; numbered boxes = the same instant"))
    ax_xy.set(xlabel="x [m] (network coordinates)", ylabel="y [m]")
    ax_sd.set_title("The same, unrolled along the road (Frenet s–d)")
    when = ",  ".join(f"{k}: {t:.1f} s" for k, t in enumerate(times, 1))
    ax_sd.set_xlabel(f"s along the reference line [m]\nsnapshots at  {when}")
    ax_sd.set(ylabel="d (left +) [m]", xlim=(s_lo, s_hi))
    _legend(ax_xy, runs, colours)
    return fig


def _time_figure(rows: int, runs: list[_Run], times: np.ndarray, what: str):
    fig, axes = plt.subplots(
        rows, 1, figsize=(11, 1.0 + 3.0 * rows), sharex=True, squeeze=False, layout="constrained"
    )
    axes = axes[:, 0]
    for ax in axes:
        _mark_times(ax, times)
        ax.grid(alpha=0.3)
    axes[0].set_title(_title(runs, what), pad=12)
    axes[-1].set_xlabel("time t [s]   (dotted, numbered: the snapshot instants of the path figure)")
    return fig, axes


def _distance_figure(runs: list[_Run], colours: dict, times: np.ndarray):
    fig, (ax,) = _time_figure(1, runs, times, "Distance along the road to the nearby vehicles")
    ax.axhline(0.0, color="0.3", lw=0.8)
    for i, run in enumerate(runs):
        hits = {e["other"]: e["t"] for e in run.summary.get("collision_events", [])}
        for vid in run.others:
            tr = run.track(vid)
            ds = tr["s"] - np.interp(tr["t"], run.traj["t"], run.traj["s"])
            ax.plot(*_gaps(tr["t"], ds), color=colours[vid], ls=_style(i), lw=1.4)
            if vid in hits:
                t_hit = hits[vid]
                ax.plot(
                    t_hit, np.interp(t_hit, tr["t"], ds), "x", color=colours[vid], ms=10, mew=2.5
                )
    ax.set_ylabel("s_other − s_ego [m] (ahead +)")
    ax.set_xlim(_t_range(runs))
    collision = Line2D([], [], color="0.2", marker="x", ls="", ms=8, mew=2, label="collision")
    hit = any(r.summary.get("collision_events") for r in runs)
    _legend(ax, runs, colours, extra=[collision] if hit else [], ego=False)
    return fig


def _t_range(runs: list[_Run]) -> tuple[float, float]:
    return min(r.traj["t"].iloc[0] for r in runs), max(r.traj["t"].iloc[-1] for r in runs)


def _speed_figure(runs: list[_Run], colours: dict, times: np.ndarray):
    fig, (ax,) = _time_figure(1, runs, times, "Speeds")
    for i, run in enumerate(runs):
        for vid in run.others:
            tr = run.track(vid)
            ax.plot(*_gaps(tr["t"], _KMH * tr["speed"]), color=colours[vid], ls=_style(i), lw=1.2)
        tj = run.traj
        ax.plot(tj["t"], _KMH * tj["ref_speed"], color=EGO_COLOUR, alpha=0.35, ls="--", lw=1.0)
        ax.plot(tj["t"], _KMH * tj["speed"], color=EGO_COLOUR, ls=_style(i), lw=1.8)
    ax.set_ylabel("speed [km/h]")
    ax.set_xlim(_t_range(runs))
    ref = Line2D([], [], color=EGO_COLOUR, alpha=0.35, ls="--", label="ego reference")
    _legend(ax, runs, colours, extra=[ref])
    return fig


def _steering_figure(runs: list[_Run], colours: dict, times: np.ndarray):
    fig, (ax_d, ax_a) = _time_figure(2, runs, times, "Ego steering and lateral acceleration")
    for i, run in enumerate(runs):
        tj = run.traj
        ax_d.plot(tj["t"], np.degrees(tj["steer"]), color=EGO_COLOUR, ls=_style(i), lw=1.4)
        ax_a.plot(tj["t"], tj["lat_accel"], color=EGO_COLOUR, ls=_style(i), lw=1.4)
    ax_d.set_ylabel("front-wheel steering angle [deg]")
    ax_a.set_ylabel("lateral acceleration [m/s²]")
    ax_a.set_xlim(_t_range(runs))
    handles = [_run_handle(i, r, EGO_COLOUR) for i, r in enumerate(runs)]
    ax_d.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small")
    return fig


_FIGURES = {
    "paths": _paths_figure,
    "distance": _distance_figure,
    "speed": _speed_figure,
    "steering": _steering_figure,
}


def _load_runs(run_dirs: list[Path], labels: list[str] | None,
               vehicle: str | None = None) -> list[_Run]:  # fmt: skip
    if not run_dirs:
        raise InputError("no run folder given")
    if labels is not None and len(labels) != len(run_dirs):
        raise InputError(f"{len(labels)} labels for {len(run_dirs)} run folders")
    labels = labels or [Path(d).resolve().name for d in run_dirs]
    cache: dict = {}
    return [_load(Path(d), lab, cache, vehicle) for d, lab in zip(run_dirs, labels, strict=True)]


def _out_dir(out_dir: Path) -> Path:
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{out_dir}: output folder cannot be created ({exc.strerror})") from exc
    return out_dir


def plot_runs(
    run_dirs: list[Path], out_dir: Path, fmt: str = "png", labels: list[str] | None = None,
    vehicle: str | None = None,
) -> list[Path]:
    """The paper's Figs. 8-13 for one run or several overlaid (solid, dashed, dotted…):
    ``paths``, ``distance``, ``speed`` and ``steering`` as ``<name>.<fmt>`` in out_dir;
    ``vehicle``: which driven vehicle of runs that drove several."""
    if fmt not in FORMATS:
        raise InputError(f"figure format '{fmt}': expected one of {', '.join(FORMATS)}")
    runs = _load_runs(run_dirs, labels, vehicle)
    colours = _colour_map(runs)
    times = _snapshot_times(runs)
    out_dir = _out_dir(Path(out_dir))
    written = []
    for name, draw in _FIGURES.items():
        fig = draw(runs, colours, times)
        path = out_dir / f"{name}.{fmt}"
        fig.savefig(path, dpi=130)
        plt.close(fig)
        written.append(path)
    return written


# --- Animation ------------------------------------------------------------------------------


def animate_run(
    run_dir: Path,
    out: Path,
    fps: int = 10,
    speedup: float = 4.0,
    window: float = 120.0,
    max_frames: int = 400,
    vehicle: str | None = None,
) -> Path:
    """A GIF of the run from above: a ``window`` [m] wide view following the ego, the road
    and every perceived vehicle, ``speedup`` times real time (fewer frames past max_frames)."""
    out = Path(out)
    if out.suffix.lower() != ".gif":
        raise InputError(f"{out}: the animation is written as a .gif file")
    if fps <= 0 or speedup <= 0:
        raise InputError(f"fps {fps} and speedup {speedup} must be > 0")
    run = _load_runs([Path(run_dir)], None, vehicle)[0]
    colours = _colour_map([run])
    traj, traffic, tolerance = run.traj, run.traffic, run.tolerance
    t0, t1 = float(traj["t"].iloc[0]), float(traj["t"].iloc[-1])
    times = np.arange(t0, t1 + 1e-9, speedup / fps)
    if len(times) > max_frames:
        times = np.linspace(t0, t1, max_frames)

    # Fixed margins (no layout engine) and one draw per frame: ~20 frames/s to render.
    fig, ax = plt.subplots(figsize=(8.6, 4.4))
    fig.subplots_adjust(left=0.08, right=0.78, bottom=0.11, top=0.92)
    height = window * (0.81 * 4.4) / (0.70 * 8.6)  # [m] the view's height at equal scale
    s_lo = max(float(traj["s"].min()) - window, 0.0)
    s_hi = min(float(traj["s"].max()) + window, run.geo.line.length)
    _road(ax, run.geo, s_lo, s_hi, frenet=False)
    ax.plot(traj["fx"], traj["fy"], color=EGO_COLOUR, lw=0.8, alpha=0.35, zorder=2)
    boxes = PolyCollection([], lw=0.8, zorder=3)
    ax.add_collection(boxes)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set(xlabel="x [m]", ylabel="y [m]")
    _legend(ax, [run], colours, extra=[Line2D([], [], color="0.6", label="other traffic")])

    def draw(t: float):
        k = int(np.clip(np.searchsorted(traj["t"].to_numpy(), t), 0, len(traj) - 1))
        ego = traj.iloc[k]
        now = _at(traffic, t, tolerance)
        now = now[(np.abs(now["x"] - ego["fx"]) < window) & (np.abs(now["y"] - ego["fy"]) < window)]
        ego_box = corners(ego["fx"], ego["fy"], ego["yaw"], run.length, run.width)
        verts = np.concatenate(
            [ego_box[None], corners(now["x"], now["y"], now["yaw"], now["length"], now["width"])]
        )
        fill = [EGO_COLOUR] + [colours.get(v, "0.6") for v in now["id"]]
        boxes.set_verts(list(verts))
        boxes.set_facecolor(fill)
        boxes.set_edgecolor("black")
        ax.set_xlim(ego["fx"] - 0.5 * window, ego["fx"] + 0.5 * window)
        ax.set_ylim(ego["fy"] - 0.5 * height, ego["fy"] + 0.5 * height)
        ax.set_title(
            f"{run.label}   t = {ego['t']:6.1f} s   v = {_KMH * ego['speed']:5.1f} km/h"
            f"   lane {int(ego['lane'])}   {ego['mode']}",
            family="monospace",
        )

    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        writer = PillowWriter(fps=fps)
        with writer.saving(fig, str(out), dpi=80):
            for t in times:
                draw(t)
                writer.grab_frame()
    except OSError as exc:
        raise InputError(f"{out}: cannot write the animation ({exc.strerror or exc})") from exc
    finally:
        plt.close(fig)
    return out
