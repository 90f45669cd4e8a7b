"""What the ego knows about itself and its surroundings at one instant, and how the
vehicles a simulator reports are placed on the ego's road (Frenet s, d and lane)."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from sumo_apf.geometry import PLAIN_FLOAT_MAX
from sumo_apf.geometry.corridor import Corridor
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine

_LOCATE_WINDOW = 15.0  # [m] around the lane-mapped s in which a neighbour is projected
# [m/s] a feeder (on a lane that joins the ego's road) slower than this on its own
# approach is waiting (its signal, its right of way, a gap): not in the ego's lane yet
_FEEDER_WAITING_SPEED = 0.5
# [m] past the end of the line, a car in the junction there whose centre lies within its
# half length and this of the end point stands in the ego's way
_END_REACH = 5.0
# [rad] a vehicle headed within this of the line moves along the road (its footprint's d
# range counts); one headed further off is crossing or turning (``_lateral_extent``)
_ALONG_ANGLE = math.radians(60.0)


@dataclass(frozen=True)
class _Vehicles:
    """Vehicles in the package's conventions; arrays aligned with ``ids``. (x, y) =
    footprint centre, world frame."""

    ids: tuple[str, ...]
    x: np.ndarray  # [m]
    y: np.ndarray  # [m]
    yaw: np.ndarray  # [rad]
    speed: np.ndarray  # [m/s]
    accel: np.ndarray  # [m/s^2]
    length: np.ndarray  # [m]
    width: np.ndarray  # [m]


@dataclass(frozen=True)
class Neighbours(_Vehicles):
    """Perceived vehicles on the ego's road.

    s, d, lane are the Frenet coordinates on the ego's reference line and the index of
    the lane holding the centre (0 = rightmost); lane -1: the vehicle is on another road
    (not on a lane of the ego's corridor), seen for contacts but not an obstacle in the
    ego's lanes.
    """

    s: np.ndarray  # [m]
    d: np.ndarray  # [m]
    lane: np.ndarray  # [-]
    # [m] the right- and leftmost d of the footprint, from its true position and heading
    # (a car across a lane line reaches into both lanes; a feeder's d above is where it
    # will enter); by default d -+ width / 2
    d_lo: np.ndarray | None = None
    d_hi: np.ndarray | None = None
    # True: a feeder, its (s, d, lane) where it will enter the ego's road, not where it is
    # (a planning prior; the logs' following gaps and TTCs leave it out); by default False
    entering: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.d_lo is None:
            object.__setattr__(self, "d_lo", self.d - 0.5 * self.width)
        if self.d_hi is None:
            object.__setattr__(self, "d_hi", self.d + 0.5 * self.width)
        if self.entering is None:
            object.__setattr__(self, "entering", np.zeros(len(self.ids), dtype=bool))

    def __len__(self) -> int:
        return len(self.ids)

    def on_corridor(self) -> Neighbours:
        """The vehicles on the ego's lanes (what the planner plans against)."""
        return self._only(self.lane >= 0)

    def without(self, ids: frozenset[str]) -> Neighbours:
        """These vehicles but those of ``ids``."""
        if not ids:
            return self
        return self._only(np.array([v not in ids for v in self.ids], dtype=bool))

    def _only(self, keep: np.ndarray) -> Neighbours:
        if keep.all():
            return self
        idx = np.flatnonzero(keep)
        return Neighbours(
            tuple(self.ids[i] for i in idx), *(getattr(self, f)[idx] for f in _ARRAYS)
        )

    def extrapolated(self, dt: float) -> Neighbours:
        """Each vehicle moved ``dt`` [s] ahead at constant speed along the road (s) and
        its heading (x, y): SUMO steps longer than the planner's period see the traffic
        where it is now, not where the last SUMO step left it."""
        if dt <= 0.0 or not len(self):
            return self
        step = self.speed * dt
        return dataclasses.replace(
            self, x=self.x + step * np.cos(self.yaw), y=self.y + step * np.sin(self.yaw),
            s=self.s + step,
        )  # fmt: skip

    def joined(self, other: Neighbours) -> Neighbours:
        """These vehicles followed by ``other``'s."""
        if not len(other):
            return self
        if not len(self):
            return other
        return Neighbours(
            self.ids + other.ids,
            *(np.concatenate([getattr(self, f), getattr(other, f)]) for f in _ARRAYS),
        )

    @classmethod
    def empty(cls) -> Neighbours:
        z = np.zeros(0)
        return cls((), z, z, z, z, z, z, z, z, z, np.zeros(0, dtype=int))


_ARRAYS = ("x", "y", "yaw", "speed", "accel", "length", "width", "s", "d", "lane", "d_lo", "d_hi",
           "entering")  # fmt: skip


@dataclass(frozen=True)
class Detections(_Vehicles):
    """Vehicles as the simulator reports them, with the simulator's lane of each."""

    lane_ids: tuple[str, ...]  # the simulator's lane each is on
    lane_pos: np.ndarray  # [m] the footprint centre's position along that lane

    @classmethod
    def empty(cls) -> Detections:
        z = np.zeros(0)
        return cls((), z, z, z, z, z, z, z, (), z)


def place_on_road(
    det: Detections, line: ReferenceLine, layout: LaneLayout, corridor: Corridor, s_ego: float
) -> Neighbours:
    """The detections with Frenet coordinates on ``line``; road membership decides.

    A vehicle on one of the corridor's lanes gets s near that lane's own mapping and d
    from its position; one on a lane feeding the corridor (an on-ramp) is placed where it
    will enter; one inside a junction on another road's internal lane whose centre is on
    the ego's road there (waiting to turn, crossing, stopped in the box) is in the lane it
    stands in, with its speed along the line (``_in_the_way``); any other vehicle is on
    another road (lane -1; s, d by plain projection, for contacts and logs).
    """
    if not det.ids:
        return Neighbours.empty()
    x, y = det.x, det.y
    s_est, lane, feeder = corridor.locate(list(det.lane_ids), det.lane_pos, s_ego)
    if feeder.any():
        # placed where it will enter only once it moves or is in the junction: cars
        # waiting at their stop lines on every approach, each placed in the lanes of the
        # others, held each other up for good at a grid junction
        waiting = feeder & (det.speed < _FEEDER_WAITING_SPEED)
        waiting &= np.array([not lid.startswith(":") for lid in det.lane_ids])
        lane[waiting], feeder[waiting] = -1, False
    on = lane >= 0
    if on.all() and not feeder.any():  # the common case, without the masks: the same floats
        s, d = line.to_frenet_window(x, y, s_est - _LOCATE_WINDOW, s_est + _LOCATE_WINDOW)
        lane = _lane_held(layout, s, d, lane)
        d_lo, d_hi = _lateral_extent(line, det, s, d)
        return Neighbours(
            det.ids, x, y, det.yaw, det.speed, det.accel, det.length, det.width, s, d, lane,
            d_lo, d_hi,
        )  # fmt: skip
    s, d = np.empty_like(x), np.empty_like(x)
    speed = det.speed
    off = ~on
    if off.any():  # other roads: for contacts and logs (the rest is set below)
        s[off], d[off] = line.to_frenet(x[off], y[off])
        speed = _in_the_way(det, line, layout, np.flatnonzero(off), s, d, lane)
    mine = on & ~feeder
    if mine.any():
        s_w, d_w = line.to_frenet_window(
            x[mine], y[mine], s_est[mine] - _LOCATE_WINDOW, s_est[mine] + _LOCATE_WINDOW
        )
        s[mine], d[mine] = s_w, d_w
        lane[mine] = _lane_held(layout, s_w, d_w, lane[mine])
    if feeder.any():  # not on the road yet: where it will enter, on the lane it joins
        s[feeder] = s_est[feeder]
        # d of the lane it joins where that lane begins (it need not exist at s yet)
        d[feeder] = layout.centre(layout.next_present(s_est[feeder], lane[feeder]), lane[feeder])
    d_lo, d_hi = _lateral_extent(line, det, s, d)
    # a feeder is where it will enter: its footprint where it is now may lie across the
    # ego's lanes in a junction box, where the lanes of every approach overlap (a car
    # crossing a grid junction to turn into the ego's road stood so in the ego's lane,
    # and the ego changed lanes around it and stood in the box)
    d_lo[feeder] = d[feeder] - 0.5 * det.width[feeder]
    d_hi[feeder] = d[feeder] + 0.5 * det.width[feeder]
    return Neighbours(det.ids, x, y, det.yaw, speed, det.accel, det.length, det.width, s, d, lane,
                      d_lo, d_hi, feeder)  # fmt: skip


def _lateral_extent(
    line: ReferenceLine, det: Detections, s: np.ndarray, d: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """[m] (d_lo, d_hi) of each footprint centred at (s, d): half its length times
    |sin| and half its width times |cos| of its heading against the line's (a car
    changing lanes reaches into the lane it moves to before its centre does). Headed
    more than ``_ALONG_ANGLE`` off the line (crossing or turning in a junction, which the
    junction rules place), d -+ half its width."""
    cos_rel, sin_rel = line.relative_heading(s, det.yaw)
    half = 0.5 * (det.length * np.abs(sin_rel) + det.width * np.abs(cos_rel))
    half = np.where(np.abs(cos_rel) >= math.cos(_ALONG_ANGLE), half, 0.5 * det.width)
    return d - half, d + half


def _in_the_way(det: Detections, line: ReferenceLine, layout: LaneLayout, off: np.ndarray,
                s: np.ndarray, d: np.ndarray, lane: np.ndarray) -> np.ndarray:  # fmt: skip
    """Vehicles ``off`` the corridor that stand in the ego's road inside a junction: their
    SUMO lane is internal (``:``) and their centre within the road's edges there. Their
    ``lane`` becomes the one they stand in (in place), and the speeds returned hold their
    component along the line, >= 0 (a car crossing the ego's path is an obstacle that
    does not move out of it along s; one turning across from the other side, none that
    comes on). Past the line's end (the route ends at the junction) only a car right at
    the end counts, at s = the end. Without this a driven car ran at 9.5 m/s into a car
    stopped in a grid junction, and one at 13 m/s into a car waiting to turn in the
    junction where its route ended, each seen as on another road. The other vehicles'
    speeds are unchanged."""
    speed = det.speed
    end = None
    for i in off.tolist():
        if not det.lane_ids[i].startswith(":"):
            continue
        si, di = float(s[i]), float(d[i])
        if si >= line.length:  # past the end (s clamped): only right at the end
            end = line.position(line.length) if end is None else end
            reach = 0.5 * float(det.length[i]) + _END_REACH
            if math.hypot(float(det.x[i]) - end[0], float(det.y[i]) - end[1]) > reach:
                continue
        if 0.0 < si <= line.length and layout.off_road_at(si, di) == 0.0:
            lane[i] = layout.nearest_lane_at(si, di)
            if speed is det.speed:
                speed = det.speed.copy()
            along = math.cos(float(det.yaw[i]) - line.heading_at(si))
            speed[i] = max(float(det.speed[i]) * along, 0.0)
    return speed


def _lane_held(layout: LaneLayout, s: np.ndarray, d: np.ndarray, own: np.ndarray) -> np.ndarray:
    """The lane nearest to d (a car changing lanes), where the layout has its own lane at
    s: within the first metre of a section it may not yet, and the nearest lane present
    then was one 6 m away (SUMO's ramp: a main-road car counted in the ego's acceleration
    lane for one cycle, and the ego's merge flip-flopped)."""
    if len(own) > PLAIN_FLOAT_MAX:
        return np.where(layout.has_lane(s, own), layout.nearest_lane(s, d), own)
    # a tick's few neighbours: the layout's plain-float lookups (the same lanes)
    return np.array(
        [layout.nearest_lane_at(a, b) if layout.has_lane_at(a, k) else k
         for a, b, k in zip(s.tolist(), d.tolist(), own.tolist(), strict=True)],
        dtype=own.dtype,
    )  # fmt: skip


@dataclass(frozen=True)
class EgoObservation:
    t: float  # [s] simulation time
    x: float  # [m] centre of gravity, world
    y: float  # [m]
    yaw: float  # [rad]
    speed: float  # [m/s]
    accel: float  # [m/s^2] longitudinal
    s: float  # [m] Frenet
    d: float  # [m]
    lane: int  # [-] lane holding the CG, 0 = rightmost
    yaw_rate: float = 0.0  # [rad/s]
