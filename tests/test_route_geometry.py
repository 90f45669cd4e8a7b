"""Reference line from a SUMO route: several edges, internal lanes, changing lane counts."""

import subprocess
from pathlib import Path

import numpy as np
import pytest
import sumolib

from sumo_apf.errors import GeometryError
from sumo_apf.geometry.smoothing import resample
from sumo_apf.sumo.network import route_geometry


def _arc(cx, cy, r, a0, a1, n):
    a = np.linspace(a0, a1, n)
    return [(cx + r * np.cos(t), cy + r * np.sin(t)) for t in a]


@pytest.fixture(scope="module")
def net(tmp_path_factory):
    """Straight (2 lanes, 3.5 m) -> 270 deg left loop (3 lanes) -> straight (3 lanes, 3 m).

    SUMO spreads lanes to the right of an edge's shape; the shapes are offset so that the
    rightmost lanes line up across the junctions (lanes are added / narrowed on the left).
    """
    d = tmp_path_factory.mktemp("net")
    loop = _arc(300.0, 100.0, 95.875, -np.pi / 2, np.pi, 200)  # ends heading south
    nodes = {"a": (0.0, 0.0), "b": (300.0, 0.0), "c": (202.25, 100.0), "e": (202.25, -400.0)}
    (d / "n.nod.xml").write_text(
        "<nodes>"
        + "".join(
            f'<node id="{k}" x="{x}" y="{y}" type="priority"/>' for k, (x, y) in nodes.items()
        )
        + "</nodes>"
    )
    shape = " ".join(f"{x},{y}" for x, y in loop)
    (d / "n.edg.xml").write_text(
        "<edges>"
        '<edge id="e1" from="a" to="b" numLanes="2" width="3.5" speed="20"/>'
        f'<edge id="e2" from="b" to="c" numLanes="3" width="3.75" speed="20" shape="{shape}"/>'
        '<edge id="e3" from="c" to="e" numLanes="3" width="3.0" speed="20"/>'
        "</edges>"
    )
    out = d / "n.net.xml"
    subprocess.run(
        [sumolib.checkBinary("netconvert"), "-n", str(d / "n.nod.xml"), "-e", str(d / "n.edg.xml"),
         "-o", str(out), "--no-turnarounds", "true", "--offset.disable-normalization", "true"],
        check=True, capture_output=True,
    )  # fmt: skip
    return sumolib.net.readNet(str(out), withInternal=True)


def _lane_centre_error(geo, net, lane_id: str) -> np.ndarray:
    """[m] distance from each 1 m sample of a SUMO lane shape to the layout's centre of
    the lane it was mapped to, placed on the reference line."""
    (st,) = geo.corridor.stretches(lane_id)
    lane = net.getLane(lane_id)
    pts, arc = resample(np.asarray(lane.getShape()), 1.0)
    s = np.interp(arc * lane.getLength() / arc[-1], st.pos, st.s)
    x, y = geo.line.to_cartesian(s, geo.layout.centres(s)[:, st.lane])
    return np.hypot(x - pts[:, 0], y - pts[:, 1])


def test_lane_centres_follow_sumo_shapes_through_every_junction(net):
    geo = route_geometry(net, ["e1", "e2", "e3"])
    for eid in ("e1", "e2", "e3"):
        for lane in net.getEdge(eid).getLanes():
            # the layout is sectioned per metre: the last metre holds the junction's taper
            err = _lane_centre_error(geo, net, lane.getID())[:-1]
            assert np.max(err) < 0.05, lane.getID()
    line = geo.line
    s = np.linspace(0, line.length, 2000)
    heading = np.unwrap(line.heading(s))
    assert np.max(np.abs(np.diff(heading))) < 0.05  # smooth through every junction
    assert heading[-1] - heading[0] == pytest.approx(-np.pi / 2 + 2 * np.pi, abs=0.05)
    # the smoothing keeps a circular road's curvature (lane 0 of the loop, r = 95.875 + 1.875)
    (st,) = geo.corridor.stretches("e2_0")
    loop = np.linspace(st.s[0] + 40.0, st.s[-1] - 40.0, 300)
    np.testing.assert_allclose(line.curvature(loop), 1 / (95.875 + 9.375), rtol=0.035)


def test_lane_layout_follows_edges(net):
    geo = route_geometry(net, ["e1", "e2", "e3"])
    assert geo.edge_ids == ("e1", "e2", "e3")
    line, layout = geo.line, geo.layout
    s_mid = {eid: float(np.mean(geo.corridor.stretches(f"{eid}_0")[0].s)) for eid in geo.edge_ids}
    assert layout.lane_count(s_mid["e1"]) == 2
    assert layout.lane_count(s_mid["e2"]) == 3
    assert layout.lane_count(s_mid["e3"]) == 3
    np.testing.assert_allclose(layout.centres(s_mid["e2"]), [0.0, 3.75, 7.5], atol=0.01)
    # lane 2's SUMO shape sits at d = 7.5 along the loop
    lane2 = np.array(net.getEdge("e2").getLanes()[2].getShape())[20:-20]
    s2, d2 = line.to_frenet(lane2[:, 0], lane2[:, 1])
    np.testing.assert_allclose(d2, 7.5, atol=0.05)
    np.testing.assert_array_equal(layout.nearest_lane(s2, d2), 2)
    assert layout.right_edge(s_mid["e3"]) == pytest.approx(-1.5, abs=0.01)
    assert layout.speed_limit(s_mid["e2"], 1) == pytest.approx(20.0)


def test_unknown_edge_is_named(net):
    with pytest.raises(GeometryError, match="nope"):
        route_geometry(net, ["e1", "nope"])


def test_the_other_directions_lane_is_not_a_feeder_through_its_u_turn(tmp_path):
    """A two-way street a -> b -> c with a side road s -> b, turnarounds on (netconvert's
    default, and OpenStreetMap conversions'): the side road feeds the route at b, the
    oncoming lanes c -> b and b -> a do not. Through their U-turn connections they had
    been feeders, and an oncoming car was placed in the ego's lane (a phantom leader
    ahead of the junction, a car behind met head-on on a narrow street)."""
    nodes = {"a": (0.0, 0.0), "b": (200.0, 0.0), "c": (400.0, 0.0), "s": (200.0, -150.0)}
    (tmp_path / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="{k}" x="{x}" y="{y}" type="priority"/>' for k, (x, y) in nodes.items())
        + "</nodes>")  # fmt: skip
    edges = [("ab", "a", "b"), ("ba", "b", "a"), ("bc", "b", "c"), ("cb", "c", "b"),
             ("sb", "s", "b")]  # fmt: skip
    (tmp_path / "n.edg.xml").write_text("<edges>" + "".join(
        f'<edge id="{i}" from="{f}" to="{t}" numLanes="1" speed="13.9"/>' for i, f, t in edges)
        + "</edges>")  # fmt: skip
    out = tmp_path / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(out)],
                   check=True, capture_output=True)  # fmt: skip
    net = sumolib.net.readNet(str(out), withInternal=True)
    lanes = [lane for e in net.getEdges() for lane in e.getLanes()]
    assert any(c.getDirection() == "t" for lane in lanes for c in lane.getOutgoing())
    corridor = route_geometry(net, ["ab", "bc"]).corridor
    feeders = {i for i in corridor.lane_ids() if any(st.feeder for st in corridor.stretches(i))}
    assert "sb_0" in feeders
    assert not feeders & {"cb_0", "ba_0"}


def _two_way_street(tmp_path, lane_width: float) -> Path:
    """a -> b -> c (200 m each) and back, one lane each way of ``lane_width`` [m], spread
    to the right of the street's centre line (OSM's lanes=1 both ways at 1.6 m)."""
    nodes = {"a": (0.0, 0.0), "b": (200.0, 0.0), "c": (400.0, 0.0)}
    (tmp_path / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="{k}" x="{x}" y="{y}" type="priority"/>' for k, (x, y) in nodes.items())
        + "</nodes>")  # fmt: skip
    edges = [("ab", "a", "b"), ("ba", "b", "a"), ("bc", "b", "c"), ("cb", "c", "b")]
    (tmp_path / "n.edg.xml").write_text("<edges>" + "".join(
        f'<edge id="{i}" from="{f}" to="{t}" numLanes="1" speed="13.9" width="{lane_width}"/>'
        for i, f, t in edges) + "</edges>")  # fmt: skip
    out = tmp_path / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(out), "--no-turnarounds"],
                   check=True, capture_output=True)  # fmt: skip
    return out


@pytest.mark.parametrize("lane_width, shift", [(1.6, 1.85 + 0.1 - 1.6), (3.2, 0.0)])
def test_a_lane_too_close_to_its_oncoming_lane_keeps_away_from_it(tmp_path, lane_width, shift):
    """Lanes 1.6 m apart (a car is 1.85 m wide): the ego's lane centre moves right until a
    car as wide centred in the oncoming lane clears it by 0.1 m, along the whole street
    and through the junction; 3.2 m lanes stay where SUMO has them."""
    net = sumolib.net.readNet(str(_two_way_street(tmp_path, lane_width)), withInternal=True)
    plain = route_geometry(net, ["ab", "bc"])
    kept = route_geometry(net, ["ab", "bc"], vehicle_width=1.85)
    s = np.arange(5.0, 395.0, 1.0)
    moved = kept.layout.centres(s)[:, 0] - plain.layout.centres(s)[:, 0]
    np.testing.assert_allclose(moved, -shift, atol=1e-9)  # to the right: d < 0
    oncoming = np.asarray(net.getLane("cb_0").getShape())
    x, y = kept.line.to_cartesian(s, kept.layout.centres(s)[:, 0])
    gap = np.abs(np.interp(x, oncoming[::-1, 0], oncoming[::-1, 1]) - y)
    assert gap.min() >= 1.85 + 0.1 - 1e-6  # two 1.85 m cars, centred, 0.1 m apart


def test_a_turn_sumo_makes_only_through_turnarounds_is_a_u_turn(tmp_path):
    """A -> B then B -> C back beside it, C 8 m from A: netconvert connects the two only by
    a turnaround (dir "t"), though the second edge is not the first one's reverse. The
    route is driven up to B and handed to SUMO there; before, the reference line could
    not follow the turn and the car stood 8 m before it for good, the road behind it full."""
    from sumo_apf.sumo.network import before_u_turn

    (tmp_path / "n.nod.xml").write_text('<nodes><node id="A" x="0" y="0"/>'
                                        '<node id="B" x="300" y="0"/><node id="C" x="0" y="8"/>'
                                        "</nodes>")  # fmt: skip
    (tmp_path / "n.edg.xml").write_text(
        '<edges><edge id="in" from="A" to="B" numLanes="1"/>'
        '<edge id="back" from="B" to="C" numLanes="1"/></edges>'
    )
    out = tmp_path / "n.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(out)],
                   check=True, capture_output=True)  # fmt: skip
    net = sumolib.net.readNet(str(out), withInternal=True)
    links = net.getEdge("in").getConnections(net.getEdge("back"))
    assert [c.getDirection() for c in links] == ["t"]
    assert before_u_turn(net, ("in", "back")) == (("in",), "B")
