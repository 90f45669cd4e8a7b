"""Run figures (paths, distance, speed, steering) and the GIF, on small synthetic runs."""

import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
from PIL import Image

from sumo_apf.config import default_config, with_overrides
from sumo_apf.cosim import TRAFFIC_COLUMNS, TRAJECTORY_COLUMNS, RunRequest, run
from sumo_apf.errors import InputError
from sumo_apf.planning.apf import HazardField, Obstacle
from sumo_apf.plots import (
    _FIGURES,
    EGO_COLOUR,
    _colour_map,
    _load_runs,
    _paths_figure,
    _snapshot_times,
    animate_run,
    hazard_map,
    plot_runs,
)
from sumo_apf.sumo.network import read_net, route_geometry

NETWORKS = Path(__file__).resolve().parent.parent / "networks"
EDGES = ["s1", "s2", "s3", "s4", "s5"]
FIGURES = ("paths", "distance", "speed", "steering")
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def line():
    return route_geometry(read_net(NETWORKS / "straight.net.xml"), EDGES).line


def _frame(columns: dict, n: int, **values) -> pd.DataFrame:
    """A frame with the real column names; unset columns get a zero of their type."""
    default = {float: 0.0, bool: False, object: "", np.int64: 0}
    return pd.DataFrame(
        {c: values.get(c, np.full(n, default[kind], dtype=kind)) for c, kind in columns.items()}
    )


def _make_run(folder: Path, line, change: bool = True, traffic: bool = True, collision=None):
    """10 s at 72 km/h on the straight road; a lane change between 3 and 6 s when ``change``.

    Others: 'stopped' at s = 150 m in the right lane (perceived within 150 m), 'fast' in the
    left lane at 90 km/h, 'far' 400 m ahead (never the closest: not drawn with MAX_OTHERS=2).
    """
    folder.mkdir(parents=True)
    t = np.round(np.arange(0.0, 10.0 + 1e-9, 0.1), 2)
    s = 20.0 + 20.0 * t
    u = np.clip((t - 3.0) / 3.0, 0.0, 1.0)
    d = 4.0 * (3 * u**2 - 2 * u**3) if change else np.zeros_like(t)
    x, y = line.to_cartesian(s, d)
    mode = np.where((t >= 3.0) & (t < 6.0), "change", "keep") if change else np.full(t.size, "keep")
    traj = _frame(
        TRAJECTORY_COLUMNS, t.size, t=t, x=x, y=y, yaw=line.heading(s), s=s, d=d,
        speed=np.full(t.size, 20.0), vx=np.full(t.size, 20.0), ref_speed=np.full(t.size, 20.0),
        steer=0.01 * np.gradient(d), lat_accel=np.gradient(np.gradient(d, t), t),
        lane=(d > 2.0).astype(np.int64), mode=mode.astype(object),
    )  # fmt: skip
    traj.to_parquet(folder / "trajectory.parquet", index=False)
    rows = []
    if traffic:
        n = t.size
        for vid, s0, v, d0 in (("stopped", 150.0, 0.0, 0.0), ("fast", 40.0, 25.0, 4.0),
                               ("far", 420.0, 20.0, 4.0)):  # fmt: skip
            so = s0 + v * t
            xo, yo = line.to_cartesian(so, d0)
            full = _frame(
                TRAFFIC_COLUMNS, n, t=t, id=np.full(n, vid, object), x=xo, y=yo,
                yaw=line.heading(so), speed=np.full(n, v), s=so, d=np.full(n, d0),
                lane=np.full(n, int(d0 > 2)), length=np.full(n, 4.6), width=np.full(n, 1.8),
            )  # fmt: skip
            rows.append(full[np.abs(so - s) < (450.0 if vid == "far" else 150.0)])
    frame = pd.concat(rows).sort_values("t") if rows else _frame(TRAFFIC_COLUMNS, 0)
    frame.to_parquet(folder / "traffic.parquet", index=False)
    summary = {
        "status": "complete",
        "sumocfg": str(NETWORKS / "straight.sumocfg"),
        "route_edges": EDGES,
        "collision_events": [collision] if collision else [],
    }
    (folder / "summary.json").write_text(json.dumps(summary))
    return folder


def _assert_png(path: Path) -> None:
    assert path.is_file() and path.read_bytes()[:8] == PNG, path
    with Image.open(path) as im:
        assert im.size[0] > 400 and im.size[1] > 200


def test_one_run_writes_the_four_figures(tmp_path, line):
    folder = _make_run(tmp_path / "run", line)
    written = plot_runs([folder], tmp_path / "fig")
    assert [p.name for p in written] == [f"{n}.png" for n in FIGURES]
    for p in written:
        _assert_png(p)


def test_two_runs_overlay_with_labels(tmp_path, line):
    apf = _make_run(tmp_path / "apf", line)
    hit = {"t": 6.5, "other": "stopped", "ego_at_fault": True}
    keep = _make_run(tmp_path / "keep", line, change=False, collision=hit)
    written = plot_runs([apf, keep], tmp_path / "fig", labels=["APF", "lane keep"])
    for p in written:
        _assert_png(p)
    with pytest.raises(InputError, match="labels"):
        plot_runs([apf, keep], tmp_path / "fig", labels=["only one"])


@pytest.mark.parametrize(("fmt", "magic"), [("svg", b"<svg"), ("pdf", b"%PDF")])
def test_vector_formats(tmp_path, line, fmt, magic):
    folder = _make_run(tmp_path / "run", line)
    for p in plot_runs([folder], tmp_path / "fig", fmt=fmt):
        assert p.suffix == f".{fmt}" and magic in p.read_bytes()[:400], p


def test_run_without_other_vehicles(tmp_path, line):
    folder = _make_run(tmp_path / "run", line, traffic=False)
    for p in plot_runs([folder], tmp_path / "fig"):
        _assert_png(p)


def test_relevant_vehicles_and_snapshot_instants(tmp_path, line, monkeypatch):
    monkeypatch.setattr("sumo_apf.plots.MAX_OTHERS", 2)
    (run_,) = _load_runs([_make_run(tmp_path / "run", line)], None)
    assert sorted(run_.others) == ["fast", "stopped"]  # 'far' never came close
    times = _snapshot_times([run_])
    assert times[0] == 0.0 and times[-1] == 10.0
    assert np.any(np.isclose(times, 3.0)) and np.any(np.isclose(times, 6.0))  # lane change
    assert 5 <= len(times) <= 8 and np.all(np.diff(times) > 0)


def _line(ax, colour, lw=None):
    """The one line of ``colour`` (and width ``lw``) on ``ax``, as (x, y) arrays."""
    found = [ln for ln in ax.get_lines()
             if ln.get_color() == colour and (lw is None or ln.get_linewidth() == lw)]  # fmt: skip
    assert len(found) == 1, [(ln.get_color(), ln.get_linewidth()) for ln in ax.get_lines()]
    x, y = found[0].get_data()
    return np.asarray(x, float), np.asarray(y, float)


def test_the_figures_plot_the_runs_values(tmp_path, line):
    """Each figure's lines hold the logged values in the units of its axis labels."""
    (run_,) = _load_runs([_make_run(tmp_path / "run", line)], None)
    colours, times = _colour_map([run_]), _snapshot_times([run_])
    tj, tr = run_.traj, run_.traffic
    stopped, fast = colours["stopped"], colours["fast"]

    fig = _FIGURES["speed"]([run_], colours, times)
    (ax,) = fig.axes
    t, v = _line(ax, EGO_COLOUR, 1.8)
    np.testing.assert_allclose(t, tj["t"])
    np.testing.assert_allclose(v, 3.6 * tj["speed"])  # km/h
    t, v = _line(ax, fast)
    np.testing.assert_allclose(v[np.isfinite(v)], 3.6 * 25.0)
    plt.close(fig)

    fig = _FIGURES["steering"]([run_], colours, times)
    ax_d, ax_a = fig.axes
    np.testing.assert_allclose(_line(ax_d, EGO_COLOUR)[1], np.degrees(tj["steer"]))
    np.testing.assert_allclose(_line(ax_a, EGO_COLOUR)[1], tj["lat_accel"])
    plt.close(fig)

    fig = _FIGURES["distance"]([run_], colours, times)
    t, ds = _line(fig.axes[0], stopped)
    seen = tr[tr["id"] == "stopped"]
    np.testing.assert_allclose(t, seen["t"])
    np.testing.assert_allclose(ds, 150.0 - (20.0 + 20.0 * seen["t"].to_numpy()), atol=1e-9)
    plt.close(fig)

    fig = _FIGURES["paths"]([run_], colours, times)
    ax_xy, ax_sd = fig.axes[:2]
    s, d = _line(ax_sd, EGO_COLOUR)
    np.testing.assert_allclose(s, tj["s"])
    np.testing.assert_allclose(d, tj["d"])
    x, y = _line(ax_xy, EGO_COLOUR)
    np.testing.assert_allclose(x, tj["fx"])
    np.testing.assert_allclose(y, tj["fy"])
    s, d = _line(ax_sd, fast)
    np.testing.assert_allclose(d, 4.0)
    np.testing.assert_allclose(s, tr.loc[tr["id"] == "fast", "s"])
    plt.close(fig)


def test_overlaid_runs_each_plot_their_own_values(tmp_path, line):
    """Two runs overlaid: the first solid, the second dashed, each with its own d(s)."""
    folders = [_make_run(tmp_path / "apf", line), _make_run(tmp_path / "keep", line, change=False)]
    runs = _load_runs(folders, ["APF", "keep"])
    fig = _FIGURES["paths"](runs, _colour_map(runs), _snapshot_times(runs))
    ax_sd = fig.axes[1]
    egos = {ln.get_linestyle(): ln.get_ydata() for ln in ax_sd.get_lines()
            if ln.get_color() == EGO_COLOUR}  # fmt: skip
    np.testing.assert_allclose(egos["-"], runs[0].traj["d"])
    np.testing.assert_allclose(egos["--"], 0.0)
    assert np.max(egos["-"]) == pytest.approx(4.0)
    plt.close(fig)


CURVE_EDGES = ["approach", "turn_in", "turn_out", "exit_a", "exit_b"]


class _Shifted:
    """A reference line read from ``shift`` [m] on: places a synthetic run on the bend."""

    def __init__(self, line, shift: float) -> None:
        self.line, self.shift = line, shift

    def to_cartesian(self, s, d):
        return self.line.to_cartesian(np.asarray(s) + self.shift, d)

    def heading(self, s):
        return self.line.heading(np.asarray(s) + self.shift)


def _on_curve(folder: Path, shift: float = 1000.0) -> Path:
    """The synthetic run at s = 1020-1220 m of the curve network (on its R 350 m bend)."""
    curve = route_geometry(read_net(NETWORKS / "curve.net.xml"), CURVE_EDGES).line
    _make_run(folder, _Shifted(curve, shift))
    for name in ("trajectory.parquet", "traffic.parquet"):
        frame = pd.read_parquet(folder / name)
        frame["s"] += shift
        frame.to_parquet(folder / name, index=False)
    summary = json.loads((folder / "summary.json").read_text())
    summary.update(sumocfg=str(NETWORKS / "curve.sumocfg"), route_edges=CURVE_EDGES)
    (folder / "summary.json").write_text(json.dumps(summary))
    return folder


def test_runs_on_different_roads_each_draw_their_own_road(tmp_path, line):
    runs = _load_runs([_make_run(tmp_path / "straight", line), _on_curve(tmp_path / "curve")],
                      None)  # fmt: skip
    fig = _paths_figure(runs, _colour_map(runs), _snapshot_times(runs))
    ax_xy = fig.axes[0]
    road = np.vstack([ln.get_xydata() for ln in ax_xy.get_lines() if ln.get_color() == "0.45"])
    road = road[np.all(np.isfinite(road), axis=1)]
    for r in runs:  # every point of each ego's path within a lane of a drawn road line
        ego = r.traj[["fx", "fy"]].to_numpy()
        gap = np.min(np.linalg.norm(ego[:, None, :] - road[None, ::4, :], axis=2), axis=1)
        assert gap.max() < 4.5, (r.label, gap.max())
    # and each road only where its own run was: the straight one (y ~ 98 m) not out to
    # the curve run's s of 1000 m and more
    assert road[road[:, 1] < 120.0, 0].max() < 1000.0
    plt.close(fig)


def test_bad_input_is_one_clear_error(tmp_path, line):
    with pytest.raises(InputError, match="summary.json"):
        plot_runs([tmp_path / "missing"], tmp_path / "fig")
    (tmp_path / "unfinished").mkdir()
    with pytest.raises(InputError, match="not a finished run"):
        plot_runs([tmp_path / "unfinished"], tmp_path / "fig")
    with pytest.raises(InputError, match="summary.json"):
        animate_run(tmp_path / "missing", tmp_path / "a.gif")
    folder = _make_run(tmp_path / "run", line)
    with pytest.raises(InputError, match="format"):
        plot_runs([folder], tmp_path / "fig", fmt="jpeg")
    with pytest.raises(InputError, match=".gif"):
        animate_run(folder, tmp_path / "a.mp4")


def test_animation_is_a_gif(tmp_path, line):
    folder = _make_run(tmp_path / "run", line)
    out = animate_run(folder, tmp_path / "anim" / "run.gif", fps=10, speedup=4.0)
    assert out.read_bytes()[:6] == b"GIF89a"
    with Image.open(out) as im:
        assert im.n_frames == 26  # 10 s at 4x real time, 10 frames/s


@pytest.mark.sumo
def test_figures_of_a_real_run(tmp_path):
    out = tmp_path / "run"
    run(RunRequest(sumocfg=NETWORKS / "straight.sumocfg", out_dir=out, end=5.0))
    for p in plot_runs([out, out], tmp_path / "fig"):
        _assert_png(p)
    assert animate_run(out, tmp_path / "run.gif").stat().st_size > 1000


# -- the hazard map: the planner's own field at the instant ---------------------------------


def _set_plan(folder: Path, t: float, mode: str, target_id: str, target_lane: int) -> None:
    """The planner's log at tick t: its mode, target obstacle and (changing) target lane."""
    traj = pd.read_parquet(folder / "trajectory.parquet")
    at = np.isclose(traj["t"], t)
    traj.loc[at, "mode"], traj.loc[at, "target_id"] = mode, target_id
    traj.loc[at, "plan_target_lane"] = target_lane
    traj.to_parquet(folder / "trajectory.parquet", index=False)


def _on_target_side(grid, obstacle, side: int) -> None:
    """At the obstacle's s the field's least value on the road lies on ``side`` of it."""
    j = int(np.argmin(np.abs(grid.s[0] - obstacle.s)))
    p = np.where(grid.on_road[:, j], grid.potential[:, j], np.inf)
    d_min = grid.d[int(np.argmin(p)), j]
    assert side * (d_min - obstacle.d) > 2.0, (d_min, obstacle.d)


def _assert_field_values(grid, expected: HazardField) -> None:
    for i, j in ((0, 0), (10, 57), (60, 200), (61, 201), (90, 333), (119, 399)):
        s, d = grid.s[i, j], grid.d[i, j]
        assert grid.potential[i, j] == pytest.approx(float(expected.potential(s, d)), abs=1e-12)


def test_hazard_map_draws_the_planners_field_to_the_right(tmp_path, line):
    """At t = 8 s the ego (s 180 m, left lane 1) changes to the RIGHT lane 0 past 'fast'
    (s 240 m, lane 1): the field attracts to lane 0 and holds 'fast' alone as its obstacle,
    although 'far' sorts first and lane 1 + 1 is what the map once drew."""
    folder = _make_run(tmp_path / "run", line)
    _set_plan(folder, 8.0, "change", "fast", 0)
    cfg = default_config()
    _, pf, grid = hazard_map(folder, cfg, tmp_path / "map.png", t=8.0)
    assert (pf.mode, pf.target_id, pf.target_lane) == ("change", "fast", 0)
    assert pf.obstacle == Obstacle(s=240.0, d=4.0, length=4.6, width=1.8, speed=25.0)
    layout = route_geometry(read_net(NETWORKS / "straight.net.xml"), EDGES).layout
    _assert_field_values(grid, HazardField(cfg.apf, layout, 20.0, 0, (pf.obstacle,)))
    _on_target_side(grid, pf.obstacle, side=-1)


def test_hazard_map_of_a_follow_tick_draws_the_lane_the_strategy_tries(tmp_path, line):
    """At t = 2 s (s 60 m, lane 0) behind 'stopped' (s 150 m, lane 0) with no feasible
    change: the field toward lane 1, the strategy's first side (left), 'stopped' as TO."""
    folder = _make_run(tmp_path / "run", line)
    _set_plan(folder, 2.0, "follow", "stopped", -1)
    cfg = default_config()
    _, pf, grid = hazard_map(folder, cfg, tmp_path / "map.png", t=2.0)
    assert (pf.target_id, pf.target_lane) == ("stopped", 1)
    assert pf.obstacle == Obstacle(s=150.0, d=0.0, length=4.6, width=1.8, speed=0.0)
    _assert_field_values(grid, HazardField(cfg.apf, pf.field.layout, 20.0, 1, (pf.obstacle,)))
    _on_target_side(grid, pf.obstacle, side=+1)
    right_first = with_overrides(cfg, {"strategy.passing_sides": "right,left"})
    _, pf, _ = hazard_map(folder, right_first, tmp_path / "map.png", t=2.0)
    assert pf.target_lane == 1  # no lane to the right of lane 0: the left one


def test_hazard_map_without_a_target_is_the_road_potential(tmp_path, line):
    folder = _make_run(tmp_path / "run", line)
    _set_plan(folder, 5.0, "change", "signal:J3:0", 1)  # a stop line: not in the logs
    cfg = default_config()
    for t, why in ((2.0, "no target obstacle"), (5.0, "a stop line")):
        _, pf, grid = hazard_map(folder, cfg, tmp_path / "map.png", t=t)
        assert pf.obstacle is None and pf.target_id == "" and why in pf.note
        assert "road's potential only" in pf.note
        ego_lane = 0 if t == 2.0 else 1  # d = 0 at 2 s, 2.96 m (lane 1) at 5 s
        assert pf.target_lane == ego_lane
        _assert_field_values(grid, HazardField(cfg.apf, pf.field.layout, 20.0, ego_lane))
