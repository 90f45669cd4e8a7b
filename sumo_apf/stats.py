"""Tables for ``sumo-apf stats``: one row per run folder, or per group of a batch study."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd

from sumo_apf.errors import InputError

# (column, summary key, scale): the main figures of a run, in the order they are printed
COLUMNS = (
    ("planner", "planner", None),
    ("status", "status", None),
    ("sim_s", "simulated_duration_s", 1.0),
    ("distance_m", "distance_m", 1.0),
    ("mean_kmh", "mean_speed_mps", 3.6),
    ("lane_changes", "lane_changes", None),
    ("collisions", "collisions", None),
    ("at_fault", "at_fault_collisions", None),
    ("min_ttc_s", "min_ttc_s", 1.0),
    ("tet_s", "tet_s", 1.0),
    ("tit_s2", "tit_s2", 1.0),
    ("min_thw_s", "min_thw_s", 1.0),
    ("max_drac_mps2", "max_drac_mps2", 1.0),
    ("peak_lat_accel_mps2", "peak_lat_accel_mps2", 1.0),
    ("peak_steer_rate_radps", "peak_steer_rate_radps", 1.0),
    ("rms_tracking_error_m", "rms_tracking_error_m", 1.0),
    ("sumo_ssm_min_ttc_s", "sumo_ssm_min_ttc_s", 1.0),
)


def read_summary(run_dir: Path) -> dict:
    path = Path(run_dir) / "summary.json"
    if not path.is_file():
        raise InputError(f"{run_dir}: not a run folder (no summary.json)")
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}: malformed JSON ({exc.msg})") from exc


def run_table(run_dirs: list[Path]) -> pd.DataFrame:
    """One row per run; a missing value (e.g. min TTC when never closing) is NaN."""
    rows = []
    for run_dir in run_dirs:
        summary = read_summary(run_dir)
        row = {"run": Path(run_dir).name}
        for column, key, scale in COLUMNS:
            value = summary.get(key)
            row[column] = value * scale if scale is not None and value is not None else value
        rows.append(row)
    table = pd.DataFrame(rows).set_index("run")
    for column, _, scale in COLUMNS:
        if scale is not None:  # JSON null (never closing, no SSM) -> NaN
            table[column] = pd.to_numeric(table[column]).astype(float)
    return table


# -- batch studies: a folder with runs.parquet (``sumo-apf batch``) -----------------------

CONFIDENCE = 0.95  # of the Wilson and t intervals
TTC_CONFLICT = 1.5  # [s] a minimum TTC below this counts as a serious conflict
TTC_CLIP = 10.0  # [s] minimum TTC clipped here in paired differences (inf = no conflict)
CDF_CLIP = 60.0  # [s] the CDF's x range: runs at or beyond it (or never closing) end there
NO_CONFLICT_NOTE = (
    "min TTC: a run that was never closing on a leader (min_ttc_s null or inf) counts as "
    "+inf ('no conflict') in the quantiles, and as 10 s in the paired differences"
)


def is_batch_dir(path: Path) -> bool:
    return (Path(path) / "runs.parquet").is_file()


def read_batch(folder: Path) -> pd.DataFrame:
    path = Path(folder) / "runs.parquet"
    if not path.is_file():
        raise InputError(f"{folder}: not a batch folder (no runs.parquet)")
    try:
        return pd.read_parquet(path)
    except Exception as exc:  # pyarrow raises several types for a damaged file
        raise InputError(f"{path}: cannot be read ({exc})") from exc


def sweep_columns(table: pd.DataFrame) -> list[str]:
    """The swept values: the columns between ``run_id`` and ``status``."""
    cols = list(table.columns)
    return cols[cols.index("run_id") + 1 : cols.index("status")]


def wilson(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Wilson score interval of a proportion k / n (NaN, NaN for n = 0)."""
    if n == 0:
        return float("nan"), float("nan")
    from scipy.stats import binomtest

    ci = binomtest(int(k), int(n)).proportion_ci(confidence_level=confidence, method="wilson")
    return float(ci.low), float(ci.high)


def t_interval(d: np.ndarray, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """Student t interval of the mean of ``d`` (NaN, NaN for fewer than 2 values).

    All values equal gives the point (mean, mean): scipy warns of its zero variance.
    """
    if len(d) < 2:
        return float("nan"), float("nan")
    import warnings

    from scipy.stats import ttest_1samp

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        ci = ttest_1samp(d, 0.0).confidence_interval(confidence_level=confidence)
    return float(ci.low), float(ci.high)


def _min_ttc(table: pd.DataFrame) -> np.ndarray:
    ttc = pd.to_numeric(table["min_ttc_s"]).to_numpy(dtype=float)
    return np.where(np.isnan(ttc), np.inf, ttc)


def _check_by(table: pd.DataFrame, by: list[str]) -> None:
    for col in by:
        if col not in table.columns or col in ("status", "reason", "run_id"):
            known = ", ".join(sweep_columns(table))
            raise InputError(f"--by {col}: not a swept value (known: {known})")


def batch_table(table: pd.DataFrame, by: list[str]) -> pd.DataFrame:
    """One row per group: run counts, collision rate (Wilson 95 %), min-TTC figures, rates.

    Rates use the complete runs only; TET, TIT, lane changes are pooled per km driven.
    """
    _check_by(table, by)
    out = []
    groups = table.groupby(by, sort=True, dropna=False) if by else [((), table)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        ok = g[g["status"] == "complete"]
        n = len(ok)
        coll = int((pd.to_numeric(ok["collisions"]) > 0).sum())
        lo, hi = wilson(coll, n)
        ttc = _min_ttc(ok)
        km = float(pd.to_numeric(ok["distance_m"]).sum()) / 1000.0
        q = (np.quantile(ttc, [0.05, 0.5, 0.95], method="inverted_cdf") if n
             else [np.nan] * 3)  # fmt: skip
        own_rate = own_lo = own_hi = np.nan  # (a table from before the column)
        if "at_fault_collisions" in ok:
            own = int((pd.to_numeric(ok["at_fault_collisions"]) > 0).sum())
            own_rate, (own_lo, own_hi) = (own / n if n else np.nan), wilson(own, n)
        row = dict(zip(by, key, strict=True))
        row.update({
            "runs": len(g), "failed": int((g["status"] != "complete").sum()),
            "collision_rate": coll / n if n else np.nan, "collision_lo": lo, "collision_hi": hi,
            "at_fault_rate": own_rate,
            "at_fault_lo": own_lo, "at_fault_hi": own_hi,
            "ttc_below_1.5s": float(np.mean(ttc < TTC_CONFLICT)) if n else np.nan,
            "min_ttc_q05": q[0], "min_ttc_q50": q[1], "min_ttc_q95": q[2],
            "tet_s_per_km": float(ok["tet_s"].sum()) / km if km > 0 else np.nan,
            "tit_s2_per_km": float(ok["tit_s2"].sum()) / km if km > 0 else np.nan,
            "mean_kmh": 3.6 * float(ok["mean_speed_mps"].mean()) if n else np.nan,
            "lane_changes_per_km": float(ok["lane_changes"].sum()) / km if km > 0 else np.nan,
        })  # fmt: skip
        if "penetration" in table.columns:
            row.update(network_figures(ok))
        out.append(row)
    result = pd.DataFrame(out)
    return result.set_index(by) if by else result


_NET_COLLISIONS = "network_collisions"


def network_figures(ok: pd.DataFrame) -> dict:
    """A penetration study's whole-network figures of the complete runs ``ok``: the
    collisions among any vehicles (``network_collisions``: ours for pairs with a driven
    vehicle, SUMO's for its own; a run with one counts, Wilson 95 %), SUMO's SSM
    minimum TTC over every vehicle (quantiles over runs; NaN when the study ran without
    ``ssm``), its conflicts below TTC* (``metrics.ttc_threshold``, 3 s by default: the
    summary's ``sumo_ssm_short_ttc_s``) per run, and the space-mean speed of all trips."""
    n = len(ok)
    hit = int((pd.to_numeric(ok[_NET_COLLISIONS]) > 0).sum()) if n else 0
    lo, hi = wilson(hit, n)
    ssm = pd.to_numeric(ok.get("sumo_ssm_min_ttc_s", pd.Series(dtype=float))).to_numpy(float)
    ssm = ssm[np.isfinite(ssm)]
    q = np.quantile(ssm, [0.05, 0.5]) if ssm.size else [np.nan, np.nan]
    short = pd.to_numeric(ok.get("sumo_ssm_short_ttc_conflicts", pd.Series(dtype=float)))
    return {
        "net_collision_rate": hit / n if n else np.nan, "net_collision_lo": lo,
        "net_collision_hi": hi, "ssm_min_ttc_q05": q[0], "ssm_min_ttc_q50": q[1],
        "ssm_short_ttc_per_run": float(short.mean()) if len(short) else np.nan,
        "net_kmh": 3.6 * float(pd.to_numeric(ok["network_mean_speed_mps"]).mean())
        if n else np.nan,
    }  # fmt: skip


def paired_comparison(table: pd.DataFrame, by: list[str]) -> pd.DataFrame:
    """Each planner against the first (in run order) on the same seeds and sweep values.

    Pairs are matched on every swept value except the planner; only pairs where both
    runs completed count. Reported per group of ``by`` (without ``planner``): the mean
    difference of minimum TTC clipped to [0, 10] s (inf = 10) with a 95 % t interval,
    and the difference in collision rate.
    """
    if "planner" not in table.columns:
        return pd.DataFrame()
    _check_by(table, by)
    keys = [c for c in sweep_columns(table) if c != "planner"]
    planners = list(dict.fromkeys(table["planner"]))
    if len(planners) < 2:
        return pd.DataFrame()
    ok = table[table["status"] == "complete"].copy()
    ok["ttc_clip"] = np.clip(_min_ttc(ok), 0.0, TTC_CLIP)
    ok["collided"] = (pd.to_numeric(ok["collisions"]) > 0).astype(float)
    wide = ok.pivot_table(index=keys, columns="planner", values=["ttc_clip", "collided"],
                          aggfunc="first")  # fmt: skip
    group_cols = [c for c in by if c != "planner"]
    wide = wide.reset_index()
    first = planners[0]
    rows = []
    groups = wide.groupby(group_cols, sort=True) if group_cols else [((), wide)]
    for key, g in groups:
        key = key if isinstance(key, tuple) else (key,)
        for other in planners[1:]:
            if ("ttc_clip", other) not in g.columns or ("ttc_clip", first) not in g.columns:
                continue
            d = (g[("ttc_clip", other)] - g[("ttc_clip", first)]).dropna().to_numpy()
            c = (g[("collided", other)] - g[("collided", first)]).dropna().to_numpy()
            n = len(d)
            mean = float(d.mean()) if n else np.nan
            lo, hi = t_interval(d)
            row = dict(zip(group_cols, key, strict=True))
            row.update({"planner": other, "vs": first, "pairs": n,
                        "d_min_ttc_s": mean, "d_min_ttc_lo": lo, "d_min_ttc_hi": hi,
                        "d_collision_rate": float(c.mean()) if len(c) else np.nan})  # fmt: skip
            rows.append(row)
    result = pd.DataFrame(rows)
    return result.set_index([*group_cols, "planner"]) if len(result) else result


def paired_penetration(table: pd.DataFrame) -> pd.DataFrame:
    """Each penetration against the lowest on the same seeds (and other swept values):
    mean differences of the network's SSM minimum TTC (clipped to [0, 10] s, none = 10)
    and of its mean speed [km/h], with 95 % t intervals, and of the network collision
    rate. Empty when the study does not sweep the penetration."""
    if "penetration" not in table.columns or table["penetration"].nunique() < 2:
        return pd.DataFrame()
    keys = [c for c in sweep_columns(table) if c != "penetration"]
    ok = table[table["status"] == "complete"].copy()
    ssm = pd.to_numeric(ok["sumo_ssm_min_ttc_s"]).to_numpy(dtype=float)
    ok["ssm_clip"] = np.clip(np.where(np.isnan(ssm), np.inf, ssm), 0.0, TTC_CLIP)
    ok["kmh"] = 3.6 * pd.to_numeric(ok["network_mean_speed_mps"])
    ok["net_collided"] = (pd.to_numeric(ok[_NET_COLLISIONS]) > 0).astype(float)
    wide = ok.pivot_table(index=keys, columns="penetration",
                          values=["ssm_clip", "kmh", "net_collided"], aggfunc="first")  # fmt: skip
    levels = sorted(ok["penetration"].unique())
    base = levels[0]
    rows = []
    for level in levels[1:]:
        row = {"penetration": level, "vs": base}
        for name, col in (("d_ssm_min_ttc_s", "ssm_clip"), ("d_net_kmh", "kmh")):
            d = (wide[(col, level)] - wide[(col, base)]).dropna().to_numpy()
            lo, hi = t_interval(d)
            row.update({name: float(d.mean()) if len(d) else np.nan,
                        f"{name}_lo": lo, f"{name}_hi": hi})  # fmt: skip
            row["pairs"] = len(d)
        c = (wide[("net_collided", level)] - wide[("net_collided", base)]).dropna()
        row["d_net_collision_rate"] = float(c.mean()) if len(c) else np.nan
        rows.append(row)
    return pd.DataFrame(rows).set_index("penetration")


def plot_batch(table: pd.DataFrame, by: list[str], out_dir: Path) -> list[Path]:
    """Minimum-TTC CDF per group, and collision rate against demand per planner (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    ok = table[table["status"] == "complete"]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    groups = ok.groupby(by, sort=True) if by else [("all", ok)]
    for key, g in groups:
        ttc = np.sort(np.clip(_min_ttc(g), 0.0, CDF_CLIP))
        y = np.arange(1, len(ttc) + 1) / len(ttc)
        label = (
            ", ".join(
                f"{c}={v}"
                for c, v in zip(by, key if isinstance(key, tuple) else (key,), strict=True)
            )
            or "all"
        )
        ax.step(np.r_[0.0, ttc], np.r_[0.0, y], where="post", label=label)
    ax.axvline(TTC_CONFLICT, color="grey", lw=0.8, ls=":")
    ax.set_xlabel(f"minimum TTC [s] (never closing, or above {CDF_CLIP:g} s: at the right end)")
    ax.set_ylabel("share of runs")
    ax.set_xlim(0, CDF_CLIP)
    ax.set_ylim(0, 1.02)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    paths.append(out_dir / "min_ttc_cdf.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)

    if "scale" in table.columns:
        fig, ax = plt.subplots(figsize=(6, 4))
        series = ["planner"] if "planner" in table.columns else []
        agg = batch_table(table, [*series, "scale"]).reset_index()
        for name, g in agg.groupby(series) if series else [("all", agg)]:
            name = name[0] if isinstance(name, tuple) else name
            r = g["collision_rate"].to_numpy()
            err = [r - g["collision_lo"].to_numpy(), g["collision_hi"].to_numpy() - r]
            ax.errorbar(g["scale"], r, yerr=err, marker="o", capsize=3, label=str(name))
        ax.set_xlabel("demand scale [-]")
        ax.set_ylabel("collision rate (95 % Wilson)")
        ax.set_ylim(-0.02, 1.02)
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        paths.append(out_dir / "collision_rate_vs_demand.png")
        fig.savefig(paths[-1], dpi=120)
        plt.close(fig)
    if "penetration" in table.columns:
        paths.append(_plot_penetration(table, by, out_dir, plt))
    return paths


def _plot_penetration(table: pd.DataFrame, by: list[str], out_dir: Path, plt) -> Path:
    """Network collision rate, SSM minimum TTC and mean speed against the penetration."""
    series = [c for c in by if c != "penetration"]
    agg = batch_table(table, [*series, "penetration"]).reset_index()
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    for name, g in agg.groupby(series) if series else [("all", agg)]:
        label = ", ".join(map(str, name)) if isinstance(name, tuple) else str(name)
        x = 100 * g["penetration"].to_numpy()
        r = g["net_collision_rate"].to_numpy()
        err = [r - g["net_collision_lo"].to_numpy(), g["net_collision_hi"].to_numpy() - r]
        axes[0].errorbar(x, r, yerr=err, marker="o", capsize=3, label=label)
        line = axes[1].plot(x, g["ssm_min_ttc_q50"], marker="o", label=f"{label} median")
        axes[1].plot(x, g["ssm_min_ttc_q05"], marker="v", ls="--", color=line[0].get_color(),
                     label=f"{label} 5 %")  # fmt: skip
        axes[2].plot(x, g["net_kmh"], marker="o", label=label)
    titles = ("runs with a collision (95 % Wilson)", "SSM minimum TTC over the network [s]",
              "network mean speed [km/h]")  # fmt: skip
    for ax, title in zip(axes, titles, strict=True):
        ax.set_xlabel("share driven by the stack [%]")
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylim(-0.02, 1.02)
    fig.tight_layout()
    path = out_dir / "penetration.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
