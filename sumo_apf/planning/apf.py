"""Hazard model of Section 2.2 (eqs 5-11) in Frenet coordinates, with analytic gradients.

    P_U(s, d) = A(s) A(d) + W(s, d) + P_A(s, d) + P_O(s, d)                 (eqs 5, 6)

Road profile A(d), eq 7 generalised to N lanes of any widths (taken from the LaneLayout
at each s). Inside lane i (centre c_i, width w_i) and on its half towards the line of
height h (P_m for an inner lane line, 1 for a road edge):

    A(d) = h (1 - cos(2 pi (d - c_i) / w_i)) / 2

This is eq 7 exactly for the paper's two lanes (D_r = 0, D_l = L_w): 0 on every lane
centre, P_m on every inner lane line, 1 on both road edges, with zero slope at centres
and lines, so A(d) is C1 in d (its second derivative jumps where the two halves of a
lane have different heights or the two lanes at a line have different widths).

Beyond the road edges (not in the paper, where the cosine would fall again) d is clamped
to the edge, so A(d) stays 1, and a quadratic wall W = k_w e^2 is added, e the distance
beyond the edge. W is *not* multiplied by A(s): A(s) = 0 near the obstacle removes the
lane lines there (that is what makes the lane change possible), but a path must still
never leave the road. W and its slope are 0 at the edge, so the field stays C1 there;
k_w is steep enough that P_O's strongest lateral push holds a path within ~3 cm of it.

Barrier amplitude A(s), eq 8: 0 within S_d of the obstacle, linear ramp to 1 at S_t,
1 beyond. S_d = t_h v_h + d_0 (eq 10) at the ego's speed. The ramp ends at
max(S_t, S_d + min_barrier_ramp), so it never shrinks below min_barrier_ramp (or
inverts) at high speed, where S_d approaches S_t. With several obstacles (the coupled
field of the "standard method" baseline) A(s) uses the obstacle nearest in s, which
equals min_i A_i(s) because every A_i shares S_d and S_t. Without obstacles A(s) = 1.

Attraction P_A, eq 9 with the target lane (PAPER.md explains the printed D_r):
(|d - D_target(s)| + |s - s_aim|) / 100, s_aim = s_o + 0.5 S_s of ``obstacles[0]`` (the
target obstacle; for a coupled field put the obstacle the aim point refers to first).
D_target(s) is the target lane's centre at s, or the leftmost existing lane's centre
where the target lane does not exist; it is piecewise constant in s and its s-derivative
is taken as 0 (jumps at section boundaries, as do A(d) and the walls).

Repulsion P_O, eq 11, summed over obstacles. With G = exp(-c1 (s-s_o)^2 - c2 (d-d_o)^2):
P_O = (G - P_t) / (1 - P_t) where G > 2 P_t (there |G - P_t| / (1 - P_t) > P_s), else
P_s = P_t / (1 - P_t). P_O = 1 at the obstacle centre, P_s far away, continuous, with a
kink (gradient jump) on the contour G = 2 P_t.

Kinks, where the gradient is a one-sided value or the sign function's 0 at the tie:
|d - D_target| and |s - s_aim| (sign), the ramp ends |s - s_o| = S_d and = S_t, the
contour G = 2 P_t, equidistant obstacles in A(s), and section boundaries in s.
Everything is vectorised over broadcastable arrays of (s, d); ``gradient_at`` is a
plain-float twin of ``gradient`` for the gradient-descent loop.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from sumo_apf.config import ApfParams
from sumo_apf.errors import ConfigError
from sumo_apf.geometry.lanes import LaneLayout

ArrayLike = np.ndarray | float
UNIFORM_MARGIN = 1e-6  # [m] how far short of a change uniform_until's bounds stop


@dataclass(frozen=True)
class Obstacle:
    """An obstacle in Frenet coordinates (its centre)."""

    s: float  # [m] arc length of the centre
    d: float  # [m] lateral offset of the centre
    length: float  # [m]
    width: float  # [m]
    speed: float = 0.0  # [m/s] along s (the field itself treats obstacles as static)


def obstacle_columns(obstacles: tuple[Obstacle, ...]) -> tuple[np.ndarray, ...]:
    """(s, d, length, width) [m] of the obstacles (at least one) as arrays."""
    columns = zip(*((o.s, o.d, o.length, o.width) for o in obstacles), strict=True)
    return tuple(np.array(c, float) for c in columns)


@dataclass(frozen=True)
class _Section:
    """Plain-float copy of one lane section for ``gradient_at``."""

    lines: tuple[float, ...]  # [m] lane lines, right edge first
    centres: tuple[float, ...]  # [m]
    widths: tuple[float, ...]  # [m]
    first_lane: int  # [-] lane index of centres[0]


@dataclass(frozen=True)
class HazardField:
    """P_U of eq 5 for one ego speed, one target lane and a tuple of obstacles."""

    params: ApfParams
    layout: LaneLayout
    ego_speed: float  # [m/s] v_h of eq 10
    target_lane: int  # [-] lane whose centre P_A attracts to (0 = rightmost)
    obstacles: tuple[Obstacle, ...] = ()

    def __post_init__(self) -> None:
        p = self.params
        if not 0.0 <= p.repulsion_threshold < 0.5:
            raise ConfigError(
                f"apf.repulsion_threshold = {p.repulsion_threshold}: expected 0 <= P_t < 0.5"
            )
        if not 0.0 <= p.lane_line_height <= 1.0:
            raise ConfigError(f"apf.lane_line_height = {p.lane_line_height}: expected 0..1")
        for name in ("repulsion_s", "repulsion_d", "attraction_scale", "min_barrier_ramp"):
            if getattr(p, name) <= 0:
                raise ConfigError(f"apf.{name} = {getattr(p, name)}: expected a value > 0")
        if self.target_lane < 0:
            raise ConfigError(f"target lane {self.target_lane}: expected >= 0")
        object.__setattr__(self, "obstacles", tuple(self.obstacles))

    # ------------------------------------------------------------------ derived values
    @property
    def desired_gap(self) -> float:
        """[m] S_d = t_h v_h + d_0 (eq 10)."""
        return self.params.time_headway * self.ego_speed + self.params.standstill_distance

    @property
    def barrier_end(self) -> float:
        """[m] where the ramp of A(s) ends: max(S_t, S_d + min_barrier_ramp)."""
        return max(self.params.barrier_range, self.desired_gap + self.params.min_barrier_ramp)

    @property
    def aim_s(self) -> float | None:
        """[m] s_o + 0.5 S_s of the target obstacle (obstacles[0]); None without one."""
        if not self.obstacles:
            return None
        return self.obstacles[0].s + 0.5 * self.params.attraction_offset

    def target_centre(self, s: ArrayLike) -> np.ndarray:
        """[m] D_target(s): centre of the target lane (or of the leftmost lane, if fewer)."""
        return self.layout.centre(np.asarray(s, float), self.target_lane)

    # ------------------------------------------------------------------ components
    def lane_profile(self, s: ArrayLike, d: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """A(d) of eq 7 (N lanes, clamped beyond the edges) and dA/dd."""
        s, d = np.broadcast_arrays(np.asarray(s, float), np.asarray(d, float))
        layout = self.layout
        right, left = layout.right_edge(s), layout.left_edge(s)
        lo, hi = layout.lowest_lane(s), layout.highest_lane(s)
        dc = np.clip(d, right, left)
        i = layout.lane_of(s, dc)
        c, w = layout.centre(s, i), layout.width(s, i)
        pm = self.params.lane_line_height
        h = np.where(dc >= c, np.where(i < hi, pm, 1.0), np.where(i == lo, 1.0, pm))
        phase = 2.0 * np.pi * (dc - c) / w
        value = 0.5 * h * (1.0 - np.cos(phase))
        slope = np.where((d > right) & (d < left), h * np.pi / w * np.sin(phase), 0.0)
        return value, slope

    def barrier_amplitude(self, s: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """A(s) of eq 8 (nearest obstacle in s) and dA/ds."""
        s = np.asarray(s, float)
        if not self.obstacles:
            return np.ones_like(s), np.zeros_like(s)
        so = np.array([o.s for o in self.obstacles])
        rel = s[..., None] - so
        k = np.argmin(np.abs(rel), axis=-1)
        rel = np.take_along_axis(rel, k[..., None], axis=-1)[..., 0]
        dist = np.abs(rel)
        sd, st = self.desired_gap, self.barrier_end
        value = np.clip((dist - sd) / (st - sd), 0.0, 1.0)
        slope = np.where((dist > sd) & (dist < st), np.sign(rel) / (st - sd), 0.0)
        return value, slope

    def edge_wall(self, s: ArrayLike, d: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """W = k_w e^2 beyond the road edges (0 on the road) and dW/dd."""
        s, d = np.broadcast_arrays(np.asarray(s, float), np.asarray(d, float))
        beyond_left = np.maximum(d - self.layout.left_edge(s), 0.0)
        beyond_right = np.maximum(self.layout.right_edge(s) - d, 0.0)
        k = self.params.edge_wall_gain
        return k * (beyond_left**2 + beyond_right**2), 2.0 * k * (beyond_left - beyond_right)

    def attraction(self, s: ArrayLike, d: ArrayLike) -> tuple[np.ndarray, ...]:
        """P_A of eq 9 and its gradient (dP/ds, dP/dd)."""
        s, d = np.broadcast_arrays(np.asarray(s, float), np.asarray(d, float))
        scale = self.params.attraction_scale
        lat = d - self.target_centre(s)
        value = np.abs(lat) / scale
        gd = np.sign(lat) / scale
        if self.aim_s is None:
            return value, np.zeros_like(s), gd
        lon = s - self.aim_s
        return value + np.abs(lon) / scale, np.sign(lon) / scale, gd

    def repulsion(self, s: ArrayLike, d: ArrayLike) -> tuple[np.ndarray, ...]:
        """P_O of eq 11 summed over the obstacles, and its gradient (dP/ds, dP/dd)."""
        s, d = np.broadcast_arrays(np.asarray(s, float), np.asarray(d, float))
        p = self.params
        pt, c1, c2 = p.repulsion_threshold, p.repulsion_s, p.repulsion_d
        floor = pt / (1.0 - pt)
        value, gs, gd = np.zeros_like(s), np.zeros_like(s), np.zeros_like(s)
        for o in self.obstacles:
            ds, dd = s - o.s, d - o.d
            g = np.exp(-c1 * ds**2 - c2 * dd**2)
            inside = g > 2.0 * pt
            value += np.where(inside, (g - pt) / (1.0 - pt), floor)
            gs += np.where(inside, -2.0 * c1 * ds * g / (1.0 - pt), 0.0)
            gd += np.where(inside, -2.0 * c2 * dd * g / (1.0 - pt), 0.0)
        return value, gs, gd

    # ------------------------------------------------------------------ totals
    def road(self, s: ArrayLike, d: ArrayLike) -> np.ndarray:
        """P_R = A(s) A(d) + W + P_A (eq 6 plus the beyond-edge wall)."""
        a_s, _ = self.barrier_amplitude(s)
        a_d, _ = self.lane_profile(s, d)
        wall, _ = self.edge_wall(s, d)
        return a_s * a_d + wall + self.attraction(s, d)[0]

    def potential(self, s: ArrayLike, d: ArrayLike) -> np.ndarray:
        """P_U = P_R + P_O (eq 5), shape of broadcast(s, d)."""
        return self.road(s, d) + self.repulsion(s, d)[0]

    def gradient(self, s: ArrayLike, d: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """(dP_U/ds, dP_U/dd), shape of broadcast(s, d); F = -gradient (eq 13)."""
        a_s, da_s = self.barrier_amplitude(s)
        a_d, da_d = self.lane_profile(s, d)
        _, dwall = self.edge_wall(s, d)
        _, as_, ad_ = self.attraction(s, d)
        _, os_, od_ = self.repulsion(s, d)
        return da_s * a_d + as_ + os_, a_s * da_d + dwall + ad_ + od_

    # ------------------------------------------------------------------ plain floats
    @cached_property
    def _sections(self) -> tuple[tuple[float, ...], tuple[_Section, ...]]:
        starts = tuple(float(sec.s_start) for sec in self.layout.sections)
        secs = []
        for sec in self.layout.sections:
            w = tuple(float(x) for x in sec.widths)
            c = tuple(float(x) for x in sec.centres)
            lines = (c[0] - 0.5 * w[0], *(ci + 0.5 * wi for ci, wi in zip(c, w, strict=True)))
            secs.append(_Section(lines, c, w, sec.first_lane))
        return starts, tuple(secs)

    @cached_property
    def _ramp(self) -> tuple[float, float]:
        return self.desired_gap, self.barrier_end

    def gradient_at(self, s: float, d: float) -> tuple[float, float]:
        """``gradient`` at one point, in plain floats (much faster than the arrays)."""
        gs, gd, _ = self.gradient_hessian_at(s, d)
        return gs, gd

    @cached_property
    def _point_terms(self) -> tuple:
        """What ``gradient_hessian_at`` reads per call, gathered once per field: each
        product of constants as the per-call expression formed it (the same floats)."""
        p = self.params
        pt, c1, c2 = p.repulsion_threshold, p.repulsion_s, p.repulsion_d
        obstacles = tuple((o.s, o.d) for o in self.obstacles)
        # exp(e) > 2 P_t cannot hold below this exponent (exp is accurate to an ulp):
        # the far obstacles skip their exp, the near ones take the exact test
        cutoff = math.log(2.0 * pt) - 1e-9 if pt > 0.0 else -math.inf
        return (
            obstacles, tuple(o[0] for o in obstacles), 0.5 * p.attraction_offset,
            2.0 * p.edge_wall_gain, p.lane_line_height,
            p.attraction_scale, -c1, c2, 2.0 * pt, 1.0 - pt, 2.0 * c1, 2.0 * c2,
            4.0 * c2 * c2, cutoff,
        )  # fmt: skip

    def uniform_until(self, s: float, d: float) -> float:
        """[m] the s up to which ``gradient_hessian_at(s', d)`` gives the same gradient
        as at (s, d), for every s' in [s, bound); s itself where it may change at once.
        d2P/dd2 is the same too, except at a lane centre (there A(s) still scales it).

        At a fixed d the field changes along s only at a section boundary, where A(s)
        leaves its regime (1 beyond S_t of every obstacle, 0 within S_d of one; at a lane
        centre A(d) and its slope are 0 and A(s) drops out of the gradient), at P_A's aim
        point, and where an obstacle's exponent reaches the cut-off of its repulsion.
        Each bound is kept ``UNIFORM_MARGIN`` short, far above the rounding of the
        expressions it mirrors.
        """
        m = UNIFORM_MARGIN
        (obstacles, obstacle_s, half_offset, _, _, _, neg_c1, c2, _, _, _, _, _,
         cutoff) = self._point_terms  # fmt: skip
        starts, secs = self._sections
        k = max(bisect.bisect_right(starts, s) - 1, 0)
        bound = starts[k + 1] - m if k + 1 < len(starts) else math.inf
        zones = []  # open intervals of s where the field changes
        for o_s, o_d in obstacles:
            reach = -cutoff - c2 * (d - o_d) ** 2 + 1e-12  # = c1 (s - o_s)^2 on the cut-off
            if reach >= 0.0:
                r = math.sqrt(reach / -neg_c1) + m
                zones.append((o_s - r, o_s + r))
        if obstacles:
            aim = obstacle_s[0] + half_offset
            zones.append((aim - m, aim + m))
            if d not in secs[k].centres:
                sd, st = self._ramp
                dist = min(abs(s - o_s) for o_s in obstacle_s)
                if dist <= sd - m:  # A(s) = 0 while some obstacle stays within S_d
                    bound = min(bound, max(o_s + sd - m for o_s in obstacle_s
                                           if abs(s - o_s) <= sd - m))  # fmt: skip
                elif dist >= st + m:  # A(s) = 1 until one comes within S_t
                    zones += [(o_s - st - m, o_s + st + m) for o_s in obstacle_s]
                else:
                    return s
        for lo, hi in zones:
            if lo < s < hi:
                return s
            if s <= lo:
                bound = min(bound, lo)
        return max(bound, s)

    def gradient_hessian_at(self, s: float, d: float) -> tuple[float, float, float]:
        """(dP_U/ds, dP_U/dd, d2P_U/dd2) at one point, in plain floats.

        The lateral second derivative lets the gradient descent take stable lateral steps
        in the stiff valleys of the lane profile (gdm.py); the |.| of P_A contributes 0.
        """
        (obstacles, obstacle_s, half_offset, two_kw, line_height, scale, neg_c1, c2,
         twice_pt, one_less_pt, two_c1, two_c2, four_c2c2, cutoff) = self._point_terms  # fmt: skip
        s, d = float(s), float(d)
        starts, secs = self._sections
        sec = secs[max(bisect.bisect_right(starts, s) - 1, 0)]
        lines, n = sec.lines, len(sec.widths)
        # A(s): the obstacle nearest in s (the first of equals, as min(key=abs))
        a_s, da_s = 1.0, 0.0
        ga_s = 0.0
        if obstacles:
            rel = s - obstacle_s[0]
            dist = abs(rel)
            for o_s in obstacle_s[1:]:
                r = s - o_s
                if abs(r) < dist:
                    rel, dist = r, abs(r)
            sd, st = self._ramp
            if dist <= sd:
                a_s = 0.0
            elif dist < st:
                a_s, da_s = (dist - sd) / (st - sd), math.copysign(1.0, rel) / (st - sd)
            lon = s - obstacle_s[0] - half_offset
            ga_s = (lon > 0) - (lon < 0)
        # A(d) and the wall; where A(s) = 0 (within S_d) A(d) is multiplied by zeros only
        dwall = hwall = a_d = da_d = dda_d = 0.0
        if d <= lines[0]:
            a_d, dwall, hwall = 1.0, -two_kw * (lines[0] - d), two_kw
        elif d >= lines[-1]:
            a_d, dwall, hwall = 1.0, two_kw * (d - lines[-1]), two_kw
        elif a_s != 0.0 or da_s != 0.0:
            i = min(bisect.bisect_right(lines, d) - 1, n - 1)
            c, w = sec.centres[i], sec.widths[i]
            inner = i + 1 < n if d >= c else i > 0  # its half towards an inner lane line
            h = line_height if inner else 1.0
            phase = 2.0 * math.pi * (d - c) / w
            a_d = 0.5 * h * (1.0 - math.cos(phase))
            da_d = h * math.pi / w * math.sin(phase)
            dda_d = 2.0 * h * (math.pi / w) ** 2 * math.cos(phase)
        # P_A
        lat = d - sec.centres[min(max(self.target_lane - sec.first_lane, 0), n - 1)]
        ga_d = (lat > 0) - (lat < 0)
        # P_O
        go_s = go_d = ho_d = 0.0
        for o_s, o_d in obstacles:
            ds, dd = s - o_s, d - o_d
            e = neg_c1 * ds * ds - c2 * dd * dd
            if e < cutoff:
                continue
            g = math.exp(e)
            if g > twice_pt:
                go_s -= two_c1 * ds * g / one_less_pt
                go_d -= two_c2 * dd * g / one_less_pt
                ho_d += (four_c2c2 * dd * dd - two_c2) * g / one_less_pt
        return (
            da_s * a_d + ga_s / scale + go_s,
            a_s * da_d + dwall + ga_d / scale + go_d,
            a_s * dda_d + hwall + ho_d,
        )
