"""Obstacle prediction (issue 16 point 4): the predictor against analytic motion, its
use in the strategy, scripted lane changes, and the ego reacting earlier in SUMO."""

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_apf.config import default_config, with_overrides
from sumo_apf.errors import ConfigError, InputError
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import EgoObservation, Neighbours
from sumo_apf.planning.strategy import ApfPlanner
from sumo_apf.prediction import meeting_time, predict
from sumo_apf.scenario import load_scenario, write_sumo_files

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_scenarios import GOOD, _write, gap_to, run_scenario  # noqa: E402

LINE = ReferenceLine(np.array([[0.0, 0.0], [2000.0, 0.0]]))
LAYOUT = LaneLayout([LaneSection(0.0, (4.0, 4.0))])  # lane 0 centre d = 0, lane 1 d = 4
T = np.linspace(0.0, 4.0, 41)
V = 70 / 3.6


def cars(*rows):
    """rows: (id, s, d, lane, speed, accel, yaw)."""
    ids, s, d, lane, speed, accel, yaw = zip(*rows, strict=True)
    n = len(rows)
    s, d = np.array(s, float), np.array(d, float)
    return Neighbours(tuple(ids), s, d, np.array(yaw, float), np.array(speed, float),
                      np.array(accel, float), np.full(n, 4.6), np.full(n, 1.8), s, d,
                      np.array(lane))  # fmt: skip


# -- the predictor ---------------------------------------------------------------------


def test_none_is_static():
    p = predict(cars(("a", 100.0, 0.3, 0, 20.0, -2.0, 0.1)), T, "none", LINE, LAYOUT)
    assert np.all(p.s == 100.0) and np.all(p.d == 0.3) and np.all(p.v == 20.0)


def test_cv_moves_at_speed_and_lateral_rate():
    yaw = 0.05
    p = predict(cars(("a", 100.0, 0.0, 0, 20.0, -2.0, yaw)), T, "cv", LINE, LAYOUT)
    np.testing.assert_allclose(p.s[0], 100.0 + 20.0 * T)
    np.testing.assert_allclose(p.d[0], 20.0 * math.sin(yaw) * T)
    np.testing.assert_allclose(p.v[0], 20.0)


@pytest.mark.parametrize("mode", ["cv", "ca", "lane"])
def test_a_car_keeping_its_lane_where_the_lanes_move_against_the_line_stays_in_it(mode):
    """Three 3.2 m lanes drift right at 0.03 m/m up to s = 100 m (the reference line
    moving over to another lane, as along an acceleration lane), then run parallel to
    it. A car in lane 2 at 90 m, heading along its lane at 25 m/s, has d' = -0.75 m/s
    but changes no lane: it is predicted in lane 2, on its centre (extrapolating d'
    put it in lane 1 after 2.6 s)."""
    sections = [LaneSection(float(k), (3.2, 3.2, 3.2),
                            offsets=tuple(3.2 * i - 0.03 * min(k, 100) for i in range(3)))
                for k in range(0, 300)]  # fmt: skip
    layout = LaneLayout(sections)
    d0 = 6.4 - 0.03 * 90
    car = cars(("a", 90.0, d0, 2, 25.0, 0.0, math.atan(-0.03)))
    p = predict(car, T, mode, LINE, layout)
    assert np.all(p.lane[0] == 2)
    centre = np.asarray(layout.centre(p.s[0], 2))
    np.testing.assert_allclose(p.d[0], centre, atol=0.02)


def test_ca_brakes_to_rest_and_stays():
    p = predict(cars(("a", 100.0, 0.0, 0, 6.0, -3.0, 0.0)), T, "ca", LINE, LAYOUT)
    t = np.minimum(T, 2.0)  # stops at 2 s, 6 m on
    np.testing.assert_allclose(p.s[0], 100.0 + 6.0 * t - 1.5 * t * t)
    np.testing.assert_allclose(p.v[0], np.maximum(6.0 - 3.0 * T, 0.0))
    assert p.s[0, -1] == pytest.approx(106.0)


def test_lane_relaxes_into_the_lane_it_moves_into():
    rate = 1.0  # [m/s] towards lane 1 (d = 4), from d = 1
    yaw = math.asin(rate / 20.0)
    p = predict(cars(("a", 100.0, 1.0, 0, 20.0, 0.0, yaw)), T, "lane", LINE, LAYOUT)
    tau = 3.0 / rate  # initial rate = its lateral rate
    np.testing.assert_allclose(p.d[0], 4.0 - 3.0 * np.exp(-T / tau))
    np.testing.assert_allclose(p.s[0], 100.0 + 20.0 * T)
    assert p.lane[0, 0] == 0 and p.lane[0, -1] == 1


def test_lane_returns_a_drifting_car_to_its_centre():
    p = predict(cars(("a", 100.0, 0.5, 0, 20.0, 0.0, 0.0)), T, "lane", LINE, LAYOUT)
    np.testing.assert_allclose(p.d[0], 0.5 * np.exp(-T / 1.0))
    assert np.all(p.lane[0] == 0)


def test_meeting_time():
    assert meeting_time(40.0, 20.0, 10.0, 0.0, "none", 3.0) == 0.0
    assert meeting_time(20.0, 20.0, 10.0, 0.0, "cv", 5.0) == pytest.approx(2.0)  # 20/(20-10)
    assert meeting_time(40.0, 20.0, 25.0, 0.0, "cv", 3.0) == 3.0  # never met: horizon
    # ca: 20 t = 10 + 10 t - t^2  ->  t^2 + 10 t - 10 = 0
    assert meeting_time(10.0, 20.0, 10.0, -2.0, "ca", 5.0) == pytest.approx(-5 + math.sqrt(35))


# -- configuration and the strategy ---------------------------------------------------


def test_prediction_key_is_validated():
    assert default_config().planner.prediction == "none"
    with pytest.raises(ConfigError, match="planner.prediction = 'kalman': expected"):
        with_overrides(default_config(), {"planner.prediction": "kalman"})


def _planner(mode):
    cfg = with_overrides(default_config(), {"planner.prediction": mode})
    return ApfPlanner(cfg, LINE, LAYOUT)


def _ego():
    return EgoObservation(0.0, 100.0, 0.0, 0.0, V, 0.0, 100.0, 0.0, 0)


def test_a_cut_in_car_is_a_leader_only_with_prediction():
    rate = -1.2  # [m/s] towards lane 0
    cut = cars(("cut", 140.0, 3.2, 1, 14.0, 0.0, math.asin(rate / 14.0)))
    for mode, expected in (("none", None), ("lane", "cut"), ("cv", "cut")):
        p = _planner(mode)
        ref = p.plan(_ego(), cut)
        leader = p.leader(_ego(), cut, 0)
        assert (leader.id if leader else None) == expected, mode
        assert (ref.target_id == "cut") == (expected is not None), mode


def test_a_braking_leader_is_a_target_earlier_with_ca():
    braking = cars(("lead", 140.0, 0.0, 0, V - 0.5, -1.0, 0.0))  # 0.5 m/s slower: no TO yet
    assert _planner("none").plan(_ego(), braking).mode == "keep"
    assert _planner("ca").plan(_ego(), braking).mode == "change"


def test_gdm_places_the_to_where_the_ego_meets_it():
    slow = cars(("to", 160.0, 0.0, 0, 10.0, 0.0, 0.0))
    p = _planner("cv")
    p.predicted = p._predict(slow)
    leader = p.leader(_ego(), slow, 0)
    s, d, v = p._to_position(_ego(), slow, leader)
    t = min(leader.gap / (V - 10.0), 3.0)
    assert s == pytest.approx(160.0 + 10.0 * t, abs=1e-6) and d == 0.0 and v == 10.0
    p = _planner("none")
    p.predicted = p._predict(slow)
    assert p._to_position(_ego(), slow, leader)[0] == 160.0


# -- scripted lane changes --------------------------------------------------------------

LANE_CHANGE = "speed_kmh = 20.0\n[[obstacles.lane_changes]]\nat = 2.0\nto_lane = 1\nduration = 3.0"


def test_lane_changes_are_read_and_set_sumos_duration(tmp_path):
    sc = load_scenario(_write(tmp_path, GOOD.replace("speed_kmh = 20.0", LANE_CHANGE)))
    (c,) = sc.obstacles[0].lane_changes
    assert (c.at, c.to_lane, c.duration) == (2.0, 1, 3.0)
    cfg = write_sumo_files(sc, tmp_path / "out").read_text()
    assert '<lanechange.duration value="3.0"' in cfg


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (("to_lane = 1", "to_lane = 1\nfoo = 2"), "unknown key 'foo' in [obstacles[0].lane_ch"),
        (("to_lane = 1", "to_lane = 1.5"), "obstacles[0].lane_changes[0].to_lane = 1.5: expected"),
        (("to_lane = 1\n", ""), "[obstacles[0].lane_changes[0]] needs 'to_lane'"),
        (("duration = 3.0", "duration = -1.0"), "obstacles[0].lane_changes[0].duration = -1.0"),
        (("to_lane = 1", "to_lane = -1"), "lane_changes[0].to_lane = -1: expected a lane >= 0"),
        (("to_lane = 1", "to_lane = 4"), "lane 4 does not exist"),
    ],
)  # fmt: skip
def test_bad_lane_changes_are_named_in_one_line(tmp_path, edit, message):
    path = _write(tmp_path, GOOD.replace("speed_kmh = 20.0", LANE_CHANGE).replace(*edit, 1))
    with pytest.raises(InputError) as err:
        write_sumo_files(load_scenario(path), tmp_path / "out")
    assert message in str(err.value) and "\n" not in str(err.value)


# -- in SUMO: the ego reacts earlier -------------------------------------------------------


def _run(name, mode, tmp_path, vid):
    """(time the ego first targets ``vid``, its first braking harder than 1 m/s^2 or
    None, min gap to ``vid`` while in its lane, min speed) of the scenario under mode."""
    import test_scenarios as ts

    load = ts.load_scenario
    ts.load_scenario = lambda p: dataclasses.replace(
        load(p), config=with_overrides(load(p).config, {"planner.prediction": mode})
    )
    try:
        sc, summary, traj, traffic = run_scenario(name, tmp_path / mode)
    finally:
        ts.load_scenario = load
    assert summary["collisions"] == 0 and summary["solver_failures"] == 0
    t = traj["t"].to_numpy()
    targeted = (traj["target_id"] == vid).to_numpy()
    braking = np.gradient(traj["speed"].to_numpy(), t) < -1.0
    other = traffic[traffic["id"] == vid]
    same_lane = traj["lane"].to_numpy() == np.interp(t, other["t"], other["lane"]).round()
    gap = gap_to(traj, traffic, vid, sc.config).to_numpy()
    return (
        float(t[np.argmax(targeted)]),
        float(t[np.argmax(braking)]) if braking.any() else None,
        float(gap[same_lane & (gap > -5.0)].min()),
        float(traj["speed"].min()),
    )


@pytest.mark.sumo
def test_braking_leader_is_passed_earlier_with_ca(tmp_path):
    t_none, _, _, v_none = _run("braking_leader", "none", tmp_path, "leader")
    t_ca, _, _, v_ca = _run("braking_leader", "ca", tmp_path, "leader")
    # measured: TO (and lane change) at 3.31 s vs 2.05 s (1.26 s earlier); min speed
    # 18.91 vs 19.44 m/s
    assert t_ca < t_none - 1.0
    assert v_ca > v_none + 0.3


@pytest.mark.sumo
def test_cut_in_is_followed_earlier_with_lane(tmp_path):
    t_none, brake_none, gap_none, _ = _run("cut_in", "none", tmp_path, "cutter")
    t_lane, brake_lane, gap_lane, _ = _run("cut_in", "lane", tmp_path, "cutter")
    # measured: leader at 3.05 s vs 2.25 s, braking > 1 m/s^2 from 3.09 s vs 2.31 s
    # (0.8 s earlier); min gap in its lane 17.0 m vs 17.8 m. (Without prediction the
    # cutter is a leader once its footprint reaches 0.3 m into the ego's lane; by its
    # centre alone that was at 3.65 s, and the gap fell to 14.3 m.)
    assert t_lane < t_none - 0.5
    assert brake_lane < brake_none - 0.5
    assert gap_lane > gap_none + 0.5
