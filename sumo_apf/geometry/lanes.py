"""Lane layout along the reference line: each lane's centre offset, width and limit at s.

The road is a sequence of sections ordered by s. A section holds the lanes present over
its s interval, rightmost first, as lane *indices* that are stable along the whole
route: index 0 is the rightmost lane anywhere on the route, a lane keeps its index from
edge to edge, and a lane added on the right of a through lane takes the index below it
(so the through lane's index does not change where lanes appear or end). A section's
lanes are contiguous indices ``first_lane .. first_lane + n - 1``; each has its own
centre offset d (lanes to the right of the reference line at d < 0), width and speed
limit. Queries are vectorised over s; per-lane arrays are padded with NaN where a lane
does not exist.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass

import numpy as np

from sumo_apf.errors import GeometryError
from sumo_apf.geometry import clamp

_BEFORE_END = 0.5  # [m] a lane's end is looked at this far before it
_MAX_CHAINED_ENDS = 8  # [-] lane ends followed in one route_changes (a route has few)


@dataclass(frozen=True)
class LaneSection:
    s_start: float  # [m] where this section begins on the reference line
    widths: tuple[float, ...]  # [m] lane widths, rightmost first
    edge_id: str = ""  # SUMO edge the section comes from (for messages and logs)
    offsets: tuple[float, ...] | None = None  # [m] lane-centre d; None: lane 0 at d = 0, abutting
    first_lane: int = 0  # [-] index of the section's rightmost lane
    speed_limits: tuple[float, ...] = ()  # [m/s] per lane; () = no limit known
    # [m] per lane: the s where the route needs another lane (the lane ends or the route
    # leaves it); () = every lane can be followed to the route's end
    route_ends: tuple[float, ...] = ()

    @property
    def centres(self) -> np.ndarray:
        """[m] lane-centre offsets d, rightmost first."""
        if self.offsets is not None:
            return np.asarray(self.offsets, dtype=float)
        w = np.asarray(self.widths)
        return np.concatenate([[0.0], np.cumsum(0.5 * (w[:-1] + w[1:]))])


class LaneLayout:
    def __init__(self, sections: list[LaneSection]) -> None:
        if not sections:
            raise GeometryError("lane layout needs at least one section")
        starts = np.array([sec.s_start for sec in sections])
        if np.any(np.diff(starts) < 0):
            raise GeometryError("lane sections must be ordered by s")
        for sec in sections:
            if not sec.widths or min(sec.widths) <= 0:
                raise GeometryError(f"edge '{sec.edge_id}' has no drivable lane of positive width")
            if sec.offsets is not None and len(sec.offsets) != len(sec.widths):
                raise GeometryError(f"edge '{sec.edge_id}': one offset per lane expected")
        self.sections = tuple(sections)
        self.max_lanes = max(sec.first_lane + len(sec.widths) for sec in sections)
        self._starts = starts
        pad = np.full((len(sections), self.max_lanes), np.nan)
        self._widths, self._centres, self._limits = pad.copy(), pad.copy(), pad.copy()
        self._ends = pad.copy()
        for i, sec in enumerate(sections):
            sl = slice(sec.first_lane, sec.first_lane + len(sec.widths))
            self._widths[i, sl] = sec.widths
            self._centres[i, sl] = sec.centres
            self._limits[i, sl] = sec.speed_limits or (math.inf,) * len(sec.widths)
            self._ends[i, sl] = sec.route_ends or (math.inf,) * len(sec.widths)
        self._lo = np.array([sec.first_lane for sec in sections])
        self._hi = np.array([sec.first_lane + len(sec.widths) - 1 for sec in sections])
        self._lines = _lane_lines(self._centres, self._widths)
        # Plain-float copies for the scalar fast paths (one s per call, as in a tick).
        self._starts_list = starts.tolist()
        self._centres_lists = [self._centres[i].tolist() for i in range(len(sections))]
        self._widths_lists = [self._widths[i].tolist() for i in range(len(sections))]
        self._lo_list, self._hi_list = self._lo.tolist(), self._hi.tolist()
        self._ends_lists = [self._ends[i].tolist() for i in range(len(sections))]

    def _section_at(self, s: float) -> int:
        # searched after the first start: the clipped section index directly
        return bisect_right(self._starts_list, s, 1, len(self._starts_list)) - 1

    def centre_at(self, s: float, lane: int) -> float:
        """[m] ``centres(s)[lane]`` of one s as a float (NaN where the lane does not exist)."""
        row = self._centres_lists[self._section_at(s)]
        return row[lane] if 0 <= lane < len(row) else math.nan

    def lanes_at(self, s: float) -> range:
        """The lanes present at one s, rightmost first (``lowest_lane`` .. ``highest_lane``)."""
        i = self._section_at(s)
        return range(self._lo_list[i], self._hi_list[i] + 1)

    def route_end_at(self, s: float, lane: int) -> float:
        """``route_end(s, lane)`` of one s as a float."""
        i = self._section_at(s)
        if not self._lo_list[i] <= lane <= self._hi_list[i]:
            return float(s)
        return self._ends_lists[i][lane]

    def has_lane_at(self, s: float, lane: int) -> bool:
        """``has_lane(s, lane)`` of one s, as a bool."""
        i = self._section_at(s)
        return self._lo_list[i] <= lane <= self._hi_list[i]

    def width_at(self, s: float, lane: int) -> float:
        """``width(s, lane)`` of one s, as a float."""
        i = self._section_at(s)
        return self._widths_lists[i][min(max(lane, self._lo_list[i]), self._hi_list[i])]

    def off_road_at(self, s: float, d: float) -> float:
        """``off_road(s, d)`` of one point, as a float (the same arithmetic)."""
        i = self._section_at(s)
        centres, widths = self._centres_lists[i], self._widths_lists[i]
        lo, hi = self._lo_list[i], self._hi_list[i]
        right = centres[lo] - 0.5 * widths[lo]
        left = centres[hi] + 0.5 * widths[hi]
        return max(max(right - d, d - left), 0.0)

    def nearest_lane_at(self, s: float, d: float) -> int:
        """``nearest_lane(s, d)`` of one point, as an int."""
        row = self._centres_lists[self._section_at(s)]
        best, best_dist = 0, math.inf
        for i, c in enumerate(row):
            dist = abs(c - d)  # NaN (no lane) never compares smaller
            if dist < best_dist:
                best, best_dist = i, dist
        return best

    def section_index(self, s: np.ndarray | float) -> np.ndarray:
        # searchsorted - 1 is at most len - 1: only the lower bound can bind
        return np.maximum(np.searchsorted(self._starts, s, side="right") - 1, 0)

    # ---- which lanes exist

    def lowest_lane(self, s: np.ndarray | float) -> np.ndarray:
        """[-] index of the rightmost lane present at s."""
        return self._lo[self.section_index(s)]

    def highest_lane(self, s: np.ndarray | float) -> np.ndarray:
        """[-] index of the leftmost lane present at s."""
        return self._hi[self.section_index(s)]

    def has_lane(self, s: np.ndarray | float, lane: int | np.ndarray) -> np.ndarray:
        i = self.section_index(s)
        return (self._lo[i] <= lane) & (lane <= self._hi[i])

    def clamp_lane(self, s: np.ndarray | float, lane: int | np.ndarray) -> np.ndarray:
        """[-] ``lane`` where it exists at s, else the nearest lane that does (a lane that
        ends merges into its neighbour)."""
        i = self.section_index(s)
        return clamp(lane, self._lo[i], self._hi[i])

    def next_present(self, s: np.ndarray, lane: np.ndarray) -> np.ndarray:
        """[m] s itself where ``lane`` exists there, else the start of the next section
        that has it (s where none ahead does)."""
        s, lane = np.broadcast_arrays(np.asarray(s, float), np.asarray(lane))
        i = self.section_index(s)
        out = s.astype(float).copy()
        for j in np.flatnonzero(~((self._lo[i] <= lane) & (lane <= self._hi[i]))):
            ahead = np.flatnonzero(
                (self._lo <= lane[j]) & (lane[j] <= self._hi) & (self._starts > s[j])
            )
            if ahead.size:
                out[j] = self._starts[ahead[0]]
        return out

    def lane_count(self, s: np.ndarray | float) -> np.ndarray:
        i = self.section_index(s)
        return self._hi[i] - self._lo[i] + 1

    # ---- lane geometry

    def centres(self, s: np.ndarray | float) -> np.ndarray:
        """[m] (…, max_lanes) lane-centre offsets at s, NaN where a lane does not exist."""
        return self._centres[self.section_index(s)]

    def centre(self, s: np.ndarray | float, lane: int | np.ndarray) -> np.ndarray:
        """[m] centre offset of ``lane`` at s; where it does not exist, the nearest lane's."""
        i = self.section_index(s)
        k = clamp(lane, self._lo[i], self._hi[i])
        return self._centres[i, k]

    def width(self, s: np.ndarray | float, lane: int | np.ndarray) -> np.ndarray:
        """[m] width of ``lane`` (clamped like ``centre``) at s."""
        i = self.section_index(s)
        return self._widths[i, clamp(lane, self._lo[i], self._hi[i])]

    def widths(self, s: np.ndarray | float) -> np.ndarray:
        """[m] (…, max_lanes) lane widths at s, NaN where a lane does not exist."""
        return self._widths[self.section_index(s)]

    def speed_limit(self, s: np.ndarray | float, lane: int | np.ndarray) -> np.ndarray:
        """[m/s] the speed limit of ``lane`` (clamped like ``centre``) at s; inf if unknown."""
        i = self.section_index(s)
        return self._limits[i, clamp(lane, self._lo[i], self._hi[i])]

    def route_end(self, s: np.ndarray | float, lane: int | np.ndarray) -> np.ndarray:
        """[m] the s where the route needs another lane than ``lane`` (it ends or the
        route leaves it); inf when it can be followed to the route's end; s itself where
        the lane is not present."""
        i = self.section_index(s)
        present = (self._lo[i] <= lane) & (lane <= self._hi[i])
        end = self._ends[i, clamp(lane, 0, self.max_lanes - 1)]
        return np.where(present, end, np.asarray(s, float))

    def route_changes(self, s: float, lane: int) -> list[tuple[int, float]]:
        """(hop, by) pairs: the signed lane changes the route needs from ``lane`` at one s,
        one per lane end on the way (+ to the left), each with the s [m] it must be done
        by (the end of the lane it leaves): where the lane stops serving the route, to the
        nearest lane that goes on (it may have appeared since, like an exit's deceleration
        lane), then the same from there. Empty: the lane serves the route to its end, or
        every lane ends where it does."""
        changes = []
        for _ in range(_MAX_CHAINED_ENDS):
            end = self.route_end_at(s, lane)
            if not math.isfinite(end):
                break
            before = max(end - _BEFORE_END, s)
            i = int(self.section_index(before))
            lanes = np.arange(self._lo[i], self._hi[i] + 1)
            onward = lanes[self._ends[i, lanes] > end + _BEFORE_END]
            if not onward.size:
                break  # every lane ends here: the route cannot be followed further
            nxt = int(onward[np.argmin(np.abs(onward - lane))])
            changes.append((nxt - lane, end))
            s, lane = before, nxt
        return changes

    def route_hops(self, s: float, lane: int) -> list[int]:
        """[-] the hops of ``route_changes``."""
        return [hop for hop, _ in self.route_changes(s, lane)]

    def changes_needed(self, s: float, lane: int) -> int:
        """[-] signed lane changes the route still needs from ``lane`` at one s, net (+ to
        the left; SUMO's bestLaneOffset): the sum of ``route_hops``."""
        return sum(self.route_hops(s, lane))

    def next_change(self, s: float, lane: int, spacing: float = 0.0) -> tuple[int, float]:
        """(the first change the route needs from ``lane`` at one s, signed, 0 if none;
        the s [m] by which it must be made so that each later change still fits before
        the lane end it is needed by, ``spacing`` [m] of road a change: the least over the
        chained lane ends of end_k - (changes up to end_k - 1) x spacing, inf if none).
        Only the ends close behind this lane's own count: two changes to an exit from
        the lane next to it, not the changes for turns a kilometre on. An acceleration
        lane that ends before an exit on the same side needs one change left, then one
        right: net 0, yet it ends; (0, inf) only where the lane serves the route or
        every lane ends with it."""
        changes = self.route_changes(s, lane)
        if not changes:
            return 0, math.inf
        by, made = math.inf, 0
        for hop, end in changes:
            made += abs(hop)
            by = min(by, end - max(made - 1, 0) * spacing)
        return changes[0][0], by

    def changes_left(self, s: float, lane: int) -> int:
        """[-] how many lane changes the route still needs from ``lane`` at one s, either
        way (the hops' sizes summed)."""
        return sum(abs(h) for h in self.route_hops(s, lane))

    def right_edge(self, s: np.ndarray | float) -> np.ndarray:
        """[m] d of the road's right edge."""
        i = self.section_index(s)
        lo = self._lo[i]
        return self._centres[i, lo] - 0.5 * self._widths[i, lo]

    def left_edge(self, s: np.ndarray | float) -> np.ndarray:
        """[m] d of the road's left edge."""
        i = self.section_index(s)
        hi = self._hi[i]
        return self._centres[i, hi] + 0.5 * self._widths[i, hi]

    def lane_lines(self, s: np.ndarray | float) -> np.ndarray:
        """[m] (…, max_lanes + 1) boundary offsets: entry k is the right boundary of lane k
        (the last, the left boundary of the last lane); NaN where no lane borders it."""
        return self._lines[self.section_index(s)]

    def lane_of(self, s: np.ndarray | float, d: np.ndarray | float) -> np.ndarray:
        """[-] index of the lane whose boundaries hold d (clamped to the lanes present)."""
        i = self.section_index(s)
        with np.errstate(invalid="ignore"):
            above = np.sum(np.asarray(d)[..., None] >= self._lines[i], axis=-1)
        lo = self._lo[i]
        return clamp(lo + above - 1, lo, self._hi[i])

    def nearest_lane(self, s: np.ndarray | float, d: np.ndarray | float) -> np.ndarray:
        """Index of the lane whose centre is closest to d."""
        centres = self.centres(s)
        dist = np.abs(centres - np.asarray(d)[..., None])
        return np.argmin(np.where(np.isnan(dist), np.inf, dist), axis=-1)

    def off_road(self, s: np.ndarray | float, d: np.ndarray | float) -> np.ndarray:
        """[m] how far d lies outside the road's edges at s (0 on the road)."""
        d = np.asarray(d, float)
        return np.maximum(np.maximum(self.right_edge(s) - d, d - self.left_edge(s)), 0.0)

    def on_road(self, s: np.ndarray | float, d: np.ndarray | float) -> np.ndarray:
        return (np.asarray(d) >= self.right_edge(s)) & (np.asarray(d) <= self.left_edge(s))


def _lane_lines(centres: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """``LaneLayout.lane_lines`` of every section: (sections, max_lanes + 1)."""
    right, left = centres - 0.5 * widths, centres + 0.5 * widths
    # boundary k: lane k's right side, or lane k-1's left side where lane k is absent
    last_left = left[:, -1:]
    prev_left = np.concatenate([np.full_like(last_left, np.nan), left[:, :-1]], axis=1)
    return np.concatenate([np.where(np.isnan(right), prev_left, right), last_left], axis=1)
