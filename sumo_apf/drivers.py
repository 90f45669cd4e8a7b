"""Who drives the ego during a co-simulation step.

``PlannedEgo``: the paper's stack. The plant advances on its own clock within each
SUMO step; the planner runs every planner period and the tracker every controller
period, and each controller tick is one trajectory row. The ego is then written back
to SUMO.

``SumoEgo``: the ego left to SUMO's own car-following and lane-change models (the
``--planner sumo`` baseline); it is read back after every SUMO step, one row per step,
with the controller columns NaN.
"""

from __future__ import annotations

import math

from sumo_apf.config import SimConfig
from sumo_apf.control.emergency import EmergencyBrake
from sumo_apf.control.tracker import Tracker
from sumo_apf.geometry.lanes import LaneLayout
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.road_hazards import SignalPolicy, lane_end_walls
from sumo_apf.profiling import StageClock
from sumo_apf.recorder import ColumnLog
from sumo_apf.sumo.bridge import EgoPose, SumoBridge
from sumo_apf.vehicle import ActuatorCommand, EgoPlant

ROUTE_END_MARGIN = 1.0  # [m] the route counts as completed this close to its end


def at_route_end(line: ReferenceLine, front_s: float) -> bool:
    """Whether a front bumper at ``front_s`` [m] has arrived at the end of the route."""
    return front_s >= line.length - ROUTE_END_MARGIN


class FrenetTrack:
    """The ego's (s, d), each projection searched near the last one (warm start).

    The window covers what the ego can drive between two calls, so a route that passes
    near itself (a loop, a second lap on the same edges, a hairpin) keeps s continuous:
    AHEAD, or twice the straight distance moved since the last call where that is more
    (a SUMO step of 1 s at 30 m/s: the window of 20 m held s back by ~10 m a step, and
    SUMO's own driving was reported off the road).
    """

    BEHIND = 10.0  # [m] the window starts this far behind the last s
    AHEAD = 20.0  # [m] and ends at least this far ahead (> 40 m/s x 0.05 s, with room)

    def __init__(self, line: ReferenceLine, s_start_max: float) -> None:
        self.line = line
        self._first_window = (0.0, s_start_max)  # [m] the first route edge's stretch
        self._memo: tuple[float, float, float, float] | None = None  # the last (x, y, s, d)

    def __call__(self, x: float, y: float) -> tuple[float, float]:
        memo = self._memo
        if memo is None:
            lo, hi = self._first_window
        else:
            x0, y0, s0, d0 = memo
            if x0 == x and y0 == y:
                return s0, d0
            moved = math.hypot(x - x0, y - y0)
            lo, hi = s0 - self.BEHIND, s0 + max(self.AHEAD, 2.0 * moved)
        s, d = self.line.frenet_near(x, y, lo, hi)
        self._memo = (x, y, s, d)
        return s, d


# The trajectory columns a PlannedEgo writes, in the order ``_row`` builds them.
_ROW_COLUMNS = (
    "t", "x", "y", "yaw", "speed", "vx", "vy", "accel", "lat_accel", "yaw_rate", "s", "d",
    "lane", "lane_offset", "steer", "steer_cmd", "force", "force_cmd", "ref_x", "ref_y",
    "ref_yaw", "ref_d", "ref_speed", "lateral_error", "heading_error", "speed_error", "mode",
    "target_id", "plan_target_lane", "mpc_status", "mpc_ok", "mpc_iterations",
    "mpc_solve_time", "controller_time", "planner_time", "path_time", "speed_time",
    "speed_status", "plan_fallback", "emergency",
)  # fmt: skip


def _row(t, st, s, d, lane, lane_offset, step, force_cmd, ref, emergency, controller_time,
         plan_times) -> tuple:  # fmt: skip
    """One trajectory row (``_ROW_COLUMNS``) of a controller tick. ``plan_times``: the
    wall times [s] (whole, path, speed) of a plan made since the last row, None if none
    was."""
    lat, info = step.lateral, ref.info
    plan_time, path_time, speed_time = plan_times or (0.0, 0.0, 0.0)
    return (
        t, st.x, st.y, st.yaw, st.speed, st.vx, st.vy, st.ax, st.ay, st.yaw_rate, s, d,
        lane, lane_offset, st.steer, step.command.steer, st.force, force_cmd,
        step.ref_x, step.ref_y, step.ref_yaw, step.ref_d, step.ref_speed, step.lateral_error,
        step.heading_error, st.vx - step.ref_speed, ref.mode, ref.target_id,
        ref.target_lane, lat.status, lat.ok, lat.iterations, lat.solve_time, controller_time,
        plan_time, path_time, speed_time, info.speed_status, info.fallback, emergency,
    )  # fmt: skip


class PlannedEgo:
    def __init__(
        self,
        cfg: SimConfig,
        planner,
        line: ReferenceLine,
        layout: LaneLayout,
        pose: EgoPose,
        periods: dict[str, int],
        t0: float,
        log: ColumnLog,
        frenet: FrenetTrack | None = None,
    ) -> None:
        self.cfg = cfg
        self.planner = planner
        self.line = line
        self.layout = layout
        self.frenet = frenet or FrenetTrack(line, line.length)
        self.periods = periods
        self.t0 = t0
        self.log = log
        log.check_order(_ROW_COLUMNS)
        self.tracker = Tracker.of(cfg, line)
        # Start in equilibrium: the force that holds the departure speed on level road.
        hold = self.tracker.pi.resistance(pose.speed, 0.0)
        self.plant = EgoPlant(
            cfg.vehicle,
            cfg.plant,
            EgoPlant.initial_state(cfg.vehicle, pose.x, pose.y, pose.yaw, pose.speed, force=hold),
        )
        self.tick = 0
        self.ref = None
        self.emergency = EmergencyBrake(cfg.emergency, cfg.vehicle)
        self.signal_policy = SignalPolicy(cfg.road)
        self._signals: tuple = ()
        self._traffic = Neighbours.empty()
        self._unlogged_plan: tuple | None = None  # [s] (whole, path, speed) not yet logged
        self.command: ActuatorCommand | None = None  # what the plant is driven with
        self.clock = StageClock("planner", "controller", "plant", "logging", "ego_frenet")

    @property
    def timing(self) -> dict[str, float]:
        """[s] wall-clock sums per stage (summary.json "timing"; not part of the results)."""
        return self.clock.totals

    @property
    def pose(self) -> EgoPose:
        st = self.plant.state
        return EgoPose(st.x, st.y, st.yaw, st.vx)

    @property
    def mode(self) -> str:
        return self.ref.mode if self.ref is not None else "keep"

    @property
    def target_lane(self) -> int:
        """The lane the plan's change heads for; -1 when not changing."""
        return self.ref.target_lane if self.ref is not None else -1

    @property
    def failures(self) -> int:
        return self.tracker.failures

    @property
    def lane_changes(self) -> int | None:
        """Completed changes as the planner counts them; None if it does not."""
        return getattr(self.planner, "lane_changes", None)

    @property
    def safety_relaxed(self) -> int:
        """Car-following plans whose hard safety row (eq 23) had no solution."""
        return getattr(getattr(self.planner, "car_following", None), "safety_relaxed", 0)

    def advance(self, traffic: Neighbours, signals: tuple = ()) -> None:
        """One SUMO step of plant steps; plan and track at their periods.

        ``traffic``: the vehicles on the ego's corridor as SUMO's last step left them;
        with SUMO steps longer than the planner's period each plan sees them moved on at
        constant speed to its own time. ``signals``: the stop lines ahead, as
        ``SumoBridge.next_signals`` (traffic lights) and ``JunctionFoes.stop_lines``
        (links where it gives way) give them, ordered along s.
        """
        self._signals = signals
        p, dt = self.periods, self.cfg.timing.plant_dt
        every_plan, every_control = p["planner"], p["controller"]
        clock, plant = self.clock, self.plant
        for k in range(p["sumo"]):
            # The two periods need not divide each other (50 and 20 ms): each runs on its
            # own ticks; the controller uses the newest plan.
            plan_now = self.tick % every_plan == 0
            control_now = self.tick % every_control == 0
            if plan_now or control_now:
                # the ego's Frenet position and lane, once for both stages of this tick
                clock.start()
                st = plant.state
                s, d = self.frenet(st.x, st.y)
                lane = self.layout.nearest_lane_at(s, d)
                clock.lap("ego_frenet")
                if at_route_end(self.line, s + self.cfg.vehicle.cg_to_front):
                    # arrived: SUMO takes a vehicle off here, in the middle of its step; at
                    # 1 s steps one driven on went up to 13 m into the junction beyond
                    self.tick += p["sumo"] - k
                    return
                if plan_now:
                    self._plan(st, s, d, lane, traffic.extrapolated(k * dt))
                if control_now:
                    self._control(st, s, d, lane)
            clock.start()
            plant.step(self.command, dt)
            clock.lap("plant")
            self.tick += 1

    def _plan(self, st, s: float, d: float, lane: int, traffic: Neighbours) -> None:
        t = self.t0 + self.tick * self.cfg.timing.plant_dt
        obs = EgoObservation(t, st.x, st.y, st.yaw, st.speed, st.ax, s, d, lane, st.yaw_rate)
        traffic = lane_end_walls(self.line, self.layout, s, st.speed, traffic, self.cfg.road,
                                 self.cfg.ego.perception_range)  # fmt: skip
        # Emergency braking sees the lane ends too, not the stop lines: a light that turns
        # red after the ego decided to pass at amber is no emergency.
        self._traffic = traffic
        front = s + self.cfg.vehicle.cg_to_front
        traffic = self.signal_policy.walls(
            self.line, self.layout, front, st.speed, self._signals, traffic
        )
        parts = self.planner.clock  # the planner's own sections (path, speed)
        before = dict(parts.totals)
        self.clock.start()
        self.ref = self.planner.plan(obs, traffic)
        plan_time = self.clock.lap("planner")
        split = parts.since(before)
        self._unlogged_plan = (plan_time, split["path"], split["speed"])

    def _control(self, st, s: float, d: float, lane: int) -> None:
        t = self.t0 + self.tick * self.cfg.timing.plant_dt
        ref = self.ref
        clock = self.clock
        clock.start()
        step = self.tracker.step(st, s, d, ref)
        emergency = self.emergency.update(t, s, d, st.vx, self._traffic, (ref.s, ref.d))
        command = step.command
        if emergency:  # friction-limited braking; the MPC keeps steering
            command = ActuatorCommand(command.steer, -self.emergency.brake_force)
        self.command = command
        controller_time = clock.lap("controller")
        # A plan made since the last row is logged (with its times) on this row.
        lane_offset = d - self.layout.centre_at(s, lane)
        self.log.append_row(_row(t, st, s, d, lane, lane_offset, step, command.force, ref,
                                 emergency, controller_time, self._unlogged_plan))  # fmt: skip
        self._unlogged_plan = None
        clock.lap("logging")

    def write_back(self, bridge: SumoBridge) -> None:
        pose = self.pose
        s, _ = self.frenet(pose.x, pose.y)
        xf, yf = bridge.front_bumper(pose.x, pose.y, pose.yaw)
        reach = self.cfg.vehicle.length  # [m] the bumper lies within this ahead of the CG's s
        s_f, d_f = self.line.frenet_near(xf, yf, s, s + reach)
        on_road = float(self.layout.off_road(s_f, d_f)) == 0.0
        bridge.write_ego(pose.x, pose.y, pose.yaw, pose.speed, exact=on_road)

    def observe(self, bridge: SumoBridge, t: float) -> None:
        """Nothing to read: the plant is the truth."""


_NAN_CONTROL = dict.fromkeys(
    ("steer", "steer_cmd", "force", "force_cmd", "ref_x", "ref_y", "ref_yaw", "ref_d",
     "ref_speed", "lateral_error", "heading_error", "speed_error", "mpc_solve_time",
     "controller_time", "planner_time", "path_time", "speed_time"),
    math.nan,
)  # fmt: skip


class SumoEgo:
    failures = 0
    mode = "sumo"
    target_lane = -1

    def __init__(
        self,
        cfg: SimConfig,
        line: ReferenceLine,
        layout: LaneLayout,
        pose: EgoPose,
        t0: float,
        log: ColumnLog,
        bridge: SumoBridge,
        frenet: FrenetTrack | None = None,
    ) -> None:
        self.cfg = cfg
        self.line = line
        self.layout = layout
        self.frenet = frenet or FrenetTrack(line, line.length)
        self.log = log
        self.pose = pose
        self._previous: tuple[float, float, float] | None = None  # t, yaw, lane
        self.lane_changes = 0
        self.timing: dict[str, float] = {}  # no stages of its own
        bridge.api.vehicle.setMaxSpeed(bridge.ego_id, cfg.ego.desired_speed)
        self.observe(bridge, t0)

    def advance(self, traffic: Neighbours, signals: tuple = ()) -> None:
        """SUMO drives."""

    def write_back(self, bridge: SumoBridge) -> None:
        """SUMO already has the ego where it drove it."""

    def observe(self, bridge: SumoBridge, t: float) -> None:
        self.pose = pose = bridge.ego_pose()
        s, d = self.frenet(pose.x, pose.y)
        lane = self.layout.nearest_lane_at(s, d)
        yaw_rate = 0.0
        if self._previous is not None:
            t_prev, yaw_prev, lane_prev = self._previous
            dyaw = math.remainder(pose.yaw - yaw_prev, 2 * math.pi)
            yaw_rate = dyaw / (t - t_prev) if t > t_prev else 0.0
            self.lane_changes += lane != lane_prev
        self._previous = (t, pose.yaw, lane)
        self.log.append(
            t=t, x=pose.x, y=pose.y, yaw=pose.yaw, speed=pose.speed, vx=pose.speed, vy=0.0,
            accel=float(bridge.api.vehicle.getAcceleration(bridge.ego_id)),
            lat_accel=pose.speed * yaw_rate, yaw_rate=yaw_rate, s=s, d=d, lane=lane,
            lane_offset=d - self.layout.centre_at(s, lane), mode="sumo", target_id="",
            plan_target_lane=-1,
            mpc_status="", mpc_ok=True, mpc_iterations=0, speed_status="",
            plan_fallback=False, emergency=False, **_NAN_CONTROL,
        )  # fmt: skip
