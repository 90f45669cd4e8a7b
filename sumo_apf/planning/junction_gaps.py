"""Gap acceptance where the ego's link has no right of way (a minor road, a permissive
turn): may it cross before, or after, every foe that has priority?

The ego reaches the stop line after ``time_to_cover(distance)`` and has cleared the
conflict once its rear has left the junction (distance + crossing length + its length),
speeding up at ``accel`` to ``v_max`` from its speed now. Each foe keeps its speed: it
arrives at ``distance / speed`` and has left once its rear has crossed. The link is clear
when every foe has left ``gap`` before the ego arrives, or arrives ``gap`` after the ego
has cleared (SUMO's jmTimegapMinor, 1 s). A foe standing before its line waits for
something else (a queue, its own gap: SUMO's drivers do not count such a car as coming);
one standing in the box blocks it. Not the paper's (its roads have no junctions).
"""

from __future__ import annotations

import math

import numpy as np

_STANDING = 0.5  # [m/s] a foe slower than this stands
_CRAWL = 0.1  # [m/s] the speed a foe standing in the box is taken to leave it at


def time_to_cover(distance: float, speed: float, accel: float, v_max: float) -> float:
    """[s] to drive ``distance`` [m] from ``speed`` [m/s], speeding up at ``accel`` [m/s^2]
    up to ``v_max`` [m/s] (a car starting from standstill crosses slower than it drives)."""
    if distance <= 0.0:
        return 0.0
    v0 = min(max(speed, 0.0), v_max)
    t_full = (v_max - v0) / accel  # [s] until v_max
    d_full = (v0 + v_max) * 0.5 * t_full
    if distance <= d_full:
        return (math.sqrt(v0 * v0 + 2.0 * accel * distance) - v0) / accel
    return t_full + (distance - d_full) / v_max


def clear_to_cross(
    distance: float, speed: float, crossing: float, length: float, accel: float, v_max: float,
    foe_distance: np.ndarray, foe_speed: np.ndarray, foe_crossing: np.ndarray,
    foe_length: np.ndarray, gap: float,
) -> bool:  # fmt: skip
    """Whether the ego, ``distance`` [m] before its stop line, may cross a junction box of
    ``crossing`` [m] ahead of or behind every foe (arrays: the foe's front to its own stop
    line, < 0 once inside the box; its speed; its crossing; its length), see module."""
    coming = (foe_speed >= _STANDING) | (foe_distance < 0.0)
    if not coming.any():
        return True
    foe_distance, foe_speed = foe_distance[coming], foe_speed[coming]
    foe_crossing, foe_length = foe_crossing[coming], foe_length[coming]
    arrive = time_to_cover(distance, speed, accel, v_max)
    cleared = time_to_cover(distance + crossing + length, speed, accel, v_max)
    v = np.maximum(foe_speed, _CRAWL)
    foe_arrive = np.maximum(foe_distance, 0.0) / v
    foe_left = (foe_distance + foe_crossing + foe_length) / v
    return bool(np.all((foe_left + gap <= arrive) | (foe_arrive >= cleared + gap)))
