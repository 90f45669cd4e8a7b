"""Honest outcomes (sumo_apf/outcome.py): leaving the road and losing control end a run.

The rules on hand-made ticks (timers, resets, thresholds), then on the plant itself: a
steady circle and steering sines it recovers from never trip; its spins do.
"""

import dataclasses
import math

import numpy as np
import pytest

from sumo_apf.config import (
    GRAVITY,
    OutcomeParams,
    PlantParams,
    VehicleParams,
    default_config,
    with_overrides,
)
from sumo_apf.errors import ConfigError
from sumo_apf.metrics import json_safe
from sumo_apf.outcome import LEFT_ROAD, LOST_CONTROL, STUCK, OutcomeMonitor, describe
from sumo_apf.vehicle import ActuatorCommand, EgoPlant

VEH = VehicleParams()
PAR = OutcomeParams()
MU_G = VEH.friction * GRAVITY
HALF = 1.6  # [m] half of a 3.2 m lane
DT = 0.01  # [s] tick


def monitor(**kw) -> OutcomeMonitor:
    return OutcomeMonitor(dataclasses.replace(PAR, **kw), VEH)


def feed(mon, t0, duration, *, off=0.0, r=0.0, beta=0.0, v=20.0, dt=DT):
    """Ticks from t0 for ``duration`` s (both ends included); the first reason, or None."""
    n = round(duration / dt)
    for k in range(n + 1):
        t = t0 + k * dt
        reason = mon.update(t, v * t, 0.0, v * t, off, HALF, r, beta, v)
        if reason is not None:
            return reason, t
    return None, t0 + n * dt


# -- leaving the road ---------------------------------------------------------------------


def test_off_road_by_0_6_lane_trips_after_1_s_not_before():
    off = 0.6 * 2 * HALF  # [m] 0.6 lane beyond the edge of the nearest lane
    mon = monitor()
    assert feed(mon, 0.0, 0.9, off=off) == (None, pytest.approx(0.9))
    assert mon.event is None and mon.figures() is None
    mon = monitor()
    reason, t = feed(mon, 0.0, 1.1, off=off)
    assert reason == LEFT_ROAD and t == pytest.approx(1.0 + DT)  # held for over 1 s
    e = mon.event
    assert (e.quantity, e.unit, e.value, e.threshold) == ("off_road_distance", "m", off, HALF)
    assert e.since_t == 0.0 and e.duration == pytest.approx(1.0 + DT)
    assert e.s == pytest.approx(20.0 * t) and e.since_s == 0.0 and e.speed == 20.0
    assert mon.figures()["since_t_s"] == 0.0 and mon.figures()["reason"] == LEFT_ROAD


def test_off_road_by_less_than_half_a_lane_never_trips():
    mon = monitor()
    assert feed(mon, 0.0, 30.0, off=0.45 * 2 * HALF)[0] is None
    assert feed(mon, 30.0, 30.0, off=HALF)[0] is None  # exactly half a lane is not "more"


def test_back_on_the_road_resets_the_timer():
    off = 0.6 * 2 * HALF
    mon = monitor()
    assert feed(mon, 0.0, 0.9, off=off)[0] is None
    assert feed(mon, 0.91, 0.05, off=0.0)[0] is None  # back on a lane for a few ticks
    assert feed(mon, 0.97, 0.9, off=off)[0] is None  # 1.8 s off in all, never 1 s on end
    reason, t = feed(mon, 1.88, 0.5, off=off)
    assert reason == LEFT_ROAD
    assert mon.event.since_t == pytest.approx(0.97)  # the second excursion's start
    assert t == pytest.approx(0.97 + 1.0 + DT)


def test_no_lane_known_counts_as_off_road():
    mon = monitor()
    assert feed(mon, 0.0, 1.1, off=math.inf)[0] == LEFT_ROAD
    line = describe({"ended_by": LEFT_ROAD, "failure": json_safe(mon.figures())})
    assert line.startswith("left the road at t = 1.01 s") and "inf m" in line


# -- losing control on hand-made ticks ----------------------------------------------------


def test_steady_circle_below_friction_never_trips():
    """v r = 0.95 mu g, the side slip of the linear steady state, at 8-36 m/s."""
    for v in (8.0, 12.0, 20.0, 30.0, 36.0):
        r = 0.95 * MU_G / v
        alpha_r = VEH.mass * VEH.lf / VEH.wheelbase * 0.95 * MU_G / VEH.cornering_stiffness_rear
        beta = VEH.lr * r / v - alpha_r
        mon = monitor()
        assert feed(mon, 0.0, 20.0, r=r, beta=beta, v=v)[0] is None, v
        assert feed(mon, 20.0, 5.0, r=-r, beta=-beta, v=v)[0] is None, v  # turning right


def test_spin_trips_after_the_sustain_time_and_not_before():
    v = 20.0
    r = 1.6 * MU_G / v + PAR.yaw_rate_margin  # well above what the tyres sustain
    mon = monitor()
    assert feed(mon, 0.0, 0.3, r=r, v=v)[0] is None  # 0.3 s is not longer than 0.3 s
    reason, t = feed(mon, 0.31, 1.0, r=r, v=v)
    assert reason == LOST_CONTROL and t == pytest.approx(0.31)
    e = mon.event
    assert e.quantity == "yaw_rate" and e.unit == "rad/s" and e.value == pytest.approx(r)
    assert e.threshold == pytest.approx(MU_G / v + PAR.yaw_rate_margin)
    assert e.since_t == 0.0 and e.sustain == PAR.control_time
    # latched: the first failure stays, whatever comes next
    assert mon.update(5.0, 0, 0, 0, 10.0, HALF, 0.0, 0.0, v) == LOST_CONTROL
    assert mon.event is e


def test_side_slip_beyond_the_stable_range_trips_and_is_named():
    v = 25.0
    limit = VEH.lr * MU_G / v**2 + PAR.side_slip_limit
    mon = monitor()
    assert feed(mon, 0.0, 5.0, beta=0.95 * limit, v=v)[0] is None
    assert feed(mon, 5.0, 0.5, beta=-math.radians(40.0), r=0.5, v=v)[0] == LOST_CONTROL
    e = mon.event
    assert e.quantity == "side_slip" and e.threshold == pytest.approx(limit)
    line = describe({"ended_by": LOST_CONTROL, "failure": mon.figures()})
    assert line.startswith("lost control at t = 5.31 s") and "(40.0 deg)" in line


def test_a_noisy_tick_does_not_end_a_run():
    mon = monitor()
    for k in range(2000):
        spike = k % 20 == 0  # one wild tick in twenty
        r, beta = (5.0, 1.0) if spike else (0.1, 0.01)
        assert mon.update(k * DT, 0, 0, 0, 0.0, HALF, r, beta, 20.0) is None


def test_low_speed_kinematic_slip_and_yaw_rate_do_not_trip():
    """At full lock below the kinematic blend the CG slips atan(l_r tan(delta) / L)."""
    beta = math.atan(VEH.lr * math.tan(VEH.max_steer) / VEH.wheelbase)
    assert math.degrees(beta) > 17.0  # above any "at speed" side slip bound
    for v in (0.5, 2.0, 4.0):
        r = v * math.tan(VEH.max_steer) / VEH.wheelbase
        assert feed(monitor(), 0.0, 10.0, r=r, beta=beta, v=v)[0] is None
    assert feed(monitor(), 0.0, 5.0, v=0.0)[0] is None  # standing still


def test_without_control_checks_only_the_road_counts():
    mon = OutcomeMonitor(PAR, VEH, check_control=False)
    assert feed(mon, 0.0, 5.0, r=3.0, beta=1.0)[0] is None
    assert feed(mon, 5.0, 1.5, off=4.0)[0] == LEFT_ROAD


def test_standing_longer_than_sumos_time_to_teleport_is_stuck():
    """At rest (v below 0.1 m/s) for over outcome.stuck_time (300 s, SUMO's time to
    teleport) the stack's ego is stuck; moving off in between resets the clock; a run
    SUMO drives has its own teleports."""
    mon = monitor(stuck_time=10.0)
    assert feed(mon, 0.0, 9.9, v=0.0, dt=0.1)[0] is None
    assert feed(mon, 10.0, 0.2, v=0.5, dt=0.1)[0] is None  # it moved: the clock restarts
    assert feed(mon, 10.3, 9.9, v=0.05, dt=0.1)[0] is None
    reason, t = feed(mon, 20.3, 1.0, v=0.05, dt=0.1)
    assert reason == STUCK and t == pytest.approx(20.4)
    e = mon.event
    assert (e.quantity, e.unit, e.threshold) == ("standstill", "s", 10.0)
    assert e.since_t == pytest.approx(10.3) and e.value == pytest.approx(10.1)
    assert "stuck at t = 20.40 s" in describe({"ended_by": STUCK, "failure": mon.figures()})
    sumo_drives = OutcomeMonitor(dataclasses.replace(PAR, stuck_time=10.0), VEH, False)
    assert feed(sumo_drives, 0.0, 30.0, v=0.0, dt=0.1)[0] is None
    assert monitor().params.stuck_time == 300.0


def test_non_finite_input_is_refused():
    with pytest.raises(ValueError, match="non-finite"):
        monitor().update(0.0, 0.0, 0.0, 0.0, 0.0, HALF, math.nan, 0.0, 10.0)
    with pytest.raises(ValueError, match="non-finite"):
        monitor().update(0.0, 0.0, 0.0, 0.0, math.nan, HALF, 0.0, 0.0, 10.0)


# -- the bounds against the plant ---------------------------------------------------------


def _peak_slip(stiffness: float, axle_load: float, plant: PlantParams, mu: float) -> float:
    """[rad] slip angle of the plant's magic-formula force peak for one axle."""
    b = stiffness / (plant.tyre_shape * mu * axle_load)
    alpha = np.radians(np.linspace(0.01, 30.0, 30_000))
    z = b * alpha
    force = np.sin(plant.tyre_shape * np.arctan(z - plant.tyre_curvature * (z - np.arctan(z))))
    return float(alpha[np.argmax(force)])


def test_side_slip_bound_lies_past_the_rear_tyres_peak():
    plant = PlantParams()
    m_g = VEH.mass * GRAVITY
    rear = _peak_slip(VEH.cornering_stiffness_rear, m_g * VEH.lf / VEH.wheelbase, plant,
                      VEH.friction)  # fmt: skip
    front = _peak_slip(VEH.cornering_stiffness_front, m_g * VEH.lr / VEH.wheelbase, plant,
                       VEH.friction)  # fmt: skip
    assert math.degrees(rear) == pytest.approx(6.1, abs=0.1)  # the figures OutcomeParams cites
    assert math.degrees(front) == pytest.approx(9.4, abs=0.1)
    assert rear + math.radians(3.0) < PAR.side_slip_limit <= math.radians(12.0)


def _drive(v0: float, steer, duration: float, mon: OutcomeMonitor):
    plant = EgoPlant(VEH, PlantParams(), EgoPlant.initial_state(VEH, 0.0, 0.0, 0.0, v0))
    dt = 0.01
    for k in range(round(duration / dt)):
        t = (k + 1) * dt
        st = plant.step(ActuatorCommand(steer(t), 0.0), dt)
        reason = mon.update(t, st.x, st.y, 0.0, 0.0, HALF, st.yaw_rate, st.slip_angle, st.speed)
        if reason is not None:
            return reason, t
    return None, duration


def test_plant_steady_circle_and_recovered_sines_never_trip():
    # steady circle: 20 m/s, steer for v r ~ 0.8 mu g on the linear bicycle
    k_us = VEH.mass / VEH.wheelbase * (VEH.lr / VEH.cornering_stiffness_front
                                       - VEH.lf / VEH.cornering_stiffness_rear)  # fmt: skip
    v = 20.0
    steer = 0.8 * MU_G / v**2 * (VEH.wheelbase + k_us * v**2)
    assert _drive(v, lambda t: steer, 10.0, monitor()) == (None, 10.0)
    # two periods of a steering sine, then straight: slides the plant recovers from
    for v, amp, freq in ((20.0, 0.15, 0.5), (30.0, 0.08, 0.5), (36.0, 0.15, 1.5),
                         (12.0, 0.2, 1.0), (8.0, 0.2, 1.5)):  # fmt: skip
        wave = lambda t, a=amp, f=freq: a * math.sin(2 * math.pi * f * t) if t < 2 / f else 0.0  # noqa: E731
        assert _drive(v, wave, 6.0, monitor()) == (None, 6.0), (v, amp, freq)


def test_plant_spins_trip():
    # full lock at 20 m/s: the plant oversteers into a spin (beta -> -70 deg)
    reason, t = _drive(20.0, lambda t: VEH.max_steer, 4.0, mon := monitor())
    assert reason == LOST_CONTROL and 1.0 < t < 2.0
    assert mon.event.quantity == "side_slip" and mon.event.value > mon.event.threshold
    # a slow, large sine at 30 m/s spins too
    wave = lambda t: 0.1 * math.sin(2 * math.pi * 0.3 * t)  # noqa: E731
    assert _drive(30.0, wave, 6.0, monitor())[0] == LOST_CONTROL


# -- configuration ------------------------------------------------------------------------


def test_outcome_section_in_the_configuration():
    cfg = default_config()
    assert cfg.outcome == OutcomeParams() and cfg.to_dict()["outcome"]["off_road_time"] == 1.0
    assert with_overrides(cfg, {"outcome.off_road_time": 2.0}).outcome.off_road_time == 2.0
    with pytest.raises(ConfigError, match="outcome.speed_floor"):
        with_overrides(cfg, {"outcome.speed_floor": 0.0})
    with pytest.raises(ConfigError, match="outcome.control_time"):
        with_overrides(cfg, {"outcome.control_time": -1.0})
    with pytest.raises(ConfigError, match="unknown configuration key"):
        with_overrides(cfg, {"outcome.nope": 1.0})


def test_a_run_names_the_source_tree_it_ran_from(tmp_path):
    """A summary's versions name the commit (and whether the tree had changes) when the
    package runs from a git checkout, where the version number alone does not tell two
    trees apart; a copy outside git names none."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    import sumo_apf
    from sumo_apf.run_summary import source_revision

    here = Path(sumo_apf.__file__).resolve().parent
    tracked = subprocess.run(["git", "ls-files", "--error-unmatch", "__init__.py"], cwd=here,
                             capture_output=True, check=False).returncode == 0  # fmt: skip
    if tracked:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True,
                              text=True, check=True).stdout.strip()  # fmt: skip
        assert source_revision()["sumo_apf_commit"] == head
    else:
        assert source_revision() == {}
    shutil.copytree(here, tmp_path / "sumo_apf")
    probe = "from sumo_apf.run_summary import source_revision as r; print(r())"
    out = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, capture_output=True,
                         text=True, check=True).stdout.strip()  # fmt: skip
    assert out == "{}"
