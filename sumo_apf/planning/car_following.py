"""The car-following MPC (eqs 21-23), and cruise when there is no leader.

State x = [Dds, Dv] (clearance error, leader's minus ego's speed), input the ego's
acceleration; soft gap, TTC and speed rows share one slack. The exact zero-order-hold
model (the paper's eq 21 with its sign error fixed), the rows and why each is hard or
soft: ``docs/speed_qps.md``.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp

from sumo_apf.config import SpeedPlanParams
from sumo_apf.planning.speed_qp import (
    OFF_ROW_B,
    Horizon,
    SpeedPlan,
    SpeedPlanEgo,
    check_params,
    failed_plan,
    finite,
    first_difference,
    predict_one_constant_accel,
    solver_settings,
)
from sumo_apf.qp import RowBlocks, entry_positions, make_qp, patterns

_FOLLOW_ONLY = ("clear_up", "clear_down", "gap", "ttc")  # rows switched off when cruising


class CarFollowingMpc:
    """Car-following MPC of eqs 21-23 on z = [x_1 .. x_N | a_0 .. a_{Nc-1} | eps], a held
    after N_c (``docs/speed_qps.md``). The safety row ds >= max(TTC (v_h - v_obs), ds_s)
    is hard, as in the paper; only when that QP has no solution (a cut-in closer than
    the ego can brake for) is it solved again with the row relaxed by eps (counted in
    ``safety_relaxed``). Feasible for any finite data.

    Cruise (no leader): a virtual leader at v_desired ("v_obs = v_max"), omega_Dd = 0
    and the clearance and gap rows switched off (A entries 0, b = 1): the MPC then
    tracks v_desired with the same jerk cost and limits.

    Approach (a stop point ahead that need not be reached, e.g. the end of an
    acceleration lane the ego leaves once a gap opens): the safety rows to a standing
    leader there stay hard and the cost tracks a target speed (omega_Dd = 0; the
    clearance rows are envelopes that never bind), so the ego keeps going until the
    rows make it brake. Following would pull it towards the stop and the leader's
    speed, 0. A changes only between modes.
    """

    def __init__(self, params: SpeedPlanParams, ego: SpeedPlanEgo) -> None:
        check_params(params)
        if not 1 <= params.cf_control_horizon <= params.horizon:
            raise ValueError("expected 1 <= cf_control_horizon <= horizon")
        self.params = params
        self.solver = ego.solver
        self.qp_fallbacks = 0  # [-] QPs DAQP failed and clarabel answered
        self.safety_relaxed = 0  # [-] plans whose hard safety row had no solution
        n, nc, dt = int(params.horizon), int(params.cf_control_horizon), float(params.dt)
        self.n, self.nc, self.dt = n, nc, dt
        self.t = dt * np.arange(n + 1)
        self._th, self._d0 = ego.time_headway, ego.standstill_distance
        self.a_max = min(ego.max_accel, ego.friction_accel)  # [m/s^2]
        self.a_min = -min(ego.max_decel, ego.friction_accel)  # [m/s^2]
        self.da_max = params.cf_max_jerk * dt  # [m/s^2] |Da| per step
        # the input acting at step k: a_k, held at a_{Nc-1} after N_c
        self._held = np.minimum(np.arange(n), nc - 1)
        # [m/s^2] half the jerk limit over the steps a is held (_speed_bounds)
        self._ramp = 0.5 * self.da_max * (self._held + 1)
        self._z = Horizon(n, nc, 1)
        self._A_d, B_d = car_following_matrices(dt, self._th)
        hold = sp.csr_matrix((np.ones(n), (np.arange(n), self._held)), shape=(n, nc))
        self._rows = _car_following_rows(self._z, self._z.dynamics(self._A_d, B_d, hold),
                                         self._th, params)  # fmt: skip
        P, A, n_eq = self._cost(), self._rows.matrix(), self._rows.n_eq
        P_pat, A_pat = patterns(P, A)  # the data order of the modes' numbers
        # One persistent solver per mode, never switched: a switch rebuilt the condensed
        # problem (a vehicle in traffic switches every few plans) and lost the warm start.
        # The paper's QP takes DAQP's infeasibility verdict as it is: the relaxed QP
        # (same optimum whenever the paper's has one) is the fallback, not clarabel.
        self._qp = {}
        for mode, (P_data, A_data) in self._mode_data(P_pat, A_pat).items():
            P_mode, A_mode = P_pat.copy(), A_pat.copy()
            P_mode.data, A_mode.data = P_data, A_data
            self._qp[mode] = make_qp(self.solver, P_mode, A_mode, n_eq, solver_settings(),
                                     fallback=mode == "relaxed")  # fmt: skip
        self._b = self._constant_b()
        self._q = np.zeros(self._z.size)
        self._q[self._z.extra()] = params.cf_slack_linear_weight

    def _cost(self) -> sp.csc_matrix:
        """P's pattern: every state's diagonal entry (values per mode), the jerk block on
        a (a_{-1} through q) and rho on eps."""
        p, diff = self.params, first_difference(self.nc)
        return sp.block_diag(
            [
                sp.diags(np.ones(2 * self.n)),
                2.0 * p.cf_weight_jerk * (diff.T @ diff),
                sp.diags([2.0 * p.cf_slack_weight]),
            ],
            format="csc",
        )

    def _mode_data(
        self, P_pat: sp.csc_matrix, A_pat: sp.csc_matrix
    ) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """(P, A) data of following with the safety rows hard (the paper's), of cruising
        (omega_Dd = 0, follow rows off), of approaching (cruise's P, following's hard A)
        and of following with the safety rows relaxed (A as built)."""
        p, rows = self.params, self._rows
        idx_d = 2 * np.arange(self.n)  # Dds_k (diagonal of the state block)
        pos_d = entry_positions(P_pat, idx_d, idx_d)
        pos_v = entry_positions(P_pat, idx_d + 1, idx_d + 1)
        P_follow = P_pat.data.copy()
        P_follow[pos_d] = 2.0 * p.cf_weight_clearance
        P_follow[pos_v] = 2.0 * p.cf_weight_speed
        P_cruise = P_follow.copy()
        P_cruise[pos_d] = 0.0
        A_hard = A_pat.data.copy()  # the eps column of the safety rows at 0
        k, eps = np.arange(self.n), np.full(self.n, self._z.extra())
        for name in ("gap", "ttc"):
            A_hard[rows.entry_positions(A_pat, name, k, eps)] = 0.0
        A_cruise = A_pat.data.copy()
        A_cruise[rows.data_positions(A_pat, *_FOLLOW_ONLY)] = 0.0
        A_relaxed = A_pat.data.copy()
        return {"hard": (P_follow, A_hard), "cruise": (P_cruise, A_cruise),
                "approach": (P_cruise, A_hard), "relaxed": (P_follow, A_relaxed)}  # fmt: skip

    def _constant_b(self) -> np.ndarray:
        p, rows = self.params, self._rows
        b = np.zeros(rows.m)
        b[rows["a_max"]] = self.a_max
        b[rows["a_min"]] = -self.a_min
        b[rows["jerk_up"]] = b[rows["jerk_down"]] = self.da_max
        b[rows["clear_up"]] = p.cf_max_clearance_excess
        b[rows["clear_down"]] = p.cf_max_clearance_shortfall
        return b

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
        [m/s^2], never faster than v_desired [m/s] (default ``params.max_speed``); with
        ``gap=None`` cruise at v_desired. The leader's acceleration is used only if it
        brakes, unless ``accel_as_given`` (the caller's prediction). ``ok`` is False only
        for non-finite data or a solver failure.
        """
        v_cap = self.params.max_speed if v_desired is None else v_desired
        if gap is None:
            return self.cruise(v_ego, a_ego, v_cap)
        if not finite(v_ego, a_ego, gap, v_lead, a_lead, v_cap):
            return failed_plan(self.t, "NonFinite", 0.0)
        v_cap = min(max(float(v_cap), 0.0), self.params.max_speed)
        a_obs = float(a_lead) if accel_as_given else min(float(a_lead), 0.0)
        disp, v_obs = predict_one_constant_accel(float(v_lead), a_obs, self.t)
        return self._solve(float(v_ego), float(a_ego), float(gap), disp, v_obs, v_cap, "hard")

    def cruise(self, v_ego: float, a_ego: float, v_desired: float) -> SpeedPlan:
        """No leader: track v_desired [m/s] (a virtual leader at that speed, no gap rows)."""
        if not finite(v_ego, a_ego, v_desired):
            return failed_plan(self.t, "NonFinite", 0.0)
        v_cap = min(max(float(v_desired), 0.0), self.params.max_speed)
        v_obs = np.full(self.n + 1, v_cap)
        return self._solve(float(v_ego), float(a_ego), 0.0, v_cap * self.t, v_obs, v_cap, "cruise")

    def approach(self, v_ego: float, a_ego: float, gap: float, v_target: float) -> SpeedPlan:
        """Drive at v_target [m/s] towards a stop point ``gap`` [m] ahead, braking only as
        the hard safety rows to a standing leader there demand (see the class)."""
        if not finite(v_ego, a_ego, gap, v_target):
            return failed_plan(self.t, "NonFinite", 0.0)
        v_cap = min(max(float(v_target), 0.0), self.params.max_speed)
        s_obs, v_obs = np.zeros(self.n + 1), np.zeros(self.n + 1)
        return self._solve(float(v_ego), float(a_ego), float(gap), s_obs, v_obs, v_cap, "approach")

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
        dt, ramp = self.dt, self._ramp
        lo, hi = a_prev - ramp, a_prev + ramp
        a_dn = np.minimum(np.maximum(-self.params.cf_overspeed_decel, lo), hi)  # np.clip's
        a_up = np.minimum(np.maximum(0.0, lo), hi)
        v_dn = v_ego + dt * np.cumsum(a_dn)
        v_up = v_ego + dt * np.cumsum(a_up)
        return np.minimum(0.0, v_up), np.maximum(v_cap, v_dn)

    def _vectors(
        self, v_ego: float, a_prev: float, gap: float, s_obs: np.ndarray, v_obs: np.ndarray,
        v_cap: float, mode: str,
    ) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
        """(q, b) of one plan: the leader's motion, the ego's state and the mode."""
        p, dt, th, d0, rows = self.params, self.dt, self._th, self._d0, self._rows
        x0 = np.array([gap - (th * v_ego + d0), v_obs[0] - v_ego])
        w = leader_disturbance(s_obs, v_obs, dt)
        w[0] += self._A_d @ x0  # x_1 = A_d x_0 + B_d a_0 + w_0
        b = self._b.copy()
        b[rows["dynamics"]] = w.ravel()
        b[rows["jerk_up"]][0] += a_prev  # a_0 - a_{-1} <= da_max
        b[rows["jerk_down"]][0] -= a_prev  # a_{-1} - a_0 <= da_max
        vo = v_obs[1:]
        floor, ceiling = self._speed_bounds(v_ego, a_prev, v_cap)
        b[rows["v_floor"]] = vo - floor  # v_h >= floor (hard; no Dv_max: docs)
        b[rows["v_ceiling"]] = np.minimum(p.cf_max_speed_error, ceiling - vo)  # v_h <= ceiling
        for name, value in (("gap", th * vo + d0 - p.cf_min_gap), ("ttc", th * vo + d0)):
            b[rows[name]] = value
        if mode == "cruise":
            for name in _FOLLOW_ONLY:
                b[rows[name]] = OFF_ROW_B
        q = self._q.copy()
        q[self._z.inputs.start] = -2.0 * p.cf_weight_jerk * a_prev  # a_{-1} in the jerk term
        if mode == "approach":  # omega_Dv (v_h - v_cap)^2 with v_h = v_obs - Dv: linear in Dv
            q[self._z.second] = 2.0 * p.cf_weight_speed * (v_cap - vo)
        return q, b

    def _solve(
        self,
        v_ego: float,
        a_ego: float,
        gap: float,
        s_obs: np.ndarray,
        v_obs: np.ndarray,
        v_cap: float,
        mode: str,
    ) -> SpeedPlan:
        """One plan in ``mode`` ("hard": following, "cruise" or "approach"; the class)."""
        a_prev = min(max(a_ego, self.a_min), self.a_max)
        # Near rest a braking a_ego cannot last: easing a = -A to 0 at half the jerk
        # limit costs A^2 / j_max of speed, so braking beyond sqrt(j_max v) is not
        # carried into the jerk rows (at rest the brakes "release" at once) and the
        # plan never has to reverse to honour the jerk limit.
        a_prev = max(a_prev, -math.sqrt(self.params.cf_max_jerk * max(v_ego, 0.0)))
        q, b = self._vectors(v_ego, a_prev, gap, s_obs, v_obs, v_cap, mode)
        res = self._qp[mode].solve(q, b)
        self.qp_fallbacks += res.fallback
        solve_time = res.solve_time
        if mode != "cruise" and not res.ok and res.status != "NonFinite":
            self.safety_relaxed += 1
            # always a following QP (its P holds the following weights), also for an
            # approach: with no solution a stop is all that is left to plan
            res = self._qp["relaxed"].solve(q, b)
            self.qp_fallbacks += res.fallback
            solve_time += res.solve_time
        if not res.ok:
            return failed_plan(self.t, res.status, solve_time, res.fallback)
        x, z, dt = res.x, self._z, self.dt
        v = np.empty(self.n + 1)
        v[0], v[1:] = v_ego, v_obs[1:] - x[z.second]
        a = x[z.inputs][self._held]
        s = np.empty(self.n + 1)
        s[0] = 0.0
        np.cumsum(v[:-1] * dt + 0.5 * a * dt * dt, out=s[1:])
        return SpeedPlan(self.t.copy(), s, v, a, res.status, solve_time, True, res.fallback)


def _car_following_rows(
    z: Horizon, dynamics: sp.spmatrix, th: float, params: SpeedPlanParams
) -> RowBlocks:
    """The car-following MPC's rows on z = [x_1 .. x_N | a_0 .. a_{Nc-1} | eps]."""
    n, nc = z.n, z.n_inputs
    rows = RowBlocks(z.size)
    rows.equal("dynamics", dynamics)
    diff = first_difference(nc)
    for name, block in (("a_max", sp.eye(nc)), ("a_min", -sp.eye(nc)),
                        ("jerk_up", diff), ("jerk_down", -diff)):  # fmt: skip
        rows.below(name, z.rows(inputs=block))  # hard input rows
    e1 = -np.ones((n, 1))  # the slack's column, relaxation factor 1
    sel_d, sel_v = z.states([1.0, 0.0]), z.states([0.0, 1.0])
    rows.below("clear_up", z.rows(sel_d, extra=e1))
    rows.below("clear_down", z.rows(-sel_d, extra=e1))
    # v_h >= floor is hard (see _speed_bounds: always reachable), v_h <= ceiling soft
    rows.below("v_floor", z.rows(sel_v))
    rows.below("v_ceiling", z.rows(-sel_v, extra=params.cf_slack_speed_scale * e1))
    # ds >= ds_s: -Dds + t_h Dv <= b; ds >= TTC (v_h - v_obs): -Dds + (t_h - TTC) Dv <= b
    rows.below("gap", z.rows(z.states([-1.0, th]), extra=e1))
    rows.below("ttc", z.rows(z.states([-1.0, th - params.cf_ttc]),
                             extra=params.cf_slack_ttc_scale * e1))  # fmt: skip
    rows.below("eps", sp.csr_matrix(([-1.0], ([0], [z.extra()])), shape=(1, z.size)))
    return rows


def car_following_matrices(dt: float, time_headway: float) -> tuple[np.ndarray, np.ndarray]:
    """(A_d (2, 2), B_d (2, 1)) of x(k+1) = A_d x(k) + B_d a_h(k) + w(k), x = [Dds, Dv],
    step dt [s], time headway t_h [s] (exact under a zero-order hold; docs/speed_qps.md).
    """
    A_d = np.array([[1.0, dt], [0.0, 1.0]])
    B_d = np.array([[-(time_headway * dt + 0.5 * dt * dt)], [-dt]])
    return A_d, B_d


def leader_disturbance(s_obs: np.ndarray, v_obs: np.ndarray, dt: float) -> np.ndarray:
    """w (N, 2) of the car-following model from the leader's positions s_obs [m] and
    speeds v_obs [m/s] at t_0 .. t_N: w_d = (s_obs,k+1 - s_obs,k) - v_obs,k dt,
    w_v = v_obs,k+1 - v_obs,k.
    """
    w = np.empty((len(s_obs) - 1, 2))
    w[:, 0] = (s_obs[1:] - s_obs[:-1]) - v_obs[:-1] * dt  # np.diff's floats
    w[:, 1] = v_obs[1:] - v_obs[:-1]
    return w
