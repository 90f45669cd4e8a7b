"""Gap acceptance for the target lane's follower: can it stay behind the ego?

The lane-change speed QP (eqs 17-19) keeps S_e to the target lane's vehicles only while
the change lasts; a fast car approaching from behind can still meet it there and then
have to brake hard once the ego is in its lane (measured on SUMO's ramp: a merge at
9 m/s about 1 m ahead of a car doing 31 m/s). So a change is only begun (and only
continued while the ego has not yet crossed into the target lane) if every vehicle the
ego ends up ahead of can, after a reaction time, brake comfortably to the ego's speed
and stop closing a standstill gap behind it; the ego holding its planned speed:

    gap >= g_0 + dv tau + dv^2 / (2 b),    dv = max(v_f - v_e, 0)

(gap bumper to bumper, v_f the follower's speed, v_e the ego's). This is the safety
criterion of MOBIL (Kesting, Treiber & Helbing 2007: the new follower's deceleration
stays below b_safe) with a constant-deceleration follower, and the closing part of
SUMO's LC2013 secure back gap (``MSCFModel::getSecureGap``, tau = SUMO's default 1 s).
The time-headway part of a safe gap (equal speeds) stays the QP's S_e.
"""

from __future__ import annotations

import numpy as np

from sumo_apf.config import StrategyParams


def required_follower_gap(
    follower_speed: np.ndarray | float, ego_speed: np.ndarray | float, params: StrategyParams
) -> np.ndarray:
    """[m] bumper-to-bumper gap a follower at ``follower_speed`` [m/s] needs behind an
    ego at ``ego_speed`` [m/s] to stay behind it braking at ``follower_decel``."""
    dv = np.maximum(np.asarray(follower_speed, float) - np.asarray(ego_speed, float), 0.0)
    return (
        params.follower_min_gap
        + dv * params.follower_reaction_time
        + dv**2 / (2.0 * params.follower_decel)
    )


def followers_can_stay_behind(
    t: np.ndarray,
    ego_s: np.ndarray,
    ego_v: np.ndarray,
    from_k: int,
    rel_s: np.ndarray,
    speed: np.ndarray,
    length: np.ndarray,
    ego_cg_to_rear: float,
    params: StrategyParams,
) -> bool:
    """Whether every follower (centre ``rel_s`` [m] behind the ego's centre of gravity
    now, negative; ``speed`` [m/s], ``length`` [m]) has its required gap at each step
    ``from_k`` on of the ego's planned (t [s], s [m], v [m/s]), the followers at
    constant speed. From ``from_k`` (where the ego's footprint enters the lane) on,
    because before it the follower has nobody to brake for."""
    if rel_s.size == 0 or from_k >= len(t):
        return True
    t, s, v = (np.asarray(x, float)[from_k:] for x in (t, ego_s, ego_v))
    follower_front = rel_s[:, None] + speed[:, None] * t[None, :] + 0.5 * length[:, None]
    gap = s[None, :] - ego_cg_to_rear - follower_front
    need = required_follower_gap(speed[:, None], v[None, :], params)
    return bool(np.all(gap >= need))
