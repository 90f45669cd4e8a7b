"""The lane-change speed QP (eqs 15-20): a speed profile along a committed path that
keeps S_e from the target lane's vehicles, or "do not change lane now".

Formulation, the linearised safety rows and the eq-16 refinement: ``docs/speed_qps.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from sumo_apf.config import SpeedPlanParams
from sumo_apf.planning.speed_qp import (
    Horizon,
    SpeedPlan,
    SpeedPlanEgo,
    check_params,
    double_integrator,
    double_integrator_rows,
    failed_plan,
    finite,
    first_difference,
    predict_constant_accel,
    solver_settings,
)
from sumo_apf.qp import QpResult, make_qp

_MIN_CURVATURE = 1e-9  # [1/m] floor of |kappa| in eq 16 (a straight line: no bound)
_SLIP_TOLERANCE = 1e-3  # [m/s] a planned speed this far above eq 16 is a violation
_NOMINAL_MIN_SPEED = 0.1  # [m/s] speed floor when timing the nominal profile (no 1/0)
_ON_PATH = 1e-9  # [m] a nominal position this far past the path's end is still on it
# [m] how far outside its reach the first step's safe interval must lie for
# blocked_at_first_step: far beyond the solvers' tolerances, so it never contradicts them
_CLEARLY = 1e-3
# [m] b of an S_e row with no vehicle or off its steps: beyond any 5 s of driving
_FAR = 1e4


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
    # the dangerous direction of the measured acceleration (a car ahead braking, one
    # behind speeding up; the helpful one is taken as 0: nothing says it lasts)
    accel_as_given: bool = False

    @classmethod
    def none(cls) -> OtherVehicles:
        z = np.zeros(0)
        return cls(z, z, z, z)


@dataclass(frozen=True)
class _Vehicles:
    """``OtherVehicles`` as checked 1-D float arrays."""

    rel_s: np.ndarray  # [m]
    speed: np.ndarray  # [m/s]
    accel: np.ndarray  # [m/s^2] as the safety rows use it
    length: np.ndarray  # [m]
    behind: np.ndarray  # bool: the ego stays behind it


class LaneChangeSpeedPlanner:
    """Speed profile along a committed lane-change path, eqs 15-20, on
    z = [s_1, v_1, ..., s_N, v_N | a_0 .. a_{N-1}] (``docs/speed_qps.md``).

    Infeasible (status from the solver, e.g. "PrimalInfeasible") means: do not change
    lane now.
    """

    def __init__(self, params: SpeedPlanParams, ego: SpeedPlanEgo) -> None:
        check_params(params)
        self.params = params
        self.ego = ego
        self.solver = ego.solver
        self.qp_fallbacks = 0  # [-] QPs DAQP failed and clarabel answered
        self.n = int(params.horizon)
        self.dt = float(params.dt)
        self.t = self.dt * np.arange(self.n + 1)
        self.a_max = min(params.lc_max_accel, ego.max_accel)  # [m/s^2]
        self.a_min = -min(params.lc_max_decel, ego.max_decel)  # [m/s^2]
        self.v_min = params.lc_min_speed  # [m/s]
        self._z = Horizon(self.n, self.n)
        self._A_d, _ = double_integrator(self.dt)
        n, p, z = self.n, params, self._z
        # cost: omega_v on each v_k, the jerk block on a (a_{-1} enters through q)
        p_diag = np.tile([0.0, 2.0 * p.lc_weight_speed], n)
        diff = first_difference(n)
        P = sp.block_diag(
            [sp.diags(p_diag), 2.0 * p.lc_weight_jerk * (diff.T @ diff)], format="csc"
        )
        rows = self._rows = double_integrator_rows(z, self.dt)
        # eqs 18-19 of every vehicle at step k are bounds on s_k: the nearest one the ego
        # stays behind (s_k <= b) and the nearest it stays ahead of (-s_k <= b); the
        # matrix never changes, only b (_FAR: no vehicle, or a step without the rows)
        s_k = z.states([1.0, 0.0])
        rows.below("behind", z.rows(s_k))
        rows.below("ahead", z.rows(-s_k))
        # infeasible is this QP's routine "not now": DAQP's certificate stands (it agrees
        # with clarabel's on every recorded refusal, tests/test_qp_settings.py)
        self._qp = make_qp(self.solver, P, rows.matrix(), rows.n_eq, solver_settings(),
                           trust_infeasible=True)  # fmt: skip

        self._q = np.zeros(z.size)
        self._b = np.zeros(rows.m)
        self._b[rows["a_max"]] = self.a_max
        self._b[rows["a_min"]] = -self.a_min
        self._b[rows["v_min"]] = -self.v_min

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
            veh = _vehicles(others, self.ego.length)
        except (TypeError, ValueError):
            return failed_plan(self.t, "BadInput", 0.0)
        if not finite(v0, a0, path_s, kappa, veh.rel_s, veh.speed, veh.accel, veh.length, cap):
            return failed_plan(self.t, "NonFinite", 0.0)
        sizes = {a.size for a in (veh.rel_s, veh.speed, veh.accel, veh.length, veh.behind)}
        bad_path = path_s.size < 1 or kappa.shape != path_s.shape or np.any(np.diff(path_s) < 0)
        if bad_path or len(sizes) != 1:
            return failed_plan(self.t, "BadShape", 0.0)
        v0 = max(float(v0), 0.0)
        a0 = min(max(float(a0), self.a_min), self.a_max)
        return self._solve(v0, a0, path_s, kappa, veh, cap, enter_s, gap, v_target)

    def blocked_at_first_step(
        self,
        v0: float,
        others: OtherVehicles,
        v_max: float | None = None,
        gap: tuple[float, float] | None = None,
    ) -> bool:
        """Whether no plan on any path can keep S_e from ``others`` at the first step
        (where the safety rows always hold, ``enter_s`` = 0): its position lies between
        braking and speeding up as hard as the QP's rows allow, and a vehicle alongside
        asks for one outside that. True means ``plan`` is infeasible on every path, so a
        try can skip its path (most failed tries while following fail here: a car within
        S_e in the target lane); False says nothing. Bad input: False (``plan`` reports it).
        """
        try:
            veh = _vehicles(others, self.ego.length)
            cap = min(self.params.max_speed if v_max is None else float(v_max),
                      self.params.max_speed)  # fmt: skip
        except (TypeError, ValueError):
            return False
        if veh.rel_s.size == 0 or not finite(v0, cap, veh.rel_s, veh.speed, veh.accel,
                                             veh.length):  # fmt: skip
            return False
        v0, dt = max(float(v0), 0.0), self.dt
        v_cap = max(cap, v0 + self.a_min * dt)  # as _solve's v_max row at step 1
        a_lo = max(self.a_min, (self.v_min - v0) / dt)
        a_hi = min(self.a_max, (v_cap - v0) / dt)
        if a_lo > a_hi:
            return False  # the rows conflict on their own: plan says why
        s_lo, s_hi = v0 * dt + 0.5 * a_lo * dt * dt, v0 * dt + 0.5 * a_hi * dt * dt
        lo, hi = self._safe_interval(v0, veh, self.t[1:2], *self._gap(gap))
        return bool(lo[0] > min(hi[0], s_hi) + _CLEARLY or hi[0] < s_lo - _CLEARLY)

    # ---------------------------------------------------------------- internals

    def _solve(
        self,
        v0: float,
        a0: float,
        path_s: np.ndarray,
        kappa: np.ndarray,
        veh: _Vehicles,
        cap: float,
        enter_s: float,
        gap: tuple[float, float] | None,
        v_target: float | None,
    ) -> SpeedPlan:
        p, tk, rows = self.params, self.t[1:], self._rows
        mu_g = self.ego.friction_accel
        # nominal positions: the fastest eq-16-feasible profile from v0 at s = 0 (the
        # ego; samples behind it dropped), capped at v0
        fwd = path_s > 0.0
        s_bar = nominal_positions(
            np.r_[0.0, path_s[fwd]], np.r_[np.interp(0.0, path_s, kappa), kappa[fwd]],
            mu_g, min(v0, cap), v0, self.a_max, -self.a_min, tk,
        )  # fmt: skip
        active = s_bar <= path_s[-1] + _ON_PATH  # the paper's N_p = S_p / v
        active[0] = True  # at least one step is constrained

        q = self._q.copy()
        q[self._z.second] = -2.0 * p.lc_weight_speed * (v0 if v_target is None else v_target)
        q[self._z.inputs.start] = -2.0 * p.lc_weight_jerk * a0  # a_{-1} = a0 in the jerk term
        b = self._b.copy()
        b[rows["dynamics"]][:2] = self._A_d @ np.array([0.0, v0])  # x_1 = A_d x_0 + B_d a_0
        v_cap = np.maximum(cap, v0 + self.a_min * tk)  # an ego above the cap comes down

        safe = active & (s_bar >= enter_s - _ON_PATH)
        if enter_s <= 0.0:
            safe[0] = True
        lo, hi = self._safe_interval(v0, veh, tk, *self._gap(gap))
        b[rows["behind"]] = np.where(safe, np.minimum(hi, _FAR), _FAR)
        b[rows["ahead"]] = np.where(safe, np.minimum(-lo, _FAR), _FAR)
        return self._refine_slip(q, b, v0, path_s, kappa, s_bar, active, v_cap)

    def _refine_slip(
        self,
        q: np.ndarray,
        b: np.ndarray,
        v0: float,
        path_s: np.ndarray,
        kappa: np.ndarray,
        s_bar: np.ndarray,
        active: np.ndarray,
        v_cap: np.ndarray,
    ) -> SpeedPlan:
        """Eq 16 on windows around the nominal positions s_bar [m], then around the plan's
        own positions while it breaks eq 16 there (``lc_slip_refinements`` times)."""
        p, t, tk = self.params, self.t, self.t[1:]
        mu_g = self.ego.friction_accel
        half = 0.5 * v0 * self.dt + 0.5 * p.lc_slip_window_accel * tk * tk
        total, fell_back = 0.0, False
        for _ in range(int(p.lc_slip_refinements) + 1):
            k_max = _max_abs_on_windows(path_s, kappa, s_bar - half, s_bar + half)
            v_slip = np.sqrt(mu_g / np.maximum(k_max, _MIN_CURVATURE))
            b[self._rows["v_max"]] = np.where(active, np.minimum(v_cap, v_slip), v_cap)
            res = self._qp.solve(q, b)
            total += res.solve_time
            fell_back |= res.fallback
            self.qp_fallbacks += res.fallback
            if not res.ok:
                return failed_plan(t, res.status, total, fell_back)
            s_sol, v_sol, a_sol = self._unpack(res, v0)
            kap = np.abs(np.interp(s_sol[1:], path_s, kappa))
            bound = np.sqrt(mu_g / np.maximum(kap, _MIN_CURVATURE))
            if np.all(v_sol[1:][active] <= bound[active] + _SLIP_TOLERANCE):
                return SpeedPlan(t.copy(), s_sol, v_sol, a_sol, res.status, total, True,
                                 fell_back)  # fmt: skip
            s_bar = s_sol[1:]
        return failed_plan(t, "SlipBound", total, fell_back)

    def _gap(self, gap: tuple[float, float] | None) -> tuple[float, float]:
        """(t_h [s], d_0 [m]) of S_e: ``gap``, or eq 10's."""
        return gap if gap is not None else (self.ego.time_headway, self.ego.standstill_distance)

    def _safe_interval(
        self, v0: float, veh: _Vehicles, t: np.ndarray, t_h: float, d_0: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """(lowest, highest) ego position [m] at the times t [s] that eqs 18-19 allow,
        with S_e from the time headway t_h [s] and standstill d_0 [m]: behind the nearest
        vehicle it stays behind, ahead of the nearest it passes (+-inf: none)."""
        ego, behind = self.ego, veh.behind
        disp, _ = predict_constant_accel(veh.speed, veh.accel, t)
        s_i = veh.rel_s[:, None] + disp  # [m] (m, N) other's centre, from the ego's start
        hi, lo = np.full(t.size, np.inf), np.full(t.size, -np.inf)
        # [m] S_e = S_d (eq 10) of whoever follows: the ego behind a vehicle ahead, the
        # other vehicle behind the ego (a parked car behind needs no 30 m gap)
        if behind.any():
            reach = 0.5 * veh.length[behind] + ego.cg_to_front + (t_h * v0 + d_0)
            hi = np.min(s_i[behind] - reach[:, None], axis=0)
        passed = ~behind
        if passed.any():
            s_e = t_h * np.maximum(veh.speed[passed], 0.0) + d_0
            reach = 0.5 * veh.length[passed] + ego.cg_to_rear + s_e
            lo = np.max(s_i[passed] + reach[:, None], axis=0)
        return lo, hi

    def _unpack(self, res: QpResult, v0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(s [m], v [m/s], a [m/s^2]) of a solution, with s_0 = 0 and v_0 = v0."""
        x, z = res.x, self._z
        return np.r_[0.0, x[z.first]], np.r_[v0, x[z.second]], x[z.inputs].copy()


def _vehicles(others: OtherVehicles, ego_length: float) -> _Vehicles:
    """Flat float arrays of ``others``; raises TypeError / ValueError on bad input."""
    rel_s = np.asarray(others.rel_s, dtype=float).ravel()
    speed = np.asarray(others.speed, dtype=float).ravel()
    accel = np.asarray(others.accel, dtype=float).ravel()
    if others.length is None:
        length = np.full(rel_s.size, ego_length)
    else:
        length = np.asarray(others.length, dtype=float).ravel()
    behind = rel_s >= 0.0 if others.stay_behind is None else others.stay_behind
    behind = np.asarray(behind, dtype=bool).ravel()
    if not others.accel_as_given and behind.size == accel.size:
        # the measured acceleration only where it makes the vehicle more dangerous
        accel = np.where(behind, np.minimum(accel, 0.0), np.maximum(accel, 0.0))
    return _Vehicles(rel_s, speed, accel, length, behind)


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
    """[m] positions at times t [s] of the fastest profile along the path (path_s [m],
    kappa [1/m]) that starts at v0 [m/s], never exceeds v_target [m/s] or eq 16 (mu_g
    [m/s^2]) at the path samples, and changes speed within +accel / -decel [m/s^2]: the
    classic backward / forward pass, each a cumulative minimum of v^2 -+ 2 a s (O(M), no
    loop). Past the path's end the last speed is held.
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
