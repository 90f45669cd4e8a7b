"""Safety, comfort, tracking and efficiency figures of one run (pure numpy / pandas).

``compute(trajectory, traffic, vehicle, params)`` takes the two tables of a run folder
(``trajectory.parquet``: one row per 20 ms controller tick, the ego's CG; ``traffic.parquet``:
one row per SUMO step per perceived vehicle, the footprint centre) and returns
``(summary, per_tick)``: a dict of the figures below and a DataFrame, indexed like
``trajectory``, of per-tick columns to add to it.

Summary keys
------------

=========================  =====  ==========================================================
key                        unit   definition
=========================  =====  ==========================================================
``ttc_threshold_s``        s      TTC* used by TET / TIT (``MetricsParams.ttc_threshold``)
``ttc_2d_horizon_s``       s      look-ahead of the 2-D TTC (``MetricsParams.ttc_2d_horizon``)
``collisions``             --     footprint-overlap onsets (one per contact per other vehicle)
``collision_events``       --     list of ``{"t", "other", "relative_speed_mps", "ego_mode"}``,
                                  one per onset: first tick of overlap, the other's id,
                                  ``|v_ego - v_other|`` (velocity vectors) and the ego's mode
``min_ttc_s``              s      minimum of ``ttc_min_s`` (leader in the ego's lane and, in
                                  lane changes, in the target lane); inf if never closing
``tet_s``                  s      time exposed: sum of tick durations with ``ttc_min_s`` < TTC*
``tit_s2``                 s^2    time integrated: sum of (TTC* - ``ttc_min_s``) x tick duration
                                  over those ticks
``min_ttc_2d_s``           s      minimum of ``ttc_2d_s``; inf if no conflict within the horizon
``min_thw_s``              s      minimum time headway ``thw_s`` to the ego-lane leader; inf if
                                  never a leader
``min_gap_m``              m      minimum bumper-to-bumper gap ``gap_m`` to the ego-lane leader
                                  (negative = overlapping along s); inf if never a leader
``max_drac_mps2``          m/s^2  maximum ``drac_mps2``; 0 if never closing on a leader
``peak_lat_accel_mps2``    m/s^2  max ``|lat_accel|``
``peak_long_jerk_mps3``    m/s^3  max ``|d accel / dt|`` (``long_jerk_mps3``)
``peak_lat_jerk_mps3``     m/s^3  max ``|d lat_accel / dt|`` (``lat_jerk_mps3``)
``peak_steer_rate_radps``  rad/s  max ``|d steer / dt|`` (road-wheel angle, ``steer_rate_radps``)
``rms_tracking_error_m``   m      root mean square of ``lateral_error`` over the ticks
``peak_tracking_error_m``  m      max ``|lateral_error|``
``mean_speed_mps``         m/s    mean of ``speed`` over the ticks (the ticks are uniform)
``travel_time_s``          s      last tick's ``t`` minus the first's (simulated duration)
``distance_m``             m      last tick's ``s`` minus the first's (along the reference line)
``path_length_m``          m      length of the CG's polyline, sum of ``|(dx, dy)|``
``lane_changes``           --     ticks where ``lane`` differs from the previous tick's
``junction_conflicts``     --     vehicles on other roads (lane -1: crossing or merging traffic)
                                  that came within ``conflict_ttc`` 2-D TTC of the ego
                                  (``junction_conflict_ids``)
``lane_change_events``     --     per change episode: times, lanes, target, speeds, peak
                                  lateral acceleration / jerk, longitudinal jerk, and the
                                  smallest gaps it left ahead of and behind it in the
                                  target lane (bumper to bumper) while it lasted
``lane_change_episodes``   --     completed runs of ``mode == "change"`` (followed by another
                                  mode; a run cut off by the end of the log does not count)
=========================  =====  ==========================================================

Every float is finite except where the table says inf. Python's ``json`` writes inf as
``Infinity``, which is not JSON: pass the summary through ``json_safe`` first, which turns
inf and NaN into ``null``. In ``summary.json`` a ``null`` ``min_*`` therefore means "never"
(no closing leader, no leader, no 2-D conflict within the horizon); ``max_drac_mps2`` is
null only if the ego closed on a same-lane leader it already overlapped along s.

Per-tick columns
----------------

``leader_id`` (None if none), ``gap_m``, ``closing_speed_mps``, ``ttc_s``, ``thw_s``,
``drac_mps2``: the leader in the ego's lane. ``target_lane`` (-1 outside lane changes),
``target_leader_id``, ``ttc_target_s``: the leader in the target lane during a lane change.
``ttc_min_s`` = min(``ttc_s``, ``ttc_target_s``). ``ttc_2d_s``, ``ttc_2d_id``: 2-D TTC and
the vehicle it is to. ``long_jerk_mps3``, ``lat_jerk_mps3``, ``steer_rate_radps``.

Conventions (ego-lane leader; the target-lane leader likewise):

- no leader: ``gap_m`` = inf, ``closing_speed_mps`` = NaN, ``ttc_s`` = ``thw_s`` = inf,
  ``drac_mps2`` = 0;
- not closing (closing speed <= 0): ``ttc_s`` = inf, ``drac_mps2`` = 0;
- gap <= 0 (bumpers overlap along s): ``ttc_s`` = ``thw_s`` = 0 and ``drac_mps2`` = inf if
  closing, else 0;
- ego standing (speed 0) with a gap > 0: ``thw_s`` = inf.

Definitions
-----------

Alignment. Each neighbour is interpolated to the ego's ticks that lie within its observed
times: linearly between two consecutive observations of it (yaw along the shorter arc),
at most 1.5 SUMO steps apart (the step is the median spacing of the traffic's times), so a
vehicle that left the perception range and came back is not bridged; at a tick that
coincides (within 1 us) with an observation, that observation. Never extrapolated: a
tick before a vehicle's first or after its last observation does not see it. ``lane``,
``length`` and ``width`` are held from the earlier observation, so a neighbour enters a
lane at the first tick at or after the SUMO step that reports it there. A feeder placed
where it will enter the ego's road (``entering``: the planner's prior, not where it is)
counts as on another road (lane -1) until it is on it.

Following TTC (the SSM car-following definition). The leader in lane L is the vehicle
with ``lane`` = L whose footprint centre is ahead of the ego's (in s) with the smallest
gap; gap = (s_leader - length_leader / 2) - (s_ego + cg_to_front), with s the reference
line's arc length (on a bend, a lane at offset d is (1 - kappa d) times as long: ~1 % for
4 m at R 350 m); closing speed = ``speed`` of the ego minus ``speed`` of the leader (the
ego's heading differs from the road's by a few degrees at most: cos > 0.99); TTC = gap /
closing speed when closing. L is the ego's ``lane`` at every tick and, while ``mode ==
"change"``, also the target lane: the ego's lane at the last tick of that change episode
(the change ends at the target lane's centre); for an episode cut off by the end of the
log before the ego crossed, the neighbouring lane on the side the ego moved towards.
THW = gap / ego speed; DRAC = closing speed^2 / (2 gap). In the target lane only a vehicle
wholly ahead of the ego's front bumper leads: one alongside (overlapping along s) is a
lateral conflict, which the 2-D TTC and the footprint check measure, not a following one
(counted as a leader it gave a following TTC of 0 to every car the ego passed while
changing lanes).

2-D TTC. Both oriented footprints (the ego's centred cg_to_front - length / 2 ahead of its
CG along its heading) move on at their current velocity vectors (ego: body ``vx, vy``
rotated by ``yaw``; neighbour: ``speed`` along its ``yaw``) without turning. Two convex
polygons overlap iff their projections overlap on every edge normal (separating axes);
along each of the four normals the projections move apart at a constant rate, so the
times at which they overlap form one interval, solved exactly. The footprints overlap
during the intersection of the four intervals; the TTC is its start if it lies within
[0, horizon] (0 if they overlap now), else inf. Exact, with no time-step resolution, and
vectorised over all (tick, neighbour) pairs. On bends constant velocity predicts false
conflicts with vehicles in the next lane, as it does in every 2-D CV-TTC.

Collisions. The oriented footprints (touching counts, as in
``sumo_apf.geometry.footprint.overlaps``) at every tick with the neighbours interpolated;
an event is the first tick of each contiguous run of overlap with one vehicle.

Time sums. A tick lasts until the next tick; the last tick lasts the median tick spacing.
Derivatives (jerks, steering rate) are ``numpy.gradient`` over ``t``: central differences
inside, one-sided at the ends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from sumo_apf.config import MetricsParams, VehicleParams
from sumo_apf.geometry.footprint import corners, separating_axes, spans

_TIME_TOL = 1e-6  # [s] ticks and observations closer than this are the same instant
_MAX_GAP_STEPS = 1.5  # [-] observations further apart (in SUMO steps) are not interpolated

PER_TICK_COLUMNS = (
    "leader_id", "gap_m", "closing_speed_mps", "ttc_s", "thw_s", "drac_mps2",
    "target_lane", "target_leader_id", "ttc_target_s", "ttc_min_s", "ttc_2d_s", "ttc_2d_id",
    "long_jerk_mps3", "lat_jerk_mps3", "steer_rate_radps",
)  # fmt: skip


@dataclass(frozen=True)
class NeighbourTicks:
    """Neighbours interpolated to the ego's ticks: one entry per (tick, vehicle) pair."""

    ids: np.ndarray  # (n_ids,) vehicle ids; ``vid`` indexes it
    tick: np.ndarray  # [-] index of the ego's tick
    vid: np.ndarray  # [-] index into ``ids``
    x: np.ndarray  # [m] footprint centre
    y: np.ndarray  # [m]
    yaw: np.ndarray  # [rad]
    speed: np.ndarray  # [m/s]
    s: np.ndarray  # [m] Frenet, footprint centre
    d: np.ndarray  # [m]
    lane: np.ndarray  # [-] 0 = rightmost
    length: np.ndarray  # [m]
    width: np.ndarray  # [m]

    def __len__(self) -> int:
        return len(self.tick)

    @classmethod
    def empty(cls) -> NeighbourTicks:
        z = np.zeros(0)
        i = np.zeros(0, dtype=np.int64)
        return cls(np.zeros(0, dtype=object), i, i, z, z, z, z, z, z, i, z, z)


def align_traffic(t_ego: np.ndarray, traffic: pd.DataFrame) -> NeighbourTicks:
    """Each neighbour at the ego's ticks within its observed times (see module docstring)."""
    t_ego = np.asarray(t_ego, dtype=float)
    if len(traffic) == 0 or len(t_ego) == 0:
        return NeighbourTicks.empty()
    codes, ids = pd.factorize(np.asarray(traffic["id"].astype(str), dtype=object))
    t = traffic["t"].to_numpy(dtype=float)
    order = np.lexsort((t, codes))
    code, t = codes[order], t[order]
    col = {c: traffic[c].to_numpy()[order] for c in ("x", "y", "yaw", "speed", "s", "d")}
    times = np.unique(t)
    step = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
    n = len(t)
    same_next = np.zeros(n, dtype=bool)
    same_next[:-1] = (code[1:] == code[:-1]) & (np.diff(t) <= _MAX_GAP_STEPS * step + _TIME_TOL)
    nxt = np.where(same_next, np.arange(n) + 1, np.arange(n))
    # ticks of row i: [t_i, t_next) inside a run of observations, {t_i} at a run's end
    lo = np.searchsorted(t_ego, t - _TIME_TOL, side="left")
    hi = np.where(
        same_next,
        np.searchsorted(t_ego, t[nxt] - _TIME_TOL, side="left"),
        np.searchsorted(t_ego, t + _TIME_TOL, side="right"),
    )
    count = np.maximum(hi - lo, 0)
    row = np.repeat(np.arange(n), count)
    first = np.cumsum(count) - count
    tick = np.repeat(lo, count) + (np.arange(int(count.sum())) - np.repeat(first, count))
    j = nxt[row]
    span = t[j] - t[row]
    w = np.clip((t_ego[tick] - t[row]) / np.where(span > 0, span, 1.0), 0.0, 1.0)
    w = np.where(span > 0, w, 0.0)

    def lerp(a: np.ndarray) -> np.ndarray:
        a = a.astype(float)
        return a[row] + w * (a[j] - a[row])

    yaw = col["yaw"].astype(float)
    dyaw = (yaw[j] - yaw[row] + math.pi) % (2 * math.pi) - math.pi
    return NeighbourTicks(
        ids=np.asarray(ids, dtype=object),
        tick=tick.astype(np.int64),
        vid=code[row].astype(np.int64),
        x=lerp(col["x"]),
        y=lerp(col["y"]),
        yaw=yaw[row] + w * dyaw,
        speed=lerp(col["speed"]),
        s=lerp(col["s"]),
        d=lerp(col["d"]),
        lane=_lanes(traffic)[order][row],
        length=traffic["length"].to_numpy(dtype=float)[order][row],
        width=traffic["width"].to_numpy(dtype=float)[order][row],
    )


def _lanes(traffic: pd.DataFrame) -> np.ndarray:
    """Each row's lane, -1 (another road) for a feeder placed where it will enter
    (``entering``; logs written before it have none): a car on a side road 20 m away,
    placed in the ego's lane at its entry, was a leader at a gap of -4.9 m."""
    lane = traffic["lane"].to_numpy().astype(np.int64)
    if "entering" in traffic:
        entering = traffic["entering"].fillna(False).to_numpy(dtype=bool)  # (older logs')
        lane = np.where(entering, -1, lane)
    return lane


def ego_footprint_centre(x, y, yaw, vehicle: VehicleParams) -> tuple[np.ndarray, np.ndarray]:
    """[m] centre of the ego's footprint: the CG shifted cg_to_front - length/2 along yaw."""
    shift = vehicle.cg_to_front - 0.5 * vehicle.length
    return np.asarray(x) + shift * np.cos(yaw), np.asarray(y) + shift * np.sin(yaw)


def ego_velocity(yaw, vx, vy) -> np.ndarray:
    """[m/s] (…, 2) world-frame velocity of the CG from the body velocities."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([vx * c - vy * s, vx * s + vy * c], axis=-1)


def change_episodes(is_change: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) tick indices, inclusive, of each contiguous run of True."""
    edges = np.diff(np.concatenate([[0], np.asarray(is_change, dtype=np.int8), [0]]))
    return list(
        zip(
            np.flatnonzero(edges == 1).tolist(),
            (np.flatnonzero(edges == -1) - 1).tolist(),
            strict=True,
        )
    )


def target_lanes(is_change: np.ndarray, lane: np.ndarray, d: np.ndarray) -> np.ndarray:
    """[-] target lane at each tick of a lane change, -1 elsewhere (see module docstring)."""
    out = np.full(len(lane), -1, dtype=np.int64)
    for a, b in change_episodes(is_change):
        target = int(lane[b])
        if target == lane[a]:  # cut off before crossing: the side the ego moved towards
            target += int(np.sign(d[b] - d[a]))
        out[a : b + 1] = target
    return out


def nearest_per_tick(tick: np.ndarray, mask: np.ndarray, key: np.ndarray, n_ticks: int):
    """Index of the pair with the smallest ``key`` among ``mask`` at each tick, -1 if none."""
    out = np.full(n_ticks, -1, dtype=np.int64)
    idx = np.flatnonzero(mask)
    if len(idx):
        idx = idx[np.lexsort((key[idx], tick[idx]))]
        _, first = np.unique(tick[idx], return_index=True)
        out[tick[idx[first]]] = idx[first]
    return out


def following_measures(
    gap: np.ndarray, closing: np.ndarray, ego_speed: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(TTC [s], THW [s], DRAC [m/s^2]) from gap [m] (inf: no leader), closing speed [m/s]
    (NaN: no leader) and ego speed [m/s], with the module's inf / 0 conventions."""
    gap, closing, ego_speed = np.broadcast_arrays(
        *(np.asarray(a, float) for a in (gap, closing, ego_speed))
    )
    approaching = closing > 0  # False for NaN
    apart = gap > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        ttc = np.where(apart, np.where(approaching, gap / closing, np.inf), 0.0)
        thw = np.where(apart, np.where(ego_speed > 0, gap / ego_speed, np.inf), 0.0)
        drac = np.where(approaching, np.where(apart, closing**2 / (2 * gap), np.inf), 0.0)
    return ttc, thw, drac


def time_to_overlap(a: np.ndarray, b: np.ndarray, velocity: np.ndarray, horizon=np.inf):
    """[s] first time >= 0 at which rectangles ``a`` and ``b`` (…, 4, 2) overlap when ``b``
    moves at ``velocity`` (…, 2) relative to ``a``; 0 if they overlap now, inf if never or
    later than ``horizon``. Exact: one overlap interval per separating axis, intersected."""
    return overlap_times(a, b, velocity, horizon)[0]


def overlap_times(a: np.ndarray, b: np.ndarray, velocity: np.ndarray, horizon=np.inf):
    """(``time_to_overlap``, whether they overlap now: ``footprint.overlaps``, from the
    same projections, whatever the velocity, a NaN one included)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    axes = separating_axes(a, b)
    (a_lo, a_hi), (b_lo, b_hi) = spans(axes, a), spans(axes, b)
    rate = np.einsum("...kc,...c->...k", axes, np.asarray(velocity, float))
    still = rate == 0
    safe = np.where(still, 1.0, rate)
    with np.errstate(over="ignore"):  # a tiny rate: +-inf, the right limit
        t1, t2 = (a_lo - b_hi) / safe, (a_hi - b_lo) / safe
    now = (b_hi >= a_lo) & (b_lo <= a_hi)
    enter = np.where(still, np.where(now, -np.inf, np.inf), np.minimum(t1, t2))
    leave = np.where(still, np.where(now, np.inf, -np.inf), np.maximum(t1, t2))
    t_in, t_out = enter.max(-1), leave.min(-1)
    ttc = np.where((t_in <= t_out) & (t_out >= 0), np.maximum(t_in, 0.0), np.inf)
    return np.where(ttc <= horizon, ttc, np.inf), now.all(axis=-1)


def tick_durations(t: np.ndarray) -> np.ndarray:
    """[s] each tick lasts until the next; the last one the median spacing."""
    t = np.asarray(t, float)
    if len(t) < 2:
        return np.zeros(len(t))
    dt = np.diff(t)
    return np.append(dt, np.median(dt))


def exposure(ttc: np.ndarray, dt: np.ndarray, threshold: float) -> tuple[float, float]:
    """(TET [s], TIT [s^2]): time with TTC < threshold and integral of threshold - TTC."""
    below = np.asarray(ttc) < threshold
    return float(np.sum(dt[below])), float(np.sum((threshold - ttc[below]) * dt[below]))


def time_derivative(values: np.ndarray, t: np.ndarray) -> np.ndarray:
    """d values / dt by ``numpy.gradient`` (zeros for fewer than two ticks)."""
    values = np.asarray(values, float)
    if len(values) < 2:
        return np.zeros(len(values))
    return np.gradient(values, np.asarray(t, float))


def collision_events(
    tick: np.ndarray, vid: np.ndarray, hit: np.ndarray, ids: np.ndarray, t: np.ndarray,
    rel_speed: np.ndarray, mode: np.ndarray,
) -> list[dict]:  # fmt: skip
    """One event per contiguous run of overlap ticks with each vehicle, in time order."""
    idx = np.flatnonzero(hit)
    idx = idx[np.lexsort((tick[idx], vid[idx]))]
    onset = np.ones(len(idx), dtype=bool)
    onset[1:] = (vid[idx[1:]] != vid[idx[:-1]]) | (tick[idx[1:]] != tick[idx[:-1]] + 1)
    idx = idx[onset]
    idx = idx[np.lexsort((vid[idx], tick[idx]))]
    return [
        {
            "t": float(t[tick[i]]),
            "other": str(ids[vid[i]]),
            "relative_speed_mps": float(rel_speed[i]),
            "ego_mode": str(mode[tick[i]]),
        }
        for i in idx
    ]


def _ids_or_none(ids: np.ndarray, vid: np.ndarray, pair: np.ndarray) -> np.ndarray:
    out = np.full(len(pair), None, dtype=object)
    has = pair >= 0
    out[has] = ids[vid[pair[has]]]
    return out


def _leader(nb: NeighbourTicks, lane_of_tick: np.ndarray, centre_s: np.ndarray, n: int,
            front_s: np.ndarray | None = None):  # fmt: skip
    """Pair index of the leader in lane ``lane_of_tick`` at each tick, -1 if none; with
    ``front_s``, only a vehicle wholly ahead of the ego's front bumper leads (a car
    alongside in a target lane is a lateral conflict, the 2-D TTC's, not one to follow)."""
    rear = nb.s - 0.5 * nb.length
    # lane -1: a vehicle on another road (off the ego's corridor) is nobody's leader
    mask = (nb.lane == lane_of_tick[nb.tick]) & (nb.lane >= 0) & (nb.s > centre_s[nb.tick])
    if front_s is not None:
        mask &= rear > front_s[nb.tick]
    return nearest_per_tick(nb.tick, mask, rear, n), rear


def _follower_gap(nb: NeighbourTicks, lanes, centre_s, rear_s, n: int) -> np.ndarray:
    """[m] per tick: from the nearest vehicle behind in ``lanes`` (front bumper) to the
    ego's rear bumper; inf if none (lane -1: no target lane that tick)."""
    front = nb.s + 0.5 * nb.length
    mask = (nb.lane == lanes[nb.tick]) & (nb.lane >= 0) & (nb.s < centre_s[nb.tick])
    pair = nearest_per_tick(nb.tick, mask, -front, n)
    out = np.full(n, np.inf)
    has = pair >= 0
    out[has] = rear_s[has] - front[pair[has]]
    return out


def _episode(a, b, t, lane, target, speed, lat_accel, lat_jerk, long_jerk, gap_ahead,
             gap_behind, trajectory) -> dict:  # fmt: skip
    """What one lane change (ticks a..b) was like: its smoothness and the gaps it left
    in the target lane, ahead and behind, while it lasted."""
    sl = slice(a, b + 1)
    tid = trajectory["target_id"].iloc[a] if "target_id" in trajectory else ""
    return {
        "t_start_s": float(t[a]), "t_end_s": float(t[b]), "from_lane": int(lane[a]),
        "to_lane": int(target[a]), "target_id": str(tid),
        "speed_start_mps": float(speed[a]), "speed_end_mps": float(speed[b]),
        "peak_lat_accel_mps2": float(np.max(np.abs(lat_accel[sl]))),
        "peak_lat_jerk_mps3": float(np.max(np.abs(lat_jerk[sl]))),
        "peak_long_jerk_mps3": float(np.max(np.abs(long_jerk[sl]))),
        "min_gap_ahead_m": float(np.min(gap_ahead[sl])),
        "min_gap_behind_m": float(np.min(gap_behind[sl])),
    }  # fmt: skip


def compute(
    trajectory: pd.DataFrame,
    traffic: pd.DataFrame,
    vehicle: VehicleParams,
    params: MetricsParams | None = None,
) -> tuple[dict, pd.DataFrame]:
    """(summary, per-tick columns) of one run; see the module docstring for every key."""
    params = params if params is not None else MetricsParams()
    if not (params.ttc_threshold > 0 and params.ttc_2d_horizon > 0):
        raise ValueError(f"MetricsParams needs positive threshold and horizon, got {params}")
    n = len(trajectory)
    t = trajectory["t"].to_numpy(dtype=float)
    if n > 1 and not np.all(np.diff(t) > 0):
        raise ValueError("trajectory times must increase strictly")
    x, y, yaw = (trajectory[c].to_numpy(dtype=float) for c in ("x", "y", "yaw"))
    speed = trajectory["speed"].to_numpy(dtype=float)
    s, d = trajectory["s"].to_numpy(dtype=float), trajectory["d"].to_numpy(dtype=float)
    lane = trajectory["lane"].to_numpy(dtype=np.int64)
    mode = np.asarray(trajectory["mode"].astype(str), dtype=object)
    is_change = mode == "change"
    dt = tick_durations(t)

    nb = align_traffic(t, traffic)
    cx, cy = ego_footprint_centre(x, y, yaw, vehicle)
    centre_s = s + (vehicle.cg_to_front - 0.5 * vehicle.length)
    front_s = s + vehicle.cg_to_front

    # following TTC: leader in the ego's lane, and in the target lane during changes
    def to_leader(lanes: np.ndarray, wholly_ahead: bool = False):
        pair, rear = _leader(nb, lanes, centre_s, n, front_s if wholly_ahead else None)
        has = pair >= 0
        gap = np.full(n, np.inf)
        closing = np.full(n, np.nan)
        gap[has] = rear[pair[has]] - front_s[has]
        closing[has] = speed[has] - nb.speed[pair[has]]
        return (pair, gap, closing, *following_measures(gap, closing, speed))

    lead, gap, closing, ttc, thw, drac = to_leader(lane)
    target = target_lanes(is_change, lane, d)
    if "plan_target_lane" in trajectory:  # the planner's own word, where it gives one
        planned = trajectory["plan_target_lane"].to_numpy()
        target = np.where(is_change & (planned >= 0), planned, target)
    t_lead, gap_target, _, ttc_target, _, _ = to_leader(target, wholly_ahead=True)
    ttc_min = np.minimum(ttc, ttc_target)
    tet, tit = exposure(ttc_min, dt, params.ttc_threshold)

    # 2-D TTC and footprint overlaps over all (tick, neighbour) pairs
    ego_box = corners(cx, cy, yaw, vehicle.length, vehicle.width)[nb.tick]
    other_box = corners(nb.x, nb.y, nb.yaw, nb.length, nb.width)
    v_ego = ego_velocity(yaw, trajectory["vx"].to_numpy(float), trajectory["vy"].to_numpy(float))
    v_other = nb.speed[:, None] * np.stack([np.cos(nb.yaw), np.sin(nb.yaw)], axis=-1)
    v_rel = v_other - v_ego[nb.tick]
    ttc_pair, hit = overlap_times(ego_box, other_box, v_rel, params.ttc_2d_horizon)
    ttc_2d = np.full(n, np.inf)
    np.minimum.at(ttc_2d, nb.tick, ttc_pair)
    nearest_2d = nearest_per_tick(nb.tick, np.isfinite(ttc_pair), ttc_pair, n)
    # vehicles on other roads (crossing, merging: lane -1) the ego came close to colliding with
    other_road = (nb.lane < 0) & (ttc_pair < params.conflict_ttc)
    conflicts = sorted({str(nb.ids[v]) for v in nb.vid[other_road]})
    events = collision_events(
        nb.tick, nb.vid, hit, nb.ids, t, np.hypot(v_rel[:, 0], v_rel[:, 1]), mode
    )

    long_jerk = time_derivative(trajectory["accel"].to_numpy(float), t)
    lat_accel = trajectory["lat_accel"].to_numpy(float)
    lat_jerk = time_derivative(lat_accel, t)
    steer_rate = time_derivative(trajectory["steer"].to_numpy(float), t)
    lat_err = trajectory["lateral_error"].to_numpy(float)

    def peak(a: np.ndarray) -> float:
        return float(np.max(np.abs(a))) if len(a) else 0.0

    def lowest(a: np.ndarray) -> float:
        return float(np.min(a)) if len(a) else math.inf

    episodes = change_episodes(is_change)
    rear_s = s - (vehicle.length - vehicle.cg_to_front)
    gap_behind = _follower_gap(nb, target, centre_s, rear_s, n)
    figures = [
        _episode(
            a,
            b,
            t,
            lane,
            target,
            speed,
            lat_accel,
            lat_jerk,
            long_jerk,
            gap_target,
            gap_behind,
            trajectory,
        )  # fmt: skip
        for a, b in episodes
    ]
    summary = {
        "ttc_threshold_s": float(params.ttc_threshold),
        "ttc_2d_horizon_s": float(params.ttc_2d_horizon),
        "collisions": len(events),
        "collision_events": events,
        "min_ttc_s": lowest(ttc_min),
        "tet_s": tet,
        "tit_s2": tit,
        "min_ttc_2d_s": lowest(ttc_2d),
        "min_thw_s": lowest(thw),
        "min_gap_m": lowest(gap),
        "max_drac_mps2": float(np.max(drac)) if n else 0.0,
        "peak_lat_accel_mps2": peak(lat_accel),
        "peak_long_jerk_mps3": peak(long_jerk),
        "peak_lat_jerk_mps3": peak(lat_jerk),
        "peak_steer_rate_radps": peak(steer_rate),
        "rms_tracking_error_m": float(np.sqrt(np.mean(lat_err**2))) if n else 0.0,
        "peak_tracking_error_m": peak(lat_err),
        "mean_speed_mps": float(np.mean(speed)) if n else 0.0,
        "travel_time_s": float(t[-1] - t[0]) if n else 0.0,
        "distance_m": float(s[-1] - s[0]) if n else 0.0,
        "path_length_m": float(np.sum(np.hypot(np.diff(x), np.diff(y)))),
        "lane_changes": int(np.count_nonzero(np.diff(lane))),
        "lane_change_episodes": sum(1 for _, b in episodes if b < n - 1),
        "lane_change_events": figures,
        "junction_conflicts": len(conflicts),
        "junction_conflict_ids": conflicts,
    }
    per_tick = pd.DataFrame(
        {
            "leader_id": _ids_or_none(nb.ids, nb.vid, lead),
            "gap_m": gap,
            "closing_speed_mps": closing,
            "ttc_s": ttc,
            "thw_s": thw,
            "drac_mps2": drac,
            "target_lane": target,
            "target_leader_id": _ids_or_none(nb.ids, nb.vid, t_lead),
            "ttc_target_s": ttc_target,
            "ttc_min_s": ttc_min,
            "ttc_2d_s": ttc_2d,
            "ttc_2d_id": _ids_or_none(nb.ids, nb.vid, nearest_2d),
            "long_jerk_mps3": long_jerk,
            "lat_jerk_mps3": lat_jerk,
            "steer_rate_radps": steer_rate,
        },
        index=trajectory.index,
    )
    return summary, per_tick


def json_safe(obj):
    """A copy of ``obj`` that ``json.dump(..., allow_nan=False)`` accepts: inf / NaN -> None,
    numpy scalars and arrays -> Python numbers and lists."""
    if isinstance(obj, dict):
        return {k: json_safe(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple | np.ndarray):
        return [json_safe(v) for v in obj]
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj
