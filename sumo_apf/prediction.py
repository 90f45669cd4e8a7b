"""Prediction matrices of linear discrete-time models, for the condensed MPCs.

For x_{k+1} = A x_k + B u_k with the input held after N_c moves (u_k = u_{min(k,
N_c-1)}, the paper's MPC convention) every predicted output is affine in the moves.
Both helpers are batched products and index arrays: no loop over the horizon.
"""

from __future__ import annotations

import numpy as np


def matrix_powers(M: np.ndarray, n: int) -> np.ndarray:
    """(n + 1, k, k) stack of M^0 .. M^n by doubling: M^(m+1..2m) = M^(1..m) M^m, so
    ceil(log2 n) batched products instead of n sequential ones."""
    out = np.empty((n + 1,) + M.shape)
    out[0] = np.eye(M.shape[0])
    if n >= 1:
        out[1] = M
    m = 1
    while m < n:
        k = min(m, n - m)
        out[m + 1 : m + 1 + k] = out[1 : 1 + k] @ out[m]
        m += k
    return out


def held_input_response(pulse: np.ndarray, n_moves: int) -> np.ndarray:
    """(N, r, n_moves * p) response of the outputs at steps 1..N to each of ``n_moves``
    moves of a p-dimensional input, the last one held to the end of the horizon.

    ``pulse`` (N, r, p) is the pulse response, pulse[m] = C A^m B. The output at step
    k answers move j < n_moves - 1 through pulse[k - 1 - j] (nothing before it) and
    the held last move through pulse[0] + .. + pulse[k - n_moves]. Columns are ordered
    move by move, so with n_moves = N and B = I this is the map of a disturbance
    sequence w_0 .. w_{N-1}, flattened row by row.
    """
    n, r, p = pulse.shape
    k = np.arange(1, n + 1)
    out = np.zeros((n, r, n_moves, p))
    lag = k[:, None] - 1 - np.arange(n_moves - 1)[None, :]  # (N, n_moves - 1)
    out[:, :, :-1, :] = np.where(
        (lag >= 0)[:, None, :, None], pulse[np.maximum(lag, 0)].transpose(0, 2, 1, 3), 0.0
    )
    held = k - n_moves
    out[:, :, -1, :] = np.where(
        (held >= 0)[:, None, None], np.cumsum(pulse, axis=0)[np.maximum(held, 0)], 0.0
    )
    return out.reshape(n, r, n_moves * p)
