"""A Kalman filter per neighbour in the road's Frenet frame (numeric core, no SUMO).

State per track: x = (s, s_dot, s_ddot, d, d_dot) [m, m/s, m/s^2, m, m/s]: constant
acceleration along the road (white jerk of spectral density ``jerk_psd``), constant
velocity across it (white lateral acceleration of density ``lateral_accel_psd``). Along
the road the acceleration is estimated because the planner's car-following QP uses the
leader's; across it a lane change is a short velocity pulse, which a constant-velocity
model follows with less noise than a constant-acceleration one.

Measurements z = (s, s_dot, d, d_dot), each with its own covariance R (``sensing.py``
derives them from the world-frame position, speed and heading with their noise).
Association is by id (SUMO's ids are known). A track is born at its first detection
(the measurement, R, and ``initial_accel_sigma`` for the acceleration) and deleted
after ``max_missed`` SUMO steps in a row without a detection; until then it coasts
(prediction only, its covariance growing). All tracks share one clock: ``update``
predicts every track to the measurement time, then corrects the detected ones (Joseph
form, so P stays symmetric positive definite).

The filter is consistent (NEES in its chi-square band) when the measurement noise is
white, as assumed; Gauss-Markov noise (``perception.correlation_time`` > 0) is
correlated in time, which this filter does not model: its covariance then understates
the error.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

STATE = ("s", "s_dot", "s_ddot", "d", "d_dot")
MEASURED = np.array([0, 1, 3, 4])  # indices of z = (s, s_dot, d, d_dot) in the state
N_STATE = len(STATE)
N_MEAS = len(MEASURED)


@dataclass(frozen=True)
class TrackerParams:
    """The neighbour tracker's tuning (ours, not the paper's; tests/test_tracking.py)."""

    # [m^2/s^5] white-jerk density along s: over 1 s a leader's acceleration drifts by
    # ~2 m/s^2 (1 sigma), enough for a braking onset (SUMO's cars brake at up to 4.5-9)
    jerk_psd: float = 4.0
    # [m^2/s^3] white lateral-acceleration density: ~0.7 m/s lateral speed change in 1 s
    # (1 sigma), a lane change's (peak lateral speed ~1-1.5 m/s over 3-5 s)
    lateral_accel_psd: float = 0.5
    initial_accel_sigma: float = 2.0  # [m/s^2] acceleration uncertainty at a track's birth
    max_missed: int = 10  # [-] SUMO steps in a row without a detection: then deleted


@dataclass(frozen=True)
class Tracks:
    """The tracks at ``t``: ids, states (n, 5) and covariances (n, 5, 5), rows aligned."""

    t: float  # [s]
    ids: tuple[str, ...]
    x: np.ndarray  # (n, 5) in STATE order
    P: np.ndarray  # (n, 5, 5)
    missed: np.ndarray  # (n,) SUMO steps since the last detection (0: detected at t)

    def __len__(self) -> int:
        return len(self.ids)


def transition(dt: float) -> np.ndarray:
    """F of a step of ``dt`` [s]: constant acceleration along s, constant velocity across."""
    F = np.eye(N_STATE)
    F[0, 1], F[0, 2], F[1, 2] = dt, 0.5 * dt * dt, dt
    F[3, 4] = dt
    return F


def process_noise(dt: float, params: TrackerParams) -> np.ndarray:
    """[state units^2] Q of a step of ``dt`` [s]: the exact discretisation of white jerk
    (along s) and of white acceleration (across)."""
    Q = np.zeros((N_STATE, N_STATE))
    Q[:3, :3] = params.jerk_psd * np.array(
        [[dt**5 / 20, dt**4 / 8, dt**3 / 6], [dt**4 / 8, dt**3 / 3, dt**2 / 2],
         [dt**3 / 6, dt**2 / 2, dt]]
    )  # fmt: skip
    Q[3:, 3:] = params.lateral_accel_psd * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
    return Q


class NeighbourTracker:
    """Kalman filters of every neighbour seen, associated by id."""

    def __init__(self, params: TrackerParams | None = None) -> None:
        self.params = params or TrackerParams()
        self.t: float | None = None
        self.ids: list[str] = []
        self.x = np.zeros((0, N_STATE))
        self.P = np.zeros((0, N_STATE, N_STATE))
        self.missed = np.zeros(0, dtype=int)
        self.deleted = 0  # tracks deleted so far

    def tracks(self) -> Tracks:
        return Tracks(self.t if self.t is not None else 0.0, tuple(self.ids), self.x.copy(),
                      self.P.copy(), self.missed.copy())  # fmt: skip

    def predict(self, t: float) -> None:
        """Every track moved to time ``t`` [s] (no-op at or before the current time)."""
        if self.t is None or t <= self.t:
            self.t = t if self.t is None else self.t
            return
        dt = t - self.t
        self.t = t
        if not self.ids:
            return
        F = transition(dt)
        Q = process_noise(dt, self.params)
        self.x = self.x @ F.T
        self.P = np.einsum("ij,njk,lk->nil", F, self.P, F) + Q

    def update(self, t: float, ids: tuple[str, ...], z: np.ndarray, R: np.ndarray) -> Tracks:
        """One SUMO step's detections at time ``t`` [s]: ``z`` (m, 4) = (s, s_dot, d,
        d_dot) with covariances ``R`` (m, 4, 4). Predicts, corrects, births and deletes;
        returns the tracks at ``t``."""
        self.predict(t)
        z = np.asarray(z, dtype=float).reshape(-1, N_MEAS)
        R = np.asarray(R, dtype=float).reshape(-1, N_MEAS, N_MEAS)
        index = {vid: i for i, vid in enumerate(self.ids)}
        rows = np.array([index.get(vid, -1) for vid in ids], dtype=int)
        old = rows >= 0
        self.missed += 1
        if old.any():
            self._correct(rows[old], z[old], R[old])
            self.missed[rows[old]] = 0
        if (~old).any():
            self._birth([vid for vid, o in zip(ids, old, strict=True) if not o], z[~old], R[~old])
        gone = self.missed > self.params.max_missed
        if gone.any():
            keep = np.flatnonzero(~gone)
            self.deleted += int(gone.sum())
            self.ids = [self.ids[i] for i in keep]
            self.x, self.P, self.missed = self.x[keep], self.P[keep], self.missed[keep]
        return self.tracks()

    def _correct(self, rows: np.ndarray, z: np.ndarray, R: np.ndarray) -> None:
        x, P = self.x[rows], self.P[rows]
        H = np.zeros((N_MEAS, N_STATE))
        H[np.arange(N_MEAS), MEASURED] = 1.0
        innovation = z - x[:, MEASURED]
        PHt = P[:, :, MEASURED]  # P H^T
        S = PHt[:, MEASURED, :] + R  # H P H^T + R
        K = np.linalg.solve(S, PHt.transpose(0, 2, 1)).transpose(0, 2, 1)  # P H^T S^-1
        x = x + np.einsum("nij,nj->ni", K, innovation)
        A = np.eye(N_STATE) - K @ H  # Joseph form: A P A^T + K R K^T
        P = A @ P @ A.transpose(0, 2, 1) + K @ R @ K.transpose(0, 2, 1)
        self.x[rows] = x
        self.P[rows] = 0.5 * (P + P.transpose(0, 2, 1))

    def _birth(self, ids: list[str], z: np.ndarray, R: np.ndarray) -> None:
        m = len(ids)
        x = np.zeros((m, N_STATE))
        x[:, MEASURED] = z
        P = np.zeros((m, N_STATE, N_STATE))
        P[np.ix_(np.arange(m), MEASURED, MEASURED)] = R
        P[:, 2, 2] = self.params.initial_accel_sigma**2
        self.ids.extend(ids)
        self.x = np.concatenate([self.x, x])
        self.P = np.concatenate([self.P, P])
        self.missed = np.concatenate([self.missed, np.zeros(m, dtype=int)])
