"""The linear 2-DOF bicycle model of the lateral MPC (paper eqs 24-27).

State x = [v_y, psi, r, Y]: body lateral velocity [m/s], yaw [rad], yaw rate [rad/s]
and lateral position [m] in a frame whose x axis is (nearly) aligned with the vehicle,
so the kinematics Y' = u sin(psi) + v_y cos(psi) linearise to Y' = u psi + v_y. The
longitudinal position X is not needed by the lateral controller and is left out.
Input: the road-wheel angle delta [rad]. Linear tyres on each axle:

    F_yf = C_f alpha_f,  alpha_f = delta - (v_y + l_f r) / u
    F_yr = C_r alpha_r,  alpha_r = -(v_y - l_r r) / u

(the paper prints C_f and l_f in the rear-axle terms; both are typos). The model is
singular at u = 0, so the speed is floored at ``LateralMpcParams.min_speed``.
"""

from __future__ import annotations

import math

import numpy as np

from sumo_apf.config import LateralMpcParams, VehicleParams

N_STATES = 4  # [v_y, psi, r, Y]
N_INPUTS = 1  # [delta]
IDX_VY, IDX_PSI, IDX_R, IDX_Y = 0, 1, 2, 3

# Entries of A_d = I + dt A and B_d = dt B that can be non-zero for some speed and
# some vehicle; the MPC's sparsity pattern is built from these, never from values.
STATE_PATTERN = np.array(
    [
        [1, 0, 1, 0],
        [0, 1, 1, 0],
        [1, 0, 1, 0],
        [1, 1, 0, 1],
    ],
    dtype=bool,
)
INPUT_PATTERN = np.array([[1], [0], [1], [0]], dtype=bool)


_DEFAULT_MPC = LateralMpcParams()


def model_speed(speed: float, params: LateralMpcParams) -> float:
    """[m/s] the speed the model is linearised at: ``speed`` floored at ``min_speed``."""
    return speed if speed != speed else max(float(speed), params.min_speed)  # NaN stays NaN


def continuous_matrices(
    vehicle: VehicleParams, speed: float, params: LateralMpcParams | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Continuous (A (4, 4), B (4, 1)) of x' = A x + B delta at speed ``speed`` [m/s]."""
    u = model_speed(speed, params or _DEFAULT_MPC)
    m, iz = vehicle.mass, vehicle.yaw_inertia
    lf, lr = vehicle.lf, vehicle.lr
    cf, cr = vehicle.cornering_stiffness_front, vehicle.cornering_stiffness_rear
    A = np.array(
        [
            [-(cf + cr) / (m * u), 0.0, (lr * cr - lf * cf) / (m * u) - u, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [(lr * cr - lf * cf) / (iz * u), 0.0, -(lf * lf * cf + lr * lr * cr) / (iz * u), 0.0],
            [1.0, u, 0.0, 0.0],
        ]
    )
    B = np.array([[cf / m], [0.0], [lf * cf / iz], [0.0]])
    return A, B


def euler_matrices(
    vehicle: VehicleParams, speed: float, dt: float, params: LateralMpcParams | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Forward-Euler (A_d = I + dt A, B_d = dt B) for a step ``dt`` [s] (paper Sec 3.2).

    Entry by entry in floats (the MPC calls this every tick); equal to
    ``I + dt * continuous_matrices(...)`` (tests/test_bicycle.py).
    """
    u = model_speed(speed, params or _DEFAULT_MPC)
    m, iz = vehicle.mass, vehicle.yaw_inertia
    lf, lr = vehicle.lf, vehicle.lr
    cf, cr = vehicle.cornering_stiffness_front, vehicle.cornering_stiffness_rear
    h = dt
    coupling = lr * cr - lf * cf
    # one flat list per matrix, reshaped: a nested list costs numpy a pass per row
    Ad = np.array(
        [
            1.0 - h * (cf + cr) / (m * u), 0.0, h * (coupling / (m * u) - u), 0.0,
            0.0, 1.0, h, 0.0,
            h * coupling / (iz * u), 0.0, 1.0 - h * (lf * lf * cf + lr * lr * cr) / (iz * u), 0.0,
            h, h * u, 0.0, 1.0,
        ]
    ).reshape(4, 4)  # fmt: skip
    Bd = np.array([h * cf / m, 0.0, h * lf * cf / iz, 0.0]).reshape(4, 1)
    return Ad, Bd


def understeer_gradient(vehicle: VehicleParams) -> float:
    """[s^2/m] K_us = m / L (l_r / C_f - l_f / C_r); > 0 means understeer."""
    cf, cr = vehicle.cornering_stiffness_front, vehicle.cornering_stiffness_rear
    return vehicle.mass / vehicle.wheelbase * (vehicle.lr / cf - vehicle.lf / cr)


def steady_state_yaw_rate(vehicle: VehicleParams, speed: float, steer: float) -> float:
    """[rad/s] u delta / (L + K_us u^2), the textbook steady-state yaw rate."""
    return speed * steer / (vehicle.wheelbase + understeer_gradient(vehicle) * speed**2)


def steady_state_sideslip(vehicle: VehicleParams, speed: float, curvature) -> np.ndarray | float:
    """[rad] body slip angle beta = v_y / u at the CG of the linear model turning steadily
    on a path of ``curvature`` [1/m] at ``speed`` [m/s]: (l_r - m l_f u^2 / (C_r L)) kappa.

    The CG's velocity points along the path, so the body's yaw lies ``beta`` behind the
    path's heading (a left turn, kappa > 0: beta > 0, the nose turned less than the path).
    At low speed this is the kinematic l_r kappa (0.23 rad on a 7 m radius); it falls
    through zero at u^2 = l_r C_r L / (m l_f) (~18 m/s for the default car) and stays
    small beyond on any road a car can take at that speed.
    """
    m, L = vehicle.mass, vehicle.wheelbase
    lag = m * vehicle.lf * speed * speed / (vehicle.cornering_stiffness_rear * L)
    return (vehicle.lr - lag) * curvature


def friction_steer_limit(vehicle: VehicleParams, speed: float, lateral_accel: float) -> float:
    """[rad] the steady-state road-wheel angle that turns at ``lateral_accel`` [m/s^2] at
    ``speed`` [m/s]: atan(L a / u^2) + K_us a (kinematic turn plus the understeer the
    tyres need at that acceleration), within the actuator's ``max_steer``.

    Bounding the steering by it at a = (share of) mu g keeps a steady turn inside the
    friction circle at any speed; at low speed the actuator limit binds instead.
    """
    u2 = float(speed) * float(speed)
    kinematic = math.atan2(vehicle.wheelbase * lateral_accel, u2)  # pi/2 at standstill
    limit = kinematic + understeer_gradient(vehicle) * lateral_accel
    return min(max(limit, 0.0), vehicle.max_steer)
