"""SUMO's surrogate-safety-measures device (device.ssm) on the ego: options and output.

SUMO logs an encounter as a conflict only while one of its measures passes its
threshold (TTC or PET below, DRAC above). The TTC threshold is our own TTC horizon
(``metrics.ssm_ttc``: ``metrics.ttc_2d_horizon`` unless ``metrics.ssm_ttc_threshold``
is set), so every encounter our metrics count within that horizon is in SSM's output
too; a run whose minimum TTC stays above it has no SSM TTC (``sumo_ssm_min_ttc_s``
null, with ``sumo_ssm_ttc_threshold_s`` saying why).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

from sumo_apf.config import SimConfig

SSM_FILE = "ssm.xml"
_DRAC_THRESHOLD = 3.0  # [m/s^2] SUMO's default: a DRAC above this is a conflict
_PET_THRESHOLD = 2.0  # [s] SUMO's default: a PET below this is a conflict


def ssm_options(ids: str | tuple[str, ...], out_dir: Path, cfg: SimConfig) -> tuple[str, ...]:
    """SUMO options that attach the SSM device (TTC, DRAC, PET) to the vehicles ``ids``,
    or to every vehicle when ``ids`` is empty (a run that drives a share of the traffic:
    the whole network's encounters), with the TTC threshold ``cfg.metrics.ssm_ttc`` and
    the range ``cfg.ego.perception_range``."""
    ids = (ids,) if isinstance(ids, str) else ids
    who = ("--device.ssm.explicit", ",".join(ids)) if ids else ("--device.ssm.probability", "1")
    return (
        *who,
        "--device.ssm.measures", "TTC DRAC PET",
        "--device.ssm.thresholds", f"{cfg.metrics.ssm_ttc!r} {_DRAC_THRESHOLD} {_PET_THRESHOLD}",
        "--device.ssm.range", f"{cfg.ego.perception_range!r}",
        "--device.ssm.trajectories", "false",
        "--device.ssm.file", str(out_dir / SSM_FILE),
    )  # fmt: skip


def _minmax(root: ET.Element, tag: str, pick) -> float:
    values = []
    for el in root.iter(tag):
        raw = el.get("value")
        if raw not in (None, "", "NA"):
            value = float(raw)
            if math.isfinite(value):
                values.append(value)
    return pick(values) if values else math.nan


def read_ssm(path: Path, ttc_threshold: float | None = None,
             short_ttc: float = 3.0) -> dict[str, float]:  # fmt: skip
    """SUMO's extremes over every conflict in its output, under sumo_ssm_* keys (NaN:
    none), and the number of conflicts whose minimum TTC fell below ``short_ttc`` [s].
    The keys are there even when SUMO wrote no file (no conflict at all)."""
    out: dict[str, float] = {
        "sumo_ssm_conflicts": 0,
        "sumo_ssm_short_ttc_conflicts": 0,
        "sumo_ssm_short_ttc_s": float(short_ttc),
        "sumo_ssm_min_ttc_s": math.nan,
        "sumo_ssm_max_drac_mps2": math.nan,
        "sumo_ssm_min_pet_s": math.nan,
    }
    if ttc_threshold is not None:
        out["sumo_ssm_ttc_threshold_s"] = float(ttc_threshold)
    if not path.is_file():
        return out
    root = ET.parse(path).getroot()
    out.update({
        "sumo_ssm_conflicts": len(root.findall("conflict")),
        "sumo_ssm_short_ttc_conflicts": sum(
            _minmax(c, "minTTC", min) < short_ttc for c in root.iter("conflict")
        ),
        "sumo_ssm_min_ttc_s": _minmax(root, "minTTC", min),
        "sumo_ssm_max_drac_mps2": _minmax(root, "maxDRAC", max),
        "sumo_ssm_min_pet_s": _minmax(root, "PET", min),
    })  # fmt: skip
    return out
