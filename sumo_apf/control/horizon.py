"""Prediction matrices of linear discrete-time models, for the condensed MPC.

For x_{k+1} = A x_k + B u_k with the input held after N_c moves (u_k = u_{min(k,
N_c-1)}, the paper's MPC convention) every predicted output is affine in the moves.
Both are built without a loop over the horizon.
"""

from __future__ import annotations

import functools

import numpy as np


def matrix_powers(M: np.ndarray, n: int) -> np.ndarray:
    """(n + 1, k, k) stack of M^0 .. M^n by doubling: M^(m+1..2m) = M^(1..m) M^m, so
    ceil(log2 n) products instead of n sequential ones. Each product is one ``np.dot``
    of the stacked powers seen as one (j k, k) matrix: a batched ``matmul`` of small
    matrices costs twice as much."""
    k = M.shape[0]
    out = np.empty((n + 1,) + M.shape)
    out[0] = _identity(k)
    if n >= 1:
        out[1] = M
    rows = out.reshape(-1, k)  # out[j] is rows[j k : (j + 1) k]
    m = 1
    while m < n:
        j = min(m, n - m)
        np.dot(rows[k : k * (1 + j)], out[m], out=rows[k * (m + 1) : k * (m + 1 + j)])
        m += j
    return out


@functools.cache
def _identity(k: int) -> np.ndarray:
    """M^0, built once per size (np.eye costs as much as two of the products)."""
    eye = np.eye(k)
    eye.flags.writeable = False
    return eye


def held_input_map(n: int, n_moves: int) -> np.ndarray:
    """(N, n_moves, N) 0/1 map T from the pulse response to the response to held moves:
    the outputs at step k answer move j through sum_m T[k-1, j, m] pulse[m].

    The output at step k answers move j < n_moves - 1 through pulse[k - 1 - j] (nothing
    before it) and the last move, held to the end of the horizon, through pulse[0] +
    .. + pulse[k - n_moves]. Constant for a horizon: build it once, then each new
    model costs one matrix product.
    """
    k = np.arange(1, n + 1)[:, None, None]
    j = np.arange(n_moves)[None, :, None]
    m = np.arange(n)[None, None, :]
    last = j == n_moves - 1
    return np.where(last, m <= k - n_moves, m == k - 1 - j).astype(float)
