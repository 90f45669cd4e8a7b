"""Gradient-descent lane-change path (Section 2.3, eqs 12-14) and its smoothing.

1. Descent (``descend``). From the ego's (s, d), follow the induced force F = -grad P_U
   (eq 13) of a HazardField (road + target obstacle for the paper's planner), eq 14:

       s_{k+1} = s_k + gamma F_s' / |F|,        F_s' = max(F_s, eta |F|)
       d_{k+1} = d_k + Delta s F_d / (F_s' + Delta s max(d2P/dd2, 0))

   Two changes to eq 14, both numerical:
   - Forward clamp: where the obstacle pushes back (F_s < 0) or the force is nearly
     lateral, F_s is raised to the share eta of |F|, so s strictly increases (by at
     least gamma eta per step). A path the clamp pushes into an obstacle's footprint
     (GDM trapped in a local minimum) stops there, not converged.
   - Linearly implicit lateral step: where the field is flat across (d2P/dd2 <= 0) it is
     eq 14's gamma F_d / |F| exactly; in the stiff valleys of the lane profile it is
     stable. With P_A's tiny forward pull (1/100) the explicit eq 14 zig-zags across a
     lane centre with an amplitude of about gamma / 2 and crawls forward.
   The lateral step never crosses the target centre D_target (the kink of |d - D_target|),
   it lands on it. The descent stops, converged, when s >= s_aim (0.5 S_s past the target
   obstacle, the minimum of P_A's s-term) and |d - D_target| <= settle_tolerance; else
   after max_steps. The standard method (``baseline``) runs the same loop towards a goal
   point ahead, with a trap box grown by the ego's size (``descend``'s parameters).
   Where there is no lateral force and the field is the same along s (a lane centre
   with nothing in reach: most of a path), the step repeats; those steps are appended at
   once (``_uniform_run``), the same floats as the loop's. Where a car dead ahead pushes
   the path back along the target centre, the clamp crawls at gamma eta a step with a
   lateral zig-zag of ~1e-10 m (up to ~260 steps of a trapped standard-method path):
   those steps too are appended at once (``_centre_crawl``), on the centre, the loop's
   points within CRAWL_TOLERANCE.

2. Smoothing (``smooth``). The raw polyline has a corner at every step and, in this
   field, crosses the lane line almost as a step where |s - s_o| ~ S_d (there A(s) has
   lowered the lane-line barrier below P_A's lateral pull of 1/100). The path handed on
   is the discrete smoothing spline of the raw d(s) on a grid of path_spacing, a QP:

       min  sum h (d_i - d_raw,i)^2  +  l^6 sum h (Delta^3 d_i / h^3)^2,   l = max(l_min, v tau)

   subject to
   - d = d0, d' = start_slope, d'' = 0 at the ego (it drives straight along the road);
   - d = d_end, d' = d'' = 0 at the end: a settling tail of settle_length in the target
     lane is appended to the raw path first;
   - d - D_target within the raw path's range of d - D_target: no overshoot and no
     swerve the wrong way (within 3 l of the ego widened by l |start_slope| on the side
     its heading points to); min(d_raw) <= d <= max(d_raw) where the lanes are parallel
     to the reference line, and no overshoot either where they move against it;
   - past a lane end the route leaves (``settle_by``), within settle_tolerance of D_target;
   - |d''| <= share mu g / v^2: eq 16 with a margin (|kappa| <= |d''| on a straight road),
     and <= tan(max_steer) / wheelbase (matters only at a few m/s);
   - for every obstacle the raw path reaches, on the side the raw path passes it: the
     ego's footprint (centred on the path point, axis-aligned) keeps lateral_clearance
     from the obstacle's footprint wherever they overlap in s.
   The curvature-rate penalty spreads the lane change over roughly v tau on each side of
   the raw step: a time constant, so the lateral acceleration is about the same at any
   speed. If the QP fails (no curvature-feasible path clears the obstacle) the same
   objective without the inequalities is returned and ``feasible`` is False.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import clarabel
import numpy as np
import scipy.sparse as sp
from scipy.linalg import solve_banded

from sumo_apf.config import GRAVITY, ApfParams, VehicleParams
from sumo_apf.planning.apf import UNIFORM_MARGIN, HazardField, obstacle_columns
from sumo_apf.qp import PersistentQp, default_settings

SPEED_FLOOR = 1.0  # [m/s] below: the curvature bound of eq 16 uses this speed (no v = 0)


@dataclass(frozen=True)
class Descent:
    """The raw gradient-descent polyline (eq 14)."""

    s: np.ndarray  # [m] strictly increasing
    d: np.ndarray  # [m]
    converged: bool  # reached its stop: settled past the aim point, or at the goal
    steps: int  # [-] descent steps taken
    trapped: bool = False  # stopped in an obstacle's (grown) box or on a zero force
    # backward[i]: the raw F_s <= 0 (eq 14 without the clamp stops or turns back) at point i
    backward: np.ndarray | None = None


@dataclass(frozen=True)
class GdmPath:
    """A smoothed GDM lane-change path d(s) on a uniform s grid."""

    s: np.ndarray  # [m] uniform grid from the ego's s, strictly increasing
    d: np.ndarray  # [m] smoothed lateral offset
    converged: bool  # the raw descent settled in the target lane past the obstacle
    steps: int  # [-] raw descent steps
    feasible: bool  # the smoothing QP met its curvature and clearance constraints
    raw_s: np.ndarray  # [m] the raw descent polyline (strictly increasing)
    raw_d: np.ndarray  # [m]

    @property
    def ok(self) -> bool:
        """Usable for a lane change: converged and feasible."""
        return self.converged and self.feasible

    @property
    def slope(self) -> np.ndarray:
        """[-] dd/ds."""
        return np.gradient(self.d, self.s)

    def curvature(self, ref_curvature: np.ndarray | float | None = None) -> np.ndarray:
        """[1/m] curvature of the path in the plane.

        Without ``ref_curvature`` (a straight reference line) this is the curvature of
        d(s), d'' / (1 + d'^2)^1.5. With the reference line's curvature kappa_r at
        ``self.s`` it is the exact Frenet-to-Cartesian formula:
        kappa = ((d'' + (kappa_r' d + kappa_r d') tan a) cos^2 a / (1 - kappa_r d)
        + kappa_r) cos a / (1 - kappa_r d),  a = atan2(d', 1 - kappa_r d).
        """
        d1 = np.gradient(self.d, self.s)
        d2 = np.gradient(d1, self.s)
        if ref_curvature is None:
            return d2 / (1.0 + d1**2) ** 1.5
        kr = np.broadcast_to(np.asarray(ref_curvature, float), self.s.shape)
        dkr = np.gradient(kr, self.s)
        one = 1.0 - kr * self.d
        a = np.arctan2(d1, one)
        ca = np.cos(a)
        inner = (d2 + (dkr * self.d + kr * d1) * np.tan(a)) * ca**2 / one + kr
        return inner * ca / one


def descend(
    field: HazardField,
    s0: float,
    d0: float,
    goal_s: float | None = None,
    footprint: tuple[float, float] = (0.0, 0.0),
) -> Descent:
    """Raw GDM from (s0, d0) [m] over ``field`` (eq 14 with the forward clamp, see module).

    The two planners that descend differ only in these parameters:

    * ``goal_s`` None (the paper's): P_A's s-term is the field's own, aiming 0.5 S_s past
      the target obstacle, and the descent stops, converged, when it has settled on the
      target centre past that aim point. A value [m] (the standard method): the s-term
      aims at goal_s instead (the classic APF goal point ahead; a 1/100 forward pull
      everywhere) and the descent stops, converged, once s >= goal_s.
    * ``footprint`` [m] (half length, half width): added to every obstacle's half length
      and half width in the trap test. The paper's planner passes 0: its only obstacle is
      the target obstacle, the smoothing then keeps the ego's footprint clear of it
      (``keep_clear``) and the speed QP keeps it clear of the others, so the test only
      catches the clamp pushing the path point into the obstacle itself. The standard
      method passes the ego's half size: its raw path is its only check against the
      obstacles, so it is trapped where the ego's footprint would touch one (also where
      a path is squeezed between two cars), and its S_f (eq 34) ends there.

    Trapped (``Descent.trapped``): stopped in a grown box or on a zero force. (One
    function, over 60 lines with this docstring: the loop is the descent's hot path, in
    plain floats, and reads best whole.)
    """
    if goal_s is None and not field.obstacles:
        raise ValueError("GDM needs a target obstacle: the aim point of eq 9 refers to it")
    p = field.params
    gamma, eta, tol = p.step_length, p.min_forward_share, p.settle_tolerance
    scale = p.attraction_scale
    aim = field.aim_s
    grow_l, grow_w = footprint
    boxes = [(o.s, o.d, 0.5 * o.length + grow_l, 0.5 * o.width + grow_w) for o in field.obstacles]
    s, d = float(s0), float(d0)
    out_s, out_d, backward = [s], [d], []
    converged = trapped = False
    steps = 0
    d_t = float(field.target_centre(s))
    s_next_section = _next_section_start(field, s)
    gradient_hessian_at = field.gradient_hessian_at
    while steps < p.max_steps:
        gs, gd, hdd = gradient_hessian_at(s, d)
        if goal_s is not None:  # swap the field's aim for the goal ahead (s < goal_s here)
            if aim is not None:
                gs -= ((s > aim) - (s < aim)) / scale
            gs -= 1.0 / scale
        fs, fd = -gs, -gd
        norm = math.hypot(fs, fd)
        backward.append(fs <= 0.0)
        if norm == 0.0:
            trapped = True
            break
        clamped = fs < eta * norm
        fs = max(fs, eta * norm)  # F_s / |F| >= eta: s always increases
        ds = gamma * fs / norm
        if clamped and d == d_t and _may_crawl(gs, gd, ds, eta, scale):
            run, trapped = _centre_crawl(field, s, d, ds, eta, goal_s, boxes,
                                         p.max_steps - steps, s_next_section)  # fmt: skip
            if run.size:
                steps += run.size
                out_s += run.tolist()
                out_d += [d] * run.size
                backward += [True] * (run.size - 1)
                s = out_s[-1]
                if trapped:
                    break
                continue
        dd = ds * fd / (fs + ds * max(hdd, 0.0))  # = gamma F_d / |F| where d2P/dd2 <= 0
        if (d_t - d) * (d_t - d - dd) < 0.0:  # would cross the target centre: land on it
            dd = d_t - d
        if fd == 0.0 and math.copysign(1.0, d + dd) == math.copysign(1.0, d):
            # no lateral force, d stays put: where the gradient is the same along s so is
            # this step, the same floats again and again until something ahead changes
            # (most of a path; d2P/dd2 does not enter a step without lateral force)
            run = _uniform_run(field, s, d, ds, goal_s, boxes, p.max_steps - steps)
            if run.size:
                steps += run.size
                out_s += run.tolist()
                out_d += [d] * run.size
                backward += [backward[-1]] * (run.size - 1)
                s = out_s[-1]
                continue
        s, d = s + ds, d + dd
        steps += 1
        out_s.append(s)
        out_d.append(d)
        if s >= s_next_section:  # the target centre may move at a section boundary
            d_t = float(field.target_centre(s))
            s_next_section = _next_section_start(field, s)
        for bs, bd, hl, hw in boxes:
            if abs(s - bs) <= hl and abs(d - bd) <= hw:
                trapped = True  # the clamp pushed the path into an obstacle: a local minimum
                break
        if trapped:
            break
        converged = (s >= aim and abs(d - d_t) <= tol) if goal_s is None else s >= goal_s
        if converged:
            break
    return Descent(np.array(out_s), np.array(out_d), converged, steps, trapped,
                   np.array(backward, dtype=bool))  # fmt: skip


def smooth(
    field: HazardField,
    raw: Descent,
    vehicle: VehicleParams,
    start_slope: float = 0.0,
    start_curvature: float = 0.0,
    settle_by: float = math.inf,
) -> tuple[np.ndarray, np.ndarray, bool]:
    """(s, d, feasible): the constrained smoothing spline of the raw path (see module).

    The path starts at the ego's d with its slope dd/ds and second derivative d''
    (``start_curvature`` [1/m]), so a new plan continues the lateral motion under way.
    From ``settle_by`` [m] on it is in the target lane (``settle_in_lane``).
    """
    p = field.params
    h = p.path_spacing
    v = max(field.ego_speed, SPEED_FLOOR)
    s0, d0 = float(raw.s[0]), float(raw.d[0])
    n = int(math.ceil((raw.s[-1] + p.settle_length - s0) / h)) + 1
    s = s0 + h * np.arange(n)
    # The settling tail ends where the target lane does (one the route leaves for another
    # lane soon after, as the middle lane of two changes to an exit): past it D_target is
    # another lane's centre, a step no path follows, and every path into it failed.
    gone = (s > raw.s[-1]) & ~field.layout.has_lane(s, field.target_lane)
    held = math.inf  # [m] the tail follows the target centre up to here, then holds it
    if gone.any():
        first = int(np.argmax(gone))
        held = float(s[first - 1])
        s = s[: max(first, 7)]
        n = s.size
    y = np.interp(s, raw.s, raw.d)
    if raw.converged:  # the settling tail follows the target lane's centre (on real roads
        # it moves against the reference line where lanes merge or the line changes lane)
        tail = s > raw.s[-1]
        y[tail] = field.target_centre(np.minimum(s[tail], held))
        d_end = float(field.target_centre(min(float(s[-1]), held)))
    else:
        d_end = float(raw.d[-1])
    ell = max(p.min_smoothing_length, v * p.smoothing_time)
    # The raw path's range; near the ego widened by where its own heading carries it.
    early = s - s0 <= 3.0 * ell
    lo, hi = _raw_range(field, raw, s, d_end)
    lo += np.where(early, min(start_slope, 0.0) * ell, 0)
    hi += np.where(early, max(start_slope, 0.0) * ell, 0)
    settle_in_lane(s, field, settle_by, p.settle_tolerance, lo, hi)
    # The last three samples are held at d_end (d' = d'' = 0 there): where the target
    # centre still moves there (into a bend of the line), the bands around it (the raw
    # range, the settling) excluded them, and every path into the lane failed (a car
    # stood 90 s at the end of its lane). The obstacles and the road still bound them.
    lo[-3:], hi[-3:] = np.minimum(lo[-3:], d_end), np.maximum(hi[-3:], d_end)
    keep_clear(s, raw, field.obstacles, vehicle, p, lo, hi)
    keep_on_road(s, field, vehicle, np.where(early, d0, np.nan), lo, hi)
    kappa = min(
        p.lateral_accel_share * vehicle.friction * GRAVITY / v**2,  # eq 16 with a margin
        math.tan(vehicle.max_steer) / vehicle.wheelbase,  # the car's tightest turn
    )
    # d_0, d_1 and d_2 whose first and second differences are the slope and curvature
    start = d0 + start_slope * h * np.arange(3.0) + start_curvature * h**2 * np.array([0, 0, 1])
    d, ok = _smoothing_qp(y, h, ell, start, d_end, lo, hi, kappa)
    if not ok:
        d = _smoothing_spline(y, h, ell, start, d_end)
    return s, d, ok


def _raw_range(field: HazardField, raw: Descent, s: np.ndarray, d_end: float):
    """(lo, hi) [m] on d(s): the raw path's range of offsets from the target lane's
    centre, around that centre. Where the reference line moves over to another lane
    within an edge, the lanes move against it: a range of d itself lets the smoothed
    path overshoot the target lane by as much as the raw path's span of d (17 cm into a
    90 deg turn right after a change into the turning lane). On a road whose lanes are
    parallel to the line it is the range of d."""
    centre = field.target_centre(s)
    off = raw.d - field.target_centre(raw.s)
    end = d_end - centre[-1]
    return centre + min(off.min(), end), centre + max(off.max(), end)


def keep_clear(s, raw: Descent, obstacles, vehicle: VehicleParams, p: ApfParams,
               lo: np.ndarray, hi: np.ndarray) -> None:  # fmt: skip
    """Tighten the bounds ``lo``/``hi`` on d(s) in place so the ego's footprint keeps
    ``p.lateral_clearance`` to every obstacle the raw path passes, on the side it passes."""
    if not obstacles:
        return
    o_s, o_d, o_l, o_w = obstacle_columns(obstacles)
    # the raw path never reached it, or it is behind the ego: no side
    passed = (raw.s[-1] >= o_s) & (o_s + 0.5 * o_l >= s[0])
    if not passed.any():
        return
    o_s, o_d, o_l, o_w = o_s[passed], o_d[passed], o_l[passed], o_w[passed]
    left = np.interp(o_s, raw.s, raw.d) - o_d > 0  # passed on its left: d above it
    # Overlap in s, widened by one grid step so that the samples on both sides of the
    # overlap's ends are held (a linear interpolation between them then is too).
    near = np.abs(s - o_s[:, None]) <= (0.5 * (o_l + vehicle.length) + p.path_spacing)[:, None]
    gap = 0.5 * (o_w + vehicle.width) + p.lateral_clearance
    floor = np.where(near & left[:, None], (o_d + gap)[:, None], -np.inf).max(axis=0)
    ceiling = np.where(near & ~left[:, None], (o_d - gap)[:, None], np.inf).min(axis=0)
    np.maximum(lo, floor, out=lo)
    np.minimum(hi, ceiling, out=hi)


def settle_in_lane(s, field: HazardField, settle_by: float, tolerance: float,
                   lo: np.ndarray, hi: np.ndarray) -> None:  # fmt: skip
    """Tighten ``lo``/``hi`` in place so that from ``settle_by`` [m] on the path is within
    ``tolerance`` [m] of the target lane's centre. A change out of a lane the route
    leaves (the lane ends, or the route turns off from another lane) must be complete
    where the lane stops serving: the paper's aim point lies 0.5 S_s past its target
    obstacle, and a path settling there settles inside the junction, in the turn."""
    at = s >= settle_by
    centre = field.target_centre(s[at])
    lo[at] = np.maximum(lo[at], centre - tolerance)
    hi[at] = np.minimum(hi[at], centre + tolerance)


def keep_on_road(s, field: HazardField, vehicle: VehicleParams, start: np.ndarray,
                 lo: np.ndarray, hi: np.ndarray) -> None:  # fmt: skip
    """Tighten ``lo``/``hi`` in place so that the footprint stays on the road: a jerk-
    penalised fit of a quick change rings, and without this bound a low-speed change out
    of an ending lane swung back past the lane's end. ``start``: the ego's d near its
    start (NaN beyond); an ego that starts off the road is not excluded there."""
    half = 0.5 * vehicle.width
    b_lo = field.layout.right_edge(s) + half
    b_hi = field.layout.left_edge(s) - half
    if not b_lo[0] <= start[0] <= b_hi[0]:
        b_lo, b_hi = np.fmin(b_lo, start), np.fmax(b_hi, start)
    new_lo, new_hi = np.maximum(lo, b_lo), np.minimum(hi, b_hi)
    ok = new_lo <= new_hi
    lo[ok], hi[ok] = new_lo[ok], new_hi[ok]


def plan_path(
    field: HazardField,
    s0: float,
    d0: float,
    vehicle: VehicleParams | None = None,
    start_slope: float = 0.0,
    start_curvature: float = 0.0,
    settle_by: float = math.inf,
) -> GdmPath:
    """GDM lane-change path from the ego at (s0, d0) [m], heading slope dd/ds = start_slope
    and d'' = start_curvature [1/m] (both of the ego's motion now); in the target lane
    from ``settle_by`` [m] on (a lane end).

    ``vehicle`` gives the ego's footprint (clearance) and friction (curvature bound);
    pass the run's ``cfg.vehicle`` (the default is ``VehicleParams()``).
    """
    vehicle = VehicleParams() if vehicle is None else vehicle
    raw = descend(field, s0, d0)
    s, d, ok = smooth(field, raw, vehicle, start_slope, start_curvature, settle_by)
    return GdmPath(s, d, raw.converged, raw.steps, ok, raw.s, raw.d)


# ---------------------------------------------------------------------- internals
def _uniform_run(field: HazardField, s: float, d: float, ds: float, goal_s: float | None,
                 boxes: list, budget: int) -> np.ndarray:  # fmt: skip
    """The next points s + ds, s + 2 ds, ... (each the previous plus ds, as the loop adds)
    of a descent standing still in d at (s, d), as long as the field is the same along
    s there (``HazardField.uniform_until``) and no stop test of ``descend`` can fire: the
    goal, the aim point, a trap box this d is inside of. Empty if there is none."""
    m = UNIFORM_MARGIN
    bound = field.uniform_until(s, d)
    if goal_s is not None:
        bound = min(bound, goal_s - m)
    elif s >= field.aim_s - m:  # past the aim point it converges at the next point
        return np.empty(0)  # if at all (and the field's aim zone bounds the run before)
    for bs, bd, hl, hw in boxes:
        if abs(d - bd) <= hw + m:
            if bs - hl - m < s < bs + hl + m:
                return np.empty(0)
            if s <= bs - hl - m:
                bound = min(bound, bs - hl - m)
    n = min(int((bound - s) / ds) + 1, budget)
    if n < 2:
        return np.empty(0)
    run = np.cumsum(np.concatenate(([s], np.full(n, ds))))[1:]  # sequential sums
    return run[: np.searchsorted(run, bound)]


CRAWL_TOLERANCE = 1e-9  # [m] the largest lateral step off the centre a crawl leaves out


def _may_crawl(gs, gd, ds: float, eta: float, scale: float):
    """Whether clamped steps from the target centre with this gradient (the loop's, goal
    term included; floats or arrays) are steps of a centre crawl (``_centre_crawl``):
    pushed back, and a lateral step within CRAWL_TOLERANCE that P_A's pull undoes."""
    lateral = abs(gd)
    return (
        (gs >= 1e-6)
        & (gs <= 100.0)
        & (lateral <= 0.5 / scale)
        & (ds * lateral <= CRAWL_TOLERANCE * eta * gs)
    )


def _centre_crawl(
    field: HazardField, s: float, d: float, ds: float, eta: float, goal_s: float | None,
    boxes: list, budget: int, section_end: float,
) -> tuple[np.ndarray, bool]:  # fmt: skip
    """(points, trapped): the descent's next points while it crawls along the target
    lane's centre d [m] from s [m], ds [m] a step: the s of a car dead ahead.

    There the obstacle pushes back (F_s < 0), the clamp holds every step at gamma eta,
    and the lateral force is a sliver (|F_d| <= 1/(2 x attraction_scale), the lateral
    step <= CRAWL_TOLERANCE): each step off the centre lands back on it the step after
    (P_A's pull, 1/attraction_scale, is the larger), the loop's zig-zag of 1e-10 m in S2
    over up to ~260 steps of a trapped path. The crawl's points are s + k ds on the centre:
    the loop's to the rounding of the clamp's ds and within CRAWL_TOLERANCE in d. It ends
    on the loop's own stops (a trap box: trapped; before the goal or the aim point, the
    next lane section, the step budget) or at the first point where the conditions
    fail, on an even point, where the loop's zig-zag is back on the centre exactly.
    Empty where it would not cover 2 points."""
    aim, scale = field.aim_s, field.params.attraction_scale
    bound = section_end - UNIFORM_MARGIN  # (the target centre may move at the next one)
    if goal_s is not None:
        bound = min(bound, goal_s - UNIFORM_MARGIN)
    elif aim is not None:  # past the aim point on the centre the loop has converged
        bound = min(bound, aim - UNIFORM_MARGIN)
    hits = [(bs, hl) for bs, bd, hl, hw in boxes if abs(d - bd) <= hw]  # the loop's test
    for bs, hl in hits:  # past the first box ahead there is nothing to look at
        if s < bs + hl:
            bound = min(bound, max(bs - hl, s) + 2.0 * ds)
    n = min(int((bound - s) / ds) + 1, budget)
    if n < 2:
        return np.empty(0), False
    grid = np.cumsum(np.concatenate(([s], np.full(n, ds))))  # s + k ds, as the loop adds
    at, new = grid[:-1], grid[1:]  # the points the steps start from, and where they end
    # on the centre A(d), its slope and P_A's lateral term are 0: P_A's s-term and P_O
    # are the gradient (their array forms; the same as the loop's to the rounding)
    _, gs, gd = field.repulsion(at, d)
    gs = gs + field.attraction(at, d)[1]
    if goal_s is not None:
        if aim is not None:
            gs -= np.sign(at - aim) / scale
        gs -= 1.0 / scale
    ok = _may_crawl(gs, gd, ds, eta, scale) & (new < bound)
    trap = np.zeros(n, bool)
    for bs, hl in hits:
        trap |= np.abs(new - bs) <= hl
    stop = np.flatnonzero(~ok | trap)
    i = int(stop[0]) if stop.size else n
    if i < n and ok[i] and trap[i]:
        return new[: i + 1], True
    keep = i - i % 2  # the zig-zag's last point on the centre
    return (new[:keep] if keep >= 2 else np.empty(0)), False


def _next_section_start(field: HazardField, s: float) -> float:
    starts = [sec.s_start for sec in field.layout.sections if sec.s_start > s]
    return min(starts) if starts else math.inf


def difference(n: int, order: int, h: float = 1.0) -> sp.csr_matrix:
    """(n - order, n) order-th differences on a grid of spacing h [m], divided by h^order."""
    D = sp.eye(n, format="csr")
    for _ in range(order):
        D = D[1:] - D[:-1]
    return D / h**order


def smoothing_settings() -> clarabel.DefaultSettings:
    """clarabel's settings of the smoothing QPs."""
    settings = default_settings()
    # No iterative refinement: dear, and it barely moves this optimum (README, Performance).
    settings.iterative_refinement_enable = False
    return settings


_JERK = np.array([-1.0, 3.0, -3.0, 1.0])  # a third difference's weights
_CURVE = np.array([1.0, -2.0, 1.0])  # a second difference's


def _qp_structure(n: int, h: float, curvature_rows: bool) -> tuple[sp.csc_matrix, sp.csc_matrix]:
    """(upper triangle of D3'D3, A) of the smoothing QP on n points of spacing h, in
    sorted CSC, from index arrays (scipy.sparse's slicing and stacking took 0.6-1.2 ms of
    a grid's 1-2 ms solver build, once per path length). Every entry of D3'D3's band is
    stored: I + D3'D3 has its pattern."""
    # D3'D3 = sum over D3's rows of the outer product of its weights at columns i..i+3
    a, b = np.triu_indices(4)
    i = np.arange(n - 3)[:, None]
    jerk = sp.coo_matrix(
        (np.tile(np.outer(_JERK, _JERK)[a, b] / h**6, n - 3), ((i + a).ravel(), (i + b).ravel())),
        shape=(n, n),
    ).tocsc()
    j = np.arange(n)
    # rows 0-5: d_0, d_1 - d_0 (slope at the ego), d_2 - 2 d_1 + d_0 (its curvature), the
    # end's three d; then the bounds d <= hi, -d <= -lo; then +-D2 (the curvature rows)
    rows = [np.array([0, 1, 1, 2, 2, 2, 3, 4, 5]), 6 + j, 6 + n + j]
    cols = [np.array([0, 1, 0, 2, 0, 1, n - 3, n - 2, n - 1]), j, j]
    values = [np.array([1.0, 1.0, -1.0, 1.0, 1.0, -2.0, 1.0, 1.0, 1.0]), np.ones(n), -np.ones(n)]
    if curvature_rows:  # +-D2: row i is (d_i - 2 d_i+1 + d_i+2) / h^2
        i2 = np.repeat(np.arange(n - 2), 3)
        c2, v2 = i2 + np.tile(np.arange(3), n - 2), np.tile(_CURVE / h**2, n - 2)
        rows += [6 + 2 * n + i2, 6 + 2 * n + (n - 2) + i2]
        cols += [c2, c2]
        values += [v2, -v2]
    m = 6 + 2 * n + (2 * (n - 2) if curvature_rows else 0)
    A = sp.coo_matrix(
        (np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))), shape=(m, n)
    ).tocsc()
    return jerk, A


@lru_cache(maxsize=64)
def _smoothing_solver(
    n: int, h: float, curvature_rows: bool
) -> tuple[PersistentQp, np.ndarray, np.ndarray]:
    """(solver, identity data, D3'D3 data) of one grid and row set, the data in the
    order of the solver's P pattern: each plan updates P for its own l in place (0.5
    against 2.1 ms for a solver built per plan). Built on P at l = 1, so its scaling,
    and every answer, is the same whatever was solved before; a solver built at l >= 10
    stopped at AlmostSolved on most paths, this one solves them (objectives within
    1e-6 of the best of l = 1, 3, 10)."""
    jerk, A = _qp_structure(n, h, curvature_rows)
    P = jerk.copy()
    rows = P.indices
    cols = np.repeat(np.arange(n), np.diff(P.indptr))
    eye = (rows == cols).astype(float)
    P.data = P.data + eye
    qp = PersistentQp(P, A, n_eq=6, settings=smoothing_settings())
    return qp, eye, jerk.data


def _smoothing_qp(
    y: np.ndarray,
    h: float,
    ell: float,
    start: np.ndarray,
    d_end: float,
    lo: np.ndarray,
    hi: np.ndarray,
    kappa: float,
) -> tuple[np.ndarray, bool]:
    """Solve without the curvature rows first (they rarely bind); add them if needed."""
    n = y.size
    if n < 7 or np.any(lo > hi):
        return y.copy(), False
    # rows: d_0, d_1 - d_0, d_2 - 2 d_1 + d_0 of the start values, and the flat end
    b_eq = np.array([start[0], start[1] - start[0], start[2] - 2 * start[1] + start[0],
                     d_end, d_end, d_end])  # fmt: skip
    for curvature_rows in (False, True):
        qp, eye, jerk = _smoothing_solver(n, h, curvature_rows)
        # Objective divided by ell^3: the terms' entries are then ~1/ell^3 and ~20 ell^3,
        # the balance that gave clarabel the most accurate optimum (ell^-6 loses ~1e-4).
        P_data = 2.0 * h * (eye / ell**3 + jerk * ell**3)
        q = -2.0 * h * y / ell**3
        b = [b_eq, hi, -lo] + ([np.full(2 * (n - 2), kappa)] if curvature_rows else [])
        result = qp.solve(q, np.concatenate(b), P_data=P_data)
        if not result.ok:
            if curvature_rows:
                return y.copy(), False
            continue
        x = result.x.copy()
        x[:3] = start  # the equalities, exact (solver's ~1e-15)
        x[-3:] = d_end
        if curvature_rows or np.max(np.abs(np.diff(x, 2))) <= kappa * h**2:
            return x, True
    return y.copy(), False


def _smoothing_spline(
    y: np.ndarray, h: float, ell: float, start: np.ndarray, d_end: float
) -> np.ndarray:
    """The QP's objective and equalities only: a banded linear solve (the fallback)."""
    n = y.size
    if n < 7:
        return y.copy()
    D3 = difference(n, 3, h)
    M = (sp.eye(n) / ell**6 + D3.T @ D3).tolil()
    rhs = y / ell**6
    pins = {0: start[0], 1: start[1], 2: start[2]}
    pins |= {n - 3: d_end, n - 2: d_end, n - 1: d_end}
    for i, value in pins.items():
        M.rows[i], M.data[i] = [i], [1.0]
        rhs[i] = value
    M = M.todia()
    bands = np.zeros((7, n))
    for off, diag in zip(M.offsets, M.data, strict=True):
        if abs(off) <= 3:
            bands[3 - off] = diag
    return solve_banded((3, 3), bands, rhs)
