"""The lanes with right of way over a link, from SUMO's junction logic (sumo/junctions.py)."""

import subprocess
from pathlib import Path

import numpy as np
import pytest

from sumo_apf.perception import Detections
from sumo_apf.sumo.junctions import JunctionFoes, _foe_vehicles
from sumo_apf.sumo.network import read_net

CROSS = Path(__file__).parent / "data" / "roads" / "priority_cross"
pytestmark = pytest.mark.sumo


@pytest.fixture
def api():
    import libsumo
    import sumolib

    libsumo.start([sumolib.checkBinary("sumo"), "-c", str(CROSS / "priority_cross.sumocfg"),
                   "--no-step-log", "true"])  # fmt: skip
    yield libsumo
    libsumo.close()


def test_the_minor_links_foe_is_the_major_road_measured_to_its_stop_line(api):
    net = read_net(CROSS / "priority_cross.net.xml")
    junctions = JunctionFoes(net)
    (foe,) = junctions.foes(api, "WC_0", "CE_0", ":C_1_0")  # the minor road's straight link
    assert foe.lane == "SC_0" and not foe.signalised
    assert junctions.foes(api, "SC_0", "CN_0", ":C_0_0") == ()  # the major road has none
    sc = net.getLane("SC_0").getLength()
    assert foe.approach == {"SC_0": pytest.approx(sc)}  # nothing feeds SC
    assert foe.box == {":C_0_0": 0.0}
    assert foe.crossing == pytest.approx(net.getLane(":C_0_0").getLength())
    # a car 100 m before the major road's line and one in its box, 2 m in: distances of
    # their fronts to the line; a car on the minor road is nobody's foe
    z = np.zeros(3)  # lane_pos: the footprint centres
    det = Detections(ids=("a", "b", "c"), x=z, y=z, yaw=z, speed=np.full(3, 10.0), accel=z,
                     length=np.full(3, 4.6), width=np.full(3, 1.8),
                     lane_ids=("SC_0", ":C_0_0", "WC_0"),
                     lane_pos=np.array([sc - 100.0 - 2.3, -0.3, 50.0]))  # fmt: skip
    ids, dist, speed, crossing, length = _foe_vehicles([foe], det)
    assert ids == ["a", "b"]
    np.testing.assert_allclose(dist, [100.0, -2.0])


def test_right_before_left_gives_the_lane_from_the_right_priority(tmp_path):
    """A netgenerate grid of right-before-left junctions: going east through B1, the ego
    gives way to the road from its right (northbound, from B0), not to the one from its
    left (southbound, from B2)."""
    import libsumo
    import sumolib

    net_file = tmp_path / "rbl.net.xml"
    subprocess.run([sumolib.checkBinary("netgenerate"), "--grid", "--grid.number", "3",
                    "--default-junction-type", "right_before_left", "--default.lanenumber",
                    "1", "--no-turnarounds", "-o", str(net_file)],
                   check=True, capture_output=True)  # fmt: skip
    libsumo.start([sumolib.checkBinary("sumo"), "-n", str(net_file), "--no-step-log", "true"])
    try:
        foes = JunctionFoes(read_net(net_file)).foes(libsumo, "A1B1_0", "B1C1_0", ":B1_10_0")
    finally:
        libsumo.close()
    lanes = {f.lane for f in foes}
    assert "B0B1_0" in lanes and "B2B1_0" not in lanes


@pytest.mark.parametrize("speed", [27.8, 13.9])
def test_a_fast_merge_is_no_line_to_give_way_at_a_turn_into_a_road_is(tmp_path, speed):
    """Two roads joining into one lane, the minor one without right of way: SUMO lists the
    major road as a foe of the minor link. Driven fast (a motorway merge), its cars are
    feeders to follow in the ego's lane, no box to wait before; at 50 km/h (a turn into
    a road) they are foes to give way to."""
    import libsumo
    import sumolib

    (tmp_path / "m.nod.xml").write_text(
        '<nodes><node id="A" x="-200" y="-30"/><node id="B" x="-200" y="30"/>'
        '<node id="M" x="0" y="0" type="priority"/><node id="E" x="200" y="0"/></nodes>'
    )
    (tmp_path / "m.edg.xml").write_text(
        f'<edges><edge id="AM" from="A" to="M" priority="1" speed="{speed}"/>'
        f'<edge id="BM" from="B" to="M" priority="3" speed="{speed}"/>'
        f'<edge id="ME" from="M" to="E" speed="{speed}"/></edges>'
    )
    net_file = tmp_path / "m.net.xml"
    subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(tmp_path / "m.nod.xml"),
                    "-e", str(tmp_path / "m.edg.xml"), "-o", str(net_file)],
                   check=True, capture_output=True)  # fmt: skip
    net = read_net(net_file)
    (conn,) = net.getLane("AM_0").getOutgoing()
    libsumo.start([sumolib.checkBinary("sumo"), "-n", str(net_file), "--no-step-log", "true"])
    try:
        assert libsumo.lane.getFoes("AM_0", "ME_0") == ("BM_0",)
        foes = JunctionFoes(net).foes(libsumo, "AM_0", "ME_0", conn.getViaLaneID())
    finally:
        libsumo.close()
    assert [f.lane for f in foes] == ([] if speed > 20 else ["BM_0"])
