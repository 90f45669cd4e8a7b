"""Oriented vehicle footprints and their overlap (separating-axis test), vectorised."""

from __future__ import annotations

import numpy as np


def corners(x, y, yaw, length, width) -> np.ndarray:
    """[m] (…, 4, 2) corners of rectangles centred at (x, y) with heading yaw [rad]."""
    x, y, yaw, length, width = np.broadcast_arrays(*map(np.asarray, (x, y, yaw, length, width)))
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * length, 0.5 * width
    local = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]], dtype=float)
    dx = local[:, 0] * hl[..., None]
    dy = local[:, 1] * hw[..., None]
    px = x[..., None] + c[..., None] * dx - s[..., None] * dy
    py = y[..., None] + s[..., None] * dx + c[..., None] * dy
    return np.stack([px, py], axis=-1)


def overlaps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether rectangle(s) ``a`` (…, 4, 2) and ``b`` (…, 4, 2) overlap (touching counts)."""
    a, b = np.broadcast_arrays(a, b)
    axes = separating_axes(a, b)
    (a_lo, a_hi), (b_lo, b_hi) = spans(axes, a), spans(axes, b)
    return ~np.any((a_hi < b_lo) | (b_hi < a_lo), axis=-1)


def separating_axes(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(…, 4, 2) the normals of two edges of each rectangle, the axes that can separate
    them."""
    edges = np.concatenate([a[..., 1:3, :] - a[..., 0:2, :], b[..., 1:3, :] - b[..., 0:2, :]], -2)
    return np.stack([-edges[..., 1], edges[..., 0]], axis=-1)


def spans(axes: np.ndarray, box: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi), each (…, 4): the box's corners projected on each axis, their least and
    greatest. Corner by corner in arrays of pairs (a batched matmul and reductions over
    axes of 4 cost ~4x as much on a run's (tick, neighbour) pairs)."""
    ax, ay = axes[..., 0], axes[..., 1]
    p = [ax * box[..., j, None, 0] + ay * box[..., j, None, 1] for j in range(4)]
    return (np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3])),
            np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3])))  # fmt: skip
