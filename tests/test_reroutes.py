"""The driven vehicle keeps the route it was taken over with: SUMO's rerouting of it (its
rerouting device, a rerouter) is undone, so SUMO's links, and the drivers that give way
to it at junctions, are on the route it drives."""

import subprocess

import pytest

from sumo_apf.cosim import RunRequest, run

pytestmark = pytest.mark.sumo


def _grid_run(tmp_path, route: str, destination: str):
    """A 3x3 netgenerate grid; the ego drives ``route`` from A0 north, with a rerouter on
    its second edge, A1A2, that sends every vehicle to the edge ``destination`` instead,
    and a rerouting device that re-plans its route every 2 s."""
    import sumolib

    net = tmp_path / "g.net.xml"
    subprocess.run([sumolib.checkBinary("netgenerate"), "--grid", "--grid.number", "3",
                    "--grid.length", "150", "--default.lanenumber", "1", "--no-turnarounds",
                    "-o", str(net)], check=True, capture_output=True)  # fmt: skip
    (tmp_path / "r.rou.xml").write_text(
        '<routes><vehicle id="ego" depart="0" departSpeed="10">'
        f'<route edges="{route}"/></vehicle></routes>')  # fmt: skip
    (tmp_path / "rr.add.xml").write_text(
        '<additional><rerouter id="rr" edges="A1A2"><interval begin="0" end="1000">'
        f'<destProbReroute id="{destination}"/></interval></rerouter></additional>')  # fmt: skip
    cfg = tmp_path / "c.sumocfg"
    cfg.write_text(
        '<configuration><input><net-file value="g.net.xml"/><route-files value="r.rou.xml"/>'
        '<additional-files value="rr.add.xml"/></input><time><step-length value="0.2"/>'
        '</time><routing><device.rerouting.probability value="1"/>'
        '<device.rerouting.period value="2"/></routing></configuration>')  # fmt: skip
    return run(RunRequest(sumocfg=cfg, out_dir=tmp_path / "out", ego_id="ego"))


def test_a_rerouted_ego_keeps_the_route_it_drives(tmp_path):
    """A0 -> A2 -> C2, sent to C1 on A1A2 (SUMO's way: A2 -> B2 -> B1 -> C1)."""
    summary = _grid_run(tmp_path, "A0A1 A1A2 A2B2 B2C2", "B1C1")
    assert summary["route_edges"] == ["A0A1", "A1A2", "A2B2", "B2C2"]
    assert summary["status"] == "complete" and summary["route_completed"]
    # the rerouter's change (on entering A1A2), put back the same step
    assert summary["reroutes_undone"] == 1
    event = summary["reroute_events"][0]
    assert event["sumo_route"][-2:] == ["B2B1", "B1C1"] and event["restored"]


def test_a_route_sumo_only_extends_is_the_same_route(tmp_path):
    """Racing's rerouters send cars round again at the end of their route: nothing the
    ego drives changes, nothing is undone."""
    summary = _grid_run(tmp_path, "A0A1 A1A2", "B2C2")
    assert summary["status"] == "complete" and summary["route_completed"]
    assert summary["reroutes_undone"] == 0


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


def test_the_rerouting_device_is_off_while_the_run_drives_and_back_after():
    from types import SimpleNamespace

    import libsumo

    from sumo_apf.config import default_config
    from sumo_apf.sumo.bridge import SumoBridge

    veh = _FakeVehicle()
    api = SimpleNamespace(vehicle=veh, constants=libsumo.constants)
    bridge = SumoBridge(api, "ego", default_config().vehicle, 100.0)
    bridge.pin_route()
    assert veh.params["device.rerouting.period"] == "0"
    bridge.unpin_route()
    assert veh.params["device.rerouting.period"] == "5.00"
