"""The bundled road networks (networks/*) and the script that builds them.

Geometry is checked on the lane shapes SUMO actually uses: lane width and count,
lane offsets from the road centre, point spacing, heading continuity along the
whole route (normal lanes chained through the junction-internal lanes), the
radius and sweep of the curves; then the routes/config files, a short SUMO run
showing background traffic never blocks a 70 km/h ego in the right lane, and a
rebuild that must reproduce the committed files.
"""

from __future__ import annotations

import functools
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import sumolib

REPO = Path(__file__).resolve().parent.parent
NET_DIR = REPO / "networks"
BUILD_SCRIPT = REPO / "tools" / "build_networks.py"
NAMES = ("straight", "curve", "s_curve")

LANE_WIDTH = 4.0  # [m]
SPEED_LIMIT = 27.78  # [m/s]
EGO_SPEED = 19.44  # [m/s]
# [m] how far a segment may stray from the arc it stands for: h dtheta / 8 for a
# segment of length h next to a heading change dtheta (1 m on R = 350 m: 0.36 mm)
MAX_CHORD_ERROR = 1e-3
MAX_HEADING_JUMP = 2.0  # [deg] between consecutive shape segments
# Consecutive points closer than this are duplicates: a lane ends where the next
# internal lane starts, and at a straight junction the internal lane is written
# as two equal points (length 0.1 m in SUMO, zero in its shape).
MIN_SEGMENT = 0.01  # [m]


@functools.cache
def net(name: str, folder: Path = NET_DIR) -> sumolib.net.Net:
    return sumolib.net.readNet(str(folder / f"{name}.net.xml"), withInternal=True)


def normal_edges(n: sumolib.net.Net) -> list:
    return [e for e in n.getEdges() if e.getFunction() == ""]


def route_edge_ids(name: str) -> list[str]:
    root = ET.parse(NET_DIR / f"{name}.rou.xml").getroot()
    return root.find("route[@id='main']").get("edges").split()


def lane_chain(name: str, index: int) -> list:
    """Lane `index` of every route edge, with the internal lanes between them."""
    n = net(name)
    edges = [n.getEdge(e) for e in route_edge_ids(name)]
    chain = []
    for edge, nxt in zip(edges, edges[1:] + [None], strict=True):
        lane = edge.getLane(index)
        chain.append(lane)
        if nxt is None:
            break
        (conn,) = [c for c in lane.getOutgoing() if c.getTo() is nxt]
        chain.append(n.getLane(conn.getViaLaneID()))
    return chain


def chain_points(lanes: list) -> np.ndarray:
    """Concatenated shapes with (near-)duplicate points removed."""
    pts = np.vstack([np.asarray(lane.getShape()) for lane in lanes])
    keep = np.r_[True, np.linalg.norm(np.diff(pts, axis=0), axis=1) >= MIN_SEGMENT]
    return pts[keep]


def headings(pts: np.ndarray) -> np.ndarray:
    d = np.diff(pts, axis=0)
    return np.unwrap(np.arctan2(d[:, 1], d[:, 0]))


def max_chord_error(pts: np.ndarray) -> float:
    """[m] the largest h dtheta / 8 over the segments beside each heading change: a
    straight may be one long segment, a bend needs short ones."""
    h = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    turn = np.abs(np.diff(headings(pts)))
    return float(np.max(np.maximum(h[:-1], h[1:]) * turn) / 8.0) if len(turn) else 0.0


def max_heading_jump_deg(pts: np.ndarray) -> float:
    return float(np.degrees(np.max(np.abs(np.diff(headings(pts))))))


def resample(pts: np.ndarray, step: float = 1.0) -> np.ndarray:
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))]
    t = np.arange(0.0, s[-1], step)
    return np.c_[np.interp(t, s, pts[:, 0]), np.interp(t, s, pts[:, 1])]


def three_point_curvature(pts: np.ndarray, k: int = 10) -> np.ndarray:
    """Signed curvature (left > 0) of circles through points i-k, i, i+k."""
    a, b, c = pts[: -2 * k], pts[k:-k], pts[2 * k :]
    ab, bc, ac = b - a, c - b, c - a
    cross = ab[:, 0] * ac[:, 1] - ab[:, 1] * ac[:, 0]
    norms = np.linalg.norm(ab, axis=1) * np.linalg.norm(bc, axis=1) * np.linalg.norm(ac, axis=1)
    return 2.0 * cross / norms


def arcs(pts: np.ndarray, max_radius: float) -> list[tuple[int, float]]:
    """(turn sign, heading change in deg) of every run with radius <= max_radius."""
    pts = resample(pts)
    k = 10
    kappa = three_point_curvature(pts, k)
    heading = headings(pts)
    found = []
    for sign in (1, -1):
        tight = np.r_[False, sign * kappa >= 1.0 / max_radius, False]
        edges = np.flatnonzero(np.diff(tight.astype(int)))
        for start, stop in zip(edges[::2], edges[1::2], strict=True):
            # kappa[i] belongs to point i + k; headings[j] to segment j -> j+1.
            turn = heading[stop - 1 + k] - heading[start + k]
            found.append((sign, float(np.degrees(turn))))
    return found


def lateral_offsets(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Signed distance (left > 0) of each point from the nearest polyline segment."""
    a, b = polyline[:-1], polyline[1:]
    d = b - a
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip(np.einsum("psk,sk->ps", rel, d) / np.einsum("sk,sk->s", d, d), 0.0, 1.0)
    foot = a[None] + t[..., None] * d[None]
    dist = np.linalg.norm(points[:, None, :] - foot, axis=2)
    nearest = np.argmin(dist, axis=1)
    rows = np.arange(len(points))
    cross = d[nearest, 0] * rel[rows, nearest, 1] - d[nearest, 1] * rel[rows, nearest, 0]
    return np.sign(cross) * dist[rows, nearest]


# ----------------------------------------------------------------------------
# Lanes and shapes


@pytest.mark.parametrize("name", NAMES)
def test_files_exist(name):
    for suffix in (".net.xml", ".rou.xml", ".sumocfg"):
        assert (NET_DIR / f"{name}{suffix}").is_file()


@pytest.mark.parametrize("name", NAMES)
def test_two_lanes_of_4m_at_the_speed_limit(name):
    for edge in normal_edges(net(name)):
        assert edge.getLaneNumber() == 2, edge.getID()
        for lane in edge.getLanes():
            assert lane.getWidth() == pytest.approx(LANE_WIDTH), lane.getID()
            assert lane.getSpeed() == pytest.approx(SPEED_LIMIT, abs=0.01), lane.getID()


@pytest.mark.parametrize("name", NAMES)
def test_lane_0_is_right_of_centre_and_lane_1_left(name):
    for edge in normal_edges(net(name)):
        centre = np.asarray(edge.getShape())
        for index, expected in ((0, -LANE_WIDTH / 2), (1, LANE_WIDTH / 2)):
            offsets = lateral_offsets(np.asarray(edge.getLane(index).getShape()), centre)
            np.testing.assert_allclose(offsets, expected, atol=1e-3, err_msg=edge.getID())


@pytest.mark.parametrize("name", NAMES)
def test_shape_points_dense_where_lanes_bend_and_no_kinks_in_lanes(name):
    for edge in net(name).getEdges():
        for lane in edge.getLanes():
            pts = chain_points([lane])
            assert max_chord_error(pts) <= MAX_CHORD_ERROR, lane.getID()
            if len(pts) > 2:
                assert max_heading_jump_deg(pts) <= MAX_HEADING_JUMP, lane.getID()


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("index", [0, 1])
def test_heading_continuous_along_route_through_junctions(name, index):
    chain = lane_chain(name, index)
    assert any(lane.getEdge().getFunction() == "internal" for lane in chain)
    pts = chain_points(chain)
    assert max_chord_error(pts) <= MAX_CHORD_ERROR
    assert max_heading_jump_deg(pts) <= MAX_HEADING_JUMP


@pytest.mark.parametrize("name", NAMES)
def test_route_covers_all_edges_joined_by_straight_lane_keeping_internal_lanes(name):
    n = net(name)
    route = route_edge_ids(name)
    assert sorted(route) == sorted(e.getID() for e in normal_edges(n))
    assert 3 <= len(route) <= 7
    for edge_id, next_id in zip(route, route[1:], strict=False):
        assert n.getEdge(edge_id).getToNode().getType() == "priority"
        conns = n.getEdge(edge_id).getOutgoing()[n.getEdge(next_id)]
        assert sorted((c.getFromLane().getIndex(), c.getToLane().getIndex()) for c in conns) == [
            (0, 0),
            (1, 1),
        ]
        for c in conns:
            assert c.getDirection() == "s"
            via = n.getLane(c.getViaLaneID())
            assert via.getLength() < 1.0  # short: a junction, not a road piece
            shape = np.asarray(via.getShape())
            # Internal lane starts where the incoming lane ends and ends where the
            # outgoing lane starts.
            assert np.allclose(shape[0], c.getFromLane().getShape()[-1], atol=1e-3)
            assert np.allclose(shape[-1], c.getToLane().getShape()[0], atol=1e-3)
    # Nothing else: no turnarounds, no links from the last edge.
    all_conns = [c for e in normal_edges(n) for cs in e.getOutgoing().values() for c in cs]
    assert len(all_conns) == 2 * (len(route) - 1)


@pytest.mark.parametrize("name", NAMES)
def test_coordinates_positive(name):
    xmin, ymin, _, _ = net(name).getBoundary()
    assert xmin > 0 and ymin > 0


# ----------------------------------------------------------------------------
# Road layouts


def route_length(name: str) -> float:
    return sum(lane.getLength() for lane in lane_chain(name, 0))


def test_straight_is_straight_and_long():
    assert route_length("straight") >= 2500.0
    pts = chain_points(lane_chain("straight", 0))
    assert np.ptp(headings(pts)) < 1e-3
    assert arcs(pts, max_radius=10_000.0) == []


@pytest.mark.parametrize("index", [0, 1])
def test_curve_has_a_tight_arc_of_at_least_90_degrees(index):
    assert route_length("curve") >= 2000.0
    found = arcs(chain_points(lane_chain("curve", index)), max_radius=400.0)
    assert len(found) == 1
    sign, turn = found[0]
    assert sign == 1 and turn >= 90.0  # a left turn (lane 0 is the outer lane)


@pytest.mark.parametrize("index", [0, 1])
def test_s_curve_has_a_left_then_a_right_arc_of_at_most_300m(index):
    assert route_length("s_curve") >= 2000.0
    found = arcs(chain_points(lane_chain("s_curve", index)), max_radius=300.0)
    assert sorted(sign for sign, _ in found) == [-1, 1]
    for sign, turn in found:
        assert sign * turn >= 45.0


# ----------------------------------------------------------------------------
# Routes and configuration


@pytest.mark.parametrize("name", NAMES)
def test_routes_hold_the_ego_and_background_flows(name):
    root = ET.parse(NET_DIR / f"{name}.rou.xml").getroot()
    ego_type = root.find("vType[@id='ego_type']")
    assert {k: ego_type.get(k) for k in ("length", "width", "minGap", "vClass")} == {
        "length": "4.85",
        "width": "1.85",
        "minGap": "2.0",
        "vClass": "passenger",
    }
    assert float(ego_type.get("maxSpeed")) == 40.0
    ego = root.find("vehicle[@id='ego']")
    assert ego.get("type") == "ego_type" and ego.get("route") == "main"
    assert ego.get("depart") == "0" and ego.get("departLane") == "0"
    assert float(ego.get("departSpeed")) == pytest.approx(EGO_SPEED)
    flows = root.findall("flow")
    assert flows
    for flow in flows:
        assert float(flow.get("end")) <= 300.0
        vtype = root.find(f"vType[@id='{flow.get('type')}']")
        assert vtype.get("carFollowModel") == "Krauss" and float(vtype.get("sigma")) == 0.5


@pytest.mark.parametrize("name", NAMES)
def test_sumocfg_names_existing_files_and_runs_long_enough(name):
    cfg = NET_DIR / f"{name}.sumocfg"
    root = ET.parse(cfg).getroot()
    for key in ("net-file", "route-files"):
        assert (cfg.parent / root.find(f"input/{key}").get("value")).is_file()
    assert float(root.find("time/step-length").get("value")) == 0.05
    assert float(root.find("time/begin").get("value")) == 0.0
    assert float(root.find("time/end").get("value")) >= route_length(name) / EGO_SPEED + 20.0


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("seed", [23423, 1, 2])
def test_background_traffic_never_blocks_a_70kmh_ego_in_lane_0(name, seed):
    """SUMO drives the ego (no lane changes): it must never meet a slower leader."""
    libsumo = pytest.importorskip("libsumo")
    cfg = NET_DIR / f"{name}.sumocfg"
    libsumo.start(["sumo", "-c", str(cfg), "--seed", str(seed), "--no-step-log", "--no-warnings"])
    try:
        libsumo.simulationStep()
        libsumo.vehicle.setLaneChangeMode("ego", 0)
        n_background = 0
        while "ego" in libsumo.vehicle.getIDList():
            speed = libsumo.vehicle.getSpeed("ego")
            assert libsumo.vehicle.getLaneIndex("ego") == 0
            assert speed >= EGO_SPEED - 0.01, (
                f"ego slowed to {speed} at t={libsumo.simulation.getTime()}"
            )
            leader = libsumo.vehicle.getLeader("ego", 150.0)
            if leader and leader[0]:
                assert libsumo.vehicle.getSpeed(leader[0]) >= speed, leader
            n_background = max(n_background, libsumo.vehicle.getIDCount() - 1)
            libsumo.simulationStep()
        assert libsumo.simulation.getTime() < libsumo.simulation.getEndTime()
        assert n_background >= 3  # there was traffic to meet
    finally:
        libsumo.close()


# ----------------------------------------------------------------------------
# Reproducibility


def test_rebuild_reproduces_the_committed_networks(tmp_path):
    subprocess.run([sys.executable, str(BUILD_SCRIPT), "--out", str(tmp_path)], check=True)
    for name in NAMES:
        old, new = net(name), net(name, tmp_path)
        assert sorted(e.getID() for e in old.getEdges()) == sorted(
            e.getID() for e in new.getEdges()
        )
        for edge in old.getEdges():
            other = new.getEdge(edge.getID())
            assert edge.getLaneNumber() == other.getLaneNumber()
            for lane, other_lane in zip(edge.getLanes(), other.getLanes(), strict=True):
                assert lane.getID() == other_lane.getID()
                assert lane.getWidth() == other_lane.getWidth()
                assert lane.getLength() == pytest.approx(other_lane.getLength(), abs=1e-6)
                np.testing.assert_allclose(
                    lane.getShape(), other_lane.getShape(), rtol=0, atol=1e-6
                )
        for suffix in (".rou.xml", ".sumocfg"):
            assert (tmp_path / f"{name}{suffix}").read_text() == (
                NET_DIR / f"{name}{suffix}"
            ).read_text()


def test_a_network_is_read_once_per_file_version(tmp_path):
    """sumolib's graph is cyclic garbage once dropped: runs on one file share one read."""
    from sumo_apf.sumo.network import read_net

    path = tmp_path / "n.net.xml"
    path.write_bytes((Path(__file__).parents[1] / "networks" / "straight.net.xml").read_bytes())
    first = read_net(path)
    assert read_net(path) is first
    path.write_bytes(path.read_bytes() + b"\n")  # a new version of the file is read anew
    assert read_net(path) is not first
