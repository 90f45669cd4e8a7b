"""The projection's fast code (complex numbers, plain floats for a few points) against
plain numpy of the same algorithm: the nearest table point, one step along its tangent,
Newton's method. Equal to rounding (numpy's complex products are fused), and the
iterations stop on the same test, so within a nanometre."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_apf.geometry import PLAIN_FLOAT_MAX
from sumo_apf.geometry import refline as R  # noqa: N812 (short name for many uses)


def _reference_all(curve, u):
    i = np.clip(np.searchsorted(curve.breaks, u, side="right") - 1, 0, curve.c.shape[1] - 1)
    t = (np.asarray(u) - curve.breaks[i])[..., None]
    c3, c2, c1, c0 = curve.c[0, i], curve.c[1, i], curve.c[2, i], curve.c[3, i]
    return (((c3 * t + c2) * t + c1) * t + c0, (3.0 * c3 * t + 2.0 * c2) * t + c1,
            6.0 * c3 * t + 2.0 * c2)  # fmt: skip


_NM = 1e-9  # [m]


def _close(got, want):
    np.testing.assert_allclose(got, want, rtol=0.0, atol=_NM)


def _reference_seed(line, p, k, lo, hi):
    t = line._curve(line._s_table[k], 1)
    t = t / np.hypot(t[..., 0], t[..., 1])[..., None]
    along = np.sum((p - line._table_xy[k]) * t, axis=-1)
    return np.clip(line._s_table[k] + np.clip(along, -R._TABLE_SPACING, R._TABLE_SPACING),
                   lo, hi)  # fmt: skip


def _reference_newton(line, p, k, lo, hi):
    s = _reference_seed(line, p, k, lo, hi)
    for _ in range(R._NEWTON_ITERATIONS):
        c, d1, d2 = _reference_all(line._curve, s)
        diff = c - p
        g = np.sum(diff * d1, axis=-1)
        dg = np.sum(d1 * d1, axis=-1) + np.sum(diff * d2, axis=-1)
        step = np.where(dg > 1e-9, g / np.where(dg > 1e-9, dg, 1.0), 0.0)
        s = np.clip(s - np.clip(step, -R._TABLE_SPACING, R._TABLE_SPACING), lo, hi)
        if np.all(np.abs(step) < R._NEWTON_TOLERANCE):
            break
    diff = p - line._curve(s, 0)
    t = line._curve(s, 1)
    return s, (t[..., 0] * diff[..., 1] - t[..., 1] * diff[..., 0]) / np.hypot(t[..., 0], t[..., 1])


def _reference_window(line, x, y, s_lo, s_hi):
    px, py, lo, hi = np.broadcast_arrays(*(np.asarray(a, float) for a in (x, y, s_lo, s_hi)))
    lo, hi = np.clip(lo, 0.0, line.length), np.clip(hi, 0.0, line.length)
    i0 = np.floor(lo / R._TABLE_SPACING).astype(int)
    i1 = np.maximum(np.ceil(hi / R._TABLE_SPACING).astype(int), i0)
    width = int(np.max(i1 - i0, initial=0)) + 1
    idx = np.minimum(np.minimum(i0[..., None] + np.arange(width), i1[..., None]),
                     len(line._s_table) - 1)  # fmt: skip
    cand = line._table_xy[idx]
    dist = (cand[..., 0] - px[..., None]) ** 2 + (cand[..., 1] - py[..., None]) ** 2
    k = np.take_along_axis(idx, np.argmin(dist, -1)[..., None], -1)[..., 0]
    return _reference_newton(line, np.stack([px, py], axis=-1), k, lo, hi)


def _random_line(rng) -> R.ReferenceLine:
    heading = np.cumsum(rng.normal(0.0, 0.25, 40))
    pts = np.cumsum(np.stack([np.cos(heading), np.sin(heading)], -1) * 8.0, axis=0)
    return R.ReferenceLine(pts, position_noise=float(rng.choice([0.0, 0.003])))


@pytest.mark.parametrize("seed", range(15))
def test_projection_is_the_reference(seed):
    rng = np.random.default_rng(seed)
    line = _random_line(rng)
    n = int(rng.integers(1, 80))
    s_true = rng.uniform(-20.0, line.length + 20.0, n)  # beyond both ends too
    x, y = line.to_cartesian(np.clip(s_true, 0, line.length), rng.uniform(-8, 8, n))
    u = rng.uniform(-5.0, line.length + 5.0, (n, 3))
    for got, want in zip(line._curve.all(u), _reference_all(line._curve, u), strict=True):
        np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(line._curve.derivative(u), _reference_all(line._curve, u)[1])
    lo, hi = s_true - rng.uniform(0, 20, n), s_true + rng.uniform(-5, 20, n)  # hi < lo too
    for got, want in zip(line.to_frenet_window(x, y, lo, hi),
                         _reference_window(line, x, y, lo, hi), strict=True):  # fmt: skip
        _close(got, want)
    _, idx = line._tree.query(np.stack([x, y], -1))
    p = np.stack([x, y], -1)
    for got, want in zip(line.to_frenet(x, y),
                         _reference_newton(line, p, idx, 0.0, line.length),
                         strict=True):  # fmt: skip
        _close(got, want)
    sw, dw = line.to_frenet_window(x.reshape(-1, 1), y.reshape(-1, 1), lo[:, None], hi[:, None])
    assert sw.shape == (n, 1) and dw.shape == (n, 1)


@pytest.mark.parametrize("seed", range(30))
def test_few_points_plain_float_path_is_the_reference(seed):
    """Up to geometry.PLAIN_FLOAT_MAX points take the plain-float Newton loop (the windowed
    projection and the whole-line one): the same values."""
    rng = np.random.default_rng(100 + seed)
    line = _random_line(rng)
    n = int(rng.integers(0, PLAIN_FLOAT_MAX + 1))
    s_true = rng.uniform(-20.0, line.length + 20.0, n)
    x, y = line.to_cartesian(np.clip(s_true, 0, line.length), rng.uniform(-8, 8, n))
    lo, hi = s_true - rng.uniform(0, 20, n), s_true + rng.uniform(-5, 20, n)  # hi < lo too
    for got, want in zip(line.to_frenet_window(x, y, lo, hi),
                         _reference_window(line, x, y, lo, hi), strict=True):  # fmt: skip
        assert got.dtype == want.dtype and got.shape == want.shape
        _close(got, want)
    p = np.stack([x, y], -1)
    _, idx = line._tree.query(p)
    for got, want in zip(line.to_frenet(x, y),
                         _reference_newton(line, p, idx, 0.0, line.length),
                         strict=True):  # fmt: skip
        assert got.dtype == want.dtype and got.shape == want.shape
        _close(got, want)
    if n:  # scalars and broadcasting through the same path
        got = line.to_frenet_window(x[0], y[0], lo[0], hi)
        want = _reference_window(line, x[0], y[0], lo[0], hi)
        for g, w in zip(got, want, strict=True):
            _close(g, w)


def _laps(n_laps: int = 6, radius: float = 60.0, gap: float = 0.2) -> R.ReferenceLine:
    """A ring driven ``n_laps`` times, each lap ``gap`` outside the last: the rows of
    the other laps are nearer to a point off its own lap than any row of its own."""
    a = np.linspace(0.0, 2.0 * np.pi * n_laps, 300 * n_laps)
    r = radius + gap * a / (2.0 * np.pi)
    return R.ReferenceLine(np.column_stack([r * np.cos(a), r * np.sin(a)]))


@pytest.mark.parametrize("seed", range(6))
def test_wide_windows_of_many_points_find_the_reference_rows(seed, monkeypatch):
    """Windows of hundreds of rows for hundreds of points (a route's lane shapes) take
    the KD-tree's nearest rows, the row scan where those are all outside the window:
    the same projection as scanning every row of every window."""
    rng = np.random.default_rng(200 + seed)
    laps = seed % 2 == 0
    line = _laps() if laps else _random_line(rng)
    n = int(rng.integers(R._WIDE_WINDOW + 1, 400))
    s_true = rng.uniform(0.0, line.length, n)
    x, y = line.to_cartesian(s_true, rng.uniform(-1, 1, n) if laps else rng.uniform(-3, 3, n))
    # a lap's window: its own lap only (the other laps' rows there lie elsewhere)
    half = 0.45 * line.length / 6 if laps else float(rng.uniform(R._WIDE_WINDOW, line.length))
    lo, hi = s_true - half, s_true + half
    assert np.max(np.ceil(hi) - np.floor(lo)) > R._WIDE_WINDOW
    scanned = []
    scan = R.ReferenceLine._nearest_rows_scanned
    monkeypatch.setattr(
        R.ReferenceLine,
        "_nearest_rows_scanned",
        lambda self, px, *a: scanned.append(len(px)) or scan(self, px, *a),
    )
    got = line.to_frenet_window(x, y, lo, hi)
    for g, want in zip(got, _reference_window(line, x, y, lo, hi), strict=True):
        _close(g, want)
    if laps:  # each point on its own lap, though other laps' rows are nearer to many
        np.testing.assert_allclose(got[0], s_true, atol=1e-6)
        assert 0 < sum(scanned) < n


@pytest.mark.parametrize("n", [2, 3, 4, 5, 9, 200])
def test_the_interpolating_spline_is_scipys_cubic_spline(n):
    """Not-a-knot ends, every coefficient the same float as scipy's ``CubicSpline``
    (which the package no longer imports: see the next test)."""
    from scipy.interpolate import CubicSpline

    rng = np.random.default_rng(n)
    x = np.cumsum(rng.uniform(0.05, 4.0, n))
    y = rng.normal(0.0, 30.0, (n, 2)) + [512_345.0, 5_804_321.0]
    c, breaks = R._not_a_knot(x, y)
    want = CubicSpline(x, y, axis=0)
    np.testing.assert_array_equal(c, want.c)
    np.testing.assert_array_equal(breaks, want.x)


def test_a_route_line_does_not_import_scipy_interpolate(imports_of):
    """Its import (scipy.optimize, scipy.special with it) was ~0.2 s of every start."""
    code = ("import numpy as np; from sumo_apf.geometry.refline import ReferenceLine; "
            "a = np.linspace(0, 3, 400); ReferenceLine(np.column_stack([50 * np.cos(a), "
            "50 * np.sin(a)]))")  # fmt: skip
    assert "scipy.interpolate" not in imports_of(code)
