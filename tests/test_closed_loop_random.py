"""Randomised closed loop without SUMO: planner + tracker + plant among random obstacles.

``drivers.PlannedEgo`` wires the paper's planner, the tracker and the plant exactly as a
co-simulation does; here the obstacles move at constant speed along their lanes instead
of being read from SUMO. Whatever the obstacles do, the loop must stay finite, inside
the actuator limits, and every failed QP must coincide with its documented fallback.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.config import default_config, periods_in_plant_steps
from sumo_apf.cosim import TRAJECTORY_COLUMNS
from sumo_apf.drivers import PlannedEgo
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours
from sumo_apf.planning.strategy import ApfPlanner
from sumo_apf.recorder import ColumnLog
from sumo_apf.sumo.bridge import EgoPose

CFG = default_config()
SUMO_STEP = 0.05  # [s] as the bundled networks
DURATION = 10.0  # [s] simulated per example
EGO_S = 50.0  # [m] start of the ego's CG along the line
V0 = 70 / 3.6  # [m/s]
OK = {"Solved", "AlmostSolved"}
LAYOUT = LaneLayout([LaneSection(0.0, (4.0, 4.0))])


def _arc(radius, length, step=1.0):
    theta = np.arange(0.0, length + step, step) / radius
    return np.column_stack([radius * np.sin(theta), radius * (1.0 - np.cos(theta))])


LINES = {
    "straight": ReferenceLine(np.array([[0.0, 0.0], [1500.0, 0.0]])),
    "curve": ReferenceLine(_arc(350.0, 1200.0)),  # R 350 m left bend, as networks/curve
}

obstacle = st.tuples(
    st.floats(10.0, 150.0),  # [m] ahead of the ego's front bumper, to the obstacle's centre
    st.integers(0, 1),  # lane
    st.floats(0.0, 25.0),  # [m/s]
)


def _traffic(line, obstacles, t):
    """The obstacles at time t [s] after the start, moving along their lane centres."""
    front0 = EGO_S + CFG.vehicle.cg_to_front
    s = np.array([front0 + ahead + v * t for ahead, _, v in obstacles])
    lane = np.array([ln for _, ln, _ in obstacles])
    d = LAYOUT.centres(s)[np.arange(len(s)), lane]
    x, y = line.to_cartesian(s, d)
    n = len(obstacles)
    return Neighbours(
        tuple(f"ob{i}" for i in range(n)), x, y, line.heading(s),
        np.array([v for *_, v in obstacles]), np.zeros(n), np.full(n, 4.6), np.full(n, 1.8),
        s, d, LAYOUT.nearest_lane(s, d),
    )  # fmt: skip


def _drive(line, obstacles):
    """Run PlannedEgo for DURATION; returns the ego and its trajectory log as a frame."""
    periods = periods_in_plant_steps(CFG.timing, SUMO_STEP)
    x, y = line.to_cartesian(np.array([EGO_S]), np.array([0.0]))
    pose = EgoPose(float(x[0]), float(y[0]), float(line.heading(EGO_S)), V0)
    log = ColumnLog(TRAJECTORY_COLUMNS)
    ego = PlannedEgo(CFG, ApfPlanner(CFG, line, LAYOUT), line, LAYOUT, pose, periods, 0.0, log)
    for k in range(round(DURATION / SUMO_STEP)):
        ego.advance(_traffic(line, obstacles, k * SUMO_STEP))
    return ego, log.frame()


@pytest.mark.parametrize("road", list(LINES))
@settings(max_examples=6, deadline=None)
@given(obstacles=st.lists(obstacle, min_size=1, max_size=4))
def test_random_obstacles_keep_the_loop_finite_and_within_limits(road, obstacles):
    ego, traj = _drive(LINES[road], obstacles)
    v = CFG.vehicle
    dt = CFG.timing.controller_dt
    assert len(traj) == round(DURATION / dt)
    state = ["x", "y", "yaw", "speed", "vx", "vy", "yaw_rate", "steer", "force"]
    commands = ["steer_cmd", "force_cmd"]
    assert np.isfinite(traj[state + commands].to_numpy()).all()
    st_ = ego.plant.state
    assert all(math.isfinite(getattr(st_, f)) for f in ("x", "y", "yaw", "vx", "vy"))
    assert (traj["vx"] >= 0).all()

    # Steering: within the limit, and its rate limit per controller tick (command and wheel).
    tol = 1e-9
    for col in ("steer_cmd", "steer"):
        assert traj[col].abs().max() <= v.max_steer + tol
        assert np.abs(np.diff(traj[col])).max() <= v.max_steer_rate * dt + tol
    assert np.abs(traj["steer_cmd"].iloc[0]) <= v.max_steer_rate * dt + tol  # from 0 rad
    # Force: the command and the actuator within the drive and brake limits.
    for col in ("force_cmd", "force"):
        assert traj[col].min() >= -v.max_brake_force - tol
        assert traj[col].max() <= v.max_drive_force + tol

    # Lateral MPC: ok exactly when solved; a failed tick holds the previous command and
    # is counted (the force stayed finite, so every failure is an MPC one).
    solved = traj["mpc_status"].astype(str).isin(OK)
    assert (traj["mpc_ok"] == solved).all()
    assert ego.failures == int((~traj["mpc_ok"]).sum())
    held = traj["steer_cmd"].to_numpy()
    failed = np.flatnonzero(~traj["mpc_ok"].to_numpy())
    prev = np.concatenate([[0.0], held[:-1]])
    np.testing.assert_array_equal(held[failed], prev[failed])

    # Speed QPs: the plan used is flagged a fallback exactly when its QP did not solve,
    # and then the reference brakes from the ego's speed at the plan (at most one planner
    # period ago, hence the margin) instead.
    status = traj["speed_status"].astype(str)
    assert (status != "").all()
    assert (traj["plan_fallback"] == ~status.isin(OK)).all()
    fb = traj["plan_fallback"].to_numpy()
    margin = CFG.longitudinal.max_decel * CFG.timing.planner_dt
    assert (traj["ref_speed"][fb] <= traj["speed"][fb] + margin).all()
