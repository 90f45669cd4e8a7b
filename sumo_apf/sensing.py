"""A perception model between SUMO's truth and the planner (numeric core, no SUMO).

Each SUMO step ``Perception.perceive`` takes SUMO's truth (the neighbours within
``ego.perception_range``, as the bridge reads them) and the ego's pose, and returns what
the planner sees: the states of the neighbour tracker (``tracking.py``) fed with noisy,
late and incomplete detections. In order, per SUMO step:

1. latency: the snapshot (truth and ego pose) of ``perception.latency`` seconds ago,
   rounded up to whole SUMO steps, is the one detected; for the first ``latency`` seconds
   of a run nothing has arrived yet and the planner sees no one. The planner sees that
   world: the tracks are at the snapshot's time, not predicted to now.
2. field of view: a vehicle whose centre's bearing from the ego's centre of gravity,
   relative to the ego's heading, is outside +-field_of_view / 2 is not detected.
3. occlusion: a vehicle is hidden when the segment from the ego's centre of gravity to
   its centre crosses the footprint (oriented box) of a vehicle nearer to the ego.
4. missed detections: each remaining vehicle is missed with ``miss_probability``.
5. noise, in the world frame: x and y (each ``position_sigma``), heading
   (``heading_sigma``) and speed (``speed_sigma``; the measured speed is clipped at 0),
   white or, with ``correlation_time`` T > 0, first-order Gauss-Markov per vehicle and
   channel: e_k = phi e_(k-1) + sqrt(1 - phi^2) sigma w_k, phi = exp(-dt / T), the same
   stationary sigma. s and d move by the same position error rotated into the road
   frame at the vehicle's s: (e_s, e_d) = R(-theta(s)) (e_x, e_y) (first order in the
   error; the curvature's stretch of s, a factor 1 / (1 - kappa d) ~ 1 +- 1 %, is left
   out). The measured Frenet velocities are v (cos, sin)(yaw - theta(s)), with s_dot
   divided by (1 - kappa d).
6. tracking: the detections update the tracker; the planner gets every track, coasting
   ones included, as a ``Neighbours``: (s, d) from the state, (x, y) on the reference
   line from them, speed and heading from (s_dot (1 - kappa d), d_dot), the acceleration
   the state's s_ddot, the lane from d (lane -1, another road, as last detected), length
   and width as last detected. ``covariances`` holds each track's 5 x 5 covariance.

Randomness comes from the run's seed (numpy Generators from ``SeedSequence(seed)``: one
stream for the noise, one for the misses, so changing one option does not reshuffle the
other's draws): the same seed gives the same perception. The noise is drawn for every
vehicle in the snapshot, detected or not, so its stream does not depend on visibility.

The realised error (``summary``) compares what the planner saw (the tracks on the ego's
lanes) with SUMO's truth at the same instant, by id: RMS position error of the centre
and RMS speed error over all (SUMO step, vehicle) pairs, and the counts of detections
lost to the field of view, to occlusion and to random misses.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from sumo_apf.config import PerceptionParams, SimConfig
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours
from sumo_apf.tracking import NeighbourTracker, TrackerParams, Tracks

# Floors of the measurement noise the tracker assumes (a sigma of 0 would make R singular):
# SUMO's positions are rounded to 1 cm, speeds and angles to similar resolution.
_MIN_POSITION_SIGMA = 0.01  # [m]
_MIN_SPEED_SIGMA = 0.01  # [m/s]
_MIN_HEADING_SIGMA = 1e-3  # [rad]
_SLOW = 1.0  # [m/s] below this a track's heading is the last measured one, not its velocity's
_TIME_EPS = 1e-9  # [s]


@dataclass(frozen=True)
class Pose:
    """The ego's centre of gravity and heading (anything with x, y, yaw [m, m, rad])."""

    x: float
    y: float
    yaw: float


def in_field_of_view(ex: float, ey: float, eyaw: float, x, y, fov: float) -> np.ndarray:
    """Vehicles whose centre is within +-fov/2 [rad] of the ego's heading, seen from (ex, ey)."""
    bearing = np.arctan2(np.asarray(y) - ey, np.asarray(x) - ex) - eyaw
    bearing = (bearing + np.pi) % (2.0 * np.pi) - np.pi
    return np.abs(bearing) <= 0.5 * fov + 1e-12


def _slab(origin: np.ndarray, direction: np.ndarray, half: np.ndarray):
    """Entry and exit parameters of the line origin + t direction through |u| <= half."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - origin) / direction
        t2 = (half - origin) / direction
    lo, hi = np.minimum(t1, t2), np.maximum(t1, t2)
    parallel = np.abs(direction) < 1e-12
    inside = np.abs(origin) <= half
    lo = np.where(parallel, np.where(inside, -np.inf, np.inf), lo)
    hi = np.where(parallel, np.where(inside, np.inf, -np.inf), hi)
    return lo, hi


def occluded(ex: float, ey: float, x, y, yaw, length, width) -> np.ndarray:
    """Vehicles hidden from (ex, ey): the segment to a vehicle's centre crosses the
    footprint of a nearer vehicle. Vectorised over all (target, occluder) pairs."""
    x, y, yaw = np.asarray(x, float), np.asarray(y, float), np.asarray(yaw, float)
    n = x.size
    if n < 2:
        return np.zeros(n, dtype=bool)
    c, s = np.cos(yaw)[None, :], np.sin(yaw)[None, :]  # occluders along columns
    ox, oy = ex - x[None, :], ey - y[None, :]  # segment start, occluder-relative
    tx, ty = x[:, None] - x[None, :], y[:, None] - y[None, :]  # segment end (targets: rows)
    u0, v0 = c * ox + s * oy, -s * ox + c * oy  # in the occluder's body frame
    u1, v1 = c * tx + s * ty, -s * tx + c * ty
    lo_u, hi_u = _slab(u0, u1 - u0, 0.5 * np.asarray(length, float)[None, :])
    lo_v, hi_v = _slab(v0, v1 - v0, 0.5 * np.asarray(width, float)[None, :])
    enter = np.maximum(np.maximum(lo_u, lo_v), 0.0)
    leave = np.minimum(np.minimum(hi_u, hi_v), 1.0)
    dist = np.hypot(x - ex, y - ey)
    nearer = dist[None, :] < dist[:, None]
    blocked = (enter <= leave) & nearer & ~np.eye(n, dtype=bool)
    return blocked.any(axis=1)


class GaussMarkovNoise:
    """Per-vehicle noise of several channels: white (correlation_time 0) or first-order
    Gauss-Markov with the same stationary sigma. Vehicles not in a step are forgotten."""

    def __init__(self, sigma: np.ndarray, correlation_time: float, rng: np.random.Generator):
        self.sigma = np.asarray(sigma, dtype=float)
        self.tau = correlation_time
        self.rng = rng
        self.state: dict[str, tuple[float, np.ndarray]] = {}  # id -> (t, error)

    def draw(self, t: float, ids: tuple[str, ...]) -> np.ndarray:
        """(n, channels) errors at ``t`` [s] for ``ids`` (one standard normal each)."""
        w = self.rng.standard_normal((len(ids), self.sigma.size)) * self.sigma
        if self.tau > 0:
            for i, vid in enumerate(ids):
                prev = self.state.get(vid)
                if prev is not None:
                    phi = math.exp(-max(t - prev[0], 0.0) / self.tau)
                    w[i] = phi * prev[1] + math.sqrt(1.0 - phi * phi) * w[i]
            self.state = {vid: (t, w[i].copy()) for i, vid in enumerate(ids)}
        return w


@dataclass
class _Realised:
    """Running sums of what the planner saw against the truth."""

    samples: int = 0  # (SUMO step, vehicle) pairs compared
    position_sq: float = 0.0  # [m^2]
    speed_sq: float = 0.0  # [m^2/s^2]
    max_position: float = 0.0  # [m]
    detections: int = 0
    outside_fov: int = 0
    occluded: int = 0
    missed: int = 0
    unseen_steps: int = 0  # SUMO steps at which no snapshot had arrived yet (latency)


class Perception:
    """SUMO's truth -> detections -> tracks, once per SUMO step (see the module doc)."""

    def __init__(
        self,
        params: PerceptionParams,
        seed: int,
        line: ReferenceLine,
        layout: LaneLayout,
        tracker: TrackerParams | None = None,
    ) -> None:
        self.params = params
        self.line = line
        self.layout = layout
        noise_seq, miss_seq = np.random.SeedSequence(seed).spawn(2)
        sigma = (params.position_sigma, params.position_sigma, params.heading_sigma,
                 params.speed_sigma)  # fmt: skip
        self.noise = GaussMarkovNoise(np.array(sigma), params.correlation_time,
                                      np.random.default_rng(noise_seq))  # fmt: skip
        self.miss_rng = np.random.default_rng(miss_seq)
        self.tracker = NeighbourTracker(tracker)
        self.history: deque[tuple[float, Pose, Neighbours]] = deque()
        self.last_detected: dict[str, tuple[int, float, float, float]] = {}  # lane, L, W, yaw
        self.realised = _Realised()
        self.covariances = np.zeros((0, 5, 5))  # of the last output, rows as its ids
        self._last_t: float | None = None
        self._seen = Neighbours.empty()

    # -- the step ---------------------------------------------------------------------

    def perceive(self, t: float, pose, truth: Neighbours) -> Neighbours:
        """What the planner sees at ``t`` [s] of ``truth`` (SUMO's neighbours at ``t``),
        the ego at ``pose`` (x, y, yaw of its centre of gravity)."""
        self.history.append((t, Pose(pose.x, pose.y, pose.yaw), truth))
        snapshot = self._delayed(t)
        if snapshot is None:
            self.realised.unseen_steps += 1
            self._seen = Neighbours.empty()
        elif self._last_t is None or snapshot[0] > self._last_t + _TIME_EPS:
            self._last_t = snapshot[0]
            self._seen = self._to_neighbours(self._detect(*snapshot))
        self._account(self._seen.on_corridor(), truth)
        return self._seen

    def _delayed(self, t: float):
        """The newest snapshot at least ``latency`` old (older ones dropped), or None."""
        due = t - self.params.latency + _TIME_EPS
        chosen = None
        while self.history and self.history[0][0] <= due:
            chosen = self.history.popleft()
        if chosen is not None:
            self.history.appendleft(chosen)  # still the newest due one at the next step
        return chosen

    def _detect(self, t: float, pose: Pose, truth: Neighbours) -> Tracks:
        p, n = self.params, len(truth)
        errors = self.noise.draw(t, truth.ids) if n else np.zeros((0, 4))
        visible = np.ones(n, dtype=bool)
        if n and not p.all_round:
            fov = in_field_of_view(pose.x, pose.y, pose.yaw, truth.x, truth.y, p.field_of_view)
            self.realised.outside_fov += int((~fov).sum())
            visible &= fov
        if n and p.occlusion:
            hidden = occluded(pose.x, pose.y, truth.x, truth.y, truth.yaw, truth.length,
                              truth.width) & visible  # fmt: skip
            self.realised.occluded += int(hidden.sum())
            visible &= ~hidden
        if n and p.miss_probability > 0:
            miss = (self.miss_rng.random(n) < p.miss_probability) & visible
            self.realised.missed += int(miss.sum())
            visible &= ~miss
        idx = np.flatnonzero(visible)
        self.realised.detections += idx.size
        ids = tuple(truth.ids[i] for i in idx)
        z, R, yaw = self._measure(truth, errors, idx)
        for k, i in enumerate(idx):
            self.last_detected[truth.ids[i]] = (int(truth.lane[i]), float(truth.length[i]),
                                                float(truth.width[i]), float(yaw[k]))  # fmt: skip
        tracks = self.tracker.update(t, ids, z, R)
        live = set(tracks.ids)
        self.last_detected = {k: v for k, v in self.last_detected.items() if k in live}
        return tracks

    def _measure(self, truth: Neighbours, errors: np.ndarray, idx: np.ndarray):
        """(z (m, 4) = (s, s_dot, d, d_dot), R (m, 4, 4), measured yaw (m,)) of the
        detected vehicles ``idx``, with the world-frame errors rotated into the road."""
        p = self.params
        s, d = truth.s[idx], truth.d[idx]
        ex, ey, eyaw, ev = (errors[idx, k] for k in range(4))
        theta = self.line.heading(s)
        kappa = self.line.curvature(s)
        ct, st = np.cos(theta), np.sin(theta)
        s_m = s + ct * ex + st * ey
        d_m = d - st * ex + ct * ey
        yaw_m = truth.yaw[idx] + eyaw
        v_m = np.maximum(truth.speed[idx] + ev, 0.0)
        rel = yaw_m - theta
        stretch = np.maximum(1.0 - kappa * d, 0.1)  # 1 - kappa d: s_dot = v cos / stretch
        z = np.stack([s_m, v_m * np.cos(rel) / stretch, d_m, v_m * np.sin(rel)], axis=1)
        sp = max(p.position_sigma, _MIN_POSITION_SIGMA) ** 2
        sv = max(p.speed_sigma, _MIN_SPEED_SIGMA) ** 2
        sh = max(p.heading_sigma, _MIN_HEADING_SIGMA) ** 2
        c, sn = np.cos(rel), np.sin(rel)
        R = np.zeros((idx.size, 4, 4))
        R[:, 0, 0] = R[:, 2, 2] = sp  # isotropic position noise stays isotropic in (s, d)
        # first-order propagation of (v, yaw) noise into (s_dot, d_dot)
        j = np.stack([np.stack([c / stretch, -v_m * sn / stretch], axis=1),
                      np.stack([sn, v_m * c], axis=1)], axis=1)  # (m, 2, 2)  # fmt: skip
        vel = j @ np.diag([sv, sh]) @ j.transpose(0, 2, 1)
        R[:, 1, 1], R[:, 1, 3] = vel[:, 0, 0], vel[:, 0, 1]
        R[:, 3, 1], R[:, 3, 3] = vel[:, 1, 0], vel[:, 1, 1]
        return z, R, yaw_m

    def _to_neighbours(self, tracks: Tracks) -> Neighbours:
        n = len(tracks)
        self.covariances = tracks.P
        if not n:
            return Neighbours.empty()
        s, s_dot, s_ddot, d, d_dot = (tracks.x[:, k] for k in range(5))
        x, y = self.line.to_cartesian(s, d)
        theta = self.line.heading(s)
        stretch = np.maximum(1.0 - self.line.curvature(s) * d, 0.1)
        ground = s_dot * stretch
        speed = np.hypot(ground, d_dot)
        info = [self.last_detected[vid] for vid in tracks.ids]
        last_lane = np.array([i[0] for i in info], dtype=int)
        last_yaw = np.array([i[3] for i in info])
        yaw = np.where(speed >= _SLOW, theta + np.arctan2(d_dot, ground), last_yaw)
        lane = np.where(last_lane < 0, -1, self.layout.nearest_lane(s, d)).astype(int)
        return Neighbours(
            tracks.ids, np.asarray(x, float), np.asarray(y, float), yaw, speed, s_ddot.copy(),
            np.array([i[1] for i in info]), np.array([i[2] for i in info]), s.copy(), d.copy(),
            lane,
        )  # fmt: skip

    # -- the realised error -----------------------------------------------------------

    def _account(self, seen: Neighbours, truth: Neighbours) -> None:
        if not len(seen) or not len(truth):
            return
        where = {vid: i for i, vid in enumerate(truth.ids)}
        pairs = [(k, where[vid]) for k, vid in enumerate(seen.ids) if vid in where]
        if not pairs:
            return
        a, b = np.array(pairs).T
        pos = np.hypot(seen.x[a] - truth.x[b], seen.y[a] - truth.y[b])
        r = self.realised
        r.samples += a.size
        r.position_sq += float(np.sum(pos**2))
        r.speed_sq += float(np.sum((seen.speed[a] - truth.speed[b]) ** 2))
        r.max_position = max(r.max_position, float(pos.max()))

    def summary(self) -> dict:
        r = self.realised
        n = max(r.samples, 1)
        return {
            "perception_enabled": True,
            "perception_rms_position_error_m": math.sqrt(r.position_sq / n),
            "perception_rms_speed_error_mps": math.sqrt(r.speed_sq / n),
            "perception_max_position_error_m": r.max_position,
            "perception_samples": r.samples,
            "perception_detections": r.detections,
            "perception_missed_detections": r.missed,
            "perception_occluded": r.occluded,
            "perception_outside_fov": r.outside_fov,
            "perception_tracks_deleted": self.tracker.deleted,
            "perception_blind_steps": r.unseen_steps,
        }


def make_perception(cfg: SimConfig, seed: int, line: ReferenceLine,
                    layout: LaneLayout) -> Perception | None:  # fmt: skip
    """The run's perception model, or None when every option is off (the planner then
    gets SUMO's truth itself, the paper's setting)."""
    if not cfg.perception.enabled:
        return None
    return Perception(cfg.perception, seed, line, layout)


def planner_view(perception: Perception | None, t: float, pose, truth: Neighbours) -> Neighbours:
    """What the planner gets at ``t`` [s]: ``truth`` itself when perception is off."""
    return truth if perception is None else perception.perceive(t, pose, truth)


def perception_summary(perception: Perception | None) -> dict:
    """The summary's perception figures (zeros when off: the planner saw the truth)."""
    if perception is not None:
        return perception.summary()
    return {
        "perception_enabled": False,
        "perception_rms_position_error_m": 0.0,
        "perception_rms_speed_error_mps": 0.0,
        "perception_max_position_error_m": 0.0,
        "perception_samples": 0,
        "perception_detections": 0,
        "perception_missed_detections": 0,
        "perception_occluded": 0,
        "perception_outside_fov": 0,
        "perception_tracks_deleted": 0,
        "perception_blind_steps": 0,
    }
