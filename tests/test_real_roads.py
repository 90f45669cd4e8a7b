"""Reference line, lanes along s and projection on the real-road test networks
(tests/data/roads, built by tools/build_test_roads.py) and SUMO's shipped ramp."""

from pathlib import Path

import numpy as np
import pytest
import sumo

from sumo_apf.drivers import FrenetTrack
from sumo_apf.geometry.smoothing import resample
from sumo_apf.sumo.network import SMOOTHING_BOUND, before_u_turn, read_net, route_geometry

ROADS = Path(__file__).parent / "data" / "roads"
RAMP = Path(sumo.__file__).parent / "tools" / "game" / "ramp" / "ramp.net.xml"

# (net file, route edges, corners: the shapes have polyline corners the smoothing cuts)
ROUTES = {
    "lane_add_right": (ROADS / "lane_add_right/lane_add_right.net.xml", "a b c", False),
    "lane_drop_left": (ROADS / "lane_drop_left/lane_drop_left.net.xml", "a b", False),
    "polyline_corners": (ROADS / "polyline_corners/polyline_corners.net.xml", "p1 p2", True),
    "lefthand": (ROADS / "lefthand/lefthand.net.xml", "e0 e1 e2 e3", False),
    "exit": (ROADS / "accel_lane_exit/accel_lane_exit.net.xml", "m0 m1 m2 m3 off", True),
    "onramp": (ROADS / "accel_lane_exit/accel_lane_exit.net.xml", "ramp m1 m2 m3 m4", True),
    "grid": (
        ROADS / "grid_turns/grid_turns.net.xml",
        "left1A1 A1B1 B1B0 B0C0 C0right0",
        True,
    ),
    "ramp_onramp": (RAMP, "gneE15 gneE17 gneE18 gneE13 gneE14 gneE7 gneE8 gneE11", True),
    "ramp_offramp": (RAMP, "gneE2 offramp gneE4 gneE16 gneE18 gneE9", True),
}


def _geometry(name):
    net_file, edges, _ = ROUTES[name]
    net = read_net(net_file)
    return net, route_geometry(net, edges.split())


def _centre_errors(net, geo):
    """[m] per normal lane of the route: distances of its 1 m shape samples (its first
    and last metre, the junctions' tapers, left out) to the layout's centre of that lane."""
    out = {}
    for lane_id in sorted(geo.corridor.lane_ids()):
        if lane_id.startswith(":"):
            continue
        for st in geo.corridor.stretches(lane_id):
            if st.feeder:
                continue
            lane = net.getLane(lane_id)
            pts, arc = resample(np.asarray(lane.getShape()), 1.0)
            s = np.interp(arc * lane.getLength() / arc[-1], st.pos, st.s)
            x, y = geo.line.to_cartesian(s, geo.layout.centres(s)[:, st.lane])
            out[lane_id] = np.hypot(x - pts[:, 0], y - pts[:, 1])[1:-1]
    return out


@pytest.mark.parametrize("name", sorted(ROUTES))
def test_lane_centres_sit_on_sumo_lane_shapes(name):
    net, geo = _geometry(name)
    errors = _centre_errors(net, geo)
    assert errors
    worst = max(float(np.max(e)) for e in errors.values())
    typical = float(np.median(np.concatenate(list(errors.values()))))
    assert typical < 0.01
    if ROUTES[name][2]:  # corners are cut within the smoothing box (per axis: sqrt 2)
        assert worst < np.sqrt(2) * SMOOTHING_BOUND + 0.02
    else:
        assert worst < 0.05


@pytest.mark.parametrize("name", sorted(ROUTES))
def test_reference_has_no_sideways_jump_or_curvature_spike(name):
    _, geo = _geometry(name)
    line = geo.line
    s = np.arange(0.0, line.length, 0.25)
    heading = np.unwrap(line.heading(s))
    # no kink a car could not drive: a motorway's ramps bend at r >= 7 m, the grid's
    # junction turns at r >= 4.5 m (SUMO's internal lanes; a car's turning circle ~5 m)
    k_max = 0.22 if name == "grid" else 0.15
    assert np.max(np.abs(np.diff(heading))) < 0.25 * k_max
    assert np.max(np.abs(line.curvature(s))) < k_max
    # every lane centre moves sideways at most as fast as a lane change would
    centres = geo.layout.centres(s)
    both = ~np.isnan(centres[1:]) & ~np.isnan(centres[:-1])
    slope = np.abs(np.diff(centres, axis=0))[both] / 0.25
    assert np.max(slope) < 0.4


def test_lane_indices_are_stable_where_a_lane_is_added_on_the_right():
    net, geo = _geometry("lane_add_right")
    (a0,) = geo.corridor.stretches("a_0")
    (b0,) = geo.corridor.stretches("b_0")
    (b1,) = geo.corridor.stretches("b_1")
    (c0,) = geo.corridor.stretches("c_0")
    assert a0.lane == b1.lane == c0.lane == b0.lane + 1  # the new lane takes the index below
    lay = geo.layout
    mid_b = float(np.mean(b0.s))
    assert lay.centre(mid_b, b0.lane) < lay.centre(mid_b, b1.lane) - 3.0  # on the right: d < 0
    assert lay.lowest_lane(float(np.mean(a0.s))) == b1.lane
    # the added lane ends where b ends and the route needs lane b1 from it
    assert float(lay.route_end(mid_b, b0.lane)) == pytest.approx(b0.s[-1], abs=1.5)
    assert lay.changes_needed(mid_b, b0.lane) == 1
    assert lay.changes_needed(mid_b, b1.lane) == 0


def test_left_hand_lanes_are_ordered_by_geometry():
    net, geo = _geometry("lefthand")
    assert net.getEdge("e1").getLanes()[0].getShape() != net.getEdge("e1").getLanes()[1].getShape()
    (l0,) = geo.corridor.stretches("e1_0")
    (l1,) = geo.corridor.stretches("e1_1")
    s = float(np.mean(l0.s))
    # SUMO's lane 0 is the outer lane of a left-hand road: on the left of lane 1
    assert geo.layout.centre(s, l0.lane) > geo.layout.centre(s, l1.lane) + 3.0


def test_exit_route_needs_changes_toward_the_exit_from_any_lane():
    _, geo = _geometry("exit")
    lay = geo.layout
    (m1,) = geo.corridor.stretches("m1_1")
    s = float(np.mean(m1.s))
    lanes = range(int(lay.lowest_lane(s)), int(lay.highest_lane(s)) + 1)
    needed = [lay.changes_needed(s, k) for k in lanes]
    assert needed == sorted(needed, reverse=True)  # further left, more changes right
    assert min(needed) <= -2  # from the left lane: two changes to the exit lane


@pytest.mark.parametrize("step", [1.0, 40.0])  # [m] between calls: 40 m/s at 1 s SUMO steps
def test_projection_keeps_s_continuous_over_two_laps_of_a_ring(step):
    net = read_net(ROADS / "ring_two_laps/ring_two_laps.net.xml")
    route = ["in", "r0", "r1", "r2", "r3", "r0", "r1", "r2", "r3", "r0", "out"]
    geo = route_geometry(net, route)
    line, lay = geo.line, geo.layout
    # drive lane 0's centre along the whole route, ``step`` m between calls, as the ego
    # would at SUMO steps of 0.05 to 1 s
    s_true = np.arange(1.0, line.length - 1.0, step)
    x, y = line.to_cartesian(s_true, lay.centre(s_true, int(lay.lowest_lane(5.0))))
    track = FrenetTrack(line, net.getEdge("in").getLength() + 30.0)
    s_seen = np.array([track(float(a), float(b))[0] for a, b in zip(x, y, strict=True)])
    np.testing.assert_allclose(s_seen, s_true, atol=0.05)
    # plain (global) projection finds the other lap for much of it: the warm start matters
    s_global, _ = line.to_frenet(x, y)
    assert np.max(np.abs(s_global - s_true)) > 100.0


def test_the_ego_takes_its_sumo_vehicles_size_on_the_configured_axles():
    from sumo_apf.config import VehicleParams
    from sumo_apf.errors import InputError
    from sumo_apf.sumo.bridge import SumoVType, sized_like

    car = VehicleParams()
    truck = sized_like(car, SumoVType("truck", "passenger", 12.0, 2.5), "ego")
    assert (truck.length, truck.width) == (12.0, 2.5)
    assert (truck.lf, truck.lr) == (car.lf, car.lr)
    rear = truck.length - truck.front_overhang - car.lf - car.lr
    rear_car = car.length - car.front_overhang - car.lf - car.lr
    # the extra length is shared between the overhangs: the axles stay centred
    assert truck.front_overhang - car.front_overhang == pytest.approx(rear - rear_car)
    small = sized_like(car, SumoVType("mini", "passenger", 3.2, 1.6), "ego")
    assert small.front_overhang >= 0 and small.cg_to_front < small.length
    with pytest.raises(InputError, match="wheelbase"):
        sized_like(car, SumoVType("toy", "passenger", 2.5, 1.0), "ego")


def test_a_lane_that_appears_ahead_is_found_where_it_begins():
    from sumo_apf.geometry.lanes import LaneLayout, LaneSection

    layout = LaneLayout(
        [LaneSection(0.0, (3.5,)), LaneSection(200.0, (3.5, 3.5, 3.5), offsets=(0.0, 3.5, 7.0))]
    )
    got = layout.next_present(np.array([50.0, 250.0, 50.0, 50.0]), np.array([1, 1, 0, 5]))
    np.testing.assert_allclose(got, [200.0, 250.0, 50.0, 50.0])
    # a feeder joining lane 1 is placed at lane 1's centre where it begins, not lane 0's
    assert layout.centre(got[0], 1) == pytest.approx(3.5)


def test_a_route_is_driven_up_to_its_first_u_turn():
    """An edge followed by the one back between the same two junctions is a U-turn: the
    stack drives up to it (and gives the vehicle back to SUMO there). A loop round a
    block comes back to a junction without turning on the spot: it is driven whole."""
    net = read_net(ROADS / "grid_turns/grid_turns.net.xml")
    back = ("left1A1", "A1B1", "B1A1", "A1A0", "A0left0")
    assert before_u_turn(net, back) == (("left1A1", "A1B1"), "B1")
    block = ("left1A1", "A1B1", "B1B0", "B0A0", "A0A1", "A1left1")
    assert before_u_turn(net, block) == (block, "")
    assert before_u_turn(net, ("left1A1",)) == (("left1A1",), "")


def test_a_turn_tighter_than_the_car_is_cut_but_kept_on_sumos_lane():
    """The sharp_turn road's right turn (r ~ 3 m in its middle): the reference line bends
    within the car's steering there, cut up to a lane's width inside, but never further
    from SUMO's lanes than SUMO keeps a car on a lane (half the lane's and the car's
    widths: further out moveToXY takes it off the network, out of every driver's view)."""
    from sumo_apf.config import RoadParams, VehicleParams
    from sumo_apf.planning.road_speed import steerable_curvature

    net = read_net(ROADS / "sharp_turn/sharp_turn.net.xml")
    car = VehicleParams()
    bound = steerable_curvature(car, RoadParams())
    geo = route_geometry(net, ["WC", "CS"], max_curvature=bound, vehicle_width=car.width)
    s = np.arange(5.0, geo.line.length - 5.0, 0.25)
    assert np.max(np.abs(geo.line.curvature(s))) < 1.05 * bound
    (conn,) = [c for c in net.getEdge("WC").getLanes()[0].getOutgoing()
               if c.getTo().getID() == "CS"]  # fmt: skip
    lanes = [net.getEdge("WC").getLanes()[0], net.getLane(conn.getViaLaneID()),
             net.getEdge("CS").getLanes()[0]]  # fmt: skip
    pts = np.vstack([resample(np.asarray(ln.getShape()), 0.5)[0] for ln in lanes])
    _, off = geo.line.to_frenet(pts[:, 0], pts[:, 1])
    assert 0.5 < np.max(np.abs(off)) < 0.5 * (3.2 + car.width) - 0.25
