"""The driven vehicle keeps the route it was taken over with: SUMO's rerouting of it (its
rerouting device, a rerouter) is undone, so SUMO's links, and the drivers that give way
to it at junctions, are on the route it drives."""

import subprocess

import pytest

from sumo_apf.cosim import RunRequest, run

pytestmark = pytest.mark.sumo


def _grid_run(tmp_path):
    """A 3x3 netgenerate grid; the ego goes A0 -> A2 (north along the west side), with a
    rerouter on its second edge that sends every vehicle to C2 instead, and a rerouting
    device that re-plans its route every 2 s."""
    import sumolib

    net = tmp_path / "g.net.xml"
    subprocess.run([sumolib.checkBinary("netgenerate"), "--grid", "--grid.number", "3",
                    "--grid.length", "150", "--default.lanenumber", "1", "--no-turnarounds",
                    "-o", str(net)], check=True, capture_output=True)  # fmt: skip
    (tmp_path / "r.rou.xml").write_text(
        '<routes><vehicle id="ego" depart="0" departSpeed="10">'
        '<route edges="A0A1 A1A2"/></vehicle></routes>')  # fmt: skip
    (tmp_path / "rr.add.xml").write_text(
        '<additional><rerouter id="rr" edges="A1A2"><interval begin="0" end="1000">'
        '<destProbReroute id="B2C2"/></interval></rerouter></additional>')  # fmt: skip
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(
        '<configuration><input><net-file value="g.net.xml"/><route-files value="r.rou.xml"/>'
        '<additional-files value="rr.add.xml"/></input><time><step-length value="0.2"/>'
        '</time><routing><device.rerouting.probability value="1"/>'
        '<device.rerouting.period value="2"/></routing></configuration>')  # fmt: skip
    return run(RunRequest(sumocfg=cfg, out_dir=tmp_path / "out", ego_id="ego"))


def test_a_rerouted_ego_keeps_the_route_it_drives(tmp_path):
    summary = _grid_run(tmp_path)
    assert summary["route_edges"] == ["A0A1", "A1A2"]
    assert summary["status"] == "complete" and summary["route_completed"]
    # the rerouter's change (on entering A1A2), put back the same step
    assert summary["reroutes_undone"] == 1
    event = summary["reroute_events"][0]
    assert event["sumo_route"][-1] == "B2C2" and event["restored"]


class _FakeVehicle:
    """The vehicle domain of a TraCI API, for one vehicle with a rerouting device."""

    def __init__(self):
        self.params = {"has.rerouting.device": "true", "device.rerouting.period": "5.00"}

    def getParameter(self, vid, key):
        return self.params.get(key, "")

    def setParameter(self, vid, key, value):
        self.params[key] = value

    def getRoute(self, vid):
        return ("a", "b")

    def __getattr__(self, name):  # the speed / lane-change modes and the like
        return lambda *args: None


def test_the_rerouting_device_is_off_while_the_stack_drives_and_back_after():
    from types import SimpleNamespace

    import libsumo

    from sumo_apf.config import default_config
    from sumo_apf.sumo.bridge import SumoBridge

    veh = _FakeVehicle()
    api = SimpleNamespace(vehicle=veh, constants=libsumo.constants)
    bridge = SumoBridge(api, "ego", default_config().vehicle, 100.0)
    assert bridge.pin_route() == ("a", "b")
    assert veh.params["device.rerouting.period"] == "0"
    bridge.give_back()
    assert veh.params["device.rerouting.period"] == "5.00"
