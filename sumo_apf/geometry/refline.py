"""Reference line and Frenet frame (paper eqs 1-4).

The reference line is the centreline of the reference lane as arc-length cubic
splines x_c(s), y_c(s). Frenet coordinates: s = arc length of the closest point,
d = signed normal offset, positive to the left:

    x = x_c(s) - d sin(theta),  y = y_c(s) + d cos(theta),  theta = atan2(y_c', x_c').
"""

from __future__ import annotations

import math
from bisect import bisect_right

import numpy as np
from scipy.linalg import solve, solve_banded
from scipy.spatial import cKDTree

from sumo_apf.errors import GeometryError
from sumo_apf.geometry import PLAIN_FLOAT_MAX, clamp

_MIN_POINT_SPACING = 0.05  # [m] closer waypoints are duplicates (SUMO joins lanes end to start)
_LONG_SEGMENT = 10.0  # [m] segments longer than this are straight road: densify them
_MAX_KNOT_SPACING = 2.0  # [m] knot spacing on such segments, so the spline does not overshoot
_TABLE_SPACING = 1.0  # [m] spacing of the lookup table that seeds the projection
# [rows] windows wider than this, for as many points, ask the KD-tree for _TREE_ROWS first
_WIDE_WINDOW, _TREE_ROWS = 64, 8
_NEWTON_ITERATIONS = 8  # at most; from a seed within half a table step 3 usually suffice
_NEWTON_TOLERANCE = 1e-9  # [m] stop when every Newton step is smaller
_REPARAM_ITERATIONS = 3  # chord -> arc-length parameter; 3 passes give |c'| = 1 to ~1e-9
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(8)


def _clamp(x: float, lo: float, hi: float) -> float:
    """``min(max(x, lo), hi)`` of floats, NaN included, without the two calls."""
    x = lo if lo > x else x
    return hi if hi < x else x


def _dedupe(points: np.ndarray) -> np.ndarray:
    """The points, each closer than _MIN_POINT_SPACING to the last one kept dropped."""
    if np.hypot(*np.diff(points, axis=0).T).min(initial=np.inf) >= _MIN_POINT_SPACING:
        return points  # the usual case (a resampled chain): the loop would keep them all
    keep = [0]
    for i in range(1, len(points)):
        if np.hypot(*(points[i] - points[keep[-1]])) >= _MIN_POINT_SPACING:
            keep.append(i)
    return points[keep]


def _densify(points: np.ndarray) -> np.ndarray:
    """Insert points on segments longer than _LONG_SEGMENT (original points kept).

    SUMO shapes mix 300 m straight segments with sub-metre curve points; a cubic spline
    through such uneven knots overshoots wildly. Only long segments are split: points
    inserted on the short chords of a curve would make the spline follow the polygon.
    """
    seg = np.hypot(*np.diff(points, axis=0).T)
    n = np.where(seg > _LONG_SEGMENT, np.ceil(seg / _MAX_KNOT_SPACING).astype(int), 1)
    # each segment's 0, 1/k, ..., (k - 1)/k, as the integers i / k
    i = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
    frac = i / np.repeat(n, n)
    start = np.repeat(points[:-1], n, axis=0)
    step = np.repeat(np.diff(points, axis=0), n, axis=0)
    return np.vstack([start + frac[:, None] * step, points[-1:]])


class _PiecewiseCubic:
    """x(u), y(u) as cubic pieces; evaluates position and derivatives in one pass.

    Faster than scipy's spline objects for the many small queries of a simulation tick.
    """

    def __init__(self, c: np.ndarray, breaks: np.ndarray) -> None:
        self.breaks = breaks
        self.c = c  # (4, pieces, 2), highest power first
        # Plain-float copies for the scalar fast path (one point: no numpy overhead).
        self._breaks_list = self.breaks.tolist()
        self._n_pieces = self.c.shape[1]
        self._coef = np.moveaxis(self.c, 0, -1).reshape(self._n_pieces, 8).tolist()
        # For ``all``: one gather per call. Searching the interior breaks gives the
        # clipped piece index directly; the derivative factors are products the
        # expressions below would form anyway (3 c3, 2 c2, 6 c3: the same floats).
        self._interior = self.breaks[1:-1]
        c3, c2, c1, c0 = self.c
        self._table = np.stack([c3, c2, c1, c0, 3.0 * c3, 2.0 * c2, 6.0 * c3], axis=1)
        self._d_table = np.ascontiguousarray(self._table[:, [4, 5, 2]])  # ``derivative``'s
        # the same as complex numbers x + iy, one row per factor: the projection's Newton
        # loop on points as complex numbers takes half the numpy calls of x and y apart
        z = self._table[..., 0] + 1j * self._table[..., 1]
        self._ztable = np.ascontiguousarray(z.T)  # (7, pieces)

    def piece(self, u: float) -> tuple[float, list[float]]:
        """(u - break, [c3x, c2x, c1x, c0x, c3y, ...]) of the piece holding scalar u."""
        # searched among the interior breaks: the clipped piece index directly
        i = bisect_right(self._breaks_list, u, 1, self._n_pieces) - 1
        return u - self._breaks_list[i], self._coef[i]

    def all_scalar(self, u: float) -> tuple[float, float, float, float, float, float]:
        """(x, y, x', y', x'', y'') at scalar u, in plain floats."""
        # piece() inlined: this runs a few times per neighbour and Newton step
        breaks = self._breaks_list
        i = bisect_right(breaks, u, 1, self._n_pieces) - 1
        t = u - breaks[i]
        a3, a2, a1, a0, b3, b2, b1, b0 = self._coef[i]
        return (
            ((a3 * t + a2) * t + a1) * t + a0,
            ((b3 * t + b2) * t + b1) * t + b0,
            (3.0 * a3 * t + 2.0 * a2) * t + a1,
            (3.0 * b3 * t + 2.0 * b2) * t + b1,
            6.0 * a3 * t + 2.0 * a2,
            6.0 * b3 * t + 2.0 * b2,
        )

    def __call__(self, u, nu: int = 0) -> np.ndarray:
        i = clamp(np.searchsorted(self.breaks, u, side="right") - 1, 0, self.c.shape[1] - 1)
        t = (np.asarray(u) - self.breaks[i])[..., None]
        c3, c2, c1, c0 = self.c[0, i], self.c[1, i], self.c[2, i], self.c[3, i]
        if nu == 0:
            return ((c3 * t + c2) * t + c1) * t + c0
        if nu == 1:
            return (3.0 * c3 * t + 2.0 * c2) * t + c1
        return 6.0 * c3 * t + 2.0 * c2

    def derivative(self, u: np.ndarray) -> np.ndarray:
        """``__call__(u, 1)``, the same floats, from one gather of the three factors it
        needs (np.take along the pieces: ~5x a fancy index on a long road's lengths)."""
        i = np.searchsorted(self._interior, u, side="right")
        t = (np.asarray(u) - np.take(self.breaks, i))[..., None]
        g = np.take(self._d_table, i, axis=0)
        return (g[..., 0, :] * t + g[..., 1, :]) * t + g[..., 2, :]

    def position_tangent(self, u) -> tuple[np.ndarray, np.ndarray]:
        """Position and first derivative at u: ``all``'s one search and gather, without
        the second derivative (``__call__``'s arithmetic)."""
        i = np.searchsorted(self._interior, u, side="right")
        t = (np.asarray(u) - self.breaks[i])[..., None]
        g = self._table[i]
        c3, c2, c1 = g[..., 0, :], g[..., 1, :], g[..., 2, :]
        return ((c3 * t + c2) * t + c1) * t + g[..., 3, :], (
            g[..., 4, :] * t + g[..., 5, :]
        ) * t + c1

    def all_complex(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``all`` of a 1-D u as complex numbers x + iy (rounding may differ in the
        last bit: numpy's complex products are fused)."""
        i = np.searchsorted(self._interior, u, side="right")
        t = u - self.breaks[i]
        c3, c2, c1, c0, c3x3, c2x2, c3x6 = self._ztable[:, i]
        return ((c3 * t + c2) * t + c1) * t + c0, (c3x3 * t + c2x2) * t + c1, c3x6 * t + c2x2

    def derivative_complex(self, u: np.ndarray) -> np.ndarray:
        """``all_complex``'s first derivative alone."""
        i = np.searchsorted(self._interior, u, side="right")
        t = u - self.breaks[i]
        table = self._ztable
        return (table[4, i] * t + table[5, i]) * t + table[2, i]

    def all(self, u) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position, first and second derivative at u (``__call__``'s arithmetic)."""
        i = np.searchsorted(self._interior, u, side="right")
        t = (np.asarray(u) - self.breaks[i])[..., None]
        g = self._table[i]
        c3, c2, c1, c0 = g[..., 0, :], g[..., 1, :], g[..., 2, :], g[..., 3, :]
        c2x2 = g[..., 5, :]
        return (
            ((c3 * t + c2) * t + c1) * t + c0,
            (g[..., 4, :] * t + c2x2) * t + c1,
            g[..., 6, :] * t + c2x2,
        )


_MIN_SMOOTHING_POINTS = 5  # FITPACK's cubic smoothing needs more points than coefficients


def _fit(u: np.ndarray, pts: np.ndarray, noise: float) -> _PiecewiseCubic:
    """Interpolating spline through the points, or smoothing within ``noise``."""
    if noise <= 0.0 or len(u) < _MIN_SMOOTHING_POINTS:  # too few points to smooth
        return _PiecewiseCubic(*_not_a_knot(u, pts))
    # scipy.interpolate only here: its import (with scipy.optimize and scipy.special) is
    # ~0.2 s of a process start, and routes come smoothed already (noise 0)
    from scipy.interpolate import PPoly, make_splprep

    # FITPACK keeps sum of squared residuals <= s; 2 n sigma^2 removes the rounding noise
    # (curvature within ~1 %) while every point stays within a few sigma of its input.
    spl, _ = make_splprep(pts.T, u=u, s=2.0 * len(u) * noise**2)
    polys = [PPoly.from_spline((spl.t, spl.c[:, j], spl.k)) for j in range(2)]
    return _PiecewiseCubic(np.stack([p.c for p in polys], axis=-1), polys[0].x)


def _not_a_knot(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(c (4, pieces, 2), breaks): the cubic spline through points ``y`` (n, 2) at
    increasing ``x`` with not-a-knot ends, by scipy's ``CubicSpline`` arithmetic (the same
    floats: the slopes from one tridiagonal solve, n = 3 a parabola)."""
    n = len(x)
    dx = np.diff(x)
    dxr = dx[:, None]
    slope = np.diff(y, axis=0) / dxr
    if n == 2:
        s = np.vstack([slope, slope])
    elif n == 3:  # both ends' conditions are one: the parabola through the points
        A = np.array([[1.0, 1.0, 0.0], [dx[1], 2 * (dx[0] + dx[1]), dx[0]], [0.0, 1.0, 1.0]])
        b = np.stack([2 * slope[0], 3 * (dxr[0] * slope[1] + dxr[1] * slope[0]), 2 * slope[1]])
        s = solve(A, b, overwrite_a=True, overwrite_b=True, check_finite=False)
    else:
        A = np.zeros((3, n))  # banded: upper, main and lower diagonals
        b = np.empty((n, 2))
        A[1, 1:-1] = 2 * (dx[:-1] + dx[1:])
        A[0, 2:] = dx[:-1]
        A[-1, :-2] = dx[1:]
        b[1:-1] = 3 * (dxr[1:] * slope[:-1] + dxr[:-1] * slope[1:])
        A[1, 0] = dx[1]
        A[0, 1] = d = x[2] - x[0]
        b[0] = ((dxr[0] + 2 * d) * dxr[1] * slope[0] + dxr[0] ** 2 * slope[1]) / d
        A[1, -1] = dx[-2]
        A[-1, -2] = d = x[-1] - x[-3]
        b[-1] = (dxr[-1] ** 2 * slope[-2] + (2 * d + dxr[-1]) * dxr[-2] * slope[-1]) / d
        s = solve_banded((1, 1), A, b, overwrite_ab=True, overwrite_b=True, check_finite=False)
    t = (s[:-1] + s[1:] - 2 * slope) / dxr
    return np.stack([t / dxr, (slope - s[:-1]) / dxr - t, s[:-1], y[:-1]]), x


def _segment_lengths(curve, knots: np.ndarray) -> np.ndarray:
    """Arc length of the curve over each knot interval by Gauss-Legendre quadrature."""
    a, b = knots[:-1, None], knots[1:, None]
    u = 0.5 * (b - a) * _GAUSS_NODES[None, :] + 0.5 * (b + a)
    speed = np.hypot(*np.moveaxis(curve.derivative(u), -1, 0))
    return 0.5 * (b - a)[:, 0] * (speed @ _GAUSS_WEIGHTS)


class ReferenceLine:
    """Arc-length parameterised centreline with vectorised Frenet transforms.

    ``position_noise`` [m]: the standard deviation of the input points' error. 0 fits an
    interpolating spline through them; SUMO writes coordinates rounded to 0.01 m
    (sigma = 0.01 / sqrt(12)), which an interpolating spline turns into curvature
    noise of tens of percent, so SUMO shapes are fitted with a smoothing spline.
    """

    def __init__(self, points: np.ndarray, position_noise: float = 0.0) -> None:
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or not np.all(np.isfinite(pts)):
            raise GeometryError("reference line needs an (N, 2) array of finite points")
        pts = _dedupe(pts)
        if len(pts) < 2:
            raise GeometryError("reference line needs at least two distinct points")
        pts = _densify(pts)
        if len(pts) == 2:  # a spline needs 3 knots; add the midpoint of a straight segment
            pts = np.array([pts[0], pts.mean(axis=0), pts[1]])
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
        for _ in range(_REPARAM_ITERATIONS):
            curve = _fit(s, pts, position_noise)
            s = np.concatenate([[0.0], np.cumsum(_segment_lengths(curve, s))])
        curve = _fit(s, pts, position_noise)
        self._curve = curve
        self._spline = lambda u: curve(u, 0)
        self._d1 = lambda u: curve(u, 1)
        self._d2 = lambda u: curve(u, 2)
        self.length = float(s[-1])
        n_table = max(int(np.ceil(self.length / _TABLE_SPACING)) + 1, 2)
        self._s_table = np.linspace(0.0, self.length, n_table)
        self._table_xy = self._spline(self._s_table)
        self._table_x, self._table_y = self._table_xy[:, 0].copy(), self._table_xy[:, 1].copy()
        self._table_z = self._table_x + 1j * self._table_y
        # unit tangents there: the seed's first step along the tangent (``_seeded``)
        tangent = self._d1(self._s_table)
        self._table_t = (tangent[:, 0] + 1j * tangent[:, 1]) / np.hypot(*tangent.T)
        self._table_rows = list(zip(self._s_table.tolist(), self._table_x.tolist(),
                                    self._table_y.tolist(), self._table_t.real.tolist(),
                                    self._table_t.imag.tolist(), strict=True))  # fmt: skip
        self._last_row = len(self._s_table) - 1
        self._tree = cKDTree(self._table_xy)

    # ---- scalar fast paths (one point, plain floats; same arithmetic as the arrays')

    def heading_at(self, s: float) -> float:
        """[rad] heading(s) of one s, as a float."""
        _, _, dx, dy, _, _ = self._curve.all_scalar(min(max(s, 0.0), self.length))
        return math.atan2(dy, dx)

    def curvature_at(self, s: float) -> float:
        """[1/m] curvature(s) of one s, as a float."""
        _, _, dx, dy, ddx, ddy = self._curve.all_scalar(min(max(s, 0.0), self.length))
        return (dx * ddy - dy * ddx) / math.hypot(dx, dy) ** 3

    def frenet_near(self, x: float, y: float, s_lo: float, s_hi: float) -> tuple[float, float]:
        """[m] Frenet (s, d) of one world point, s searched only within [s_lo, s_hi].

        The warm-started projection: a caller that knows roughly where the point is (the
        last s plus the distance driven) gets the right branch where the line passes near
        itself (loops, a route that revisits its edges, tight hairpins).
        """
        i0 = max(int(math.floor(s_lo / _TABLE_SPACING)), 0)
        i1 = min(int(math.ceil(s_hi / _TABLE_SPACING)), self._last_row)
        if i1 < i0:
            i0 = i1 = min(max(i0, 0), self._last_row)
        window = self._table_xy[i0 : i1 + 1]
        k = i0 + int(np.argmin((window[:, 0] - x) ** 2 + (window[:, 1] - y) ** 2))
        lo, hi = max(s_lo, 0.0), min(s_hi, self.length)
        x, y = float(x), float(y)
        return self._newton_point(x, y, self._seeded_at(k, x, y, lo, hi), lo, hi)

    def _seeded_at(self, k: int, x: float, y: float, lo: float, hi: float) -> float:
        """``_seeded`` of one point in plain floats."""
        s, cx, cy, tx, ty = self._table_rows[k]
        along = _clamp((x - cx) * tx + (y - cy) * ty, -_TABLE_SPACING, _TABLE_SPACING)
        return _clamp(s + along, lo, hi)

    def _seeded(self, k: np.ndarray, p: np.ndarray, lo, hi) -> np.ndarray:
        """Newton's seed for complex points p nearest to table row k: the table's s plus
        the step along its tangent to p's foot (one Newton step without curvature, from
        the table alone), within [lo, hi]. From the table point itself the loop took one
        step more, at the cost of a spline evaluation."""
        along = ((p - self._table_z[k]) * self._table_t[k].conj()).real
        along = np.minimum(np.maximum(along, -_TABLE_SPACING), _TABLE_SPACING)
        return np.minimum(np.maximum(self._s_table[k] + along, lo), hi)

    def to_frenet_window(self, x, y, s_lo, s_hi) -> tuple[np.ndarray, np.ndarray]:
        """[m] ``to_frenet`` with each point's s searched only within its [s_lo, s_hi]."""
        args = [np.asarray(a, float) for a in (x, y, s_lo, s_hi)]
        shape = args[0].shape
        if any(a.shape != shape for a in args):
            args = np.broadcast_arrays(*args)
            shape = args[0].shape
        px, py, lo, hi = (a.ravel() for a in args)  # 1-D: cheap indexing
        top = self.length
        lo, hi = np.minimum(np.maximum(lo, 0.0), top), np.minimum(np.maximum(hi, 0.0), top)
        i0 = np.floor(lo / _TABLE_SPACING).astype(int)
        i1 = np.maximum(np.ceil(hi / _TABLE_SPACING).astype(int), i0)
        k = self._nearest_rows(px, py, i0, i1)
        if len(k) <= PLAIN_FLOAT_MAX:
            s, d = self._newton_plain(px.tolist(), py.tolist(), k.tolist(), lo.tolist(),
                                      hi.tolist())  # fmt: skip
        else:
            p = px + 1j * py
            s, d = self._newton(p, self._seeded(k, p, lo, hi), lo, hi)
        return s.reshape(shape), d.reshape(shape)

    def _nearest_rows(self, px, py, i0: np.ndarray, i1: np.ndarray) -> np.ndarray:
        """Each point's nearest table row among rows i0..i1 (the scan: the first of
        equals; the tree: either of two at exactly the same distance).

        Every row of every window, as arrays: a route's lane shapes have windows of
        whole edges, thousands of rows for each of thousands of points. Those points ask
        the KD-tree for their nearest rows first; the nearest inside the window is the
        answer where it is nearer than the farthest asked for (so no row left out is
        nearer); the rest are searched row by row."""
        width = int((i1 - i0).max(initial=0)) + 1
        wide = width > _WIDE_WINDOW and len(px) > _WIDE_WINDOW
        if wide and np.isfinite(px).all() and np.isfinite(py).all():  # (the tree: finite)
            dist, near = self._tree.query(np.column_stack([px, py]), k=_TREE_ROWS)
            within = np.where((near >= i0[:, None]) & (near <= i1[:, None]), dist, np.inf)
            pick = within.argmin(axis=1)
            rows = np.arange(len(near))
            k = near[rows, pick]
            rest = ~(within[rows, pick] < dist[:, -1])  # (inf: the tree held fewer rows)
            if rest.any():
                k[rest] = self._nearest_rows_scanned(px[rest], py[rest], i0[rest], i1[rest])
            return k
        return self._nearest_rows_scanned(px, py, i0, i1)

    def _nearest_rows_scanned(self, px, py, i0: np.ndarray, i1: np.ndarray) -> np.ndarray:
        width = int((i1 - i0).max(initial=0)) + 1
        idx = np.minimum(np.minimum(i0[:, None] + np.arange(width), i1[:, None]), self._last_row)
        dist = (self._table_x[idx] - px[:, None]) ** 2 + (self._table_y[idx] - py[:, None]) ** 2
        return idx[np.arange(len(idx)), dist.argmin(-1)]

    def _newton_plain(self, px: list, py: list, k: list, lo: list, hi: list):
        """``_newton`` of a few points seeded at table rows k, in plain floats: the same
        arithmetic (up to the last bit of numpy's complex products), and every point
        iterated as often as the arrays' loop does (until all have converged)."""
        n = len(k)
        seeded_at = self._seeded_at
        s = [seeded_at(*a) for a in zip(k, px, py, lo, hi, strict=True)]
        all_scalar = self._curve.all_scalar
        for _ in range(_NEWTON_ITERATIONS):
            converged = True
            for i in range(n):
                cx, cy, d1x, d1y, d2x, d2y = all_scalar(s[i])
                ex, ey = cx - px[i], cy - py[i]
                g = ex * d1x + ey * d1y
                dg = (d1x * d1x + d1y * d1y) + (ex * d2x + ey * d2y)
                step = g / dg if dg > 1e-9 else 0.0
                s[i] = _clamp(s[i] - _clamp(step, -_TABLE_SPACING, _TABLE_SPACING), lo[i], hi[i])
                if not abs(step) < _NEWTON_TOLERANCE:
                    converged = False
            if converged:
                break
        cross, tx, ty = [0.0] * n, [0.0] * n, [0.0] * n
        for i in range(n):
            cx, cy, tx[i], ty[i], _, _ = all_scalar(s[i])
            cross[i] = tx[i] * (py[i] - cy) - ty[i] * (px[i] - cx)
        # np.hypot, not math.hypot: the two may differ in the last bit
        return np.array(s), np.array(cross) / np.hypot(tx, ty)

    def _newton_point(self, x: float, y: float, s: float, lo: float, hi: float):
        all_scalar = self._curve.all_scalar
        for _ in range(_NEWTON_ITERATIONS):
            cx, cy, d1x, d1y, d2x, d2y = all_scalar(s)
            ex, ey = cx - x, cy - y
            g = ex * d1x + ey * d1y
            dg = (d1x * d1x + d1y * d1y) + (ex * d2x + ey * d2y)
            step = g / dg if dg > 1e-9 else 0.0
            s = _clamp(s - _clamp(step, -_TABLE_SPACING, _TABLE_SPACING), lo, hi)
            if abs(step) < _NEWTON_TOLERANCE:
                break
        cx, cy, tx, ty, _, _ = all_scalar(s)
        ex, ey = x - cx, y - cy
        return s, (tx * ey - ty * ex) / math.hypot(tx, ty)

    def _newton(self, p: np.ndarray, s: np.ndarray, lo, hi) -> tuple[np.ndarray, np.ndarray]:
        """Newton's method on g(s) = (c(s) - p) . c'(s) for 1-D complex points p from s,
        within [lo, hi]: each step at most a table spacing, none where g' <= 1e-9 (past
        the centre of curvature g' changes sign), until every step < _NEWTON_TOLERANCE.
        In complex numbers a . b is Re(a conj(b)), a x b is Im(conj(a) b)."""
        all_complex = self._curve.all_complex
        for _ in range(_NEWTON_ITERATIONS):
            c, d1, d2 = all_complex(s)
            e = c - p
            g = (e * d1.conj()).real
            dg = (d1 * d1.conj()).real + (e * d2.conj()).real
            step = np.divide(g, dg, out=np.zeros_like(g), where=dg > 1e-9)
            clipped = np.minimum(np.maximum(step, -_TABLE_SPACING), _TABLE_SPACING)
            s = np.minimum(np.maximum(s - clipped, lo), hi)
            if (np.abs(step) < _NEWTON_TOLERANCE).all():
                break
        c, t, _ = all_complex(s)
        return s, ((p - c) * t.conj()).imag / np.abs(t)

    def position(self, s: np.ndarray | float) -> np.ndarray:
        """[m] (…, 2) centreline point at arc length s."""
        return self._spline(clamp(s, 0.0, self.length))

    def tangent(self, s: np.ndarray | float) -> np.ndarray:
        """(…, 2) derivative dc/ds (unit length up to the parameterisation error)."""
        return self._d1(clamp(s, 0.0, self.length))

    def relative_heading(self, s: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(cos, sin) of headings ``yaw`` [rad] against the line's at 1-D s [m]."""
        t = self._curve.derivative_complex(np.minimum(np.maximum(s, 0.0), self.length))
        rel = t * np.exp(-1j * yaw) / np.abs(t)
        return rel.real, -rel.imag

    def heading(self, s: np.ndarray | float) -> np.ndarray:
        """[rad] theta(s) = atan2(y_c', x_c'), counter-clockwise from +x."""
        t = self.tangent(s)
        return np.arctan2(t[..., 1], t[..., 0])

    def curvature(self, s: np.ndarray | float) -> np.ndarray:
        """[1/m] signed curvature, positive when the line turns left."""
        sc = clamp(s, 0.0, self.length)
        d1, d2 = self._d1(sc), self._d2(sc)
        cross = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
        return cross / np.hypot(d1[..., 0], d1[..., 1]) ** 3

    def to_cartesian(
        self, s: np.ndarray | float, d: np.ndarray | float
    ) -> tuple[np.ndarray, np.ndarray]:
        """[m] world (x, y) of Frenet (s, d) (eqs 2-3)."""
        # position(s) and heading(s) from one piece search (the same floats)
        c, t = self._curve.position_tangent(clamp(s, 0.0, self.length))
        theta = np.arctan2(t[..., 1], t[..., 0])
        return c[..., 0] - d * np.sin(theta), c[..., 1] + d * np.cos(theta)

    def to_frenet(
        self, x: np.ndarray | float, y: np.ndarray | float
    ) -> tuple[np.ndarray, np.ndarray]:
        """[m] Frenet (s, d) of world points: closest point on the line, signed offset.

        Seeded from a 1 m lookup table, refined by Newton's method on
        g(s) = (c(s) - p) . c'(s) = 0. Points beyond either end get s clamped to it.
        """
        px, py = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        _, k = self._tree.query(np.stack([px, py], axis=-1))
        if px.ndim == 1 and len(px) <= PLAIN_FLOAT_MAX:  # a few vehicles off the corridor
            n = len(px)
            return self._newton_plain(px.tolist(), py.tolist(), k.tolist(), [0.0] * n,
                                      [self.length] * n)  # fmt: skip
        p = (px + 1j * py).ravel()
        s, d = self._newton(p, self._seeded(np.ravel(k), p, 0.0, self.length), 0.0, self.length)
        return s.reshape(px.shape), d.reshape(px.shape)
