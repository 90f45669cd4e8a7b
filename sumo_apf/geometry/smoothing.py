"""Bounded smoothing of a road polyline (the idea of Apollo's FEM-pos smoother).

SUMO lane shapes are polylines: corners where an OpenStreetMap way bends, kinks where
a merge joins, junction-internal arcs butted onto straights, all rounded to 1 cm. A
spline through them has curvature spikes the tracker cannot follow. Here every point is
moved within a box of ``bound`` around its raw position so that the sum of squared third
differences is least: the curvature varies as smoothly as the box allows, constant
curvature (a circular road) costs nothing and is kept, and a corner is rounded off by
at most ``bound``. One banded QP per axis, solved once per route.
"""

from __future__ import annotations

import math

import clarabel
import numpy as np
import scipy.sparse as sp

from sumo_apf.band_qp import solve_banded_qp, upper_bands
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
    points: np.ndarray,
    bound: float | np.ndarray,
    max_curvature: float = np.inf,
    room: float | np.ndarray | None = None,
) -> np.ndarray:
    """``points`` (N, 2), evenly spaced, each moved by at most ``bound`` [m] (one value,
    or one per point) per axis so that the third differences are as small as possible.

    ``max_curvature`` [1/m]: where the result bends tighter, it is solved again with
    that bound on those stretches (second-order cones on the second differences): SUMO's
    urban turns bend at about a car's tightest radius, and a path there must stay within
    what the steering can do. A bend the box cannot round that far is rounded as far as
    it can.

    ``room`` [m] (one value or one per point, per axis, at least ``bound``): how far the
    points of a bend the box cannot round may move instead. Many of SUMO's junction
    turns are tighter than any car turns: driven as drawn, the car runs wide out of the
    turn into the oncoming lane; the least move that rounds the turn cuts it on the
    inside, clear of the other lanes, and swings out only a little before and after.
    """
    raw = np.asarray(points, float)
    n = len(raw)
    bound = np.broadcast_to(np.asarray(bound, float), (n,))
    if n < 5 or np.all(bound <= 0.0):
        return raw.copy()
    D = _difference(n, 3)
    H = (D.T @ D + _DEVIATION_WEIGHT * sp.eye(n)).tocsc()
    out = raw + np.column_stack([_box_moves(H, D.T @ (D @ raw[:, axis]), bound)
                                 for axis in range(2)])  # fmt: skip
    if not np.isfinite(max_curvature):
        return out
    tight = np.flatnonzero(_curvature(out) > max_curvature) + 1
    if not tight.size:
        return out
    r = raw.T.reshape(-1)  # x then y
    box = np.tile(bound, 2)
    P = sp.block_diag([H, H], format="csc")
    eye = sp.eye(2 * n, format="csc")
    A = sp.vstack([eye, -eye], format="csc")
    h = float(np.mean(np.hypot(*np.diff(raw, axis=0).T)))
    near = np.zeros(n, dtype=bool)
    for i in tight:  # the bend and its run-in: the curvature must fall off around it
        near[max(i - _BEND_MARGIN, 1) : min(i + _BEND_MARGIN, n - 2) + 1] = True
    idx = np.flatnonzero(near)
    out = _bend(P, A, r, box, idx, n, h, max_curvature, out)
    if room is None or _worst_bend(out, idx) <= max_curvature * _CURVATURE_TOLERANCE:
        return out
    wide = bound.copy()  # the bends' stretches widened to their room, the rest as before
    wide[near] = np.maximum(np.broadcast_to(np.asarray(room, float), (n,))[near], bound[near])
    return _bend(P, A, r, np.tile(wide, 2), idx, n, h, max_curvature, out)


def _box_moves(H: sp.csc_matrix, g: np.ndarray, bound: np.ndarray) -> np.ndarray:
    """One axis's moves m = p - raw within +-``bound``: the least 1/2 m'Hm + g'm, where
    g = D3'D3 raw is the objective's gradient at the raw points. In the moves, not the
    coordinates: with coordinates of ~1e3 m in it, clarabel's relative tolerances on
    the objective left corners up to 3.6 cm (an objective 0.5 % over) off the optimum.
    By the banded dual active set (the box binds at a few corners: 2-6 banded solves,
    ~10x faster than clarabel), clarabel where that does not finish."""
    n = g.size
    res = solve_banded_qp(upper_bands(H, 3), g, -bound, bound, np.zeros(n, bool), np.zeros(0),
                          max_iter=_MAX_BAND_SOLVES)  # fmt: skip
    if not res.ok:
        eye = sp.eye(n, format="csc")
        box_rows = sp.vstack([eye, -eye], format="csc")
        res = PersistentQp(H, box_rows).solve(g, np.concatenate([bound, bound]))
    if not res.ok:
        raise GeometryError(f"road smoothing failed ({res.status})")
    return np.clip(res.x, -bound, bound)


def _bend(P, A, r, box, idx, n, h, max_curvature, fallback: np.ndarray) -> np.ndarray:
    """The smoothing with the bends at points ``idx`` bounded at ``max_curvature`` within
    ``box``, or as near it as the box allows; ``fallback`` if the solver fails.

    The box lets points slide along the line too: bunched on a bend's inside, the same
    second difference is a tighter curvature. The bound is tightened until the true one
    holds (within 1 %), or no longer helps (the box binds)."""
    limit = max_curvature * h * h
    best, worst = fallback, math.inf
    for _ in range(_CURVATURE_PASSES):
        bounded = _curvature_bounded(P, A, r, box, idx, n, limit, fallback)
        if bounded is None:
            break
        previous, worst = worst, _worst_bend(bounded, idx)
        if worst >= previous:
            break
        best = bounded
        if worst <= max_curvature * _CURVATURE_TOLERANCE or worst > previous / _CURVATURE_TOLERANCE:
            break
        limit *= max_curvature / worst
    return best


def _worst_bend(p: np.ndarray, idx: np.ndarray) -> float:
    return float(np.max(_curvature(p)[idx - 1]))


def _curvature(p: np.ndarray) -> np.ndarray:
    """[1/m] discrete curvature at points 1..n-2: |second difference| / spacing^2."""
    h = np.hypot(*np.diff(p, axis=0).T)
    return np.hypot(*np.diff(p, 2, axis=0).T) / np.maximum(h[:-1] * h[1:], 1e-12)


# [-] banded solves per axis before clarabel takes over (about one per bound the box
# holds): a solve costs ~1/60 of clarabel's on the same QP, whatever the road's length
_MAX_BAND_SOLVES = 60
_BEND_MARGIN = 15  # [-] points either side of a too-tight point that get the bound too
_CURVATURE_PASSES = 4  # [-] solves at most; the second usually holds within 1 %
_CURVATURE_TOLERANCE = 1.01  # [-] a bend this much over its bound counts as bounded
_MIN_STEP = 0.9  # [-] share of its length a step keeps along its earlier direction
# weights of a bend's excess e over its bound (second difference [m]), w1 e + w2 e^2: the
# linear part an exact penalty, far above the cones' multipliers, so a bend the box
# allows is bounded exactly; the quadratic part spreads what the box cannot take over
# the whole bend instead of leaving it at one point
_EXCESS_WEIGHT = 1e3
_EXCESS_SPREAD = 1e5


def _difference(n: int, order: int) -> sp.csr_matrix:
    D = sp.eye(n, format="csr")
    for _ in range(order):
        D = D[1:] - D[:-1]
    return D


def _curvature_bounded(P, A, r, box, idx, n, limit, ref) -> np.ndarray | None:
    """The smoothing QP with ||second difference|| <= ``limit`` at points ``idx`` where
    the box allows, and as little over it as it allows elsewhere (an exact penalty on
    each excess); None if the solver fails.

    The bound on a second difference is one on the curvature only while the points keep
    their spacing; a wide box would let them bunch on a bend's inside instead of
    rounding it. So each step around the bends keeps at least ``_MIN_STEP`` of its
    length along the direction it has in ``ref`` (an earlier solution, evenly spaced)."""
    D2 = _difference(n, 2)[idx - 1]  # row i-1 of D2 is the second difference at point i
    zero = sp.csr_matrix(D2.shape)
    m = len(idx)
    # variables: x, y, then one excess e_k >= 0 per bounded point
    # each cone: (limit + e_k, D2x_i, D2y_i); rows interleaved so cone k is rows 3k..3k+2
    rows = sp.vstack([sp.hstack([sp.csr_matrix((m, 2 * n)), -sp.eye(m)]),
                      sp.hstack([-D2, zero, sp.csr_matrix((m, m))]),
                      sp.hstack([zero, -D2, sp.csr_matrix((m, m))])])  # fmt: skip
    order = np.arange(3 * m).reshape(3, m).T.reshape(-1)
    cones_A = rows.tocsr()[order]
    cones_b = np.zeros(3 * m)
    cones_b[0::3] = limit
    # steps j -> j + 1 next to a bounded point: -(u_j . (p_{j+1} - p_j)) <= -floor_j
    j = np.union1d(idx - 1, idx)
    step = ref[j + 1] - ref[j]
    length = np.hypot(*step.T)
    u = step / np.maximum(length, 1e-12)[:, None]
    D1 = _difference(n, 1)[j]
    steps_A = -sp.hstack([sp.diags(u[:, 0]) @ D1, sp.diags(u[:, 1]) @ D1,
                          sp.csr_matrix((len(j), m))])  # fmt: skip
    steps_b = -_MIN_STEP * np.minimum(length, float(np.median(length)))
    linear_A = sp.vstack([sp.hstack([A, sp.csr_matrix((A.shape[0], m))]),
                          sp.hstack([sp.csr_matrix((m, 2 * n)), -sp.eye(m)]),
                          steps_A])  # fmt: skip
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    P_all = sp.block_diag([P, _EXCESS_SPREAD * sp.eye(m)], format="csc")
    A_all = sp.vstack([linear_A, cones_A], format="csc")
    # solved in the moves z = x - x0 from the raw points (see ``_box_moves``)
    x0 = np.concatenate([r, np.zeros(m)])
    q = np.concatenate([-_DEVIATION_WEIGHT * r, np.full(m, _EXCESS_WEIGHT)])
    b = np.concatenate([r + box, box - r, np.zeros(m), steps_b, cones_b])
    solver = clarabel.DefaultSolver(
        sp.triu(P_all, format="csc"), q + P_all @ x0, A_all, b - A_all @ x0,
        [clarabel.NonnegativeConeT(linear_A.shape[0])] + [clarabel.SecondOrderConeT(3)] * m,
        settings,
    )  # fmt: skip
    sol = solver.solve()
    if str(sol.status) not in ("Solved", "AlmostSolved"):
        return None
    x = r + np.asarray(sol.x)[: 2 * n]
    return np.clip(x, r - box, r + box).reshape(2, n).T
