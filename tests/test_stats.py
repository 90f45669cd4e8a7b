"""The intervals of ``sumo-apf stats`` (scipy's) hold the values of the hand-written ones."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from sumo_apf.stats import paired_comparison, t_interval, wilson


@pytest.mark.parametrize(
    ("k", "n", "lo", "hi"),
    [
        # the Wilson score formula at z = 1.959963984540054, as stats.wilson computed it before
        (3, 10, 0.10779126740630099, 0.6032218525388546),
        (1, 4, 0.04558726080970055, 0.6993581574175981),
        (0, 10, 0.0, 0.2775327998628892),
        (0, 4, 0.0, 0.4898908364545973),
        (10, 10, 0.7224672001371107, 1.0),
        (5, 7, 0.35893445183261935, 0.9177810759959433),
    ],
)
def test_wilson_interval_known_values(k, n, lo, hi):
    assert wilson(k, n) == pytest.approx((lo, hi), abs=1e-12)


def test_wilson_3_of_10_textbook_value():
    lo, hi = wilson(3, 10)
    assert (round(lo, 4), round(hi, 4)) == (0.1078, 0.6032)


def test_wilson_interval_of_no_runs_is_nan():
    assert all(math.isnan(v) for v in wilson(0, 0))


def test_t_interval_known_values():
    d = np.array([-1.0, -7.0, 6.0, -0.5])
    half = 3.182446305284263 * np.std(d, ddof=1) / 2  # t_{0.975, 3} s / sqrt(n)
    assert t_interval(d) == pytest.approx((d.mean() - half, d.mean() + half), abs=1e-9)
    # all pairs equal: the point itself (scipy's zero-variance warning is silenced)
    with np.errstate(all="raise"):
        assert t_interval(np.array([1.5, 1.5, 1.5])) == pytest.approx((1.5, 1.5))
    assert all(math.isnan(v) for v in t_interval(np.array([2.0])))


def test_paired_comparison_interval_and_equal_pairs():
    rows = []
    for seed, (a, b) in enumerate(((2.0, 1.0), (np.nan, 3.0), (4.0, np.nan), (1.0, 0.5)), 1):
        for planner, ttc in (("apf", a), ("sumo", b)):
            rows.append({"run_id": f"{planner}{seed}", "seed": seed, "scale": 1.0,
                         "planner": planner, "status": "complete", "reason": "",
                         "collisions": 0.0, "min_ttc_s": ttc})  # fmt: skip
    for seed in (1, 2, 3):  # another demand where both planners always agree
        for planner in ("apf", "sumo"):
            rows.append({**rows[0], "run_id": f"{planner}x{seed}", "seed": seed, "scale": 2.0,
                         "planner": planner, "min_ttc_s": 5.0})  # fmt: skip
    p = paired_comparison(pd.DataFrame(rows), ["planner", "scale"])
    one = p.loc[(1.0, "sumo")]
    d = np.array([-1.0, -7.0, 6.0, -0.5])  # clipped at 10 s: never closing = 10
    half = 3.182446305284263 * np.std(d, ddof=1) / 2
    assert one["pairs"] == 4 and one["d_min_ttc_s"] == pytest.approx(-0.625)
    assert one["d_min_ttc_lo"] == pytest.approx(-0.625 - half, abs=1e-9)
    assert one["d_min_ttc_hi"] == pytest.approx(-0.625 + half, abs=1e-9)
    same = p.loc[(2.0, "sumo")]
    assert (same["d_min_ttc_lo"], same["d_min_ttc_hi"]) == (0.0, 0.0)


def _penetration_table() -> pd.DataFrame:
    """Three seeds at 0 and 0.5: SSM minimum TTC 2.0 -> 3.0 s (+1 each), speed 20 -> 18 m/s
    on two seeds and 20 -> 19 on the third; one collision at 0.5."""
    rows = []
    for seed, (ttc, speed, hit) in enumerate([(2.0, 20.0, 0), (2.0, 20.0, 0), (2.0, 20.0, 0)]):
        rows.append({"run_id": f"a{seed}", "seed": seed, "penetration": 0.0,
                     "status": "complete", "sumo_ssm_min_ttc_s": ttc,
                     "network_mean_speed_mps": speed, "network_collisions": hit})  # fmt: skip
        rows.append({"run_id": f"b{seed}", "seed": seed, "penetration": 0.5,
                     "status": "complete", "sumo_ssm_min_ttc_s": ttc + 1.0,
                     "network_mean_speed_mps": 18.0 if seed < 2 else 19.0,
                     "network_collisions": int(seed == 0)})  # fmt: skip
    return pd.DataFrame(rows)


def test_penetration_is_compared_on_the_same_seeds():
    from sumo_apf.stats import network_figures, paired_penetration

    table = _penetration_table()
    paired = paired_penetration(table)
    row = paired.loc[0.5]
    assert row["pairs"] == 3 and row["vs"] == 0.0
    assert row["d_ssm_min_ttc_s"] == pytest.approx(1.0)
    assert row["d_ssm_min_ttc_s_lo"] == pytest.approx(1.0)  # every pair +1: a point
    d = 3.6 * np.array([-2.0, -2.0, -1.0])
    assert row["d_net_kmh"] == pytest.approx(d.mean())
    assert (row["d_net_kmh_lo"], row["d_net_kmh_hi"]) == pytest.approx(t_interval(d))
    assert row["d_net_collision_rate"] == pytest.approx(1 / 3)
    figures = network_figures(table[table["penetration"] == 0.5])
    assert figures["net_collision_rate"] == pytest.approx(1 / 3)
    assert (figures["net_collision_lo"], figures["net_collision_hi"]) == pytest.approx(wilson(1, 3))
    assert figures["net_kmh"] == pytest.approx(3.6 * (18 + 18 + 19) / 3)
    assert figures["ssm_min_ttc_q50"] == pytest.approx(3.0)
    assert paired_penetration(table[table["penetration"] == 0.0]).empty


def test_batch_table_gives_the_share_of_runs_with_a_contact_of_the_egos_fault():
    """4 complete runs: two with contacts, one of them the ego's: a collision rate of 1/2
    and an at-fault rate of 1/4 with its Wilson interval; a table from before the column
    (no ``at_fault_collisions``) reads NaN, not 0."""
    from sumo_apf.stats import batch_table

    base = {"planner": "apf", "status": "complete", "min_ttc_s": 5.0, "tet_s": 0.0,
            "tit_s2": 0.0, "distance_m": 1000.0, "mean_speed_mps": 20.0, "lane_changes": 1}
    rows = [{**base, "collisions": c, "at_fault_collisions": f}
            for c, f in ((0, 0), (2, 1), (1, 0), (0, 0))]  # fmt: skip
    row = batch_table(pd.DataFrame(rows), ["planner"]).loc["apf"]
    assert row["collision_rate"] == pytest.approx(0.5)
    assert row["at_fault_rate"] == pytest.approx(0.25)
    assert (row["at_fault_lo"], row["at_fault_hi"]) == pytest.approx(wilson(1, 4))
    old = batch_table(pd.DataFrame(rows).drop(columns="at_fault_collisions"), ["planner"])
    assert math.isnan(old.loc["apf", "at_fault_rate"])
