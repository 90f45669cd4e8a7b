"""Bounded smoothing of a road polyline (the idea of Apollo's FEM-pos smoother).

SUMO lane shapes are polylines: corners where an OpenStreetMap way bends, kinks where
a merge joins, junction-internal arcs butted onto straights, all rounded to 1 cm. A
spline through them has curvature spikes the tracker cannot follow. Here every point is
moved within a box of ``bound`` around its raw position so that the sum of squared third
differences is least: the curvature varies as smoothly as the box allows, constant
curvature (a circular road) costs nothing and is kept, and a corner is rounded off by
at most ``bound``. One sparse QP per axis pair, solved once per route.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from sumo_apf.errors import GeometryError
from sumo_apf.qp import PersistentQp

# [-] weight of (p - raw)^2 against (third difference)^2 at 1 m spacing: on SUMO ramps and
# 21 deg polyline corners 90 % of points stay within 9 cm, the box binds only at corners;
# a 100 m circle sampled every 2.3 m (SUMO, 1 cm rounding) keeps its curvature within 3 %.
_DEVIATION_WEIGHT = 3e-3


def resample(points: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every ``spacing`` [m] of arc length along a polyline (ends kept) and
    their arc lengths; duplicate points are dropped first."""
    pts = np.asarray(points, float)
    seg = np.hypot(*np.diff(pts, axis=0).T)
    keep = np.concatenate([[True], seg > 1e-6])
    pts = pts[keep]
    if len(pts) < 2:
        raise GeometryError("a road polyline needs at least two distinct points")
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    n = max(int(np.ceil(arc[-1] / spacing)), 1)
    s = np.linspace(0.0, arc[-1], n + 1)
    return np.column_stack([np.interp(s, arc, pts[:, 0]), np.interp(s, arc, pts[:, 1])]), s


def smooth_polyline(points: np.ndarray, bound: float) -> np.ndarray:
    """``points`` (N, 2), evenly spaced, each moved by at most ``bound`` [m] per axis so
    that the third differences are as small as possible."""
    raw = np.asarray(points, float)
    n = len(raw)
    if n < 5 or bound <= 0.0:
        return raw.copy()
    D = sp.eye(n, format="csr")
    for _ in range(3):
        D = D[1:] - D[:-1]
    H = (D.T @ D + _DEVIATION_WEIGHT * sp.eye(n)).tocsc()
    P = sp.block_diag([H, H], format="csc")
    eye = sp.eye(2 * n, format="csc")
    A = sp.vstack([eye, -eye], format="csc")
    r = raw.T.reshape(-1)  # x then y
    qp = PersistentQp(P, A)
    res = qp.solve(-_DEVIATION_WEIGHT * r, np.concatenate([r + bound, bound - r]))
    if not res.ok:
        raise GeometryError(f"road smoothing failed ({res.status})")
    return np.clip(res.x, r - bound, r + bound).reshape(2, n).T
