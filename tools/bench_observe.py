"""Micro-benchmark of ``ControlledVehicle.observe`` (the per-vehicle, per-SUMO-step path).

    python tools/bench_observe.py record /tmp/observe.pkl          # a short libsumo run
    python tools/bench_observe.py replay /tmp/observe.pkl --dump /tmp/out_new.pkl
    python tools/bench_observe.py compare /tmp/out_old.pkl /tmp/out_new.pkl

``record`` runs ``networks/curve_dense.sumocfg`` with every vehicle driven
(``--penetration 1.0``) and keeps, for each ``observe`` call, what SUMO reported (the
context subscription, the next lights, the step's presence lists), the ego's pose and
mode, the plant's state and the vehicle's state at entry (warm-start of its Frenet
track, the traffic it perceived last). ``replay`` rebuilds the vehicles' routes and
calls the real ``observe`` on those inputs (SUMO replaced by the recording), and each
of its parts alone: ``SumoBridge.detections``, ``place_on_road``, ``_log_traffic``,
``check_contacts``, ``OutcomeMonitor.update`` with ``_road_state`` and, for
``place_on_road``, ``Corridor.locate`` and ``ReferenceLine.to_frenet_window``. Printed:
per call [us], the median over ``--repeats`` of each repeat's mean over all calls.
``--dump`` writes every call's outputs, which ``compare`` checks bit for bit.

Another checkout's code is timed with ``PYTHONPATH=/that/checkout`` (this script
imports ``sumo_apf`` from the path).
"""

from __future__ import annotations

import argparse
import pickle
import sys
import tempfile
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DENSE = ROOT / "networks" / "curve_dense.sumocfg"


def record(out: Path, end: float) -> None:
    from sumo_apf import cli, controlled
    from sumo_apf.sumo.bridge import SumoBridge

    vehicles: dict[str, dict] = {}  # vid -> cfg, route key
    calls: list[dict] = []
    detections, next_signals = SumoBridge.detections, SumoBridge.next_signals
    init, observe = controlled.ControlledVehicle.__init__, controlled.ControlledVehicle.observe

    def rec_detections(self):
        self._rec_context = dict(self.api.vehicle.getContextSubscriptionResults(self.ego_id))
        return detections(self)

    def rec_signals(self, front_s, reach):
        self._rec_tls = tuple(self.api.vehicle.getNextTLS(self.ego_id))
        return next_signals(self, front_s, reach)

    def rec_init(self, api, vid, setup, perception_seed, step_length):
        init(self, api, vid, setup, perception_seed, step_length)
        key = next(k for k, r in setup.routes.items() if r is self.route)
        vehicles[vid] = {"cfg": self.cfg, "route": key}

    def rec_observe(self, step):
        if self.vid not in step.present:
            return observe(self, step)
        entry = {"frenet": (self.frenet._s, self.frenet._memo), "traffic": self.traffic}
        why = observe(self, step)
        plant = getattr(self.ego, "plant", None)
        st = plant.state if plant is not None else None
        calls.append({
            "vid": self.vid, "t": step.t, "present": step.present, "arrived": step.arrived,
            "teleported": step.teleported,
            "collisions": tuple((c.collider, c.victim, c.type) for c in step.collisions),
            "pose": self.pose, "mode": self.ego.mode,
            "plant": None if st is None else (st.yaw_rate, st.slip_angle, st.speed),
            "context": self.bridge._rec_context, "tls": self.bridge._rec_tls, **entry,
        })  # fmt: skip
        return why

    SumoBridge.detections, SumoBridge.next_signals = rec_detections, rec_signals
    controlled.ControlledVehicle.__init__ = rec_init
    controlled.ControlledVehicle.observe = rec_observe
    with tempfile.TemporaryDirectory() as tmp:
        cli.main(["run", str(DENSE), "--penetration", "1.0", "--end", str(end), "--quiet",
                  "--out", str(Path(tmp) / "run")])  # fmt: skip
    with open(out, "wb") as f:
        pickle.dump({"vehicles": vehicles, "calls": calls}, f)
    sizes = [len(c["context"]) - 1 for c in calls]
    print(f"{len(calls)} observe calls of {len(vehicles)} vehicles, "
          f"neighbours per call: median {np.median(sizes):.0f}, max {max(sizes)}")  # fmt: skip


class _Ego:
    """The driver, replaced by the recording: ``observe`` sets the recorded pose."""

    def __init__(self) -> None:
        self.pose = self.mode = self.plant = None
        self.call: dict = {}

    def observe(self, bridge, t) -> None:
        self.pose = self.call["pose"]


def _replayer(vid: str, info: dict, net, routes: dict):
    """A ControlledVehicle on the recorded vehicle's route, SUMO replaced by ``api.call``."""
    import libsumo

    from sumo_apf import controlled as c
    from sumo_apf.drivers import FrenetTrack
    from sumo_apf.outcome import OutcomeMonitor
    from sumo_apf.profiling import StageClock
    from sumo_apf.recorder import ColumnLog
    from sumo_apf.sumo.bridge import SumoBridge
    from sumo_apf.sumo.network import route_geometry

    key, cfg = info["route"], info["cfg"]
    if key not in routes:
        edges, vclass, curvature = key
        routes[key] = route_geometry(net, list(edges), vclass, curvature)
    route = routes[key]
    api = SimpleNamespace(constants=libsumo.constants, call={})
    api.vehicle = SimpleNamespace(
        getContextSubscriptionResults=lambda _: api.call["context"],
        getNextTLS=lambda _: api.call["tls"],
    )
    v = object.__new__(c.ControlledVehicle)
    v.vid, v.api, v.cfg, v.route = vid, api, cfg, route
    v.bridge = SumoBridge(api, vid, cfg.vehicle, cfg.ego.perception_range)
    v.ego = _Ego()
    v.frenet = FrenetTrack(route.line, 0.0)
    v.outcome = OutcomeMonitor(cfg.outcome, cfg.vehicle, check_control=True)
    v._front = cfg.vehicle.cg_to_front

    def reset() -> None:
        v.traffic_log = ColumnLog(c.TRAFFIC_COLUMNS)
        v.contacts, v.sumo_contacts = c.CollisionTracker(), c.CollisionTracker()
        v.removed, v.passed, v.clock = [], c.SignalPasses(), StageClock(*c.STAGES)
        v.perceived = v.ticks = 0

    reset()
    v.reset = reset
    return v


def _load(call: dict, v) -> None:
    """The vehicle's state at the recorded call's entry."""
    v.api.call = call
    v.ego.call, v.ego.mode = call, call["mode"]
    p = call["plant"]
    v.ego.plant = None if p is None else SimpleNamespace(
        state=SimpleNamespace(yaw_rate=p[0], slip_angle=p[1], speed=p[2]))  # fmt: skip
    v.frenet._s, v.frenet._memo = call["frenet"]
    v.traffic = call["traffic"]
    v.pose = call["pose"]
    v.outcome._event = v.outcome._off_road = v.outcome._control = None


def _step(call: dict):
    from sumo_apf.controlled import StepView

    col = tuple(SimpleNamespace(collider=a, victim=b, type=t) for a, b, t in call["collisions"])
    return StepView(call["t"], call["present"], call["arrived"], call["teleported"], col)


def replay(path: Path, repeats: int, dump: Path | None, limit: int | None) -> dict[str, float]:
    from sumo_apf import controlled as c
    from sumo_apf.perception import _LOCATE_WINDOW, place_on_road
    from sumo_apf.sumo.network import read_net
    from sumo_apf.sumo.session import read_sumocfg

    with open(path, "rb") as f:
        data = pickle.load(f)
    net = read_net(read_sumocfg(DENSE).net_file)
    routes: dict = {}
    veh = {vid: _replayer(vid, info, net, routes) for vid, info in data["vehicles"].items()}
    calls = data["calls"][:limit]
    steps = [_step(k) for k in calls]
    clock = time.perf_counter

    # Inputs of the parts, from one untimed pass.
    parts_in = []
    for call in calls:
        v = veh[call["vid"]]
        _load(call, v)
        s, d = v.frenet(v.pose.x, v.pose.y)
        det = v.bridge.detections()
        traffic = place_on_road(det, v.route.line, v.route.layout, v.route.corridor, s)
        parts_in.append((s, d, det, traffic))

    def observe_pass(out: list | None) -> float:
        for v in veh.values():
            v.reset()
        total = 0.0
        for call, step in zip(calls, steps, strict=True):
            v = veh[call["vid"]]
            _load(call, v)
            t0 = clock()
            why = v.observe(step)
            total += clock() - t0
            if out is not None:
                tr = v.traffic
                out.append((why, v.s, v.d, tr.ids, *(getattr(tr, f).tobytes() for f in (
                    "x", "y", "yaw", "speed", "accel", "length", "width", "s", "d", "lane")),
                    v.signals, [dict(e) for e in v.contacts.events], list(v.removed)))  # fmt: skip
        return total

    def part_pass(name: str) -> float:
        total = 0.0
        for v in veh.values():
            v.reset()
        for call, (s, d, det, traffic) in zip(calls, parts_in, strict=True):
            v = veh[call["vid"]]
            _load(call, v)
            r = v.route
            if name == "detections":
                t0 = clock()
                v.bridge.detections()
            elif name == "place_on_road":
                t0 = clock()
                place_on_road(det, r.line, r.layout, r.corridor, s)
            elif name == "locate":
                t0 = clock()
                r.corridor.locate(list(det.lane_ids), det.lane_pos, s)
            elif name == "to_frenet_window":
                if not det.ids:
                    continue
                s_est, lane, feeder = r.corridor.locate(list(det.lane_ids), det.lane_pos, s)
                m = (lane >= 0) & ~feeder
                if not m.any():
                    continue
                x, y = det.x[m], det.y[m]
                lo, hi = s_est[m] - _LOCATE_WINDOW, s_est[m] + _LOCATE_WINDOW
                t0 = clock()
                r.line.to_frenet_window(x, y, lo, hi)
            elif name == "log_traffic":
                v.traffic = traffic
                t0 = clock()
                v._log_traffic(call["t"])
            elif name == "check_contacts":
                t0 = clock()
                c.check_contacts(call["t"], v.pose, s, d, call["mode"], traffic, v.cfg,
                                 v.contacts)  # fmt: skip
            elif name == "outcome":
                v.s, v.d = s, d
                t0 = clock()
                v.outcome.update(call["t"], v.pose.x, v.pose.y, s, *v._road_state())
            else:
                raise ValueError(name)
            total += clock() - t0
        return total

    if dump is not None:
        out: list = []
        observe_pass(out)
        with open(dump, "wb") as f:
            pickle.dump(out, f)
    names = ["detections", "place_on_road", "locate", "to_frenet_window", "log_traffic",
             "check_contacts", "outcome"]  # fmt: skip
    per: dict[str, list[float]] = {"observe": [], **{n: [] for n in names}}
    n = len(calls)
    observe_pass(None)  # warm-up
    for _ in range(repeats):
        per["observe"].append(observe_pass(None) / n)
        for name in names:
            per[name].append(part_pass(name) / n)
    result = {k: 1e6 * float(np.median(v)) for k, v in per.items()}
    sizes = [len(k["context"]) - 1 for k in calls]
    print(f"{n} calls, neighbours per call median {np.median(sizes):.0f}; "
          f"us per call, median of {repeats} repeats (spread min..max)")  # fmt: skip
    for k, v in per.items():
        print(f"  {k:18s} {result[k]:8.1f}   ({1e6 * min(v):.1f}..{1e6 * max(v):.1f})")
    return result


def compare(a: Path, b: Path) -> int:
    with open(a, "rb") as f:
        old = pickle.load(f)
    with open(b, "rb") as f:
        new = pickle.load(f)
    if len(old) != len(new):
        print(f"different call counts: {len(old)} vs {len(new)}")
        return 1
    bad = [i for i, (x, y) in enumerate(zip(old, new, strict=True)) if x != y]
    print(f"{len(old)} calls, {len(bad)} differ" + (f" (first: {bad[0]})" if bad else ""))
    return 1 if bad else 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("record")
    r.add_argument("out", type=Path)
    r.add_argument("--end", type=float, default=20.0, help="simulated seconds [s]")
    q = sub.add_parser("replay")
    q.add_argument("recording", type=Path)
    q.add_argument("--repeats", type=int, default=7)
    q.add_argument("--dump", type=Path, help="write every call's outputs here")
    q.add_argument("--calls", type=int, help="only the first CALLS recorded calls")
    c = sub.add_parser("compare")
    c.add_argument("old", type=Path)
    c.add_argument("new", type=Path)
    args = p.parse_args(argv)
    if args.cmd == "record":
        record(args.out, args.end)
    elif args.cmd == "replay":
        replay(args.recording, args.repeats, args.dump, args.calls)
    else:
        return compare(args.old, args.new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
