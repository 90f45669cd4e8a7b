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

import clarabel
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


def smooth_polyline(
    points: np.ndarray, bound: float | np.ndarray, max_curvature: float = np.inf
) -> np.ndarray:
    """``points`` (N, 2), evenly spaced, each moved by at most ``bound`` [m] (one value,
    or one per point) per axis so that the third differences are as small as possible.

    ``max_curvature`` [1/m]: where the result bends tighter (|second difference| above
    kappa h^2), it is solved again with that bound on those stretches (second-order
    cones), as far as the box allows: SUMO's urban turns bend at about a car's tightest
    radius, and a path there must stay within what the steering can do.
    """
    raw = np.asarray(points, float)
    n = len(raw)
    bound = np.broadcast_to(np.asarray(bound, float), (n,))
    if n < 5 or np.all(bound <= 0.0):
        return raw.copy()
    r = raw.T.reshape(-1)  # x then y
    box = np.tile(bound, 2)
    D = _difference(n, 3)
    H = (D.T @ D + _DEVIATION_WEIGHT * sp.eye(n)).tocsc()
    P = sp.block_diag([H, H], format="csc")
    eye = sp.eye(2 * n, format="csc")
    A = sp.vstack([eye, -eye], format="csc")
    res = PersistentQp(P, A).solve(-_DEVIATION_WEIGHT * r, np.concatenate([r + box, box - r]))
    if not res.ok:
        raise GeometryError(f"road smoothing failed ({res.status})")
    out = np.clip(res.x, r - box, r + box).reshape(2, n).T
    h = float(np.mean(np.hypot(*np.diff(raw, axis=0).T)))
    limit = max_curvature * h * h
    bend = np.hypot(*np.diff(out, 2, axis=0).T)  # |second difference| at points 1..n-2
    tight = np.flatnonzero(bend > limit) + 1
    if not np.isfinite(limit) or not tight.size:
        return out
    near = np.zeros(n, dtype=bool)
    for i in tight:  # the bend and its run-in: the curvature must fall off around it
        near[max(i - _BEND_MARGIN, 1) : min(i + _BEND_MARGIN, n - 2) + 1] = True
    idx = np.flatnonzero(near)
    # The box lets points slide along the line too: bunched on a bend's inside, the same
    # second difference is a tighter curvature. Tighten the bound until the true one holds.
    for _ in range(_CURVATURE_PASSES):
        bounded = _curvature_bounded(P, A, r, box, idx, n, limit)
        if bounded is None:
            return out
        out = bounded
        worst = float(np.max(_curvature(out)[idx - 1]))
        if worst <= max_curvature * 1.01:
            break
        limit *= max_curvature / worst
    return out


def _curvature(p: np.ndarray) -> np.ndarray:
    """[1/m] discrete curvature at points 1..n-2: |second difference| / spacing^2."""
    h = np.hypot(*np.diff(p, axis=0).T)
    return np.hypot(*np.diff(p, 2, axis=0).T) / np.maximum(h[:-1] * h[1:], 1e-12)


_BEND_MARGIN = 15  # [-] points either side of a too-tight point that get the bound too
_CURVATURE_PASSES = 4  # [-] solves at most; the second usually holds within 1 %


def _difference(n: int, order: int) -> sp.csr_matrix:
    D = sp.eye(n, format="csr")
    for _ in range(order):
        D = D[1:] - D[:-1]
    return D


def _curvature_bounded(P, A, r, box, idx, n, limit) -> np.ndarray | None:
    """The smoothing QP with ||second difference|| <= ``limit`` at points ``idx``; None
    when the box does not allow it (the unbounded result is kept)."""
    D2 = _difference(n, 2)[idx - 1]  # row i-1 of D2 is the second difference at point i
    zero = sp.csr_matrix(D2.shape)
    m = len(idx)
    # each cone: (limit, D2x_i, D2y_i); rows interleaved so cone k is rows 3k..3k+2
    rows = sp.vstack([sp.csr_matrix((m, 2 * n)), -sp.hstack([D2, zero]), -sp.hstack([zero, D2])])
    order = np.arange(3 * m).reshape(3, m).T.reshape(-1)
    cones_A = rows.tocsr()[order]
    cones_b = np.zeros(3 * m)
    cones_b[0::3] = limit
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    solver = clarabel.DefaultSolver(
        sp.triu(P, format="csc"),
        -_DEVIATION_WEIGHT * r,
        sp.vstack([A, cones_A], format="csc"),
        np.concatenate([r + box, box - r, cones_b]),
        [clarabel.NonnegativeConeT(A.shape[0])] + [clarabel.SecondOrderConeT(3)] * m,
        settings,
    )
    sol = solver.solve()
    if str(sol.status) not in ("Solved", "AlmostSolved"):
        return None
    x = np.asarray(sol.x)
    return np.clip(x, r - box, r + box).reshape(2, n).T
