"""Where SUMO has a controlled vehicle is where its plant is (SUMO's own on-ramp merge).

What every other vehicle perceives of a controlled one is SUMO's position of it. SUMO's
ramp network: the on-ramp's acceleration lane gneE7_0 (y 51.63 m) ends at x 190.13 m
beside the main road's lane gneE7_1 (y 54.83 m); lane width 3.2 m.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sumo_apf.config import default_config
from sumo_apf.sumo.bridge import SumoBridge
from sumo_apf.sumo.network import read_net, route_geometry

libsumo = pytest.importorskip("libsumo")
sumo = pytest.importorskip("sumo")  # the eclipse-sumo wheel ships the game scenarios
GAME = Path(sumo.__file__).resolve().parent / "tools" / "game"
RAMP = GAME / "ramp.sumocfg"
ONRAMP = ["gneE15", "gneE17", "gneE18", "gneE13", "gneE14", "gneE7", "gneE8", "gneE11"]
OFFRAMP = ["gneE2", "offramp", "gneE4", "gneE16", "gneE18", "gneE9"]
pytestmark = pytest.mark.skipif(not RAMP.is_file(), reason="SUMO's ramp scenario not shipped")


@pytest.fixture
def probe():
    """A vehicle on the on-ramp route under our control, in an otherwise empty ramp."""
    libsumo.start(["sumo", "-n", str(GAME / "ramp/ramp.net.xml"), "--no-step-log",
                   "--no-warnings", "--step-length", "0.2"])  # fmt: skip
    try:
        libsumo.route.add("onramp", ONRAMP)
        libsumo.vehicle.add("p", "onramp", departPos="10")
        libsumo.simulationStep()
        bridge = SumoBridge(libsumo, "p", default_config().vehicle, 100.0)
        bridge.take_control()
        yield bridge
    finally:
        libsumo.close()


def test_sumo_has_the_vehicle_exactly_where_the_plant_is_through_a_merge(probe):
    """A lane change from the acceleration lane onto the main road at 10 m/s: SUMO's
    front bumper is the plant's to 1 cm on every step (no snap onto a lane's centre
    line, which jumped a lane width mid-change), and SUMO keeps it on a lane."""
    x = np.arange(100.0, 170.0, 2.0)  # [m] 10 m/s at 0.2 s steps
    f = np.clip((x - 110.0) / 50.0, 0.0, 1.0)
    y = 51.63 + 3.2 * f * f * (3.0 - 2.0 * f)  # smoothstep from lane 0 to lane 1 centre
    yaw = np.arctan2(np.gradient(y, x), 1.0)
    lanes = []
    for xi, yi, psi in zip(x, y, yaw, strict=True):
        probe.write_ego(xi, yi, psi, 10.0)
        libsumo.simulationStep()
        want = probe.front_bumper(xi, yi, psi)
        got = libsumo.vehicle.getPosition("p")
        assert math.dist(got, want) < 0.01, (xi, yi, got, want)
        lanes.append(libsumo.vehicle.getLaneID("p"))
    assert lanes[0] == "gneE7_0" and lanes[-1] == "gneE7_1"
    assert all(lanes)


def test_a_front_bumper_past_the_end_of_the_acceleration_lane_stays_on_a_lane(probe):
    """Off the road (past the end of gneE7_0, not yet over the main road's lane) an exact
    placement takes the vehicle off every lane (out of everyone's view, its own context
    subscription empty); the fallback maps it onto a lane of its route."""
    cg_x = 192.5 - probe.vehicle.cg_to_front  # front bumper 2.4 m past the lane's end
    probe.write_ego(cg_x, 51.8, 0.0, 5.0, exact=True)
    libsumo.simulationStep()
    assert libsumo.vehicle.getLaneID("p") == ""  # what the fallback is for
    probe.write_ego(cg_x, 51.8, 0.0, 5.0, exact=False)
    libsumo.simulationStep()
    assert libsumo.vehicle.getLaneID("p") != ""


def test_a_vehicle_crossing_the_junction_from_a_feeder_stays_in_view():
    """The off-ramp's route joins gneE18 at gneJ14, where the on-ramp's gneE17 feeds the
    same lane through the junction lane :gneJ14_0_0. A vehicle on that junction lane is
    a feeder placed where it enters (s just before gneE18's start), not on another road."""
    net = read_net(GAME / "ramp/ramp.net.xml")
    corridor = route_geometry(net, OFFRAMP).corridor
    entry = corridor.stretches("gneE18_0")[0].s[0]
    via = net.getLane(":gneJ14_0_0").getLength()
    s, lane, feeder = corridor.locate(
        ["gneE17_0", ":gneJ14_0_0", ":gneJ14_0_0"], np.array([24.0, 0.0, via]), entry
    )
    assert list(lane) == [0, 0, 0] and feeder.all()
    np.testing.assert_allclose(s[1:], [entry - via, entry], atol=0.01)
    assert s[0] < s[1]
