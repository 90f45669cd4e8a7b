"""Physics truths of the ego's nonlinear plant (sumo_apf.vehicle)."""

from __future__ import annotations

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.config import AIR_DENSITY, GRAVITY, PlantParams, VehicleParams
from sumo_apf.vehicle import ActuatorCommand, EgoPlant, PlantState

VEH = VehicleParams()
PAR = PlantParams()
DT = 0.01


def plant_at(speed: float, steer: float = 0.0, force: float = 0.0, **kw: float) -> EgoPlant:
    state = EgoPlant.initial_state(VEH, 0.0, 0.0, 0.0, speed, steer=steer, force=force)
    if kw:
        state = dataclasses.replace(state, **kw)
    return EgoPlant(VEH, PAR, state)


def resistance(speed: float, grade: float = 0.0) -> float:
    """[N] eq 33: rolling + grade + aerodynamic drag."""
    m = VEH.mass
    return (
        m * GRAVITY * (VEH.rolling_resistance * math.cos(grade) + math.sin(grade))
        + 0.5 * AIR_DENSITY * VEH.drag_coefficient * VEH.frontal_area * speed**2
    )


def hold_speed(plant: EgoPlant, target: float, grade: float = 0.0) -> float:
    """[N] a simple force loop: feed-forward resistance plus a proportional term."""
    s = plant.state
    return resistance(s.vx, grade) + VEH.mass * 2.0 * (target - s.vx)


def linear_yaw_rate(speed: float, steer: float) -> float:
    L = VEH.wheelbase
    k_us = (
        VEH.mass
        / L
        * (VEH.lr / VEH.cornering_stiffness_front - VEH.lf / VEH.cornering_stiffness_rear)
    )
    return speed * steer / (L + k_us * speed**2)


def finite(s: PlantState) -> bool:
    return all(
        math.isfinite(v)
        for v in (s.x, s.y, s.yaw, s.vx, s.vy, s.yaw_rate, s.steer, s.force, s.ax, s.ay)
    )


# ---------------------------------------------------------------- coast-down


@pytest.mark.parametrize("grade", [0.0, 0.05, -0.05])
def test_coast_down_initial_deceleration(grade: float) -> None:
    plant = plant_at(30.0)
    s = plant.step(ActuatorCommand(0.0, 0.0), DT, grade=grade)
    expected = -resistance(30.0, grade) / VEH.mass
    assert s.ax == pytest.approx(expected, rel=0.01)
    assert (s.vx - 30.0) / DT == pytest.approx(expected, rel=0.01)
    flat = plant_at(30.0).step(ActuatorCommand(0.0, 0.0), DT)
    if grade == 0.0:
        m = VEH.mass
        aero = 0.5 * AIR_DENSITY * VEH.drag_coefficient * VEH.frontal_area * 30.0**2
        assert s.ax == pytest.approx(-(m * GRAVITY * VEH.rolling_resistance + aero) / m, rel=0.01)
    else:  # the grade adds g sin(alpha)
        assert s.ax - flat.ax == pytest.approx(-GRAVITY * math.sin(grade), rel=0.01)


def test_coast_down_slows_monotonically_and_keeps_straight() -> None:
    plant = plant_at(30.0)
    prev = plant.state.vx
    for _ in range(500):
        s = plant.step(ActuatorCommand(0.0, 0.0), DT)
        assert s.vx < prev
        prev = s.vx
    assert s.y == 0.0 and s.yaw == 0.0 and s.vy == 0.0


# ---------------------------------------------------------- steady cornering


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_steady_state_yaw_rate_matches_linear_bicycle(speed: float) -> None:
    steer = 0.01
    plant = plant_at(speed)
    for _ in range(600):
        plant.step(ActuatorCommand(steer, hold_speed(plant, speed)), DT)
    s = plant.state
    assert s.vx == pytest.approx(speed, rel=0.005)
    assert s.yaw_rate == pytest.approx(linear_yaw_rate(s.vx, steer), rel=0.03)
    assert s.ay == pytest.approx(s.vx * s.yaw_rate, rel=0.01)


def test_small_slip_matches_cornering_stiffness() -> None:
    """At static load the initial tyre slope B C D equals the axle cornering stiffness:
    the first yaw acceleration after a steer offset matches the linear model."""
    steer = 0.002
    plant = plant_at(20.0, steer=steer, force=resistance(20.0))
    plant = EgoPlant(VEH, PAR, dataclasses.replace(plant.state, vy=0.0, yaw_rate=0.0))
    h = 1e-4
    s = plant.step(ActuatorCommand(steer, resistance(20.0)), h)
    cf = VEH.cornering_stiffness_front
    assert s.yaw_rate / h == pytest.approx(VEH.lf * cf * steer / VEH.yaw_inertia, rel=0.01)


# ------------------------------------------------------------ friction limit


@pytest.mark.parametrize("steer", [0.15, 0.5])
@pytest.mark.parametrize("hold", [False, True])
def test_lateral_acceleration_is_friction_limited(steer: float, hold: bool) -> None:
    plant = plant_at(25.0)
    mu_g = VEH.friction * GRAVITY
    max_ay = 0.0
    for _ in range(300):
        force = hold_speed(plant, 25.0) if hold else 0.0
        s = plant.step(ActuatorCommand(steer, force), DT)
        assert finite(s)
        assert abs(s.ay) <= mu_g * 1.001
        # tyres: friction circle; plus aerodynamic drag, which is not a tyre force
        assert math.hypot(s.ax, s.ay) <= mu_g * 1.02 + resistance(s.vx) / VEH.mass
        max_ay = max(max_ay, abs(s.ay))
    # saturated: far below the linear tyres' u^2 delta / (L + K u^2), close to mu g
    assert linear_yaw_rate(25.0, steer) * 25.0 > 1.5 * mu_g
    assert max_ay > 0.8 * mu_g


# ------------------------------------------------------------- actuator lags


def test_small_steering_step_is_first_order() -> None:
    step = 0.5 * VEH.max_steer_rate * VEH.steer_time_constant  # initial rate half the limit
    plant = plant_at(20.0)
    n = round(VEH.steer_time_constant / DT)
    for _ in range(n):
        s = plant.step(ActuatorCommand(step, resistance(20.0)), DT)
    assert s.steer / step == pytest.approx(1.0 - math.exp(-1.0), abs=0.05 * 0.632)
    for _ in range(10 * n):
        s = plant.step(ActuatorCommand(step, resistance(20.0)), DT)
    assert s.steer == pytest.approx(step, rel=1e-3)


def test_large_steering_step_respects_rate_and_angle_limits() -> None:
    plant = plant_at(5.0)
    prev = 0.0
    limited = 0
    for _ in range(300):
        s = plant.step(ActuatorCommand(2.0, 0.0), DT)
        delta = s.steer - prev
        assert 0.0 <= delta <= VEH.max_steer_rate * DT * (1 + 1e-9)
        limited += delta > VEH.max_steer_rate * DT * 0.999
        assert s.steer <= VEH.max_steer
        prev = s.steer
    assert s.steer == pytest.approx(VEH.max_steer)
    assert limited >= 0.8 * VEH.max_steer / (VEH.max_steer_rate * DT)


def test_force_step_is_first_order_and_clipped() -> None:
    plant = plant_at(10.0)
    n = round(VEH.force_time_constant / DT)
    for _ in range(n):
        s = plant.step(ActuatorCommand(0.0, 2000.0), DT)
    assert s.force / 2000.0 == pytest.approx(1.0 - math.exp(-1.0), abs=0.05 * 0.632)
    for _ in range(200):
        s = plant.step(ActuatorCommand(0.0, -1.0e6), DT)
        assert s.force >= -VEH.max_brake_force
    assert s.force == pytest.approx(-VEH.max_brake_force)


def test_power_limit() -> None:
    plant = plant_at(35.0, force=VEH.max_drive_force)  # state force is clipped on the way in
    prev = plant.state
    for _ in range(300):
        s = plant.step(ActuatorCommand(0.0, VEH.max_drive_force), DT)
        assert s.force <= VEH.max_drive_power / prev.vx * (1 + 1e-12)
        assert s.force * s.vx <= VEH.max_drive_power * 1.001
        prev = s
    assert s.force == pytest.approx(VEH.max_drive_power / s.vx, rel=0.01)
    assert s.vx > 35.0


# ------------------------------------------------------ stop and pull away


def test_brake_to_standstill_hold_and_pull_away() -> None:
    plant = plant_at(10.0)
    t = 0.0
    while plant.state.vx > 0.0:
        s = plant.step(ActuatorCommand(0.0, -VEH.max_brake_force), DT)
        t += DT
        assert finite(s) and s.vx >= 0.0
        assert t < 5.0
    # ~ mu g limited deceleration: 10 m/s in about 10 / (0.9 g) s plus the brake lag
    assert 10.0 / (VEH.friction * GRAVITY) < t < 10.0 / (VEH.friction * GRAVITY) + 0.5
    stop = plant.state
    for _ in range(500):
        s = plant.step(ActuatorCommand(0.0, -VEH.max_brake_force), DT)
        assert s.vx == 0.0 and s.vy == 0.0 and s.yaw_rate == 0.0
        assert (s.x, s.y, s.yaw) == (stop.x, stop.y, stop.yaw)
        assert s.ax == 0.0 and finite(s)
    # brake released, no drive: rolling resistance holds the car too
    for _ in range(100):
        s = plant.step(ActuatorCommand(0.0, 0.0), DT)
        assert s.vx == 0.0
    speeds = []
    for _ in range(300):
        s = plant.step(ActuatorCommand(0.0, 3000.0), DT)
        assert finite(s)
        speeds.append(s.vx)
    assert all(b >= a for a, b in zip(speeds, speeds[1:], strict=False))
    # ~ (3000 - rolling) / m after the force lag
    expected = (3000.0 - resistance(0.0)) / VEH.mass * (3.0 - VEH.force_time_constant)
    assert speeds[-1] == pytest.approx(expected, rel=0.03)
    assert s.x > stop.x


def test_uphill_standstill_does_not_roll_back() -> None:
    plant = plant_at(0.0)
    for _ in range(300):
        s = plant.step(ActuatorCommand(0.0, 0.0), DT, grade=0.1)
        assert s.vx == 0.0 and s.x == 0.0
    # drive harder than rolling + grade resistance: climbs
    for _ in range(300):
        s = plant.step(ActuatorCommand(0.0, resistance(0.0, 0.1) + 1600.0), DT, grade=0.1)
    assert s.vx > 1.5


def test_low_speed_full_steer_follows_kinematic_yaw_rate() -> None:
    speed = 0.5 * PAR.kinematic_blend_low
    plant = plant_at(speed)
    for _ in range(300):
        s = plant.step(ActuatorCommand(VEH.max_steer, hold_speed(plant, speed)), DT)
        expected = s.vx * math.tan(s.steer) / VEH.wheelbase
        assert s.yaw_rate == pytest.approx(expected, rel=1e-9, abs=1e-12)
        assert s.vy == pytest.approx(VEH.lr * expected, rel=1e-9, abs=1e-12)
    assert s.steer == pytest.approx(VEH.max_steer)
    # hold_speed is P-only: at full lock the front half of the force acts at cos(steer)
    assert s.vx == pytest.approx(speed, rel=0.02)


def test_blend_is_continuous_when_pulling_away_with_full_steer() -> None:
    plant = plant_at(0.0, steer=VEH.max_steer)
    prev = plant.state
    while plant.state.vx < PAR.kinematic_blend_high + 1.0:
        s = plant.step(ActuatorCommand(VEH.max_steer, 800.0), DT)
        assert finite(s)
        assert abs(s.yaw_rate - prev.yaw_rate) < 0.01
        assert abs(s.vy - prev.vy) < 0.01
        prev = s
    # above the blend the (understeering) dynamic model turns less than the kinematic one
    assert 0.5 < s.yaw_rate / (s.vx * math.tan(s.steer) / VEH.wheelbase) < 1.0


@pytest.mark.parametrize(("low", "high"), [(0.0, 0.2), (0.3, 0.5), (0.0, 3.0)])
def test_narrow_or_low_blend_bands_stay_stable(low: float, high: float) -> None:
    """The dynamic model gets stiff as vx -> 0; the plant sub-steps so RK4 stays stable."""
    params = PlantParams(kinematic_blend_low=low, kinematic_blend_high=high)
    plant = EgoPlant(VEH, params, PlantState(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3, 0.0))
    prev = plant.state
    for _ in range(600):
        s = plant.step(ActuatorCommand(0.3, 2000.0), DT)
        assert finite(s)
        assert abs(s.yaw_rate) <= 1.05 * s.vx * math.tan(s.steer) / VEH.wheelbase + 1e-3
        assert abs(s.yaw_rate - prev.yaw_rate) < 0.005
        prev = s
    assert s.vx > 5.0


def test_drive_power_and_brake_never_reverse_in_long_run() -> None:
    plant = plant_at(15.0)
    for i in range(3000):
        force = -VEH.max_brake_force if (i // 300) % 2 else VEH.max_drive_force
        s = plant.step(ActuatorCommand(0.2 * math.sin(i * 0.01), force), DT)
        assert s.vx >= 0.0 and finite(s)


# ------------------------------------------------------------ input checks


def test_rejects_bad_inputs() -> None:
    plant = plant_at(10.0)
    with pytest.raises(ValueError):
        plant.step(ActuatorCommand(float("nan"), 0.0), DT)
    with pytest.raises(ValueError):
        plant.step(ActuatorCommand(0.0, 0.0), 0.0)
    with pytest.raises(ValueError):
        plant.step(ActuatorCommand(0.0, 0.0), DT, grade=float("inf"))
    with pytest.raises(ValueError):
        EgoPlant(VEH, PAR, PlantState(0, 0, 0, -1.0, 0, 0, 0, 0))


def test_state_properties() -> None:
    s = PlantState(0.0, 0.0, 0.0, 3.0, 4.0, 0.0, 0.0, 0.0)
    assert s.speed == 5.0
    assert s.slip_angle == pytest.approx(math.atan2(4.0, 3.0))


# ------------------------------------------------------------ no NaN, ever

state_st = st.builds(
    PlantState,
    x=st.floats(-1e4, 1e4),
    y=st.floats(-1e4, 1e4),
    yaw=st.floats(-10.0, 10.0),
    vx=st.floats(0.0, 60.0),
    vy=st.floats(-10.0, 10.0),
    yaw_rate=st.floats(-3.0, 3.0),
    steer=st.floats(-1.0, 1.0),
    force=st.floats(-3e4, 3e4),
    ax=st.floats(-50.0, 50.0),
    ay=st.floats(-50.0, 50.0),
)
command_st = st.builds(ActuatorCommand, steer=st.floats(-3.0, 3.0), force=st.floats(-1e5, 1e5))


@settings(deadline=None, max_examples=60)
@given(
    state=state_st,
    commands=st.lists(command_st, min_size=1, max_size=8),
    grade=st.floats(-0.3, 0.3),
    dt=st.sampled_from([0.001, 0.005, 0.01]),
)
def test_never_nan_and_limits_hold(
    state: PlantState, commands: list[ActuatorCommand], grade: float, dt: float
) -> None:
    plant = EgoPlant(VEH, PAR, state)
    for i in range(120):
        s = plant.step(commands[i % len(commands)], dt, grade=grade)
        assert finite(s)
        assert s.vx >= 0.0
        assert abs(s.steer) <= VEH.max_steer
        assert -VEH.max_brake_force <= s.force <= VEH.max_drive_force
        assert -math.pi <= s.yaw <= math.pi
