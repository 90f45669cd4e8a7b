"""Gap acceptance at a link without right of way (planning/junction_gaps.py)."""

import math

import numpy as np
import pytest

from sumo_apf.planning.junction_gaps import clear_to_cross, time_to_cover


def test_time_to_cover_is_constant_acceleration_then_constant_speed():
    # from standstill at 1.5 m/s^2: d = a t^2 / 2 until 10 m/s (t = 6.67 s, d = 33.3 m)
    assert time_to_cover(12.0, 0.0, 1.5, 10.0) == pytest.approx(math.sqrt(2 * 12.0 / 1.5))
    t_full, d_full = 10.0 / 1.5, 0.5 * 10.0**2 / 1.5
    assert time_to_cover(100.0, 0.0, 1.5, 10.0) == pytest.approx(t_full + (100 - d_full) / 10)
    # at v_max already: distance / speed; nothing left to cover: 0
    assert time_to_cover(50.0, 10.0, 1.5, 10.0) == pytest.approx(5.0)
    assert time_to_cover(0.0, 3.0, 1.5, 10.0) == 0.0
    # from 4 m/s: v0 t + a t^2 / 2 = d
    t = time_to_cover(20.0, 4.0, 2.0, 30.0)
    assert 4.0 * t + t * t == pytest.approx(20.0)


def _clear(foe_distance, foe_speed, distance=10.0, speed=10.0):
    n = len(foe_distance)
    return clear_to_cross(distance, speed, 12.0, 4.5, 1.5, 10.0, np.array(foe_distance, float),
                          np.array(foe_speed, float), np.full(n, 12.0), np.full(n, 4.5),
                          1.0)  # fmt: skip


def test_a_gap_is_accepted_only_with_a_time_gap_on_both_sides():
    # the ego at 10 m/s, 10 m out: arrives in 1 s, has cleared 12 + 4.5 m later (2.65 s)
    assert _clear([], [])
    assert _clear([200.0], [14.0])  # arrives in 14 s
    assert not _clear([40.0], [14.0])  # arrives in 2.9 s, 0.2 s after the ego clears
    assert _clear([60.0], [14.0])  # 4.3 s: more than the 1 s gap after the ego has cleared
    # a foe that has left the box 1 s before the ego arrives is no conflict; one still in
    # it is (distance < 0: its front inside the box)
    assert _clear([-40.0], [14.0])  # its rear left 1.6 s ago
    assert not _clear([-6.0], [14.0])  # its rear leaves in 0.75 s
    # from standstill at the line a foe 60 m out is too close (clearing takes 4.7 s)
    assert not _clear([60.0], [14.0], distance=0.0, speed=0.0)
    # a foe standing before its line waits for something else; one standing in the box
    # blocks the link until it has left
    assert _clear([0.5], [0.0], distance=0.0, speed=0.0)
    assert not _clear([-3.0], [0.0], distance=0.0, speed=0.0)
