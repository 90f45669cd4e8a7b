"""Speed planners of the paper: the lane-change QP (eqs 15-20) and the car-following
MPC (eqs 21-23). Both are written as sparse QPs with the states as variables, their
rows in named blocks (``qp.RowBlocks``), on a persistent solver whose pattern is built
once (``qp.make_qp``: DAQP by default, which eliminates the dynamics' equalities so it
sees only the inputs; clarabel solves the sparse form as written). Each call scatters
new numbers into q, b and (for the lane-change QP) A's CSC data with numpy, never
looping over the horizon.

Common conventions: N = ``params.horizon`` steps of ``params.dt``; accelerations are
held constant over a step (zero-order hold), so every prediction below is exact for a
point mass; ``SpeedPlan.s`` is the distance the ego travels from where it is now.

Other vehicles are predicted with constant acceleration, speed clamped at 0 (a braking
car stops, never reverses). A measured acceleration is used only when it makes the
other vehicle more dangerous (a car ahead braking, a car behind speeding up); the
helpful direction is taken as 0, since nothing guarantees it lasts 5 s. With obstacle
prediction on (``planner.prediction``, ``sumo_apf/prediction_obstacles.py``) the caller
passes the accelerations its mode predicts (0 for cv / lane) and they are used as given.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import clarabel
import numpy as np
import scipy.sparse as sp

from sumo_apf.config import (
    GRAVITY,
    ApfParams,
    LongitudinalParams,
    QpParams,
    SpeedPlanParams,
    VehicleParams,
)
from sumo_apf.qp import QpResult, RowBlocks, default_settings, make_qp

# Both speed QPs keep clarabel's default tolerances and skip iterative refinement
# (~40 % of a solve). On the recorded QPs of tests/test_qp_settings.py the planned
# speeds then sit as close to a fresh default solve (<= 7e-4 m/s) as clarabel's own
# defaults do in a solver updated in place (5e-4 m/s); the 1e-6 tolerances used before
# saved one iteration but moved lane-change speeds by up to 7.5e-3 m/s.
# Plans take 5-10 (lane change) and ~10, p99 32 (car following) iterations; an
# unavoidable collision (slack of tens of metres) took up to ~150, over qp's 100.
SOLVER_MAX_ITER = 200  # [-]
_OFF_ROW_B = 1.0  # [-] b of a switched-off row (all its A entries are 0: 0 <= 1)
_MIN_CURVATURE = 1e-9  # [1/m] floor of |kappa| in eq 16 (a straight line: no bound)
_SLIP_TOLERANCE = 1e-3  # [m/s] a planned speed this far above eq 16 is a violation
_NOMINAL_MIN_SPEED = 0.1  # [m/s] speed floor when timing the nominal profile (no 1/0)


def solver_settings() -> clarabel.DefaultSettings:
    """``qp.default_settings`` without iterative refinement and with
    ``SOLVER_MAX_ITER`` iterations."""
    s = default_settings()
    s.iterative_refinement_enable = False
    s.max_iter = SOLVER_MAX_ITER
    return s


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


@dataclass(frozen=True)
class OtherVehicles:
    """Vehicles the lane-change QP must keep S_e from (the caller picks which apply).

    rel_s is the other vehicle's footprint centre minus the ego's centre of gravity
    along the road (positive ahead); ``length=None`` means every other vehicle is as
    long as the ego.
    """

    rel_s: np.ndarray  # [m]
    speed: np.ndarray  # [m/s]
    accel: np.ndarray  # [m/s^2]
    length: np.ndarray | None = None  # [m]
    # True: the ego ends up behind it; None: whoever is ahead now (rel_s >= 0). A merge
    # may choose to let a vehicle that is behind now pass first.
    stay_behind: np.ndarray | None = None
    # True: ``accel`` is the caller's prediction, used in both directions; False: only
    # the dangerous direction of the measured acceleration (module docstring)
    accel_as_given: bool = False

    @classmethod
    def none(cls) -> OtherVehicles:
        z = np.zeros(0)
        return cls(z, z, z, z)


def predict_constant_accel(
    speed: np.ndarray, accel: np.ndarray, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement [m] and speed [m/s], shape (n, len(t)), of point masses that keep
    their acceleration and stop (never reverse) when braking to rest.
    """
    v = np.maximum(np.asarray(speed, float), 0.0)[:, None]
    a = np.asarray(accel, float)[:, None]
    # a tiny braking a gives t_stop = inf (overflow), which is the right answer
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        t_stop = np.where(a < 0.0, v / -a, np.inf)
    tt = np.minimum(t[None, :], t_stop)
    return v * tt + 0.5 * a * tt * tt, np.maximum(v + a * tt, 0.0)


def _data_positions(pattern: sp.csc_matrix, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """Positions in ``pattern.data`` of (rows[i], cols[i]) (binary search, vectorised)."""
    n_rows = pattern.shape[0]
    col_of = np.repeat(np.arange(pattern.shape[1]), np.diff(pattern.indptr))
    keys = col_of.astype(np.int64) * n_rows + pattern.indices
    want = np.asarray(cols, np.int64).ravel() * n_rows + np.asarray(rows, np.int64).ravel()
    pos = np.searchsorted(keys, want)
    if np.any(pos >= keys.size) or np.any(keys[np.minimum(pos, keys.size - 1)] != want):
        raise ValueError("an entry is not in the sparsity pattern")
    return pos


def _difference(n: int) -> sp.csr_matrix:
    """(n, n) first difference: (D a)_k = a_k - a_{k-1}, a_{-1} handled through q / b."""
    return sp.csr_matrix(sp.eye(n) - sp.eye(n, k=-1))


def _failed(t: np.ndarray, status: str, solve_time: float, fallback: bool = False) -> SpeedPlan:
    n = t.size - 1
    nan = np.full(n + 1, np.nan)
    return SpeedPlan(
        t.copy(), nan, nan.copy(), np.full(n, np.nan), status, solve_time, False, fallback
    )


def _finite(*values: object) -> bool:
    try:
        return all(np.all(np.isfinite(np.asarray(v, dtype=float))) for v in values)
    except (TypeError, ValueError):
        return False


def _check_params(params: SpeedPlanParams) -> None:
    if not params.dt > 0 or params.horizon < 2:
        raise ValueError("speed planners need dt > 0 and horizon >= 2")


# ======================================================================== lane change


class LaneChangeSpeedPlanner:
    """Speed profile along a committed lane-change path, eqs 15-20.

    Decision vector (ego as a double integrator along the path, input a):

        z = [s_1, v_1, ..., s_N, v_N | a_0 .. a_{N-1}]

    Equalities s_{k+1} = s_k + v_k dt + a_k dt^2 / 2, v_{k+1} = v_k + a_k dt
    (s_0 = 0, v_0 given). Why a as the input, not Delta a: the tracker consumes a
    speed profile, and eq 17 penalises only Delta a, so (a_k - a_{k-1})^2 goes straight
    into P (tridiagonal block, a_{-1} = the ego's acceleration through q) without extra
    variables or equality rows.

    Cost (eq 17): sum_k omega_v (v_k - v_0)^2 + omega_Da (a_k - a_{k-1})^2.

    Hard inequalities, in this row order after the equalities:
      v_k <= min(v_max_k, V_slip,k)      N rows (eq 16, v_max_k as below)
      -v_k <= -v_min                     N rows
      a_k <= a_max, -a_k <= -a_min       2N rows
      safety (eqs 18-19)                 max_vehicles x N rows, one entry each

    Safety: |s_e - s_i| >= S_e is fixed per vehicle from where it is now, so it is
    linear: a vehicle with rel_s >= 0 is stayed behind, s_e(k) + (ego front) + S_e <=
    s_i(k) - L_i/2; one with rel_s < 0 is stayed ahead of, s_e(k) - (ego rear) >=
    s_i(k) + L_i/2 + S_e. S_e = S_d = t_h v + d_0 (eq 10) at the follower's speed now: the
    ego's for a vehicle ahead, the other vehicle's for one behind (the paper uses the ego's
    for both, which demands 30 m ahead of a parked car).
    Fixed pattern: rows are allocated for ``lc_max_vehicles`` vehicles; a row in use
    has +1 (behind) or -1 (ahead) on s_k, an unused row has 0 and b = 1 (0 <= 1).
    More vehicles than rows rebuild the QP once with twice the rows.

    Horizon: constraints hold at the steps whose nominal position (below) is on the
    path, s_bar_k <= S_p (the paper's N_p = S_p / v); the cost runs over all N steps.

    Anti-slip bound (eq 16) v <= sqrt(mu g / |kappa(s)|) depends on the decision
    variable s. It is made linear by evaluating it at nominal positions s_bar_k: at
    step k the largest |kappa| over the window s_bar_k -+ (v_0 dt / 2 + a_w t_k^2 / 2)
    (the distance between samples plus a growing margin, a_w =
    ``lc_slip_window_accel``) bounds v_k. The first s_bar is the fastest
    eq-16-feasible profile from v_0 (``nominal_positions``: backward / forward pass
    along s, capped at v_0), so a plan that must slow for a bend finds the bound at
    the time it actually gets there (s_bar = v_0 t_k put the bend too early in time
    and refused feasible slow-downs). If the solved plan still breaks eq 16 at its own
    positions, s_bar is set to those and the QP solved again (at most
    ``lc_slip_refinements`` times); a plan that still breaks it is refused (status
    "SlipBound"). Steps past the path end (s_bar_k > S_p, the paper's N_p = S_p / v)
    carry neither eq 16 nor the safety rows.

    v_max_k = max(v_max, v_0 - a_dec t_k): an ego already above v_max is only asked
    to come down at full deceleration, so this bound alone never makes it infeasible.
    Infeasible (status from the solver, e.g. "PrimalInfeasible") means: do not change
    lane now.
    """

    def __init__(
        self,
        params: SpeedPlanParams,
        vehicle: VehicleParams,
        apf: ApfParams,
        limits: LongitudinalParams,
        qp: QpParams | None = None,
    ) -> None:
        _check_params(params)
        self.params = params
        self.vehicle = vehicle
        self.apf = apf
        self.solver = (qp or QpParams()).solver
        self.qp_fallbacks = 0  # [-] QPs DAQP failed and clarabel answered
        self.n = int(params.horizon)
        self.dt = float(params.dt)
        self.t = self.dt * np.arange(self.n + 1)
        self.a_max = min(params.lc_max_accel, limits.max_accel)  # [m/s^2]
        self.a_min = -min(params.lc_max_decel, limits.max_decel)  # [m/s^2]
        self.v_min = params.lc_min_speed  # [m/s]
        self._build(max(int(params.lc_max_vehicles), 1))

    # ---------------------------------------------------------------- construction

    def _build(self, capacity: int) -> None:
        n, dt, p = self.n, self.dt, self.params
        self.capacity = capacity
        nx = 2 * n
        nz = nx + n
        self._ia = nx  # first column of a

        # cost: v entries and the jerk block; a_{-1} enters through q.
        p_diag = np.tile([0.0, 2.0 * p.lc_weight_speed], n)
        diff = _difference(n)
        P = sp.block_diag(
            [sp.diags(p_diag), 2.0 * p.lc_weight_jerk * (diff.T @ diff)], format="csc"
        )

        A_d = np.array([[1.0, dt], [0.0, 1.0]])
        B_d = np.array([[0.5 * dt * dt], [dt]])
        shift = sp.eye(n, k=-1)
        eq = sp.hstack([sp.eye(nx) - sp.kron(shift, A_d), -sp.kron(sp.eye(n), B_d)])

        sel_s = sp.kron(sp.eye(n), [[1.0, 0.0]])
        sel_v = sp.kron(sp.eye(n), [[0.0, 1.0]])
        z_a = sp.csr_matrix((n, n))
        z_x = sp.csr_matrix((n, nx))
        rows = self._rows = RowBlocks(nz)
        rows.equal("dynamics", eq)
        rows.below("v_max", sp.hstack([sel_v, z_a]))
        rows.below("v_min", sp.hstack([-sel_v, z_a]))
        rows.below("a_max", sp.hstack([z_x, sp.eye(n)]))
        rows.below("a_min", sp.hstack([z_x, -sp.eye(n)]))
        safe = sp.hstack([sp.kron(np.ones((capacity, 1)), sel_s), sp.csr_matrix((capacity * n, n))])
        rows.below("safety", safe)  # vehicle j, step k: row j N + k
        self._qp = make_qp(self.solver, P, rows.matrix(), rows.n_eq, solver_settings())
        pattern = self._qp.A_pattern
        self._A_data = pattern.data.copy()
        j, k = np.meshgrid(np.arange(capacity), np.arange(n), indexing="ij")
        self._pos_safe = _data_positions(pattern, rows["safety"].start + j * n + k, 2 * k)

        self._q = np.zeros(nz)
        self._b = np.zeros(rows.m)
        self._b[rows["a_max"]] = self.a_max
        self._b[rows["a_min"]] = -self.a_min
        self._b[rows["v_min"]] = -self.v_min
        self._q_v = 2 * np.arange(n) + 1
        self._A_d = A_d

    # ---------------------------------------------------------------- public API

    def plan(
        self,
        v0: float,
        a0: float,
        path_s: np.ndarray,
        path_curvature: np.ndarray,
        others: OtherVehicles | None = None,
        v_max: float | None = None,
        enter_s: float = 0.0,
        gap: tuple[float, float] | None = None,
        v_target: float | None = None,
    ) -> SpeedPlan:
        """Speed profile along the path; ``ok=False`` means "do not change lane now".

        v0, a0: the ego's speed [m/s] and acceleration [m/s^2] now (v0 is eq 17's v_0).
        path_s [m] (non-decreasing, 0 = the ego; samples behind it are allowed) and
        path_curvature [1/m]: the path, whose end S_p = path_s[-1] is the constraint
        horizon; kappa beyond it is held.
        v_max [m/s]: speed cap (default ``params.max_speed``).
        enter_s [m]: the safety rows hold from where the nominal profile reaches this
        along the path (where the ego's footprint enters the target lane); 0, the paper's:
        over the whole change.
        gap: (time headway [s], standstill distance [m]) of S_e; None: eq 10's t_h, d_0.
        v_target [m/s]: the speed eq 17's cost holds to; None: v0 (the paper's).
        """
        others = others if others is not None else OtherVehicles.none()
        try:
            cap = self.params.max_speed if v_max is None else float(v_max)
            cap = min(cap, self.params.max_speed)
            path_s = np.asarray(path_s, dtype=float).ravel()
            kappa = np.asarray(path_curvature, dtype=float).ravel()
            rel_s = np.asarray(others.rel_s, dtype=float).ravel()
            speed = np.asarray(others.speed, dtype=float).ravel()
            accel = np.asarray(others.accel, dtype=float).ravel()
            if others.length is None:
                length = np.full(rel_s.size, self.vehicle.length)
            else:
                length = np.asarray(others.length, dtype=float).ravel()
            behind = rel_s >= 0.0 if others.stay_behind is None else others.stay_behind
            behind = np.asarray(behind, dtype=bool).ravel()
        except (TypeError, ValueError):
            return _failed(self.t, "BadInput", 0.0)
        if not _finite(v0, a0, path_s, kappa, rel_s, speed, accel, length, cap):
            return _failed(self.t, "NonFinite", 0.0)
        if (
            path_s.size < 1
            or kappa.shape != path_s.shape
            or not (speed.size == accel.size == length.size == rel_s.size == behind.size)
            or np.any(np.diff(path_s) < 0)
        ):
            return _failed(self.t, "BadShape", 0.0)
        if rel_s.size > self.capacity:
            self._build(max(2 * self.capacity, rel_s.size))

        if not others.accel_as_given:
            # the measured acceleration only where it makes the vehicle more dangerous
            accel = np.where(behind, np.minimum(accel, 0.0), np.maximum(accel, 0.0))
        v0 = max(float(v0), 0.0)
        a0 = min(max(float(a0), self.a_min), self.a_max)
        t, p = self.t, self.params
        tk = t[1:]
        mu_g = self.vehicle.friction * GRAVITY
        # nominal positions: the fastest eq-16-feasible profile from v0 at s = 0 (the
        # ego; samples behind it dropped), capped at v0
        fwd = path_s > 0.0
        s_bar = nominal_positions(
            np.r_[0.0, path_s[fwd]],
            np.r_[np.interp(0.0, path_s, kappa), kappa[fwd]],
            mu_g,
            min(v0, cap),
            v0,
            self.a_max,
            -self.a_min,
            tk,
        )
        active = s_bar <= path_s[-1] + 1e-9  # the paper's N_p = S_p / v
        active[0] = True  # at least one step is constrained

        # ---- q and the parts of b that do not depend on eq 16
        q = self._q.copy()
        q[self._q_v] = -2.0 * p.lc_weight_speed * (v0 if v_target is None else v_target)
        q[self._ia] = -2.0 * p.lc_weight_jerk * a0
        rows = self._rows
        b = self._b.copy()
        b[rows["dynamics"]][:2] = self._A_d @ np.array([0.0, v0])  # x_1 = A_d x_0 + B_d a_0
        v_cap = np.maximum(cap, v0 + self.a_min * tk)

        safe = active & (s_bar >= enter_s - 1e-9)
        if enter_s <= 0.0:
            safe[0] = True
        t_h, d_0 = gap if gap is not None else (self.apf.time_headway, self.apf.standstill_distance)
        A_data, b_safe = self._safety(v0, rel_s, speed, accel, length, safe, behind, t_h, d_0)
        b[rows["safety"]] = b_safe

        # ---- eq 16 on windows around the nominal, then around the plan's own positions
        half = 0.5 * v0 * self.dt + 0.5 * p.lc_slip_window_accel * tk * tk
        total, fell_back = 0.0, False
        for _ in range(int(p.lc_slip_refinements) + 1):
            k_max = _max_abs_on_windows(path_s, kappa, s_bar - half, s_bar + half)
            v_slip = np.sqrt(mu_g / np.maximum(k_max, _MIN_CURVATURE))
            b[rows["v_max"]] = np.where(active, np.minimum(v_cap, v_slip), v_cap)
            res = self._qp.solve(q, b, A_data=A_data)
            total += res.solve_time
            fell_back |= res.fallback
            self.qp_fallbacks += res.fallback
            if not res.ok:
                return _failed(t, res.status, total, fell_back)
            s_sol, v_sol, a_sol = self._unpack(res, v0)
            kap = np.abs(np.interp(s_sol[1:], path_s, kappa))
            bound = np.sqrt(mu_g / np.maximum(kap, _MIN_CURVATURE))
            if np.all(v_sol[1:][active] <= bound[active] + _SLIP_TOLERANCE):
                return SpeedPlan(t.copy(), s_sol, v_sol, a_sol, res.status, total, True,
                                 fell_back)  # fmt: skip
            s_bar = s_sol[1:]
        return _failed(t, "SlipBound", total, fell_back)

    # ---------------------------------------------------------------- internals

    def _safety(
        self,
        v0: float,
        rel_s: np.ndarray,
        speed: np.ndarray,
        accel: np.ndarray,
        length: np.ndarray,
        active: np.ndarray,
        ahead: np.ndarray,
        t_h: float,
        d_0: float,
    ) -> tuple[np.ndarray, np.ndarray]:
        """(A data, b of the safety rows) for these vehicles (eqs 18-19, linearised);
        ``ahead``: the vehicles the ego stays behind."""
        n, cap = self.n, self.capacity
        veh = self.vehicle
        # [m] S_e = S_d (eq 10) of whoever follows: the ego behind a vehicle ahead, the
        # other vehicle behind the ego (a parked car behind needs no 30 m gap).
        follower_speed = np.where(ahead, v0, np.maximum(speed, 0.0))[:, None]
        s_e = t_h * follower_speed + d_0
        disp, _ = predict_constant_accel(speed, accel, self.t[1:])
        s_i = rel_s[:, None] + disp  # [m] (m, N) other's centre, from the ego's start
        half = 0.5 * length[:, None]
        bound_behind = s_i - half - veh.cg_to_front - s_e  # s_e(k) <= this
        bound_ahead = -(s_i + half + veh.cg_to_rear + s_e)  # -s_e(k) <= this
        sign = np.where(ahead, 1.0, -1.0)[:, None] * active[None, :]
        rows_b = np.where(ahead[:, None], bound_behind, bound_ahead)
        rows_b = np.where(active[None, :], rows_b, _OFF_ROW_B)

        coef = np.zeros((cap, n))
        b_safe = np.full((cap, n), _OFF_ROW_B)
        m = rel_s.size
        coef[:m] = sign
        b_safe[:m] = rows_b
        A_data = self._A_data.copy()
        A_data[self._pos_safe.ravel()] = coef.ravel()
        return A_data, b_safe.ravel()

    def _unpack(self, res: QpResult, v0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        x = res.x
        s = np.r_[0.0, x[0 : self._ia : 2]]
        v = np.r_[v0, x[1 : self._ia : 2]]
        a = x[self._ia : self._ia + self.n].copy()
        return s, v, a


def nominal_positions(
    path_s: np.ndarray,
    kappa: np.ndarray,
    mu_g: float,
    v_target: float,
    v0: float,
    accel: float,
    decel: float,
    t: np.ndarray,
) -> np.ndarray:
    """[m] positions at times t of the fastest profile along the path that starts at v0,
    never exceeds v_target or eq 16 at the path samples, and changes speed within
    +accel / -decel: the classic backward / forward pass, each a cumulative minimum of
    v^2 -+ 2 a s (O(M), no loop). Past the path's end the last speed is held.
    """
    v_lim = np.minimum(np.sqrt(mu_g / np.maximum(np.abs(kappa), _MIN_CURVATURE)), v_target)
    u = v_lim**2 + 2.0 * decel * path_s  # backward: v^2(s) <= V(s')^2 + 2 d (s' - s)
    vb2 = np.minimum.accumulate(u[::-1])[::-1] - 2.0 * decel * path_s
    c = vb2.copy()
    c[0] = min(c[0], v0 * v0) if v0 > 0.0 else 0.0
    w = c - 2.0 * accel * path_s  # forward: v^2(s) <= v^2(s') + 2 a (s - s')
    v2 = np.minimum(np.minimum.accumulate(w) + 2.0 * accel * path_s, vb2)
    v = np.sqrt(np.maximum(v2, 0.0))
    v = np.maximum(v, _NOMINAL_MIN_SPEED)
    dt_seg = 2.0 * np.diff(path_s) / (v[:-1] + v[1:])
    t_of_s = np.r_[0.0, np.cumsum(dt_seg)]
    s = np.interp(t, t_of_s, path_s)
    return np.where(t > t_of_s[-1], path_s[-1] + v[-1] * (t - t_of_s[-1]), s)


def _max_abs_on_windows(
    path_s: np.ndarray, kappa: np.ndarray, lo: np.ndarray, hi: np.ndarray
) -> np.ndarray:
    """max |kappa(s)| over each [lo_k, hi_k] of the piecewise-linear kappa (held at the
    ends): the samples inside the window and the interpolated window ends.
    """
    ak = np.abs(kappa)
    inside = (path_s[None, :] >= lo[:, None]) & (path_s[None, :] <= hi[:, None])
    k_in = np.max(np.where(inside, ak[None, :], 0.0), axis=1)
    k_lo = np.abs(np.interp(lo, path_s, kappa))
    k_hi = np.abs(np.interp(hi, path_s, kappa))
    return np.maximum(k_in, np.maximum(k_lo, k_hi))


# ======================================================================== car following


class CarFollowingMpc:
    """Car-following MPC of eqs 21-23 (and cruise when there is no leader).

    State x = [Dds, Dv]: Dds = ds - S_d the clearance error, ds the bumper-to-bumper
    gap, S_d = t_h v_h + d_0 (eq 10 at the ego's *predicted* speed), Dv = v_obs - v_h.

    Derivation. Over a step of dt with the ego's acceleration a_h held (zero-order
    hold) and the leader moving by D_obs,k and changing speed by w_v,k:

        ds(k+1)  = ds(k) + D_obs,k - v_h(k) dt - a_h dt^2 / 2
        S_d(k+1) = S_d(k) + t_h a_h dt                (S_d grows as the ego speeds up)
        v_h(k)   = v_obs(k) - Dv(k)

    so, exactly,

        Dds(k+1) = Dds(k) + Dv(k) dt - (t_h dt + dt^2 / 2) a_h(k) + w_d,k
        Dv(k+1)  = Dv(k) - a_h(k) dt + w_v,k

    with w_d,k = D_obs,k - v_obs(k) dt and w_v,k = v_obs(k+1) - v_obs(k). For a leader
    at constant a_obs, w_d = a_obs dt^2 / 2 and w_v = a_obs dt: this is the paper's
    eq 21 with Dv = v_obs - v_h, "- t_h a_h dt" (the printed "+" is a sign error) and
    the dt^2 / 2 terms that its forward-Euler form drops (~0.01 m per 0.1 s step per
    m/s^2). The leader's profile is predicted with its acceleration if braking (held,
    stopping at 0), its speed if accelerating.

    Decision vector z = [x_1 .. x_N | a_0 .. a_{Nc-1} | eps], a held after N_c.
    Cost: sum_{k=1..N} omega_Dd Dds_k^2 + omega_Dv Dv_k^2 + sum_{k<Nc} omega_Da Da_k^2
    + rho eps^2 + rho_1 eps, Da_k = a_k - a_{k-1}, a_{-1} = the ego's acceleration.
    The linear rho_1 makes the penalty exact: eps stays 0 whenever the soft rows can
    be met, so the single slack never relaxes a row that did not need it.

    Rows: dynamics (2N equalities); hard a_min <= a_k <= a_max and |Da_k| <= j_max dt
    (4 Nc); speed rows max(Dv_min, v_obs - v_max) <= Dv <= v_obs - v_min (the Dv and
    v_h bounds together, 2N: v_h >= v_min hard, v_h <= v_max soft; Dv <= Dv_max, an
    ego much slower than its leader, is left out: never unsafe, and as a hard row it
    conflicted with v_h >= v_min); soft rows (4N) Dds_min <= Dds <= Dds_max, ds >=
    ds_s and ds >= TTC (v_h - v_obs), with ds = Dds + t_h (v_obs - Dv) + d_0; eps >= 0.
    The hard rows are always met together (ease a to 0 at the jerk limit, see
    ``_speed_bounds``) and eps meets the rest: feasible for any finite data. v_h >= 0
    is hard so that a gap shortfall at standstill never plans reversing.

    Relaxation factors (the paper's, of its single eps): eps [m] on the clearance rows
    and on ds >= ds_s, ``cf_slack_ttc_scale`` eps on the TTC row (advisory: its
    shortfall should not relax ds_s much), ``cf_slack_speed_scale`` eps [m/s] on v_h
    <= v_max. The v_h bounds are widened to reachable profiles (``_speed_bounds``), so
    an overspeed never forces eps > 0 (which would relax the gap rows too).

    Cruise (no leader): a virtual leader at v_desired ("v_obs = v_max"), omega_Dd = 0
    and the clearance and gap rows switched off (A entries 0, b = 1): the MPC then
    tracks v_desired with the same jerk cost and limits. A changes only between modes.
    """

    def __init__(
        self,
        params: SpeedPlanParams,
        vehicle: VehicleParams,
        apf: ApfParams,
        limits: LongitudinalParams,
        qp: QpParams | None = None,
    ) -> None:
        _check_params(params)
        if not 1 <= params.cf_control_horizon <= params.horizon:
            raise ValueError("expected 1 <= cf_control_horizon <= horizon")
        self.params = params
        self.vehicle = vehicle
        self.apf = apf
        self.solver = (qp or QpParams()).solver
        self.qp_fallbacks = 0  # [-] QPs DAQP failed and clarabel answered
        n, nc, dt = int(params.horizon), int(params.cf_control_horizon), float(params.dt)
        self.n, self.nc, self.dt = n, nc, dt
        self.t = dt * np.arange(n + 1)
        th, d0 = apf.time_headway, apf.standstill_distance
        self.a_max = min(limits.max_accel, vehicle.friction * GRAVITY)  # [m/s^2]
        self.a_min = -min(limits.max_decel, vehicle.friction * GRAVITY)  # [m/s^2]
        self.da_max = params.cf_max_jerk * dt  # [m/s^2] |Da| per step

        nx = 2 * n
        self._ia = nx
        self._ie = nx + nc
        nz = nx + nc + 1

        # ---- cost (pattern with every diagonal entry, values scattered per mode)
        diff = _difference(nc)
        P = sp.block_diag(
            [
                sp.diags(np.ones(nx)),
                2.0 * params.cf_weight_jerk * (diff.T @ diff),
                sp.diags([2.0 * params.cf_slack_weight]),
            ],
            format="csc",
        )
        # ---- dynamics
        self._A_d, B_d = car_following_matrices(dt, th)
        hold = sp.csr_matrix(
            (np.ones(n), (np.arange(n), np.minimum(np.arange(n), nc - 1))), shape=(n, nc)
        )
        eq = sp.hstack(
            [sp.eye(nx) - sp.kron(sp.eye(n, k=-1), self._A_d), -sp.kron(hold, B_d), _zeros(nx, 1)]
        )
        rows = self._rows = _car_following_rows(eq, n, nc, th, params)
        self._qp = make_qp(self.solver, P, rows.matrix(), rows.n_eq, solver_settings())

        # ---- per-mode values of P and A
        P_pat, A_pat = self._qp.P_pattern, self._qp.A_pattern
        idx_d = 2 * np.arange(n)
        idx_v = idx_d + 1
        pos_d = _data_positions(P_pat, idx_d, idx_d)
        pos_v = _data_positions(P_pat, idx_v, idx_v)
        self._P_follow = P_pat.data.copy()
        self._P_follow[pos_d] = 2.0 * params.cf_weight_clearance
        self._P_follow[pos_v] = 2.0 * params.cf_weight_speed
        self._P_cruise = self._P_follow.copy()
        self._P_cruise[pos_d] = 0.0
        self._A_follow = A_pat.data.copy()
        self._A_cruise = self._A_follow.copy()
        self._A_cruise[rows.data_positions(A_pat, *_FOLLOW_ONLY)] = 0.0

        # ---- constant parts of b
        b = np.zeros(rows.m)
        b[rows["a_max"]] = self.a_max
        b[rows["a_min"]] = -self.a_min
        b[rows["jerk_up"]] = b[rows["jerk_down"]] = self.da_max
        b[rows["clear_up"]] = params.cf_max_clearance_excess
        b[rows["clear_down"]] = params.cf_max_clearance_shortfall
        self._b = b
        self._q = np.zeros(nz)
        self._q[self._ie] = params.cf_slack_linear_weight
        self._th, self._d0 = th, d0
        self._loaded: bool | None = None  # the mode whose P and A the solver holds

    # ---------------------------------------------------------------- public API

    def plan(
        self,
        v_ego: float,
        a_ego: float,
        gap: float | None,
        v_lead: float = 0.0,
        a_lead: float = 0.0,
        v_desired: float | None = None,
        accel_as_given: bool = False,
    ) -> SpeedPlan:
        """Follow a leader ``gap`` [m] ahead (bumper to bumper) at v_lead [m/s], a_lead
        [m/s^2], never faster than v_desired (default ``params.max_speed``); with
        ``gap=None`` cruise at v_desired. ``ok`` is False only for non-finite data or a
        solver failure.
        """
        v_cap = self.params.max_speed if v_desired is None else v_desired
        if gap is None:
            return self.cruise(v_ego, a_ego, v_cap)
        if not _finite(v_ego, a_ego, gap, v_lead, a_lead, v_cap):
            return _failed(self.t, "NonFinite", 0.0)
        v_cap = min(max(float(v_cap), 0.0), self.params.max_speed)
        # the leader's acceleration only if it brakes, unless the caller predicted it
        # (see the module docstring)
        a_obs = float(a_lead) if accel_as_given else min(float(a_lead), 0.0)
        disp, v_obs = predict_constant_accel(np.array([float(v_lead)]), np.array([a_obs]), self.t)
        return self._solve(float(v_ego), float(a_ego), float(gap), disp[0], v_obs[0], v_cap, True)

    def cruise(self, v_ego: float, a_ego: float, v_desired: float) -> SpeedPlan:
        """No leader: track v_desired (a virtual leader at that speed, no gap rows)."""
        if not _finite(v_ego, a_ego, v_desired):
            return _failed(self.t, "NonFinite", 0.0)
        v_cap = min(max(float(v_desired), 0.0), self.params.max_speed)
        v_obs = np.full(self.n + 1, v_cap)
        return self._solve(float(v_ego), float(a_ego), 0.0, v_cap * self.t, v_obs, v_cap, False)

    # ---------------------------------------------------------------- internals

    def _speed_bounds(
        self, v_ego: float, a_prev: float, v_cap: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """[m/s] (N,) v_h bounds at steps 1..N: 0 <= v_h <= v_cap, each widened to a
        profile the hard a / Da rows can reach, so that an ego already above v_cap
        (or braking to rest) never needs the slack: the ceiling is at least the speed
        of slowing at ``cf_overspeed_decel``, the floor at most the speed of easing
        the acceleration to 0, both reached at half the jerk limit (a profile at the
        full limit is then strictly inside: a degenerate feasible set made clarabel
        report PrimalInfeasible).
        """
        n, dt = self.n, self.dt
        k = np.minimum(np.arange(n), self.nc - 1) + 1  # a held after N_c
        ramp = 0.5 * self.da_max * k  # half the jerk limit: the set keeps an interior
        a_dn = np.clip(-self.params.cf_overspeed_decel, a_prev - ramp, a_prev + ramp)
        a_up = np.clip(0.0, a_prev - ramp, a_prev + ramp)
        v_dn = v_ego + dt * np.cumsum(a_dn)
        v_up = v_ego + dt * np.cumsum(a_up)
        return np.minimum(0.0, v_up), np.maximum(v_cap, v_dn)

    def _solve(
        self,
        v_ego: float,
        a_ego: float,
        gap: float,
        s_obs: np.ndarray,
        v_obs: np.ndarray,
        v_cap: float,
        follow: bool,
    ) -> SpeedPlan:
        p, n, dt, th, d0 = self.params, self.n, self.dt, self._th, self._d0
        a_prev = min(max(a_ego, self.a_min), self.a_max)
        # Near rest a braking a_ego cannot last: easing a = -A to 0 at half the jerk
        # limit costs A^2 / j_max of speed, so braking beyond sqrt(j_max v) is not
        # carried into the jerk rows (at rest the brakes "release" at once) and the
        # plan never has to reverse to honour the jerk limit.
        a_prev = max(a_prev, -math.sqrt(p.cf_max_jerk * max(v_ego, 0.0)))
        x0 = np.array([gap - (th * v_ego + d0), v_obs[0] - v_ego])
        w = leader_disturbance(s_obs, v_obs, dt)

        rows = self._rows
        w[0] += self._A_d @ x0  # x_1 = A_d x_0 + B_d a_0 + w_0
        b = self._b.copy()
        b[rows["dynamics"]] = w.ravel()
        b[rows["jerk_up"].start] += a_prev  # a_0 - a_{-1} <= da_max
        b[rows["jerk_down"].start] -= a_prev  # a_{-1} - a_0 <= da_max
        vo = v_obs[1:]
        floor, ceiling = self._speed_bounds(v_ego, a_prev, v_cap)
        b[rows["v_floor"]] = vo - floor  # v_h >= floor (hard; no Dv_max here, see class doc)
        b[rows["v_ceiling"]] = np.minimum(p.cf_max_speed_error, ceiling - vo)  # v_h <= ceiling
        if follow:
            b[rows["gap"]] = th * vo + d0 - p.cf_min_gap
            b[rows["ttc"]] = th * vo + d0
            P_data, A_data = self._P_follow, self._A_follow
        else:
            for name in _FOLLOW_ONLY:
                b[rows[name]] = _OFF_ROW_B
            P_data, A_data = self._P_cruise, self._A_cruise
        q = self._q.copy()
        q[self._ia] = -2.0 * p.cf_weight_jerk * a_prev

        if follow == self._loaded:
            P_data = A_data = None  # unchanged: clarabel's update costs ~50 ns an entry
        else:
            self._loaded = None  # unknown until the update below has surely happened
        res = self._qp.solve(q, b, P_data=P_data, A_data=A_data)
        self.qp_fallbacks += res.fallback
        if res.status != "NonFinite":  # (non-finite data never reach the solver)
            self._loaded = follow
        if not res.ok:
            return _failed(self.t, res.status, res.solve_time, res.fallback)
        x = res.x
        dv = x[1 : self._ia : 2]
        v = np.r_[v_ego, v_obs[1:] - dv]
        a = x[self._ia + np.minimum(np.arange(n), self.nc - 1)]
        s = np.r_[0.0, np.cumsum(v[:-1] * dt + 0.5 * a * dt * dt)]
        return SpeedPlan(self.t.copy(), s, v, a, res.status, res.solve_time, True, res.fallback)


_FOLLOW_ONLY = ("clear_up", "clear_down", "gap", "ttc")  # rows switched off when cruising


def _car_following_rows(
    eq: sp.spmatrix, n: int, nc: int, th: float, params: SpeedPlanParams
) -> RowBlocks:
    """The car-following MPC's rows on z = [x_1 .. x_N | a_0 .. a_{Nc-1} | eps]."""
    nx = 2 * n
    rows = RowBlocks(nx + nc + 1)
    rows.equal("dynamics", eq)
    diff = _difference(nc)
    z_xc, z_c1 = _zeros(nc, nx), _zeros(nc, 1)
    for name, block in (("a_max", sp.eye(nc)), ("a_min", -sp.eye(nc)),
                        ("jerk_up", diff), ("jerk_down", -diff)):  # fmt: skip
        rows.below(name, sp.hstack([z_xc, block, z_c1]))  # hard input rows
    sel_d = sp.kron(sp.eye(n), [[1.0, 0.0]])
    sel_v = sp.kron(sp.eye(n), [[0.0, 1.0]])
    z_nc = _zeros(n, nc)
    e1 = -np.ones((n, 1))  # the slack's column, relaxation factor 1
    rows.below("clear_up", sp.hstack([sel_d, z_nc, e1]))
    rows.below("clear_down", sp.hstack([-sel_d, z_nc, e1]))
    # v_h >= floor is hard (see _speed_bounds: always reachable), v_h <= ceiling soft
    rows.below("v_floor", sp.hstack([sel_v, z_nc, _zeros(n, 1)]))
    rows.below("v_ceiling", sp.hstack([-sel_v, z_nc, params.cf_slack_speed_scale * e1]))
    gap = sp.kron(sp.eye(n), [[-1.0, th]])  # -Dds + t_h Dv (ds >= ds_s)
    ttc = sp.kron(sp.eye(n), [[-1.0, th - params.cf_ttc]])  # ds >= TTC (v_h - v_obs)
    rows.below("gap", sp.hstack([gap, z_nc, e1]))
    rows.below("ttc", sp.hstack([ttc, z_nc, params.cf_slack_ttc_scale * e1]))
    rows.below("eps", sp.csr_matrix(([-1.0], ([0], [nx + nc])), shape=(1, nx + nc + 1)))
    return rows


def car_following_matrices(dt: float, time_headway: float) -> tuple[np.ndarray, np.ndarray]:
    """(A_d (2, 2), B_d (2, 1)) of x(k+1) = A_d x(k) + B_d a_h(k) + w(k), x = [Dds, Dv]
    (exact under a zero-order hold; see ``CarFollowingMpc``).
    """
    A_d = np.array([[1.0, dt], [0.0, 1.0]])
    B_d = np.array([[-(time_headway * dt + 0.5 * dt * dt)], [-dt]])
    return A_d, B_d


def leader_disturbance(s_obs: np.ndarray, v_obs: np.ndarray, dt: float) -> np.ndarray:
    """w (N, 2) of the car-following model from the leader's positions s_obs [m] and
    speeds v_obs [m/s] at t_0 .. t_N: w_d = (s_obs,k+1 - s_obs,k) - v_obs,k dt,
    w_v = v_obs,k+1 - v_obs,k.
    """
    return np.column_stack([np.diff(s_obs) - v_obs[:-1] * dt, np.diff(v_obs)])


def _zeros(rows: int, cols: int) -> sp.csr_matrix:
    return sp.csr_matrix((rows, cols))


def speed_along(s: np.ndarray, s_ego: float, v_ego: float, plan: SpeedPlan,
                brake_decel: float) -> np.ndarray:  # fmt: skip
    """[m/s] planned speed at arc lengths s; without a plan, braking at ``brake_decel``
    [m/s^2] from the ego's speed: v^2 = v_ego^2 - 2 b (s - s_ego)."""
    if plan.ok:
        return np.interp(s - s_ego, plan.s, plan.v)
    ahead = np.maximum(s - s_ego, 0.0)
    return np.sqrt(np.maximum(v_ego**2 - 2.0 * brake_decel * ahead, 0.0))
