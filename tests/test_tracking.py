"""The neighbour tracker on synthetic tracks with known truth (no SUMO)."""

import numpy as np
import pytest
from scipy.stats import chi2

from sumo_apf.tracking import (
    MEASURED,
    N_STATE,
    NeighbourTracker,
    TrackerParams,
    process_noise,
    transition,
)

DT = 0.05  # [s] a SUMO step
SIGMA_POS = 0.5  # [m]
SIGMA_VEL = 0.3  # [m/s]


def _truth_and_measurements(rng, params, steps, dt=DT):
    """A track drawn from the filter's own model, and white measurements of it."""
    x = np.array([50.0, 20.0, rng.normal(0, params.initial_accel_sigma), 1.75, 0.0])
    F, Q = transition(dt), process_noise(dt, params)
    L = np.linalg.cholesky(Q + 1e-15 * np.eye(N_STATE))
    R = np.diag([SIGMA_POS**2, SIGMA_VEL**2, SIGMA_POS**2, SIGMA_VEL**2])
    truths, zs = [], []
    for k in range(steps):
        if k:
            x = F @ x + L @ rng.standard_normal(N_STATE)
        truths.append(x.copy())
        zs.append(x[MEASURED] + rng.normal(0.0, np.sqrt(np.diag(R))))
    return np.array(truths), np.array(zs), R


def _nees(runs=300, steps=100, seed=7):
    params = TrackerParams()
    rng = np.random.default_rng(seed)
    nees = np.zeros((runs, steps))
    pos_err = np.zeros((runs, steps))
    raw_err = np.zeros((runs, steps))
    for r in range(runs):
        truth, z, R = _truth_and_measurements(rng, params, steps)
        tracker = NeighbourTracker(params)
        for k in range(steps):
            tracks = tracker.update(k * DT, ("car",), z[k][None], R[None])
            e = truth[k] - tracks.x[0]
            nees[r, k] = e @ np.linalg.solve(tracks.P[0], e)
            pos_err[r, k] = np.hypot(e[0], e[3])
            raw_err[r, k] = np.hypot(*(truth[k][[0, 3]] - z[k][[0, 2]]))
    return nees, pos_err, raw_err


def test_nees_is_within_its_chi_square_band():
    runs = 300
    nees, _, _ = _nees(runs=runs)
    lo, hi = chi2.ppf([0.025, 0.975], runs * N_STATE) / runs
    average = nees.mean(axis=0)  # over the Monte-Carlo runs, per step
    inside = (average >= lo) & (average <= hi)
    assert inside.mean() >= 0.9, (average.min(), average.max(), lo, hi)
    # and over all steps together (the band of runs x steps x 5 degrees of freedom is
    # too narrow for steps that are correlated in time; 5 % either way)
    assert nees.mean() == pytest.approx(N_STATE, rel=0.05)


def test_filtered_position_error_is_below_the_measurement_noise():
    _, pos_err, raw_err = _nees(runs=100)
    settled = slice(20, None)  # after 1 s
    filtered = np.sqrt(np.mean(pos_err[:, settled] ** 2))
    raw = np.sqrt(np.mean(raw_err[:, settled] ** 2))
    assert raw == pytest.approx(SIGMA_POS * np.sqrt(2), rel=0.05)
    assert filtered < 0.6 * raw, (filtered, raw)


def test_braking_leader_acceleration_is_estimated():
    """Off the model: a leader braking at 4 m/s^2 from t = 2 s; the acceleration estimate
    follows within 1 m/s^2 after 1 s of braking."""
    rng = np.random.default_rng(3)
    tracker = NeighbourTracker()
    R = np.diag([SIGMA_POS**2, SIGMA_VEL**2, SIGMA_POS**2, SIGMA_VEL**2])
    s, v = 0.0, 20.0
    accel = []
    for k in range(100):
        t = k * DT
        a = -4.0 if t >= 2.0 else 0.0
        z = np.array([s, v, 0.0, 0.0]) + rng.normal(0.0, np.sqrt(np.diag(R)))
        tracks = tracker.update(t, ("lead",), z[None], R[None])
        accel.append(tracks.x[0, 2])
        s, v = s + v * DT + 0.5 * a * DT**2, v + a * DT
    assert abs(np.mean(accel[10:40])) < 0.7  # cruising
    assert np.mean(accel[60:100]) == pytest.approx(-4.0, abs=1.0)


def test_birth_coasting_and_deletion():
    params = TrackerParams(max_missed=3)
    tracker = NeighbourTracker(params)
    R = np.eye(4)[None] * 0.1
    z = np.array([[10.0, 5.0, 0.0, 0.0]])
    tracker.update(0.0, ("a",), z, R)
    tracks = tracker.update(0.1, ("b",), z + [0.0, 0.0, 3.5, 0.0], R)
    assert tracks.ids == ("a", "b") and list(tracks.missed) == [1, 0]
    p_a = tracks.P[0, 0, 0]
    for k in range(2, 4):
        tracks = tracker.update(0.1 * k, ("b",), z + [0.5 * k, 0.0, 3.5, 0.0], R)
    assert tracks.ids == ("a", "b") and tracks.missed[0] == 3  # max_missed: still kept
    assert tracks.P[0, 0, 0] > p_a  # coasting: uncertainty grows
    assert tracks.x[0, 0] == pytest.approx(10.0 + 5.0 * 0.3, abs=0.2)  # moved on at 5 m/s
    tracks = tracker.update(0.4, ("b",), z, R)
    assert tracks.ids == ("b",) and tracker.deleted == 1
    tracks = tracker.update(0.5, ("a", "b"), np.vstack([z, z]), np.vstack([R, R]))
    assert tracks.ids == ("b", "a")  # reborn


def test_tracks_are_independent_of_order():
    R = np.eye(4)[None] * 0.2
    a, b = np.array([[0.0, 10.0, 0.0, 0.0]]), np.array([[30.0, 12.0, 3.5, 0.1]])
    one, two = NeighbourTracker(), NeighbourTracker()
    for k in range(5):
        shift = np.array([[k * 0.5, 0, 0, 0]])
        t1 = one.update(k * DT, ("a", "b"), np.vstack([a + shift, b + shift]), np.vstack([R, R]))
        t2 = two.update(k * DT, ("b", "a"), np.vstack([b + shift, a + shift]), np.vstack([R, R]))
    assert np.allclose(t1.x[t1.ids.index("b")], t2.x[t2.ids.index("b")])
    assert np.allclose(t1.P[t1.ids.index("a")], t2.P[t2.ids.index("a")])
