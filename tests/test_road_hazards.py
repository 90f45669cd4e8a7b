"""Lane ends and stop lines as virtual obstacles; emergency braking below the planner."""

import math

import numpy as np
import pytest

from sumo_apf.config import GRAVITY, EmergencyParams, RoadParams, VehicleParams, default_config
from sumo_apf.control.emergency import EmergencyBrake
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours
from sumo_apf.planning.road_hazards import (
    YIELD,
    SignalPolicy,
    change_length,
    is_wall,
    lane_end_walls,
)
from sumo_apf.vehicle import ActuatorCommand, EgoPlant

LINE = ReferenceLine(np.column_stack([np.linspace(0, 1000, 101), np.zeros(101)]))
INF = math.inf


def _layout(ends_lane0: float, ends_lane1: float = INF) -> LaneLayout:
    """Three lanes 3.5 m wide; lanes 0 and 1 stop serving the route at the given s."""
    return LaneLayout([LaneSection(0.0, (3.5, 3.5, 3.5), route_ends=(ends_lane0, ends_lane1, INF))])


def _car(s: float, d: float, speed: float) -> Neighbours:
    a = np.array
    return Neighbours(("car",), a([s]), a([d]), a([0.0]), a([speed]), a([0.0]), a([4.5]),
                      a([1.8]), a([s]), a([d]), a([0]))  # fmt: skip


def test_a_lane_that_ends_gets_a_wall_before_its_end():
    params = RoadParams()
    walls = lane_end_walls(LINE, _layout(300.0), 200.0, 20.0, Neighbours.empty(), params, 150.0)
    assert walls.ids == ("lane-end:0",)
    assert walls.s[0] == pytest.approx(300.0 - params.lane_end_margin, abs=0.1)
    assert walls.speed[0] == 0.0 and walls.d[0] == pytest.approx(0.0)
    # out of reach: no wall yet
    far = lane_end_walls(LINE, _layout(600.0), 200.0, 20.0, Neighbours.empty(), params, 150.0)
    assert len(far) == 0


def test_two_changes_needed_put_the_wall_one_change_length_earlier():
    params = RoadParams()
    layout = _layout(500.0, 500.0)  # lanes 0 and 1 both end: from lane 0, two changes left
    walls = lane_end_walls(LINE, layout, 360.0, 25.0, Neighbours.empty(), params, 150.0)
    by_id = dict(zip(walls.ids, walls.s, strict=True))
    assert layout.changes_needed(360.0, 0) == 2 and layout.changes_needed(360.0, 1) == 1
    assert by_id["lane-end:1"] == pytest.approx(500.0 - params.lane_end_margin, abs=0.1)
    assert by_id["lane-end:0"] == pytest.approx(
        500.0 - params.lane_end_margin - change_length(25.0, params), abs=0.1
    )


def _turn_lane_then_later_turns() -> LaneLayout:
    """Four lanes to 1000 m: the route leaves lane 0 at 300 m (lanes 1-3 go on), then
    needs lane 3 from 900 m, where lanes 0-2 stop serving it: one change left by 300 m,
    two more by 900 m (a turn lane here, turns further on)."""
    return LaneLayout([LaneSection(0.0, (3.5,) * 4, route_ends=(300.0, 900.0, 900.0, INF))])


def test_only_the_changes_due_close_behind_a_lane_end_move_its_wall():
    """From lane 0 the route needs three changes left: one by 300 m, two more by 900 m.
    The two later ones fit in the 600 m between: lane 0's wall stands at its own end (the
    net count of 3 had put it two change lengths earlier, behind an ego that had changed
    into the lane on a random network's ~100 m edges, which then drove into the junction
    from a lane with no connection to its route). Where the later end is close behind,
    it binds: with the route leaving lane 1 at 320 m, lane 0's wall is one change length
    before that."""
    params = RoadParams()
    layout = _turn_lane_then_later_turns()
    assert layout.route_changes(100.0, 0) == [(1, 300.0), (2, 900.0)]
    speed = 20.0
    spacing = change_length(speed, params)
    assert layout.next_change(100.0, 0, spacing) == (1, 300.0)
    walls = lane_end_walls(LINE, layout, 250.0, speed, Neighbours.empty(), params, 150.0)
    assert walls.ids == ("lane-end:0",)
    assert walls.s[0] == pytest.approx(300.0 - params.lane_end_margin, abs=0.1)
    close = LaneLayout([LaneSection(0.0, (3.5,) * 3, route_ends=(300.0, 320.0, INF))])
    assert close.next_change(100.0, 0, spacing) == (1, pytest.approx(320.0 - spacing))


def test_a_lane_end_keeps_its_wall_when_the_ego_is_past_the_early_one():
    """Lanes 0 and 1 stop serving the route at 300 and 320 m: from lane 0 the first
    change is due one change length before 320 m (220 m at 20 m/s). An ego already at
    250 m in lane 0 is late for the second; its lane's own end still gets its wall
    (behind the ego, the early wall was none at all)."""
    params = RoadParams()
    close = LaneLayout([LaneSection(0.0, (3.5,) * 3, route_ends=(300.0, 320.0, INF))])
    walls = lane_end_walls(LINE, close, 250.0, 20.0, Neighbours.empty(), params, 150.0)
    by_id = dict(zip(walls.ids, walls.s, strict=True))
    assert by_id["lane-end:0"] == pytest.approx(300.0 - params.lane_end_margin, abs=0.1)
    assert by_id["lane-end:1"] == pytest.approx(320.0 - params.lane_end_margin, abs=0.1)


def _accel_lane_then_exit() -> LaneLayout:
    """An acceleration lane (lane 0) that ends at 200 m, two through lanes, then from
    400 m a deceleration lane (lane 0 again) that the route leaves by at 600 m."""
    return LaneLayout([
        LaneSection(0.0, (3.5, 3.5, 3.5), route_ends=(200.0, 600.0, 600.0)),
        LaneSection(200.0, (3.5, 3.5), offsets=(3.5, 7.0), first_lane=1,
                    route_ends=(600.0, 600.0)),
        LaneSection(400.0, (3.5, 3.5, 3.5), route_ends=(INF, 600.0, 600.0)),
    ])  # fmt: skip


def test_an_acceleration_lane_before_an_exit_on_its_side_ends_with_a_wall():
    """From the acceleration lane the route needs one change left before 200 m and one
    right before 600 m: net none, yet the lane ends. It gets its wall (a driven car that
    had changed into such a lane drove to its end at 34 m/s with none, braked at 9 m/s^2
    and spun), and a car in lane 1 is not drawn into it as 'closer to the exit'."""
    params = RoadParams()
    layout = _accel_lane_then_exit()
    assert layout.route_hops(100.0, 0) == [1, -1] and layout.changes_needed(100.0, 0) == 0
    assert layout.next_change(100.0, 0) == (1, 200.0)
    assert layout.changes_left(100.0, 0) == 2 > layout.changes_left(100.0, 1) == 1
    walls = lane_end_walls(LINE, layout, 100.0, 30.0, Neighbours.empty(), params, 150.0)
    assert walls.ids == ("lane-end:0",)
    assert walls.s[0] == pytest.approx(200.0 - params.lane_end_margin, abs=0.1)
    # the deceleration lane itself serves the route: no wall there
    assert layout.next_change(450.0, 0) == (0, INF)


def test_red_is_a_stop_line_across_every_lane_and_green_is_not():
    policy = SignalPolicy(RoadParams())
    layout = _layout(INF)
    red = policy.walls(LINE, layout, 100.0, 15.0, (("tls:0", 180.0, "r"),), Neighbours.empty())
    assert sorted(red.lane.tolist()) == [0, 1, 2] and all(is_wall(i) for i in red.ids)
    np.testing.assert_allclose(red.s, 180.0 - RoadParams().stop_line_margin, atol=0.1)
    green = policy.walls(LINE, layout, 100.0, 15.0, (("tls:0", 180.0, "G"),), Neighbours.empty())
    assert len(green) == 0


def test_amber_stops_only_when_comfortable_and_the_decision_holds():
    params = RoadParams()
    layout = _layout(INF)
    speed = 15.0
    comfortable = speed**2 / (2 * params.amber_decel)  # [m] 37.5
    far = SignalPolicy(params).walls(
        LINE, layout, 100.0, speed, (("t:0", 100.0 + comfortable + 10.0, "y"),),
        Neighbours.empty(),
    )  # fmt: skip
    assert len(far) == 3
    policy = SignalPolicy(params)
    near = (("t:0", 100.0 + 0.5 * comfortable, "y"),)
    assert len(policy.walls(LINE, layout, 100.0, speed, near, Neighbours.empty())) == 0
    # it turns red while the ego is committed: drive on
    red = (("t:0", 100.0 + 0.5 * comfortable - 5.0, "r"),)
    assert len(policy.walls(LINE, layout, 105.0, speed, red, Neighbours.empty())) == 0
    # once passed (gone from the list) the next red at that signal is a stop line again
    policy.walls(LINE, layout, 150.0, speed, (), Neighbours.empty())
    again = policy.walls(LINE, layout, 300.0, speed, (("t:0", 400.0, "r"),), Neighbours.empty())
    assert len(again) == 3


def test_a_link_to_give_way_at_is_a_stop_line_whose_foes_it_stands_for():
    """A YIELD line: a wall where the ego can stop comfortably, and the foes it gives way
    to (a feeder placed in its lane before the line) leave the traffic while it stands;
    one it can no longer stop for is passed, the foe kept."""
    params = RoadParams()
    layout = _layout(INF)
    foe = _car(150.0, 0.0, 12.0)  # placed where it would enter, before the line
    line = (("yield::J_1_0", 180.0, YIELD, frozenset({"car"})),)
    out = SignalPolicy(params).walls(LINE, layout, 100.0, 15.0, line, foe)
    assert "car" not in out.ids and len(out) == 3 and all(is_wall(i) for i in out.ids)
    late = SignalPolicy(params).walls(LINE, layout, 170.0, 15.0, line, foe)
    assert late.ids == ("car",)


def test_emergency_layer_triggers_on_a_stopped_car_close_ahead_only():
    vehicle = VehicleParams()
    brake = EmergencyBrake(EmergencyParams(), vehicle)
    # the off-ramp case: a stopped car 8.8 m ahead of the bumper at 9 m/s needs ~6 m/s^2
    ego_s = 100.0
    car_s = ego_s + vehicle.cg_to_front + 8.8 + 2.25
    a_req, ttc, who = brake.required_decel(ego_s, 0.0, 9.0, _car(car_s, 0.0, 0.0))
    assert who == "car" and a_req == pytest.approx(81 / (2 * (8.8 - 2.0)), rel=1e-6)
    assert brake.update(0.0, ego_s, 0.0, 9.0, _car(car_s, 0.0, 0.0))
    # the same car in the next lane, or far ahead, or faster: no emergency
    quiet = EmergencyBrake(EmergencyParams(), vehicle)
    assert not quiet.update(0.0, ego_s, 0.0, 9.0, _car(car_s, 3.5, 0.0))
    assert not quiet.update(0.0, ego_s, 0.0, 9.0, _car(car_s + 60.0, 0.0, 0.0))
    assert not quiet.update(0.0, ego_s, 0.0, 9.0, _car(car_s, 0.0, 12.0))
    assert quiet.activations == 0


@pytest.mark.parametrize("seed", range(10))
def test_emergency_layers_plain_float_path_is_the_array_one(seed, monkeypatch):
    """A tick's few vehicles go through plain floats: the same (a_req, TTC, id) as the
    array path, ties to the first, with and without a planned path."""
    from sumo_apf.control import emergency

    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 12))
    s = rng.uniform(95.0, 160.0, n)
    d = rng.choice([0.0, 0.3, 3.5], n)
    speed = rng.choice([0.0, 5.0, 9.0, rng.uniform(0.0, 20.0)], n)
    traffic = Neighbours(tuple(f"v{i}" for i in range(n)), s, d, np.zeros(n), speed,
                         np.zeros(n), np.full(n, 4.5), np.full(n, 1.8), s, d,
                         np.zeros(n, int))  # fmt: skip
    path = (np.linspace(90.0, 250.0, 161), np.linspace(0.0, 1.0, 161))
    for plan in (None, path):
        plain = EmergencyBrake(EmergencyParams(), VehicleParams())
        got = plain.required_decel(100.0, 0.0, 12.0, traffic, plan)
        monkeypatch.setattr(emergency, "PLAIN_FLOAT_MAX", 0)
        arrays = EmergencyBrake(EmergencyParams(), VehicleParams())
        assert got == arrays.required_decel(100.0, 0.0, 12.0, traffic, plan)
        monkeypatch.undo()


def test_friction_limited_braking_stops_the_plant_before_the_stopped_car():
    """Closed loop on the nonlinear plant: at 9 m/s, 8.8 m from a stopped car, the layer's
    brake force stops the ego short of it (v^2 / 2 mu g = 4.6 m plus the actuator lag)."""
    cfg = default_config()
    v = cfg.vehicle
    brake = EmergencyBrake(cfg.emergency, v)
    gap0 = 8.8
    car_s = v.cg_to_front + gap0 + 2.25
    car = _car(car_s, 0.0, 0.0)
    plant = EgoPlant(v, cfg.plant, EgoPlant.initial_state(v, 0.0, 0.0, 0.0, 9.0))
    dt = cfg.timing.plant_dt
    for k in range(500):
        st = plant.state
        if k % 2 == 0:
            active = brake.update(k * dt, st.x, 0.0, st.vx, car)
        force = -brake.brake_force if active else 0.0
        plant.step(ActuatorCommand(steer=0.0, force=force), dt)
        if plant.state.vx < 0.05:
            break
    gap = car_s - 2.25 - (plant.state.x + v.cg_to_front)
    assert plant.state.vx < 0.05
    assert gap > 0.5  # no contact
    # and it took the friction limit, not the planner's comfortable 3 m/s^2
    travelled = plant.state.x
    assert travelled < 9.0**2 / (2 * 0.8 * v.friction * GRAVITY) + 9.0 * 0.15


def test_emergency_layer_ignores_a_car_the_planned_change_passes():
    vehicle = VehicleParams()
    ego_s = 100.0
    car_s = ego_s + vehicle.cg_to_front + 30.0
    car = _car(car_s, 0.0, 0.0)
    staying = (np.array([90.0, 200.0]), np.array([0.0, 0.0]))
    changing = (np.array([90.0, car_s - 20.0, 200.0]), np.array([0.0, 3.5, 3.5]))
    # 19.4 m/s, 30 m from a stopped car: 6.8 m/s^2 needed if the ego stays in lane
    assert EmergencyBrake(EmergencyParams(), vehicle).update(0.0, ego_s, 0.0, 19.4, car, staying)
    assert not EmergencyBrake(EmergencyParams(), vehicle).update(
        0.0, ego_s, 0.0, 19.4, car, changing
    )
