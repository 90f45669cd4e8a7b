"""What every planner shares: the road it plans on and the reference it hands on.

``PlanningRoad`` answers the lane geometry queries (a lane's centre, whether it exists
along a stretch, whether the ego's footprint reaches into it), holds the road's speed
profile (``RoadSpeed``) and turns a Frenet plan into the ``ReferenceTrajectory`` the
tracker reads: sampled on one grid (``grid``; ``lattice`` for plans whose lane geometry
is computed once) and with its speeds capped by eq 16 and the road's cap. The paper's
planner (``strategy``), the standard method (``baseline``) and lane keeping
(``lane_keep``) all plan through it; the descent loop they share (the first two) is
``gdm.descend``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from sumo_apf.config import GRAVITY, RoadParams, VehicleParams
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.planning.road_speed import RoadSpeed
from sumo_apf.reference import PlanInfo, ReferenceTrajectory

BACK = 10.0  # [m] reference kept behind the ego so the tracker can interpolate around it
SPACING = 1.0  # [m] reference sample spacing along s: finer than any lane feature that matters
_LANE_SAMPLES = 20  # [-] points along a stretch at which a lane's existence is checked
_MIN_CURVATURE = 1e-9  # [1/m] eq 16 on a straight line: no bound (no 1/0)
_TWO_PI = 2.0 * math.pi


@dataclass(frozen=True)
class _LaneGeometry:
    """A lane's centre at the lattice's points: ``ReferenceTrajectory``'s channels and
    the speed limit there (eq 16 on the centre's curvature, the road's cap)."""

    d: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    curvature: np.ndarray
    limit: np.ndarray


def anti_slip_speed(curvature: np.ndarray, friction: float) -> np.ndarray:
    """[m/s] eq 16: the highest speed whose lateral acceleration stays within mu g."""
    return np.sqrt(friction * GRAVITY / np.maximum(np.abs(curvature), _MIN_CURVATURE))


def _lattice_index(s: np.ndarray) -> int | None:
    """Index of s[0] on the lattice (points k ``SPACING``) if s runs along it, else None."""
    first = round(float(s[0]) / SPACING)
    on_lattice = s.size >= 2 and s[0] == first * SPACING and s[1] - s[0] == SPACING
    return first if on_lattice else None


def _sliced(
    geometry: _LaneGeometry, k: slice, s: np.ndarray, v: np.ndarray, mode: str,
    target_id: str, info: PlanInfo | None, target_lane: int,
) -> ReferenceTrajectory:  # fmt: skip
    """The reference on ``geometry``'s samples k (views), with speeds v [m/s]."""
    yaw = geometry.yaw[k]
    turns = math.floor((yaw[0] + math.pi) / _TWO_PI)  # the first heading in [-pi, pi)
    return ReferenceTrajectory(
        s, geometry.d[k], geometry.x[k], geometry.y[k], yaw - turns * _TWO_PI if turns else yaw,
        geometry.curvature[k], v, mode, target_id, info or PlanInfo(), target_lane,
    )  # fmt: skip


class PlanningRoad:
    """The road as the planners ask about it (lanes along s, speed cap, reference)."""

    def __init__(
        self, line: ReferenceLine, layout: LaneLayout, params: RoadParams, vehicle: VehicleParams
    ) -> None:
        self.line = line
        self.layout = layout
        self.vehicle = vehicle
        self.speed = RoadSpeed(line, layout, params, vehicle)
        self._lattice_size = math.floor(line.length / SPACING) + 1  # points k SPACING <= length
        self._lanes: dict[int, _LaneGeometry] = {}  # lane -> its centre on the lattice
        self._path: tuple | None = None  # (path, lane, first, end, geometry): path_reference

    # -- lane geometry ------------------------------------------------------------------

    def centre(self, s: np.ndarray | float, lane: int) -> np.ndarray:
        """[m] centre offset of ``lane`` at s; where it does not exist, the nearest lane's."""
        return self.layout.centre(np.atleast_1d(s), lane)

    def exists(self, lane: int, s0: float, s1: float) -> bool:
        """Whether ``lane`` is present all along [s0, s1] [m] (clipped to the line's end)."""
        if lane < 0:
            return False
        s = np.linspace(s0, min(s1, self.line.length), _LANE_SAMPLES)
        return bool(np.all(self.layout.has_lane(s, lane)))

    def touches(
        self, s: np.ndarray, d: np.ndarray, lane: int, slope: np.ndarray | float = 0.0
    ) -> np.ndarray:
        """Whether the ego's footprint at (s, d) [m] (its CG) reaches into ``lane``, headed
        at ``slope`` dd/ds to the road: its front corner on that side (square to the road
        with slope 0, the half width)."""
        heading = np.arctan(slope)
        veh = self.vehicle
        half = 0.5 * veh.width * np.cos(heading) + veh.cg_to_front * np.abs(np.sin(heading))
        return np.abs(d - self.centre(s, lane)) < 0.5 * self.layout.width(s, lane) + half

    def lane_of(self, s: np.ndarray, d: np.ndarray) -> np.ndarray:
        """[-] index of the lane holding each (s, d) [m] (clamped to the road's lanes)."""
        return self.layout.lane_of(s, d)

    # -- the reference ------------------------------------------------------------------

    def grid(self, s_ego: float, ahead: float) -> np.ndarray:
        """[m] the reference's samples: ``BACK`` behind the ego to ``ahead`` [m] in front,
        on the line; two samples around the ego where less than that is left."""
        s = np.arange(s_ego - BACK, s_ego + ahead, SPACING)
        s = s[(s >= 0.0) & (s <= self.line.length)]
        if s.size < 2:
            s = np.array([max(s_ego - 1.0, 0.0), min(s_ego + 1.0, self.line.length)])
        return s

    def lattice(self, s_ego: float, ahead: float) -> np.ndarray:
        """``grid`` on the points k ``SPACING`` of one lattice along the line: a plan's
        samples do not move with the ego, and a lane's geometry there is computed once
        (``lane_reference``)."""
        first = max(math.ceil((s_ego - BACK) / SPACING), 0)
        end = min(math.ceil((s_ego + ahead) / SPACING), self._lattice_size)
        if end - first < 2:
            return self.grid(s_ego, ahead)
        return np.arange(first, end) * SPACING

    def reference(
        self,
        s: np.ndarray,
        d: np.ndarray,
        v: np.ndarray | float,
        lane: int,
        mode: str = "keep",
        target_id: str = "",
        info: PlanInfo | None = None,
        target_lane: int = -1,
        cap: RoadSpeed | None = None,
    ) -> ReferenceTrajectory:
        """The Frenet plan (s [m], d [m], v [m/s]) on the road, its speeds capped by eq 16
        on its own curvature and by ``cap`` (default: this road's profile) of ``lane``."""
        ref = ReferenceTrajectory.from_frenet(
            self.line, s, d, v, mode, target_id, info, target_lane
        )
        road = self.speed if cap is None else cap
        limit = np.minimum(anti_slip_speed(ref.curvature, self.vehicle.friction), road.cap(s, lane))
        return dataclasses.replace(ref, speed=np.minimum(ref.speed, limit))

    def lane_reference(
        self,
        s: np.ndarray,
        v: np.ndarray | float,
        lane: int,
        mode: str = "keep",
        target_id: str = "",
        info: PlanInfo | None = None,
    ) -> ReferenceTrajectory:
        """``reference(s, centre(s, lane), v, lane, ...)`` read from the lane's geometry
        on the whole lattice, computed at its first use (a plan without a path, nearly
        every plan, then costs a few slices); ``s`` from ``lattice`` (any other grid
        goes through ``reference``). On the lattice's inner points the same floats as
        ``reference``; at the plan's two ends its differences are central too, as they
        are inside."""
        first = _lattice_index(s)
        if first is None:
            return self.reference(s, self.centre(s, lane), v, lane, mode, target_id, info)
        geometry = self._lanes.get(lane)
        if geometry is None:
            geometry = self._lanes[lane] = self._lane_geometry(lane)
        k = slice(first, first + s.size)
        v = np.minimum(v, geometry.limit[k])
        return _sliced(geometry, k, s, v, mode, target_id, info, -1)

    def path_reference(
        self,
        s: np.ndarray,
        path,
        v: np.ndarray | float,
        lane: int,
        mode: str = "keep",
        target_id: str = "",
        info: PlanInfo | None = None,
        target_lane: int = -1,
        cap: RoadSpeed | None = None,
    ) -> ReferenceTrajectory:
        """``reference`` of a plan on ``path`` (its s, d [m]; past its end the centre of
        ``lane``), read from the path's geometry on the lattice from this plan to where
        the path ends, computed at the path's first use: the plans of a committed change
        (every plan re-plans its speeds, not its path) and of its settling tail then
        cost slices, as ``lane_reference`` (on the inner points the same floats; a
        change plan's reference was 0.1-0.2 ms). ``s`` from ``lattice``."""
        first = _lattice_index(s)
        if first is None:
            d = self._on_path(s, path, lane)
            return self.reference(s, d, v, lane, mode, target_id, info, target_lane, cap)
        cached = self._path
        end = first + s.size
        if (cached is None or cached[0] is not path or cached[1] != lane
                or not cached[2] <= first < end <= cached[3]):  # fmt: skip
            last = max(end, min(math.ceil(path.s[-1] / SPACING) + s.size, self._lattice_size))
            at = np.arange(first, last) * SPACING
            ref = ReferenceTrajectory.from_frenet(self.line, at, self._on_path(at, path, lane), 0.0)
            limit = anti_slip_speed(ref.curvature, self.vehicle.friction)
            geometry = _LaneGeometry(ref.d, ref.x, ref.y, ref.yaw, ref.curvature, limit)
            for field in dataclasses.fields(geometry):  # every plan's reference views it
                getattr(geometry, field.name).flags.writeable = False
            cached = self._path = (path, lane, first, last, geometry)
        _, _, start, _, geometry = cached
        k = slice(first - start, end - start)
        road = self.speed if cap is None else cap
        limit = np.minimum(geometry.limit[k], road.cap(s, lane))
        v = np.minimum(np.broadcast_to(np.asarray(v, float), s.shape), limit)
        return _sliced(geometry, k, s, v, mode, target_id, info, target_lane)

    def _on_path(self, s: np.ndarray, path, lane: int) -> np.ndarray:
        """[m] d at s on ``path`` (its s, d), the centre of ``lane`` past its end."""
        return np.where(s <= path.s[-1], np.interp(s, path.s, path.d), self.centre(s, lane))

    def _lane_geometry(self, lane: int) -> _LaneGeometry:
        """``lane``'s centre on the whole lattice, speeds = eq 16 and the road's cap there
        (read-only: every plan's reference holds views of it)."""
        s = np.arange(self._lattice_size) * SPACING
        ref = self.reference(s, self.centre(s, lane), math.inf, lane)
        geometry = _LaneGeometry(ref.d, ref.x, ref.y, ref.yaw, ref.curvature, ref.speed)
        for field in dataclasses.fields(geometry):
            getattr(geometry, field.name).flags.writeable = False
        return geometry
