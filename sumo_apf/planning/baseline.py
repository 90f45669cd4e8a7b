"""The paper's comparison method of scenario 5, the "standard method" of ref [21].

Conventional GDM over the *coupled* field of every obstacle in range, re-planned from
the ego's current (s, d) every cycle, with the optimal velocity planner of eq 34. None
of the paper's strategy (Fig. 5) is used: no target obstacle, no commitment, no change
flag, no feasibility check of the path against the other vehicles.

Path, each cycle:
1. Field: ``HazardField`` (eqs 5-11) with every perceived vehicle whose centre is within
   ``front_range`` ahead or ``rear_range`` behind (P_O reaches ~18 m along s), all
   treated as static at their current position, as GDM does. A(s) (eq 8) then uses the
   nearest obstacle in s.
2. Attraction (eq 9) without a target obstacle. The paper's ref [21] attracts to the
   road's reference lane; with that (D_r, the right lane) a single obstacle dead ahead
   in the right lane is a symmetric local minimum and GDM never passes it, while the
   paper reports that the standard method does avoid the obstacles of 5.1. So the
   lateral term attracts to "the lane with the lowest potential ahead", chosen afresh
   each cycle: among the ego's lane and its neighbours that exist along the path, the
   one whose centre line stays longest at the coupled field's floor potential P_s (the
   free length: distance to where the centre line enters the first repulsion contour
   G = 2 P_t, from c_1, c_2, P_t; at most path_length). Ties go to the ego's lane, then
   to ``strategy.passing_sides`` order. Obstacles are static here too, so a slower car
   farther ahead makes its lane the better one. The s-term aims at the path's end,
   s_ego + ``path_length`` (the classic APF goal point ahead), instead of 0.5 S_s past a
   target obstacle this method does not have: a 1/100 forward pull everywhere.
3. Descent: eq 14 with the project's two numerical changes (gdm.py: the forward clamp
   F_s >= eta |F| and the linearly implicit lateral step), so that only the method, not
   the numerics, differs from the planner. The path ends at s_ego + path_length, or
   *trapped*: the clamp pushed it into an obstacle's footprint grown by the ego's half
   length and half width (a path squeezed between two cars is trapped too), or the
   step budget ran out. A trapped path is cut where the raw force F_s last turned
   non-positive (the start of the final stretch over which eq 14 without the clamp
   would stop or turn back): that point, the edge of the local minimum, is the end of
   the planned path.
4. Smoothing (``ReplannedSmoother``): the smoothing objective of ``gdm.smooth``, pinned
   at the ego's position and heading only, with its no-overshoot range, clearance and
   road-edge bounds but no d'' = 0 at the ego and no pinned end (see the class). d(s) is
   C2 and starts along the ego's heading; the cycle-to-cycle changes of a re-planned GDM path
   (Fig. 4c) stay, they are the method's. Beyond the path's end the reference holds
   its last offset.

Speed, eq 34, on the planned path:

    min  rho_1 (S(t_f) - S_f)^2 + int_0^t_f rho_2 (v - v_max)^2 + rho_3 a^2 dt
    s.t. v_min <= v <= v_max,  a_min <= a <= a_max

discretised with N = ``horizon`` steps of ``dt`` (t_f = N dt), a held over each step
(exact double integrator), the integral by the rectangle rule on v_1..v_N and
a_0..a_{N-1}. S_f is what the paper says, "the length of the planned path": the
trapped path's length when GDM is caught in a local minimum (so the ego brakes for it,
the paper's "brakes hard" of 5.2), else ``path_length``. As a safety net only (the
paper's eq 34 sees obstacles only through the path) S_f is also capped at the first
point where the reference (path, then its held end) brings the ego's footprint onto an
obstacle's, less the standstill distance d_0 of eq 10. v_max is the desired speed; an
ego already faster is asked to come down at a_min at most (v_k <= max(v_max, v_0 +
a_min t_k)), so the QP is always feasible for finite data. The pattern of P and A is
fixed; a call writes q and b only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from sumo_apf.band_qp import active_sides, solve_banded_qp, upper_bands
from sumo_apf.config import ApfParams, BaselineParams, SimConfig, VehicleParams
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.apf import HazardField, Obstacle, obstacle_columns
from sumo_apf.planning.gdm import (
    SPEED_FLOOR,
    Descent,
    GdmPath,
    descend,
    difference,
    keep_clear,
    keep_on_road,
    smoothing_settings,
)
from sumo_apf.planning.scaffold import PlanningRoad
from sumo_apf.planning.speed_qp import (
    Horizon,
    SpeedPlan,
    double_integrator,
    double_integrator_rows,
    failed_plan,
    solver_settings,
    speed_along,
)
from sumo_apf.profiling import PLAN_STAGES, StageClock
from sumo_apf.qp import PersistentQp, make_qp
from sumo_apf.reference import PlanInfo, ReferenceTrajectory

# ============================================================================ eq 34


class OptimalVelocityPlanner:
    """Eq 34 as a sparse QP on z = [s_1, v_1, ..., s_N, v_N | a_0 .. a_{N-1}].

    Rows: the lane-change QP's double integrator (``speed_qp.double_integrator_rows``:
    the dynamics from x_0 = [0, v_0], then v_k <= cap_k, -v_k <= -v_min, a_k <= a_max,
    -a_k <= -a_min). P is constant: 2 rho_1 on s_N, 2 rho_2 dt on each v_k, 2 rho_3 dt
    on each a_k. Solved by ``solver`` (``qp.solver``: DAQP on the condensed problem,
    clarabel behind it, as the planner's speed QPs).
    """

    def __init__(self, params: BaselineParams, solver: str = "daqp") -> None:
        if not params.dt > 0 or params.horizon < 2:
            raise ValueError("eq 34 needs dt > 0 and horizon >= 2")
        self.params = params
        n, dt = int(params.horizon), float(params.dt)
        self.n, self.dt = n, dt
        self.t = dt * np.arange(n + 1)
        self.a_max, self.a_min = float(params.max_accel), -float(params.max_decel)
        z = self._z = Horizon(n, n)
        p_x = np.tile([0.0, 2.0 * params.weight_speed * dt], n)
        p_x[z.first][-1] = 2.0 * params.weight_terminal  # s_N
        P = sp.diags(np.r_[p_x, np.full(n, 2.0 * params.weight_accel * dt)], format="csc")
        rows = self._rows = double_integrator_rows(z, dt)
        self._qp = make_qp(solver, P, rows.matrix(), rows.n_eq, solver_settings())
        self._A_d, _ = double_integrator(dt)
        b = np.zeros(rows.m)
        b[rows["v_min"]] = -float(params.min_speed)
        b[rows["a_max"]] = self.a_max
        b[rows["a_min"]] = -self.a_min
        self._b = b
        self._q = np.zeros(z.size)

    def plan(self, v0: float, s_f: float, v_max: float) -> SpeedPlan:
        """Speed profile from v0 [m/s] towards a path end s_f [m] ahead, capped at v_max
        [m/s].

        ``ok`` is False (status "NonFinite") for non-finite data or on a solver failure;
        never raises.
        """
        if not all(math.isfinite(float(x)) for x in (v0, s_f, v_max)):
            return failed_plan(self.t, "NonFinite", 0.0)
        p, dt, z, rows = self.params, self.dt, self._z, self._rows
        v0 = max(float(v0), 0.0)
        v_max = max(float(v_max), float(p.min_speed))
        q = self._q.copy()
        q[z.first][-1] = -2.0 * p.weight_terminal * float(s_f)  # s_N
        q[z.second] = -2.0 * p.weight_speed * dt * v_max
        b = self._b.copy()
        b[rows["dynamics"]][:2] = self._A_d @ np.array([0.0, v0])  # x_1 = A_d x_0 + B_d a_0
        b[rows["v_max"]] = np.maximum(v_max, v0 + self.a_min * self.t[1:])
        res = self._qp.solve(q, b)
        if not res.ok:
            return failed_plan(self.t, res.status, res.solve_time)
        x = res.x
        s, v, a = np.r_[0.0, x[z.first]], np.r_[v0, x[z.second]], x[z.inputs].copy()
        return SpeedPlan(self.t.copy(), s, v, a, res.status, res.solve_time, True)


# ============================================================================ path


@dataclass(frozen=True)
class CoupledDescent:
    """The raw GDM polyline over the coupled field (see the module docstring, step 3)."""

    descent: Descent  # the kept polyline (cut at the local minimum's edge when trapped)
    trapped: bool  # GDM was caught in a local minimum before the path's end
    full_s: np.ndarray  # [m] the uncut polyline, for diagnostics
    full_d: np.ndarray  # [m]


def coupled_descent(
    field: HazardField, s0: float, d0: float, s_goal: float, vehicle: VehicleParams
) -> CoupledDescent:
    """Raw GDM from (s0, d0) [m] to s_goal [m] over the coupled ``field``: ``gdm.descend``
    aiming at the goal, trapped where the ego's footprint reaches an obstacle's, and a
    trapped path cut at the local minimum's edge (module docstring, step 3)."""
    raw = descend(field, s0, d0, goal_s=s_goal,
                  footprint=(0.5 * vehicle.length, 0.5 * vehicle.width))  # fmt: skip
    keep = raw.s.size
    if not raw.converged:
        if raw.backward[-1]:
            # keep up to the first point of the final stretch of non-positive F_s
            free = np.flatnonzero(~raw.backward)
            keep = int(free[-1]) + 2 if free.size else 1
        else:
            keep = raw.s.size - 1  # drop the point inside the footprint
        keep = max(keep, 1)
    kept = Descent(raw.s[:keep], raw.d[:keep], raw.converged, raw.steps, raw.trapped)
    return CoupledDescent(kept, not raw.converged, raw.s, raw.d)


class ReplannedSmoother:
    """The raw polyline smoothed for a path re-planned every cycle (a persistent QP).

    The objective of ``gdm.smooth`` on a fixed grid of path_spacing from the ego over
    ``length`` (path_length + settle_length; the raw path held at its last offset):

        min  sum h (d_i - d_raw,i)^2  +  l^6 sum h (Delta^3 d_i / h^3)^2,   l = max(l_min, v tau)

    s.t. d = d0 and d' = start_slope at the ego; d = d_raw,end on the last three samples
    (d' = d'' = 0 there); min(d_raw) <= d <= max(d_raw) (no overshoot, no swerve the wrong
    way; near the ego widened by l |start_slope| on the side its heading points to); and for
    every obstacle the raw path passes, on the side it passes, the footprint gap
    lateral_clearance while they overlap in s; the footprint within the road's edges
    (``gdm.keep_on_road``). As in ``gdm.smooth``, except: no d'' = 0 at the ego (a path
    re-planned from the ego every 50 ms under that pin starts straight every cycle and,
    followed exactly, never turns) and no curvature rows (the reference's speed is capped by
    eq 16). Without the range bounds the spline rings (a dip the wrong way before a lane
    change) and a re-planned path keeps the ego in that dip. Without the heading pin the
    path may start at any angle and, followed exactly in closed loop (scenario 5.2), made
    lateral steps of ~40 m/s^2; with it the peak is ~1.5 m/s^2, at the price of an overshoot
    of up to ~0.6 m past the target centre (the ego's heading carries it on while the
    re-planned path asks it to settle). The grid is fixed, so P keeps its bands. Solved by
    ``band_qp`` (the path holds a few of its bounds: ~3.5 banded solves on average along
    S4, 0.17 ms against clarabel's 0.47), clarabel behind it on the same QP (a
    persistent solver, a call writing P's values (l), q and b).
    """

    def __init__(self, apf: ApfParams, length: float) -> None:
        self.apf = apf
        self.h = float(apf.path_spacing)
        n = max(int(math.ceil(length / self.h)) + 1, 7)
        self.n = n
        D3 = difference(n, 3, self.h)
        eye = sp.eye(n, format="csc")
        self._jerk = sp.triu(sp.csc_matrix(D3.T @ D3), format="csc")
        # d_0 = d0, d_1 - d_0 = slope h at the ego; d = d_end on the last three samples
        E = sp.csr_matrix(
            ([1.0, -1.0, 1.0, 1.0, 1.0, 1.0], ([0, 1, 1, 2, 3, 4], [0, 0, 1, n - 3, n - 2, n - 1])),
            shape=(5, n),
        )
        A = sp.vstack([E, eye, -eye], format="csc")
        P = 2.0 * self.h * (eye + self._jerk)  # pattern: diagonal + jerk band
        self._qp = PersistentQp(P, A, n_eq=5, settings=smoothing_settings())
        pattern = self._qp.P_pattern
        # values of the two terms in P's data order (same pattern: eye is in the band)
        self._eye_data = _on_pattern(pattern, sp.triu(eye, format="csc"))
        self._jerk_data = _on_pattern(pattern, self._jerk)
        self.offsets = self.h * np.arange(n)  # [m] grid from the ego
        # The same P in band storage (``band_qp``): the re-planned path holds a few of its
        # bounds, and a few banded solves beat clarabel's ~13 interior-point steps
        self._eye_bands, self._jerk_bands = upper_bands(eye, 3), upper_bands(self._jerk, 3)
        self._held = np.zeros(n, bool)  # d_0, d_1 (the slope) and the last three
        self._held[[0, 1, n - 3, n - 2, n - 1]] = True
        # the last plan's active bounds (at_lo, at_hi) on the grid from the ego: the path's
        # bounds follow the cars around it, which move with the ego more than the road
        self._last_set: tuple[np.ndarray, np.ndarray] | None = None

    def smooth(
        self, field: HazardField, raw: Descent, speed: float, start_slope: float,
        vehicle: VehicleParams,
    ) -> tuple[np.ndarray, np.ndarray, bool]:  # fmt: skip
        """(s, d, ok): the smoothed path over ``field``'s road and obstacles; ok False
        (raw path returned) if the QP failed."""
        p, h, n = self.apf, self.h, self.n
        s0, d0 = float(raw.s[0]), float(raw.d[0])
        s = s0 + self.offsets
        y = np.interp(s, raw.s, raw.d)
        ell = max(p.min_smoothing_length, max(speed, SPEED_FLOOR) * p.smoothing_time)
        early = self.offsets <= 3.0 * ell
        lo = np.full(n, raw.d.min()) + np.where(early, min(start_slope, 0.0) * ell, 0.0)
        hi = np.full(n, raw.d.max()) + np.where(early, max(start_slope, 0.0) * ell, 0.0)
        keep_clear(s, raw, field.obstacles, vehicle, p, lo, hi)
        # the footprint on the road: the heading's widening alone let a path re-planned
        # from an ego heading for the edge run off it, further each cycle
        keep_on_road(s, field, vehicle, np.where(early, d0, np.nan), lo, hi)
        lo[0] = min(lo[0], d0)
        hi[0] = max(hi[0], d0)
        if np.any(lo > hi):
            return s, y, False
        d_end = float(raw.d[-1])
        bands = 2.0 * h * (self._eye_bands / ell**3 + self._jerk_bands * ell**3)
        held = np.array([d0, d0 + start_slope * h, d_end, d_end, d_end])
        res = solve_banded_qp(bands, -2.0 * h * y / ell**3, lo, hi, self._held, held,
                              guess=self._last_set)  # fmt: skip
        self._last_set = active_sides(res, lo, hi) if res.ok else None
        if not res.ok:  # clarabel on the same QP
            # objective divided by ell^3 (as gdm: the balance clarabel solves most accurately)
            P_data = 2.0 * h * (self._eye_data / ell**3 + self._jerk_data * ell**3)
            q = -2.0 * h * y / ell**3
            b = np.concatenate([[d0, start_slope * h, d_end, d_end, d_end], hi, -lo])
            res = self._qp.solve(q, b, P_data=P_data)
            if not res.ok:
                return s, y, False
        d = res.x.copy()
        d[0] = d0
        return s, d, True


def _on_pattern(pattern: sp.csc_matrix, M: sp.csc_matrix) -> np.ndarray:
    """M's entries laid out in ``pattern.data`` order (0 where M has none)."""
    M = sp.csc_matrix(M)
    out = np.zeros(pattern.nnz)
    for col in range(pattern.shape[1]):
        rows = pattern.indices[pattern.indptr[col] : pattern.indptr[col + 1]]
        vals = np.asarray(M[rows, col].todense()).ravel()
        out[pattern.indptr[col] : pattern.indptr[col + 1]] = vals
    return out


# ============================================================================ planner


@dataclass(frozen=True)
class StandardPlan:
    """What the standard method did in its last cycle (diagnostics)."""

    path: GdmPath
    target_lane: int
    trapped: bool
    path_end: float  # [m] S_f: the distance eq 34 aims at
    speed: SpeedPlan
    obstacles: tuple[Obstacle, ...]


class StandardPlanner:
    """The "standard method" of scenario 5, behind ``ApfPlanner``'s interface."""

    def __init__(self, cfg: SimConfig, line: ReferenceLine, layout: LaneLayout) -> None:
        self.cfg = cfg
        self.road = PlanningRoad(line, layout, cfg.road, cfg.vehicle)
        self.params: BaselineParams = cfg.baseline
        self.speed_planner = OptimalVelocityPlanner(self.params, cfg.qp.solver)
        self.smoother = ReplannedSmoother(cfg.apf, self.params.path_length + cfg.apf.settle_length)
        self.last: StandardPlan | None = None
        self._obstacle_arrays: tuple | None = None  # (obstacles, their arrays): _arrays
        self.clock = StageClock(*PLAN_STAGES)  # [s] wall time of its path and speed parts

    # -- helpers ------------------------------------------------------------------------

    def _obstacles(self, ego: EgoObservation, traffic: Neighbours) -> tuple[Obstacle, ...]:
        if not len(traffic):
            return ()
        rel = traffic.s - ego.s
        finite = np.isfinite(rel) & np.isfinite(traffic.d)
        near = (rel < self.params.front_range) & (rel > -self.params.rear_range)
        sel = np.flatnonzero(finite & near)
        sel = sel[np.argsort(np.abs(rel[sel]), kind="stable")]
        return tuple(
            Obstacle(float(traffic.s[i]), float(traffic.d[i]), float(traffic.length[i]),
                     float(traffic.width[i]), float(traffic.speed[i]))
            for i in sel
        )  # fmt: skip

    def _arrays(self, obstacles: tuple[Obstacle, ...]) -> tuple[np.ndarray, ...]:
        """(s, d, length, width) [m] of the obstacles as arrays, gathered once a plan."""
        if self._obstacle_arrays is None or self._obstacle_arrays[0] is not obstacles:
            self._obstacle_arrays = (obstacles, obstacle_columns(obstacles))
        return self._obstacle_arrays[1]

    def free_length(self, s0: float, lane: int, obstacles: tuple[Obstacle, ...]) -> float:
        """[m] how far ahead of s0 the centre of ``lane`` stays at the field's floor P_s,
        capped at ``path_length`` (the entry into the first repulsion contour G = 2 P_t)."""
        p = self.cfg.apf
        free = self.params.path_length
        if not obstacles:
            return free
        o_s, o_d, _, _ = self._arrays(obstacles)
        reach = math.log(1.0 / (2.0 * p.repulsion_threshold))  # c1 ds^2 + c2 dd^2 on G = 2 P_t
        rest = reach - p.repulsion_d * (self.road.centre(o_s, lane) - o_d) ** 2
        half = np.sqrt(np.maximum(rest, 0.0) / p.repulsion_s)
        ahead = (rest > 0.0) & (o_s + half > s0)  # a contour on the lane, not behind
        if not ahead.any():
            return free
        return min(free, max(float(np.min(o_s[ahead] - half[ahead])) - s0, 0.0))

    def target_lane(self, ego: EgoObservation, obstacles: tuple[Obstacle, ...]) -> int:
        """The lane with the lowest potential ahead (longest free length; see module)."""
        reach = ego.s + self.params.path_length
        lanes = [ego.lane]
        for side in self.cfg.strategy.passing_sides.split(","):
            lane = ego.lane + (1 if side == "left" else -1)
            if self.road.exists(lane, ego.s, reach):
                lanes.append(lane)
        free = [self.free_length(ego.s, lane, obstacles) for lane in lanes]
        return lanes[int(np.argmax(free))]  # first of the longest: the ego's lane on ties

    def nearest_ahead(self, ego: EgoObservation, traffic: Neighbours) -> str:
        """id of the nearest vehicle ahead in the ego's lane within front_range, or ""."""
        if not len(traffic):
            return ""
        rel = np.where((traffic.lane == ego.lane) & (traffic.s > ego.s), traffic.s - ego.s, np.inf)
        i = int(np.argmin(rel))
        return traffic.ids[i] if rel[i] < self.params.front_range else ""

    # -- the cycle ----------------------------------------------------------------------

    def plan(self, ego: EgoObservation, traffic: Neighbours) -> ReferenceTrajectory:
        cfg, params = self.cfg, self.params
        with self.clock.section("path"):
            obstacles = self._obstacles(ego, traffic)
            lane = self.target_lane(ego, obstacles)
            field = HazardField(cfg.apf, self.road.layout, ego.speed, lane, obstacles)
            slope = float(np.tan(ego.yaw - self.road.line.heading(ego.s)))
            goal = ego.s + params.path_length
            raw = coupled_descent(field, ego.s, ego.d, goal, cfg.vehicle)
            d_raw = raw.descent
            s, d, feasible = self.smoother.smooth(field, d_raw, ego.speed, slope, cfg.vehicle)
            path = GdmPath(s, d, d_raw.converged, d_raw.steps, feasible, d_raw.s, d_raw.d)
            path_end = float(d_raw.s[-1] - ego.s) if raw.trapped else params.path_length
            s_ref, d_ref = self._reference_path(ego, path)
            path_end = min(path_end, self._conflict(ego, s_ref, d_ref, obstacles))
        with self.clock.section("speed"):
            desired = self.road.speed.desired(ego.s, ego.lane, cfg.ego.desired_speed)
            v_max = min(desired, cfg.speed.max_speed)
            speed = self.speed_planner.plan(ego.speed, path_end, v_max)

        ahead = s_ref >= ego.s
        changing = np.any(self.road.lane_of(s_ref[ahead], d_ref[ahead]) != ego.lane)
        mode = "change" if changing else "keep"
        info = PlanInfo(speed.status, fallback=not speed.ok)
        self.last = StandardPlan(path, lane, raw.trapped, path_end, speed, obstacles)
        v = speed_along(s_ref, ego.s, ego.speed, speed, cfg.fallback.brake_decel)
        target = self.nearest_ahead(ego, traffic)
        return self.road.reference(s_ref, d_ref, v, ego.lane, mode, target, info)

    def _reference_path(self, ego: EgoObservation, path: GdmPath) -> tuple[np.ndarray, ...]:
        s = self.road.grid(ego.s, self.cfg.strategy.plan_length)
        d = np.interp(s, path.s, path.d)  # held beyond the end
        behind = s < path.s[0]  # continued along the path's first slope: no kink at the ego
        slope = (path.d[1] - path.d[0]) / (path.s[1] - path.s[0])
        d[behind] = path.d[0] + slope * (s[behind] - path.s[0])
        return s, d

    def _conflict(
        self, ego: EgoObservation, s: np.ndarray, d: np.ndarray, obstacles: tuple[Obstacle, ...]
    ) -> float:
        """[m] S_f cap: distance to the first footprint overlap along the reference, less
        the standstill distance d_0 (inf when there is none)."""
        veh = self.cfg.vehicle
        first = math.inf
        ahead = s >= ego.s
        s, d = s[ahead], d[ahead]
        if obstacles and s.size:
            o_s, o_d, o_l, o_w = self._arrays(obstacles)
            hit = (np.abs(s - o_s[:, None]) <= 0.5 * (o_l[:, None] + veh.length)) & (
                np.abs(d - o_d[:, None]) <= 0.5 * (o_w[:, None] + veh.width)
            )  # (obstacle, sample)
            hits = hit.any(axis=1)
            if hits.any():
                first = float(np.min(s[np.argmax(hit[hits], axis=1)])) - ego.s
        return first - self.cfg.apf.standstill_distance
