"""What the speed QPs share: their plan, solver settings, column layout and rows.

The speed planners (``lane_change_speed``: eqs 15-20; ``car_following``: eqs 21-23;
``baseline.OptimalVelocityPlanner``: eq 34) are sparse QPs over N = ``horizon`` steps of
``dt`` with the states as variables, z = [x_1 .. x_N | inputs | extra], two states per
step, their rows in named blocks (``qp.RowBlocks``) on a persistent solver whose pattern
is built once (``qp.make_qp``). Accelerations are held over a step (zero-order hold), so
every prediction is exact for a point mass; ``SpeedPlan.s`` is the distance the ego
travels from where it is now. The formulations and their derivations are in
``docs/speed_qps.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import clarabel
import numpy as np
import scipy.sparse as sp

from sumo_apf.config import GRAVITY, SimConfig, SpeedPlanParams
from sumo_apf.qp import RowBlocks, default_settings

# Clarabel's default tolerances without iterative refinement: on the recorded QPs the
# planned speeds stay as close to a fresh default solve as clarabel's own defaults do
# (README, Performance). The budget is above qp's 100: an unavoidable collision (slack of
# tens of metres) needs more iterations than an ordinary plan.
SOLVER_MAX_ITER = 200  # [-]
OFF_ROW_B = 1.0  # [-] b of a switched-off row (all its A entries are 0: 0 <= 1)


def solver_settings() -> clarabel.DefaultSettings:
    """``qp.default_settings`` without iterative refinement and with
    ``SOLVER_MAX_ITER`` iterations."""
    s = default_settings()
    s.iterative_refinement_enable = False
    s.max_iter = SOLVER_MAX_ITER
    return s


@dataclass(frozen=True)
class SpeedPlanEgo:
    """What the speed planners need of the ego, its limits and the paper's eq 10."""

    length: float  # [m] the ego's (also the default length of other vehicles)
    cg_to_front: float  # [m] centre of gravity to front bumper
    cg_to_rear: float  # [m] centre of gravity to rear bumper
    friction_accel: float  # [m/s^2] mu g
    max_accel: float  # [m/s^2] the longitudinal controller's limits
    max_decel: float  # [m/s^2] (> 0)
    time_headway: float  # [s] t_h of eq 10's S_d = t_h v + d_0
    standstill_distance: float  # [m] d_0
    solver: str = "daqp"  # "daqp" | "clarabel" (``qp.solver``)

    @classmethod
    def of(cls, cfg: SimConfig) -> SpeedPlanEgo:
        veh = cfg.vehicle
        lim, apf = cfg.longitudinal, cfg.apf
        return cls(
            veh.length, veh.cg_to_front, veh.cg_to_rear, veh.friction * GRAVITY,
            lim.max_accel, lim.max_decel, apf.time_headway, apf.standstill_distance,
            cfg.qp.solver,
        )  # fmt: skip


@dataclass(frozen=True)
class SpeedPlan:
    t: np.ndarray  # [s] (N+1,) from 0
    s: np.ndarray  # [m] (N+1,) distance travelled along the path from the ego, s[0] = 0
    v: np.ndarray  # [m/s] (N+1,)
    a: np.ndarray  # [m/s^2] (N,) acceleration over each step
    status: str  # solver status, e.g. "Solved", "PrimalInfeasible", "NonFinite"
    solve_time: float  # [s] wall-clock time of the QP update(s) + solve(s)
    ok: bool  # feasible and finite
    qp_fallback: bool = False  # DAQP failed on (one of) its QP(s) and clarabel answered


def failed_plan(t: np.ndarray, status: str, solve_time: float, fallback: bool = False) -> SpeedPlan:
    """A plan that is not usable (NaN profile) on the times t [s]."""
    n = t.size - 1
    nan = np.full(n + 1, np.nan)
    return SpeedPlan(
        t.copy(), nan, nan.copy(), np.full(n, np.nan), status, solve_time, False, fallback
    )


def finite(*values: object) -> bool:
    """All values are numbers (or arrays of them) and finite."""
    try:
        for v in values:
            # a plain number (every plan's scalars) without a round trip through numpy
            ok = math.isfinite(v) if isinstance(v, float | int) else np.isfinite(
                np.asarray(v, dtype=float)).all()  # fmt: skip
            if not ok:
                return False
        return True
    except (TypeError, ValueError, OverflowError):
        return False


def check_params(params: SpeedPlanParams) -> None:
    if not params.dt > 0 or params.horizon < 2:
        raise ValueError("speed planners need dt > 0 and horizon >= 2")


def first_difference(n: int) -> sp.csr_matrix:
    """(n, n) first difference: (D a)_k = a_k - a_{k-1}, a_{-1} handled through q / b."""
    return sp.csr_matrix(sp.eye(n) - sp.eye(n, k=-1))


def predict_constant_accel(
    speed: np.ndarray, accel: np.ndarray, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement [m] and speed [m/s], shape (n, len(t)), of point masses with speeds
    ``speed`` [m/s] that keep their accelerations ``accel`` [m/s^2] over the times t [s]
    and stop (never reverse) when braking to rest.
    """
    v = np.maximum(np.asarray(speed, float), 0.0)[:, None]
    a = np.asarray(accel, float)[:, None]
    # a tiny braking a gives t_stop = inf (overflow), which is the right answer
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        t_stop = np.where(a < 0.0, v / -a, np.inf)
    tt = np.minimum(t[None, :], t_stop)
    return v * tt + 0.5 * a * tt * tt, np.maximum(v + a * tt, 0.0)


def predict_one_constant_accel(
    speed: float, accel: float, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``predict_constant_accel`` of one point mass (plain floats in, the same floats
    out, shape (len(t),)): the car-following MPC's leader, every plan."""
    v = max(speed, 0.0)
    tt = np.minimum(t, v / -accel) if accel < 0.0 else t
    return v * tt + 0.5 * accel * tt * tt, np.maximum(v + accel * tt, 0.0)


def speed_along(
    s: np.ndarray, s_ego: float, v_ego: float, plan: SpeedPlan, brake_decel: float
) -> np.ndarray:
    """[m/s] planned speed at arc lengths s [m]; without a plan, braking at ``brake_decel``
    [m/s^2] from the ego's speed v_ego [m/s] at s_ego [m]: v^2 = v_ego^2 - 2 b (s - s_ego)."""
    if plan.ok:
        return np.interp(s - s_ego, plan.s, plan.v)
    ahead = np.maximum(s - s_ego, 0.0)
    return np.sqrt(np.maximum(v_ego**2 - 2.0 * brake_decel * ahead, 0.0))


@dataclass(frozen=True)
class Horizon:
    """Columns of z = [x_1 .. x_N | u_0 .. u_{M-1} | extra] with x_k = (p_k, w_k): p the
    position-like state (s_k or Dds_k), w the speed-like one (v_k or Dv_k)."""

    n: int  # [-] N steps
    n_inputs: int  # [-] M
    n_extra: int = 0  # [-] e.g. a slack

    @property
    def size(self) -> int:
        return 2 * self.n + self.n_inputs + self.n_extra

    @property
    def first(self) -> slice:
        """p_1 .. p_N"""
        return slice(0, 2 * self.n, 2)

    @property
    def second(self) -> slice:
        """w_1 .. w_N"""
        return slice(1, 2 * self.n, 2)

    @property
    def inputs(self) -> slice:
        return slice(2 * self.n, 2 * self.n + self.n_inputs)

    def extra(self, i: int = 0) -> int:
        """Column of extra variable i."""
        return 2 * self.n + self.n_inputs + i

    def states(self, coef: list[float]) -> sp.spmatrix:
        """(N, 2N) rows coef[0] p_k + coef[1] w_k, one per step."""
        return sp.kron(sp.eye(self.n), [coef])

    def rows(
        self,
        states: sp.spmatrix | None = None,
        inputs: sp.spmatrix | None = None,
        extra: sp.spmatrix | np.ndarray | None = None,
    ) -> sp.spmatrix:
        """Rows over all of z from blocks on the states (m, 2N), the inputs (m, M) and the
        extra columns (m, E); a block not given is zero."""
        m = next(b.shape[0] for b in (states, inputs, extra) if b is not None)
        widths = (2 * self.n, self.n_inputs, self.n_extra)
        blocks = [sp.csr_matrix((m, w)) if b is None else b
                  for b, w in zip((states, inputs, extra), widths, strict=True) if w]  # fmt: skip
        return sp.hstack(blocks)

    def dynamics(self, A_d: np.ndarray, B_d: np.ndarray, hold: sp.spmatrix) -> sp.spmatrix:
        """(2N, |z|) x_{k+1} - A_d x_k - B_d u_(k) = b_k (x_0 enters through b): ``hold``
        (N, M) picks the input that acts at each step."""
        shift = sp.eye(self.n, k=-1)
        return self.rows(sp.eye(2 * self.n) - sp.kron(shift, A_d), -sp.kron(hold, B_d))


def double_integrator(dt: float) -> tuple[np.ndarray, np.ndarray]:
    """(A_d, B_d) of x = [s, v] under an acceleration held over dt [s] (exact)."""
    return np.array([[1.0, dt], [0.0, 1.0]]), np.array([[0.5 * dt * dt], [dt]])


def double_integrator_rows(horizon: Horizon, dt: float) -> RowBlocks:
    """The rows the lane-change QP and eq 34 share on z = [s_1, v_1 .. s_N, v_N | a_0 ..
    a_{N-1} | ...]: the dynamics (x_0 = [0, v_0] through b), then "v_max" (v_k <= b),
    "v_min" (-v_k <= b), "a_max" (a_k <= b), "a_min" (-a_k <= b), N rows each."""
    n = horizon.n
    rows = RowBlocks(horizon.size)
    rows.equal("dynamics", horizon.dynamics(*double_integrator(dt), sp.eye(n)))
    sel_v = horizon.states([0.0, 1.0])
    rows.below("v_max", horizon.rows(sel_v))
    rows.below("v_min", horizon.rows(-sel_v))
    rows.below("a_max", horizon.rows(inputs=sp.eye(n)))
    rows.below("a_min", horizon.rows(inputs=-sp.eye(n)))
    return rows
