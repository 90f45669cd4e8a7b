"""SUMO's own trip statistics (tripinfo output), read back per group of vehicles.

Network-level figures that compare runs at different penetration rates: how fast the
vehicles moved, how much time they lost against driving at their desired speed, and how
many arrived per hour. Vehicles still on the road when the run ends are written too
(``--tripinfo-output.write-unfinished``), with their trip so far, so a run cut off by
its end time does not count only its short trips.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

TRIPINFO_FILE = "tripinfo.xml"


def tripinfo_options(out_dir: Path) -> tuple[str, ...]:
    return (
        "--tripinfo-output", str(Path(out_dir) / TRIPINFO_FILE),
        "--tripinfo-output.write-unfinished", "true",
    )  # fmt: skip


def _group(trips: list[tuple[float, float, float, bool]], hours: float) -> dict:
    """Figures of (duration [s], route length [m], time loss [s], arrived) trips."""
    n = len(trips)
    duration = sum(t[0] for t in trips)
    length = sum(t[1] for t in trips)
    arrived = sum(t[3] for t in trips)
    return {
        "vehicles": n,
        "arrived": arrived,
        # space-mean speed: all distance over all time on the road
        "mean_speed_mps": length / duration if duration > 0 else math.nan,
        "mean_time_loss_s": sum(t[2] for t in trips) / n if n else math.nan,
        "time_loss_per_km_s": 1000.0 * sum(t[2] for t in trips) / length if length > 0
        else math.nan,
        "throughput_vph": arrived / hours if hours > 0 else math.nan,
    }


def read_tripinfo(path: Path, controlled: dict[str, float], hours: float) -> dict:
    """``{"controlled": ..., "sumo": ..., "all": ...}`` figures of SUMO's tripinfo file
    (empty groups when SUMO wrote none); ``hours`` [h] the simulated time.

    ``controlled``: id -> [m] the distance each controlled vehicle drove by its own log.
    SUMO's routeLength of a vehicle placed by moveToXY adds up the route positions SUMO
    maps it to, which jump when a lane change is mapped across an edge boundary (seen:
    1165 m for a trip of 464 m), so the log's distance replaces it."""
    groups: dict[str, list] = {"controlled": [], "sumo": []}
    if Path(path).is_file():
        for el in ET.parse(path).getroot().iter("tripinfo"):
            trip = (float(el.get("duration", 0.0)), float(el.get("routeLength", 0.0)),
                    float(el.get("timeLoss", 0.0)), float(el.get("arrival", -1.0)) >= 0)
            vid = el.get("id")
            if vid in controlled:
                trip = (trip[0], controlled[vid], trip[2], trip[3])
            groups["controlled" if vid in controlled else "sumo"].append(trip)
    out = {name: _group(trips, hours) for name, trips in groups.items()}
    out["all"] = _group(groups["controlled"] + groups["sumo"], hours)
    return out
