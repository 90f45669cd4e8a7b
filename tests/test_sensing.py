"""The perception model between SUMO's truth and the planner (no SUMO)."""

import math

import numpy as np
import pytest

from sumo_apf.config import default_config, with_overrides
from sumo_apf.errors import ConfigError
from sumo_apf.geometry.lanes import LaneLayout, LaneSection
from sumo_apf.geometry.refline import ReferenceLine
from sumo_apf.perception import Neighbours
from sumo_apf.sensing import (
    GaussMarkovNoise,
    Perception,
    Pose,
    in_field_of_view,
    make_perception,
    occluded,
    perception_summary,
    planner_view,
)

STRAIGHT = ReferenceLine(np.array([[0.0, 0.0], [3000.0, 0.0]]))
LAYOUT = LaneLayout([LaneSection(0.0, (3.5, 3.5))])
DT = 0.05  # [s] SUMO step


def cars(t, specs, line=STRAIGHT):
    """specs: (id, s0, d, speed); each moves at constant speed along s."""
    ids = tuple(c[0] for c in specs)
    s = np.array([c[1] + c[3] * t for c in specs], float)
    d = np.array([c[2] for c in specs], float)
    x, y = line.to_cartesian(s, d)
    n = len(specs)
    return Neighbours(
        ids, np.asarray(x, float), np.asarray(y, float), line.heading(s),
        np.array([c[3] for c in specs], float), np.zeros(n), np.full(n, 4.6), np.full(n, 1.8),
        s, d, np.where(d > 1.75, 1, 0),
    )  # fmt: skip


def perception(**opts):
    cfg = with_overrides(default_config(), {f"perception.{k}": v for k, v in opts.items()})
    return make_perception(cfg, 42, STRAIGHT, LAYOUT)


EGO_SPEED = 20.0
TRAFFIC = [("a", 150.0, 0.0, 18.0), ("b", 160.0, 3.5, 22.0), ("c", 80.0, 3.5, 21.0)]


def drive(p, steps=200, specs=TRAFFIC):
    out = []
    for k in range(steps):
        t = k * DT
        ego = Pose(100.0 + EGO_SPEED * t, 0.0, 0.0)
        out.append((t, cars(t, specs), planner_view(p, t, ego, cars(t, specs))))
    return out


def test_everything_off_is_the_truth_itself():
    assert not default_config().perception.enabled
    assert make_perception(default_config(), 1, STRAIGHT, LAYOUT) is None
    truth = cars(0.0, TRAFFIC)
    assert planner_view(None, 0.0, Pose(0, 0, 0), truth) is truth
    off = perception_summary(None)
    assert off["perception_enabled"] is False and off["perception_missed_detections"] == 0


def test_config_validation():
    base = default_config()
    for key, bad in (("position_sigma", -0.1), ("miss_probability", 1.0),
                     ("miss_probability", -0.1), ("field_of_view", 0.0),
                     ("field_of_view", 7.0), ("latency", -1.0), ("occlusion", 1)):  # fmt: skip
        with pytest.raises(ConfigError, match=f"perception.{key}"):
            with_overrides(base, {f"perception.{key}": bad})
    assert with_overrides(base, {"perception.field_of_view": 2 * math.pi}).perception.all_round
    assert with_overrides(base, {"perception.occlusion": True}).perception.enabled
    # a correlation time alone changes nothing: no noise to correlate
    assert not with_overrides(base, {"perception.correlation_time": 1.0}).perception.enabled


def test_field_of_view():
    x = np.array([10.0, 10.0, 0.0, -10.0, 10.0])
    y = np.array([0.0, 9.0, 10.0, 0.0, -11.0])  # ahead, 42 deg left, 90 left, behind, 48 right
    seen = in_field_of_view(0.0, 0.0, 0.0, x, y, math.radians(90.0))
    assert seen.tolist() == [True, True, False, False, False]
    # heading rotated by 90 deg: now the car at +y is straight ahead
    assert in_field_of_view(0.0, 0.0, math.pi / 2, x, y, 0.5)[2]
    assert in_field_of_view(0.0, 0.0, 0.0, x, y, 2 * math.pi).all()


def test_occlusion_by_a_nearer_footprint():
    # ego at the origin looking along +x; a and b in its lane, b behind a; c in the next
    # lane beside b; d far behind c, on the line of sight through c
    x = np.array([20.0, 40.0, 40.0, 80.0, 30.0])
    y = np.array([0.0, 0.0, 3.5, 7.0, -3.5])
    yaw = np.zeros(5)
    hidden = occluded(0.0, 0.0, x, y, yaw, np.full(5, 4.6), np.full(5, 1.8))
    assert hidden.tolist() == [False, True, False, True, False]
    # a truck across the view hides what is behind it; a car rotated 90 deg too
    h2 = occluded(0.0, 0.0, [20.0, 50.0], [0.0, 1.2], [math.pi / 2, 0.0], [4.6, 4.6], [1.8, 1.8])
    assert h2.tolist() == [False, True]
    assert occluded(0.0, 0.0, [10.0], [0.0], [0.0], [4.6], [1.8]).tolist() == [False]


def test_occluded_vehicle_never_reaches_the_planner():
    p = perception(occlusion=True)
    specs = [("near", 130.0, 0.0, 20.0), ("far", 170.0, 0.0, 20.0), ("side", 150.0, 3.5, 20.0)]
    for _, _, seen in drive(p, steps=20, specs=specs):
        assert set(seen.ids) == {"near", "side"}
    assert p.summary()["perception_occluded"] == 20


def test_same_seed_same_noise_other_seed_other_noise():
    def run(seed):
        cfg = with_overrides(default_config(), {"perception.position_sigma": 0.5,
                                                "perception.miss_probability": 0.2})  # fmt: skip
        return drive(make_perception(cfg, seed, STRAIGHT, LAYOUT), steps=50)

    one, two, other = run(1), run(1), run(2)
    for (_, _, a), (_, _, b) in zip(one, two, strict=True):
        assert a.ids == b.ids and np.array_equal(a.x, b.x) and np.array_equal(a.speed, b.speed)
    assert any(
        not np.array_equal(a.x, c.x)
        for (_, _, a), (_, _, c) in zip(one, other, strict=True)
        if a.ids == c.ids
    )


def test_latency_shows_the_world_late():
    p = perception(latency=0.1)  # two SUMO steps
    out = drive(p, steps=40)
    assert [len(seen) for _, _, seen in out[:2]] == [0, 0]  # nothing has arrived yet
    for k in range(2, 40):
        _, _, seen = out[k]
        _, late, _ = out[k - 2]
        order = [late.ids.index(v) for v in seen.ids]
        assert np.allclose(seen.s, late.s[order], atol=0.03)
        assert np.allclose(seen.speed, late.speed[order], atol=0.03)
    s = p.summary()
    assert s["perception_blind_steps"] == 2
    # what the planner saw lags the truth by 0.1 s at ~20 m/s: ~2 m of position error
    assert s["perception_rms_position_error_m"] == pytest.approx(2.0, rel=0.1)


def test_noise_is_filtered_and_the_realised_error_reported():
    sigma = 0.5
    p = perception(position_sigma=sigma, speed_sigma=0.5, heading_sigma=0.02)
    drive(p, steps=400)
    s = p.summary()
    assert s["perception_samples"] == 3 * 400
    raw = sigma * math.sqrt(2.0)  # the measured centre's error (both axes)
    assert 0.05 < s["perception_rms_position_error_m"] < 0.6 * raw
    assert 0.0 < s["perception_rms_speed_error_mps"] < 0.5
    assert p.covariances.shape == (3, 5, 5)


def test_missed_detections_are_counted_and_tracks_coast():
    p = perception(miss_probability=0.3)
    out = drive(p, steps=400)
    s = p.summary()
    assert s["perception_missed_detections"] / (3 * 400) == pytest.approx(0.3, abs=0.04)
    # a missed vehicle is still there for the planner (coasting, deleted after 10 steps)
    assert sum(len(seen) for *_, seen in out) >= 0.99 * 3 * 400


def test_measured_frenet_matches_the_world_error_on_a_curve():
    """s, d move by the world-frame position error rotated into the road frame: the
    measured (s, d) maps back onto the truth plus that error (to second order)."""
    radius = 200.0
    phi = np.linspace(-np.pi / 2, np.pi, 600)
    line = ReferenceLine(np.c_[radius * np.cos(phi), radius * np.sin(phi)])
    cfg = with_overrides(default_config(), {"perception.position_sigma": 0.5})
    p = make_perception(cfg, 3, line, LAYOUT)
    specs = [(f"v{i}", 20.0 + 35.0 * i, d, 15.0) for i, d in enumerate((0.0, 3.5, -1.0, 2.0))]
    truth = cars(0.0, specs, line)
    rng = np.random.default_rng(0)
    errors = np.c_[rng.normal(0, 0.5, (4, 2)), np.zeros((4, 2))]
    z, R, _ = p._measure(truth, errors, np.arange(4))
    x, y = line.to_cartesian(z[:, 0], z[:, 2])
    assert np.allclose(x, truth.x + errors[:, 0], atol=0.01)
    assert np.allclose(y, truth.y + errors[:, 1], atol=0.01)
    # a car moving along the road: s_dot = v / (1 - kappa d), d_dot = 0
    assert np.allclose(z[:, 1], 15.0 / (1.0 - truth.d / radius), rtol=1e-3)
    assert np.allclose(z[:, 3], 0.0, atol=1e-2)
    assert np.allclose(R, R.transpose(0, 2, 1)) and (np.linalg.eigvalsh(R) > 0).all()


@pytest.mark.parametrize("tau", [0.0, 0.5])
def test_gauss_markov_noise_statistics(tau):
    noise = GaussMarkovNoise(np.array([0.5, 0.1]), tau, np.random.default_rng(11))
    ids = tuple(f"v{i}" for i in range(200))
    draws = np.array([noise.draw(k * DT, ids) for k in range(300)])  # (steps, vehicles, 2)
    assert draws[..., 0].std() == pytest.approx(0.5, rel=0.05)
    assert draws[..., 1].std() == pytest.approx(0.1, rel=0.05)
    lag1 = np.mean(draws[1:, :, 0] * draws[:-1, :, 0]) / np.mean(draws[..., 0] ** 2)
    expected = math.exp(-DT / tau) if tau > 0 else 0.0
    assert lag1 == pytest.approx(expected, abs=0.02)


def test_field_of_view_and_range_in_perceive():
    p = perception(field_of_view=math.radians(120.0))
    for _, _, seen in drive(p, steps=15):  # "c" is behind the ego: never detected
        assert set(seen.ids) == {"a", "b"}
    assert p.summary()["perception_outside_fov"] == 15


def test_instance_keeps_no_unbounded_history():
    p = perception(latency=0.2)
    drive(p, steps=100)
    assert len(p.history) <= 6
    assert isinstance(p, Perception)
