"""Physics of the linear 2-DOF bicycle model (eqs 24-27)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_apf.config import LateralMpcParams, TimingParams, VehicleParams
from sumo_apf.control import bicycle

VEH = VehicleParams()
MPC = LateralMpcParams()
LAT = [bicycle.IDX_VY, bicycle.IDX_R]  # the tyre-dynamics sub-state


@pytest.mark.parametrize("speed", [5.0, 10.0, 20.0, 30.0, 40.0])
@pytest.mark.parametrize("steer", [-0.05, 0.01, 0.03])
def test_steady_state_yaw_rate_matches_understeer_formula(speed: float, steer: float) -> None:
    A, B = bicycle.continuous_matrices(VEH, speed, MPC)
    # v_y' = r' = 0 with delta constant (psi and Y keep integrating).
    vy_r = np.linalg.solve(A[np.ix_(LAT, LAT)], -B[LAT, 0] * steer)
    expected = speed * steer / (VEH.wheelbase + bicycle.understeer_gradient(VEH) * speed**2)
    assert vy_r[1] == pytest.approx(expected, rel=1e-10)
    assert bicycle.steady_state_yaw_rate(VEH, speed, steer) == pytest.approx(expected, rel=1e-12)


def test_default_car_understeers() -> None:
    assert bicycle.understeer_gradient(VEH) > 0


@given(speed=st.floats(min_value=1.0, max_value=40.0))
@settings(deadline=None, max_examples=60)
def test_eigenvalues_stable(speed: float) -> None:
    params = LateralMpcParams(min_speed=1.0)
    A, _ = bicycle.continuous_matrices(VEH, speed, params)
    lat = np.linalg.eigvals(A[np.ix_(LAT, LAT)])
    assert np.all(lat.real < 0)
    full = np.sort_complex(np.linalg.eigvals(A))
    # Two pure integrators (psi, Y) and the two stable tyre modes.
    assert np.sum(np.abs(full) < 1e-9) == 2
    assert np.all(full.real < 1e-9)


def test_kinematics_rows() -> None:
    A, B = bicycle.continuous_matrices(VEH, 17.0, MPC)
    x = np.array([0.3, 0.02, 0.1, 1.0])
    xdot = A @ x + B[:, 0] * 0.01
    assert xdot[bicycle.IDX_PSI] == pytest.approx(0.1)  # psi' = r
    assert xdot[bicycle.IDX_Y] == pytest.approx(17.0 * 0.02 + 0.3)  # Y' = u psi + v_y


@pytest.mark.parametrize("speed", [5.0, 20.0, 40.0])
def test_euler_matches_matrix_exponential_to_second_order(speed: float) -> None:
    A, B = bicycle.continuous_matrices(VEH, speed, MPC)
    errors = []
    for dt in (0.004, 0.002, 0.001):
        Ad, Bd = bicycle.euler_matrices(VEH, speed, dt, MPC)
        # Exact zero-order-hold discretisation from one augmented exponential.
        M = np.zeros((5, 5))
        M[:4, :4], M[:4, 4:] = A, B
        E = scipy.linalg.expm(M * dt)
        errors.append(max(np.abs(Ad - E[:4, :4]).max(), np.abs(Bd - E[:4, 4:]).max()))
        # Leading term of the error is dt^2 / 2 * (A^2, A B).
        lead = max(np.abs(A @ A).max(), np.abs(A @ B).max()) * dt**2 / 2
        assert errors[-1] <= 1.2 * lead
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.6) & (ratios < 4.4))  # halving dt quarters the error


def test_speed_floor() -> None:
    low = bicycle.continuous_matrices(VEH, 0.0, MPC)
    floor = bicycle.continuous_matrices(VEH, MPC.min_speed, MPC)
    assert np.array_equal(low[0], floor[0]) and np.array_equal(low[1], floor[1])
    assert np.all(np.isfinite(low[0]))
    assert bicycle.model_speed(-3.0, MPC) == MPC.min_speed
    assert np.isnan(bicycle.model_speed(float("nan"), MPC))  # NaN is not hidden


@given(speed=st.floats(min_value=0.0, max_value=60.0))
@settings(deadline=None, max_examples=60)
def test_euler_model_stable_and_monotone_above_floor(speed: float) -> None:
    """Why min_speed is what it is: at the controller period forward Euler keeps the
    tyre modes stable and non-oscillating (real eigenvalues stay in (0, 1) or complex
    inside the unit circle) at every speed the model is used at."""
    Ad, _ = bicycle.euler_matrices(VEH, speed, TimingParams().controller_dt, MPC)
    lam = np.linalg.eigvals(Ad[np.ix_(LAT, LAT)])
    assert np.all(np.abs(lam) < 1.0)
    real = np.abs(lam.imag) < 1e-12
    assert np.all(lam.real[real] > 0.0)


def test_euler_unstable_below_floor_at_controller_period() -> None:
    """The floor is needed: at 1 m/s the Euler model blows up at dt = 20 ms."""
    Ad, _ = bicycle.euler_matrices(
        VEH, 1.0, TimingParams().controller_dt, LateralMpcParams(min_speed=0.5)
    )
    assert np.max(np.abs(np.linalg.eigvals(Ad[np.ix_(LAT, LAT)]))) > 1.0


def test_patterns_cover_every_entry() -> None:
    for speed in (0.5, 5.0, 33.0):
        Ad, Bd = bicycle.euler_matrices(VEH, speed, 0.02, MPC)
        assert np.all(Ad[~bicycle.STATE_PATTERN] == 0)
        assert np.all(Bd[~bicycle.INPUT_PATTERN] == 0)


@given(speed=st.floats(min_value=-5.0, max_value=60.0), dt=st.floats(min_value=1e-3, max_value=0.1))
@settings(deadline=None, max_examples=40)
def test_euler_entries_equal_identity_plus_dt_times_continuous(speed: float, dt: float) -> None:
    A, B = bicycle.continuous_matrices(VEH, speed, MPC)
    Ad, Bd = bicycle.euler_matrices(VEH, speed, dt, MPC)
    np.testing.assert_allclose(Ad, np.eye(4) + dt * A, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(Bd, dt * B, rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("speed", [15.0, 20.0, 30.0, 40.0])
def test_friction_steer_limit_is_the_steady_turn_at_that_acceleration(speed: float) -> None:
    """The linear model's steady state at the bound turns at the requested lateral
    acceleration (to the atan's curvature, < 0.5 % above 15 m/s)."""
    a = 0.9 * VEH.friction * 9.81
    limit = bicycle.friction_steer_limit(VEH, speed, a)
    assert limit < VEH.max_steer
    ay = speed * bicycle.steady_state_yaw_rate(VEH, speed, limit)
    assert ay == pytest.approx(a, rel=5e-3)


def test_friction_steer_limit_falls_with_speed_within_the_actuator_limit() -> None:
    a = 0.9 * VEH.friction * 9.81
    speeds = np.linspace(0.0, 45.0, 91)
    limits = np.array([bicycle.friction_steer_limit(VEH, v, a) for v in speeds])
    assert limits[0] == VEH.max_steer  # standstill: the actuator binds, no division by 0
    assert np.all(limits <= VEH.max_steer) and np.all(limits > 0.0)
    assert np.all(np.diff(limits) <= 0.0)
    # K_us a is the understeer margin over the kinematic angle: ~0.02 rad at 0.9 mu g
    margin = bicycle.understeer_gradient(VEH) * a
    assert limits[-1] == pytest.approx(np.arctan(VEH.wheelbase * a / 45.0**2) + margin)


@pytest.mark.parametrize("speed", [5.0, 10.0, 20.0, 30.0])
@pytest.mark.parametrize("steer", [-0.05, 0.02])
def test_steady_state_sideslip_is_the_linear_models_slip_on_its_circle(speed, steer) -> None:
    A, B = bicycle.continuous_matrices(VEH, speed, MPC)
    vy, r = np.linalg.solve(A[np.ix_(LAT, LAT)], -B[LAT, 0] * steer)
    kappa = r / speed  # [1/m] the circle the steady turn drives
    assert bicycle.steady_state_sideslip(VEH, speed, kappa) == pytest.approx(vy / speed, rel=1e-9)


@pytest.mark.parametrize("speed", [3.0, 4.0, 6.0])
def test_steady_state_sideslip_matches_the_nonlinear_plant_in_a_tight_turn(speed) -> None:
    """The plant held at 0.4 rad (a ~7 m urban turn): its body slip v_y / v_x is the
    formula's at its path curvature r / v_x within 0.005 rad (measured 0.0001-0.0023 rad
    of 0.21-0.23 rad: the nose lies well behind the CG's direction of travel)."""
    from sumo_apf.config import PlantParams
    from sumo_apf.vehicle import ActuatorCommand, EgoPlant

    plant = EgoPlant(VEH, PlantParams(), EgoPlant.initial_state(VEH, 0.0, 0.0, 0.0, speed))
    hold = 0.02 * VEH.mass * 9.81  # [N] against rolling and cornering losses
    for _ in range(400):
        st = plant.step(ActuatorCommand(0.4, hold), 0.01)
    beta = bicycle.steady_state_sideslip(VEH, st.vx, st.yaw_rate / st.vx)
    assert 0.2 < st.vy / st.vx < 0.25
    assert st.vy / st.vx == pytest.approx(beta, abs=0.005)
