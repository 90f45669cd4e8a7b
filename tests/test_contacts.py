"""The contact check's broad phase keeps every contact the footprint test alone finds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sumo_apf import controlled
from sumo_apf.config import default_config
from sumo_apf.geometry.footprint import corners, overlaps
from sumo_apf.perception import Neighbours
from sumo_apf.sumo.bridge import EgoPose


@pytest.mark.parametrize("seed", range(30))
def test_broad_phase_gives_the_footprint_tests_contacts(seed):
    rng = np.random.default_rng(seed)
    cfg = default_config()
    v = cfg.vehicle
    n = int(rng.integers(0, 200))
    pose = EgoPose(*rng.uniform(-5, 5, 2), float(rng.uniform(-np.pi, np.pi)), 20.0)
    x, y = rng.uniform(-9, 9, n), rng.uniform(-9, 9, n)  # many touching, many near misses
    yaw, length, width = rng.uniform(-np.pi, np.pi, n), rng.uniform(2, 12, n), rng.uniform(1, 3, n)
    traffic = Neighbours(tuple(f"v{i}" for i in range(n)), x, y, yaw, rng.uniform(0, 30, n),
                         np.zeros(n), length, width, rng.uniform(-20, 20, n),
                         rng.uniform(-4, 4, n), np.zeros(n, dtype=int))  # fmt: skip
    tracker = controlled.CollisionTracker()
    controlled.check_contacts(1.0, pose, 0.0, 0.0, "keep", traffic, cfg, tracker)
    shift = v.cg_to_front - 0.5 * v.length
    ego = corners(pose.x + shift * math.cos(pose.yaw), pose.y + shift * math.sin(pose.yaw),
                  pose.yaw, v.length, v.width)  # fmt: skip
    want = {
        traffic.ids[i] for i in np.flatnonzero(overlaps(ego, corners(x, y, yaw, length, width)))
    }
    assert {e["other"] for e in tracker.events} == want
