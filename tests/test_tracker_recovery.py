"""The tracker recovers from a large error (issue 12, point 5), with the nonlinear plant.

The ego starts 2 m off a straight or circular (R 200 m, left-hand) path with a 0.3 rad
heading error, at 5, 15 and 30 m/s; the tracker runs at 20 ms, the plant at 10 ms.
Two cases of the sign combination: heading further *away* from the path (the error
first grows: the car must stop its lateral motion, then come back) and *toward* it
(at 15 and 30 m/s it cannot help overshooting: 0.3 rad at 30 m/s is 8.9 m/s of
lateral speed). On the circle both sides matter (inside the bend the curve helps a
turn back, outside it uses up grip: 0.51 g at 30 m/s), so both are run; on the
straight road the mirror images are the same runs.

Asserted, each from the measured run:

- the lateral error falls below 0.1 m within the distance in ``DISTANCE`` (measured,
  plus a margin) and stays below it for the rest of the run (>= 4 s);
- no limit cycle: after that the error crosses its settled value at most twice (1 cm
  dead band) and the steering's deviation from its settled value decays;
- the steering command never exceeds the friction-limited steering at the speed,
  atan(L a / v^2) + K_us a with a = ``mpc.steer_friction_share`` mu g (the steady-state
  steer of that lateral acceleration), nor the actuator limit; at 15 and 30 m/s the
  bound is reached (the recovery is friction-limited, the test exercises the bound);
- the lateral acceleration stays within mu g and the car never loses control (yaw rate
  within mu g / v, body slip within the rear tyre's, heading error within 0.35 rad);
- every MPC solve succeeds (no fallback), no value is NaN.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

import numpy as np
import pytest

from sumo_apf.config import GRAVITY, default_config
from sumo_apf.control.bicycle import understeer_gradient
from sumo_apf.control.tracker import Tracker
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.reference import ReferenceTrajectory
from sumo_apf.vehicle import ActuatorCommand, EgoPlant

CFG = default_config()
VEH = CFG.vehicle
MU_G = VEH.friction * GRAVITY  # [m/s^2]
RADIUS = 200.0  # [m] the circular road
S0 = 20.0  # [m] start along the reference line
CONVERGED = 0.1  # [m] |lateral error| below this: back on the path
DEAD_BAND = 0.01  # [m] sign changes of the error about its settled value count beyond this
OK = {"Solved", "AlmostSolved"}
TOL = 1e-9  # [rad]

# (road, speed [m/s], d0 [m], heading error [rad]) -> distance along the road [m] within
# which |lateral error| < 0.1 m for good: measured + 15 %, rounded up to 5 m. Measured:
#   straight  5 m/s: away 21.3, toward 14.1    15 m/s: 46.2, 15.3    30 m/s: 156.2, 113.7
#   circle    5 m/s: inside away 22.2, toward 15.0; outside away 20.5, toward 13.4
#            15 m/s: inside 43.2, 22.4; outside 49.9, 10.5
#            30 m/s: inside 134.7, 282.2; outside 313.2, 87.6
# (30 m/s on the bend: the curve takes 0.51 g of the 0.9 g the steering may use, so the
# turn back is slow: peak errors 16-20 m when the ego first runs to the other side)
DISTANCE = {
    ("straight", 5.0, 2.0, 0.3): 25.0,
    ("straight", 5.0, 2.0, -0.3): 20.0,
    ("straight", 15.0, 2.0, 0.3): 55.0,
    ("straight", 15.0, 2.0, -0.3): 20.0,
    ("straight", 30.0, 2.0, 0.3): 180.0,
    ("straight", 30.0, 2.0, -0.3): 135.0,
    ("circle", 5.0, 2.0, 0.3): 30.0,
    ("circle", 5.0, 2.0, -0.3): 20.0,
    ("circle", 5.0, -2.0, -0.3): 25.0,
    ("circle", 5.0, -2.0, 0.3): 20.0,
    ("circle", 15.0, 2.0, 0.3): 50.0,
    ("circle", 15.0, 2.0, -0.3): 30.0,
    ("circle", 15.0, -2.0, -0.3): 60.0,
    ("circle", 15.0, -2.0, 0.3): 15.0,
    ("circle", 30.0, 2.0, 0.3): 155.0,
    ("circle", 30.0, 2.0, -0.3): 325.0,
    ("circle", 30.0, -2.0, -0.3): 365.0,
    ("circle", 30.0, -2.0, 0.3): 105.0,
}
DURATION = {5.0: 12.0, 15.0: 10.0, 30.0: 17.0}  # [s] > 4 s past each bound in DISTANCE


def _line(road: str) -> ReferenceLine:
    if road == "straight":
        return ReferenceLine(np.array([[0.0, 0.0], [1000.0, 0.0]]))
    phi = np.arange(0.0, 800.0, 1.0) / RADIUS  # 4 rad of arc: no overlap, one projection
    return ReferenceLine(np.column_stack([RADIUS * np.sin(phi), RADIUS * (1.0 - np.cos(phi))]))


def friction_steer_bound(speed: float) -> float:
    """[rad] steady-state steer of the lateral acceleration share * mu g at ``speed``
    (kinematic turn + understeer), within the actuator limit."""
    a = CFG.mpc.steer_friction_share * MU_G
    bound = math.atan(VEH.wheelbase * a / speed**2) + understeer_gradient(VEH) * a
    return min(bound, VEH.max_steer)


@dataclass(frozen=True)
class Run:
    s: np.ndarray  # [m] distance along the road from the start
    error: np.ndarray  # [m] lateral error per controller tick
    heading_error: np.ndarray  # [rad]
    steer: np.ndarray  # [rad] commands
    bound: np.ndarray  # [rad] friction-limited steer at the tick's speed
    ay: np.ndarray  # [m/s^2] plant lateral acceleration per plant step
    yaw_rate: np.ndarray  # [rad/s] per plant step
    side_slip: np.ndarray  # [rad] per plant step
    speed: np.ndarray  # [m/s] per plant step
    statuses: frozenset
    failures: int

    @functools.cached_property
    def settled_index(self) -> int:
        """First tick after the last one with |error| >= CONVERGED."""
        return int(np.nonzero(np.abs(self.error) >= CONVERGED)[0][-1]) + 1

    @property
    def distance(self) -> float:
        """[m] along the road to the error's last exit from the 0.1 m band."""
        return float(self.s[self.settled_index])


@functools.cache
def run(road: str, speed: float, d0: float, psi0: float) -> Run:
    line = _line(road)
    s = np.arange(0.0, line.length, 1.0)
    ref = ReferenceTrajectory.from_frenet(line, s, 0.0, speed)
    x, y = line.to_cartesian(S0, d0)
    yaw = float(line.heading_at(S0)) + psi0
    plant = EgoPlant(VEH, CFG.plant, EgoPlant.initial_state(VEH, float(x), float(y), yaw, speed))
    tracker = Tracker.of(CFG, line)
    dt = CFG.timing.controller_dt
    n_sub = round(dt / CFG.timing.plant_dt)
    log: dict[str, list] = {k: [] for k in ("s", "e", "psi", "steer", "bound")}
    fine: dict[str, list] = {k: [] for k in ("ay", "r", "beta", "v")}
    statuses = set()
    for _ in range(round(DURATION[speed] / dt)):
        st = plant.state
        s_ego, d_ego = (float(v) for v in line.to_frenet(st.x, st.y))
        step = tracker.step(st, s_ego, d_ego, ref)
        log["s"].append(s_ego - S0)
        log["e"].append(step.lateral_error)
        log["psi"].append(step.heading_error)
        log["steer"].append(step.command.steer)
        log["bound"].append(friction_steer_bound(st.vx))
        statuses.add(step.lateral.status)
        for _ in range(n_sub):
            p = plant.step(step.command, CFG.timing.plant_dt)
            fine["ay"].append(p.ay)
            fine["r"].append(p.yaw_rate)
            fine["beta"].append(p.slip_angle)
            fine["v"].append(p.vx)
    a = {k: np.array(v) for k, v in (log | fine).items()}
    return Run(
        a["s"], a["e"], a["psi"], a["steer"], a["bound"], a["ay"], a["r"], a["beta"], a["v"],
        frozenset(statuses), tracker.failures,
    )  # fmt: skip


CASES = list(DISTANCE)


def _id(case) -> str:
    road, speed, d0, psi0 = case
    if road == "straight":
        side = "away" if d0 * psi0 > 0 else "toward"
    else:
        side = ("inside " if d0 > 0 else "outside ") + ("away" if d0 * psi0 > 0 else "toward")
    return f"{road}-{speed:.0f}mps-{side}"


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_returns_to_the_path_within_the_stated_distance(case) -> None:
    r = run(*case)
    assert np.isfinite(r.error).all() and np.isfinite(r.steer).all()
    assert np.isfinite(r.ay).all() and np.isfinite(r.yaw_rate).all()
    assert abs(r.error[0]) == pytest.approx(2.0, abs=0.02)
    assert r.distance <= DISTANCE[case]
    after = r.error[r.settled_index :]
    tick = CFG.timing.controller_dt
    assert len(after) * tick >= 4.0  # the band is held for at least 4 s, to the run's end
    assert np.abs(after).max() < CONVERGED


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_no_limit_cycle_after_convergence(case) -> None:
    r = run(*case)
    per_second = round(1.0 / CFG.timing.controller_dt)
    after = r.error[r.settled_index :]
    settled = float(np.median(after[-per_second:]))  # steady offset on the bend (~2 cm)
    assert abs(settled) < 0.03
    outside = after[np.abs(after - settled) > DEAD_BAND] - settled
    assert np.count_nonzero(np.diff(np.sign(outside))) <= 2
    # the steering's deviation from its settled value decays to nothing
    steer = r.steer[r.settled_index :]
    dev = np.abs(steer - np.median(steer[-per_second:]))
    first, last = dev[:per_second].max(), dev[-per_second:].max()
    assert last <= max(0.1 * first, 2e-4)
    assert last < 1e-3  # [rad]


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_steering_within_the_friction_limit_and_the_car_in_control(case) -> None:
    road, speed, _, _ = case
    r = run(*case)
    assert np.all(np.abs(r.steer) <= r.bound + TOL)
    assert np.abs(r.steer).max() <= VEH.max_steer + TOL
    if speed >= 15.0:  # friction-limited recovery: the bound is reached
        assert np.abs(r.steer).max() > 0.95 * r.bound.min()
    assert np.abs(r.ay).max() <= MU_G
    v = np.maximum(r.speed, 1.0)
    assert np.all(np.abs(r.yaw_rate) <= MU_G / v + 0.05)  # |v r| ~ the lateral force bound
    rear_peak_slip = math.radians(6.1)  # [rad] the plant's rear tyre at its force peak
    assert np.all(np.abs(r.side_slip) <= VEH.lr * MU_G / v**2 + rear_peak_slip)
    assert np.abs(r.heading_error).max() < 0.35  # never turned past the start's 0.3 rad much
    assert r.failures == 0 and r.statuses <= OK


def test_the_friction_bound_is_what_keeps_the_car_in_control() -> None:
    """The same 30 m/s recovery with only the actuator limit (share so large the bound is
    0.5 rad): the MPC's linear tyres ask for far more than the road gives and the car
    loses control (heading error 0.96 rad measured) - the failure this issue is about."""
    cfg = dataclasses.replace(CFG, mpc=dataclasses.replace(CFG.mpc, steer_friction_share=100.0))
    line = _line("straight")
    s = np.arange(0.0, line.length, 1.0)
    ref = ReferenceTrajectory.from_frenet(line, s, 0.0, 30.0)
    x, y = line.to_cartesian(S0, 2.0)
    plant = EgoPlant(VEH, CFG.plant, EgoPlant.initial_state(VEH, float(x), float(y), 0.3, 30.0))
    tracker = Tracker.of(cfg, line)
    worst = 0.0
    for _ in range(round(4.0 / cfg.timing.controller_dt)):
        st = plant.state
        s_ego, d_ego = (float(v) for v in line.to_frenet(st.x, st.y))
        step = tracker.step(st, s_ego, d_ego, ref)
        worst = max(worst, abs(step.heading_error))
        for _ in range(2):
            plant.step(step.command, cfg.timing.plant_dt)
    assert worst > 0.6  # twice the start's error; < 0.35 with the bound (above)


@pytest.mark.parametrize("speed", [15.0, 30.0])
def test_the_bound_held_turns_the_nonlinear_plant_inside_the_friction_circle(speed) -> None:
    """The plant held at the bound for 3 s: a steady turn near share * mu g (its
    nonlinear tyres give a little less than the linear model), in control."""
    plant = EgoPlant(VEH, CFG.plant, EgoPlant.initial_state(VEH, 0.0, 0.0, 0.0, speed))
    drive = 0.05 * VEH.mass * GRAVITY  # [N] against drag and cornering loss: speed within 5 %
    for _ in range(300):
        state = plant.step(ActuatorCommand(friction_steer_bound(plant.state.vx), drive), 0.01)
    ay = abs(state.ay)
    assert 0.75 * MU_G < ay < CFG.mpc.steer_friction_share * MU_G
    assert abs(state.yaw_rate) * state.vx == pytest.approx(ay, rel=0.02)  # steady: v r = a_y
    assert state.vx == pytest.approx(speed, rel=0.05)


def test_steering_back_while_braking_stays_inside_the_friction_circle():
    """An abandoned lane change at 28 m/s: the path is back on the old lane's centre,
    1.2 m to the right, and the emergency layer brakes at mu g for 1 s (the command's
    force replaced, as ``control/emergency.py`` does). The steering is bounded by what
    the friction circle leaves beside the braking force, so the car keeps its tyres:
    bounded at mu g alone it slid at 0.22 rad (three such cars spun on SUMO's ramp)."""
    line = _line("straight")
    ref = ReferenceTrajectory.from_frenet(line, np.arange(0.0, line.length, 1.0), 0.0, 28.0)
    x, y = line.to_cartesian(S0, 1.2)
    plant = EgoPlant(VEH, CFG.plant, EgoPlant.initial_state(VEH, float(x), float(y), 0.0, 28.0))
    tracker = Tracker.of(CFG, line)
    dt = CFG.timing.controller_dt
    share = CFG.mpc.steer_friction_share
    slip = []
    for k in range(round(6.0 / dt)):
        st = plant.state
        s_ego, d_ego = (float(v) for v in line.to_frenet(st.x, st.y))
        step = tracker.step(st, s_ego, d_ego, ref)
        left = math.sqrt(max(MU_G**2 - (st.force / VEH.mass) ** 2, 0.0))
        bound = math.atan(VEH.wheelbase * share * left / st.vx**2)
        bound = min(bound + understeer_gradient(VEH) * share * left, VEH.max_steer)
        assert abs(step.command.steer) <= bound + TOL
        force = -MU_G * VEH.mass if k * dt < 1.0 else step.command.force
        for _ in range(round(dt / CFG.timing.plant_dt)):
            slip.append(abs(plant.step(ActuatorCommand(step.command.steer, force),
                                       CFG.timing.plant_dt).slip_angle))  # fmt: skip
    assert max(slip) < 0.15  # [rad]
    assert abs(float(line.to_frenet(plant.state.x, plant.state.y)[1])) < 0.1  # back on it
