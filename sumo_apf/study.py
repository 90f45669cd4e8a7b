"""Batch studies: a TOML file that sweeps seeds, demand, planners and configuration values.

```toml
[study]
name = "density"
base = "../../networks/curve.sumocfg"   # a .sumocfg or a scenario .toml, relative to this file
end = 180.0                             # simulated seconds per run (optional)

[sweep]                                 # the runs are the Cartesian product
seed = { start = 1, count = 20 }        # or a list
scale = [0.5, 1.0, 1.5]                 # demand multiplier (SUMO's scale, per vehicle type)
planner = ["apf", "standard", "sumo"]
"apf.step_length" = [0.5, 1.0]          # any configuration value by dotted path
```

Each run gets a stable id: the first 12 hex digits of the SHA-256 of the canonical JSON
of everything that determines it (the content of the base file and of the files it
names, end, seed, scale, planner, the full configuration after overrides, the SUMO
version). The same study on the same inputs gives the same ids; any change gives new ones.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sumo_apf.config import PLANNER_NAMES, SimConfig, default_config, with_overrides
from sumo_apf.errors import ConfigError, InputError
from sumo_apf.scenario import load_scenario, read_toml
from sumo_apf.sumo.session import open_xml, read_sumocfg, sumo_version

STUDY_KEYS = ("name", "base", "end", "ego", "ssm", "description")
# the sweep keys that are not configuration paths
SWEEP_FIXED = ("seed", "scale", "planner", "penetration")


@dataclass(frozen=True)
class RunSpec:
    """One run of a study: everything a worker process needs (plain, picklable values)."""

    run_id: str
    base: str  # absolute path of the .sumocfg or scenario .toml
    end: float | None
    seed: int
    scale: float
    planner: str
    ego_id: str
    overrides: dict[str, Any] = field(default_factory=dict)  # dotted path -> value
    # the share of SUMO's road vehicles the stack drives (None: the one ego ``ego_id``)
    penetration: float | None = None
    ssm: bool = False  # SUMO's SSM device (on every vehicle when a share is driven)

    def sweep_values(self) -> dict[str, Any]:
        share = {} if self.penetration is None else {"penetration": self.penetration}
        return {"seed": self.seed, "scale": self.scale, "planner": self.planner, **share,
                **self.overrides}  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return {"run_id": self.run_id, "base": self.base, "end": self.end, "seed": self.seed,
                "scale": self.scale, "planner": self.planner, "ego_id": self.ego_id,
                "overrides": dict(self.overrides), "penetration": self.penetration,
                "ssm": self.ssm}  # fmt: skip

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RunSpec:
        return cls(**d)


@dataclass(frozen=True)
class Study:
    path: Path
    name: str
    base: Path
    end: float | None
    ego_id: str
    sweep: dict[str, list]  # key -> its values, in file order
    runs: tuple[RunSpec, ...]


def _err(path: Path, msg: str) -> InputError:
    return InputError(f"{path}: {msg}")


def _number(path: Path, key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _err(path, f"{key} = {value!r}: expected a number")
    return float(value)


def _seeds(path: Path, value: Any) -> list[int]:
    if isinstance(value, dict):
        unknown = set(value) - {"start", "count"}
        if unknown or "count" not in value:
            raise _err(path, f"sweep.seed = {value!r}: expected {{ start = N, count = M }} "
                             "or a list of integers")  # fmt: skip
        start, count = value.get("start", 1), value["count"]
        if not all(isinstance(v, int) and not isinstance(v, bool) for v in (start, count)):
            raise _err(path, f"sweep.seed = {value!r}: start and count must be integers")
        if count < 1:
            raise _err(path, f"sweep.seed.count = {count}: expected at least 1")
        return list(range(start, start + count))
    values = _as_list(path, "seed", value)
    for v in values:
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise _err(path, f"sweep.seed value {v!r}: expected an integer >= 0")
    return values


def _as_list(path: Path, key: str, value: Any) -> list:
    values = value if isinstance(value, list) else [value]
    if not values:
        raise _err(path, f"sweep.{key} is empty: expected at least one value")
    if len({json.dumps(v, sort_keys=True) for v in values}) < len(values):
        raise _err(path, f"sweep.{key} = {value!r}: repeated values")
    return values


def _base_config(base: Path) -> tuple[SimConfig, dict]:
    """The base file's configuration and its own defaults (seed, planner, end)."""
    if base.suffix == ".toml":
        sc = load_scenario(base)
        return sc.config, {"seed": sc.seed, "planner": sc.planner, "end": sc.end}
    if base.suffix == ".sumocfg":
        read_sumocfg(base)
        return default_config(), {"seed": 42, "planner": "apf", "end": None}
    raise InputError(f"{base}: study.base must be a .sumocfg or a scenario .toml")


def _files_of_sumocfg(path: Path) -> list[Path]:
    cfg = read_sumocfg(path)
    return [cfg.path, cfg.net_file, *cfg.route_files]


def input_hash(base: Path) -> str:
    """SHA-256 over the base file and every file it names (network, routes)."""
    base = Path(base).resolve()
    if base.suffix == ".toml":
        files = [base, *_files_of_sumocfg(load_scenario(base).network)]
    else:
        files = _files_of_sumocfg(base)
    h = hashlib.sha256()
    for f in files:
        h.update(f.name.encode() + b"\0" + hashlib.sha256(f.read_bytes()).digest())
    return h.hexdigest()


def run_id(base_hash: str, end: float | None, seed: int, scale: float, planner: str,
           cfg: SimConfig, ego_id: str = "ego", version: str | None = None,
           penetration: float | None = None, ssm: bool = False) -> str:  # fmt: skip
    """First 12 hex digits of the SHA-256 of the run's canonical JSON (a penetration and
    SSM enter it only when set, so the ids of one-ego studies stay what they were)."""
    payload = {
        "base_sha256": base_hash, "end": end, "seed": seed, "scale": float(scale),
        "planner": planner, "ego_id": ego_id, "config": cfg.to_dict(),
        "sumo_version": version if version is not None else sumo_version(),
    }  # fmt: skip
    if penetration is not None:
        payload["penetration"] = float(penetration)
    if ssm:
        payload["ssm"] = True
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def _expand_sumo_home(base: str) -> str:
    """``${SUMO_HOME}`` in study.base: SUMO's own scenarios (tools/game/...), from the
    environment's SUMO_HOME or else the installed eclipse-sumo wheel."""
    if "SUMO_HOME" not in base:
        return base
    home = os.environ.get("SUMO_HOME")
    if not home:
        import sumo

        home = sumo.SUMO_HOME
    return base.replace("${SUMO_HOME}", home).replace("$SUMO_HOME", home)


def load_study(path: Path) -> Study:
    """Read and check a study file; every problem is one InputError line naming the key."""
    path = Path(path)
    data = read_toml(path)
    for key in data:
        if key not in ("study", "sweep"):
            raise _err(path, f"unknown table [{key}] (known: study, sweep)")
    if "study" not in data:
        raise _err(path, "missing table [study]")
    st = data["study"]
    if not isinstance(st, dict):
        raise _err(path, "[study] must be a table")
    for key in st:
        if key not in STUDY_KEYS:
            raise _err(path, f"unknown key study.{key} (known: {', '.join(STUDY_KEYS)})")
    if "base" not in st or not isinstance(st["base"], str):
        raise _err(path, "study.base: expected the path of a .sumocfg or scenario .toml")
    name = st.get("name", path.stem)
    if not isinstance(name, str) or not name:
        raise _err(path, f"study.name = {name!r}: expected a non-empty string")
    ego_id = st.get("ego", "ego")
    if not isinstance(ego_id, str) or not ego_id:
        raise _err(path, f"study.ego = {ego_id!r}: expected a vehicle id")
    ssm = st.get("ssm", False)
    if not isinstance(ssm, bool):
        raise _err(path, f"study.ssm = {ssm!r}: expected true or false")
    base = (path.parent / _expand_sumo_home(st["base"])).resolve()
    if not base.is_file():
        raise _err(path, f"study.base '{st['base']}' does not exist ({base})")
    try:
        base_cfg, defaults = _base_config(base)
    except InputError as exc:
        raise _err(path, f"study.base: {exc}") from exc
    end = defaults["end"]
    if "end" in st:
        end = _number(path, "study.end", st["end"])
    if end is not None and not (math.isfinite(end) and end > 0):  # or the base scenario's
        where = "study.end" if "end" in st else "the base scenario's end"
        raise _err(path, f"{where} = {end:g}: expected a finite time > 0 s")

    raw = data.get("sweep", {})
    if not isinstance(raw, dict):
        raise _err(path, "[sweep] must be a table")
    sweep: dict[str, list] = {}
    overrides_keys: list[str] = []
    for key, value in raw.items():
        if key == "seed":
            sweep[key] = _seeds(path, value)
        elif key == "scale":
            values = _as_list(path, key, value)
            for v in values:
                if _number(path, "sweep.scale value", v) <= 0:
                    raise _err(path, f"sweep.scale value {v!r}: expected a number > 0")
            sweep[key] = [float(v) for v in values]
        elif key == "planner":
            values = _as_list(path, key, value)
            for v in values:
                if v not in PLANNER_NAMES:
                    raise _err(path, f"sweep.planner value {v!r}: expected one of "
                                     f"{', '.join(PLANNER_NAMES)}")  # fmt: skip
            sweep[key] = values
        elif key == "penetration":
            values = _as_list(path, key, value)
            for v in values:
                if not 0.0 <= _number(path, "sweep.penetration value", v) <= 1.0:
                    raise _err(path, f"sweep.penetration value {v!r}: expected a share in [0, 1]")
            sweep[key] = [float(v) for v in values]
        elif key in SWEEP_FIXED:
            raise _err(path, f"sweep.{key}: not sweepable")
        elif "." in key:
            values = _as_list(path, key, value)
            for v in values:  # each value alone must be a valid override
                try:
                    with_overrides(base_cfg, {key: v})
                except ConfigError as exc:
                    raise _err(path, f'sweep."{key}": {exc}') from exc
            sweep[key] = values
            overrides_keys.append(key)
        else:
            raise _err(
                path,
                f"unknown sweep key '{key}' (known: seed, scale, planner, penetration, or a "
                'configuration value by dotted path such as "apf.step_length")',
            )
    sweep.setdefault("seed", [defaults["seed"]])
    sweep.setdefault("scale", [1.0])
    sweep.setdefault("planner", [defaults["planner"]])

    base_hash = input_hash(base)
    version = sumo_version()
    keys = list(sweep)
    runs: list[RunSpec] = []
    seen: set[str] = set()
    for combo in itertools.product(*(sweep[k] for k in keys)):
        values = dict(zip(keys, combo, strict=True))
        overrides = {k: values[k] for k in overrides_keys}
        try:
            cfg = with_overrides(base_cfg, overrides) if overrides else base_cfg
        except ConfigError as exc:  # a combination of individually valid values
            raise _err(path, f"sweep combination {overrides}: {exc}") from exc
        share = values.get("penetration")
        rid = run_id(base_hash, end, values["seed"], values["scale"], values["planner"], cfg,
                     ego_id, version, share, ssm)  # fmt: skip
        if rid in seen:
            continue
        seen.add(rid)
        runs.append(RunSpec(rid, str(base), end, values["seed"], values["scale"],
                            values["planner"], ego_id, overrides, share, ssm))  # fmt: skip
    return Study(path.resolve(), name, base, end, ego_id, sweep, tuple(runs))


# -- demand scaling -----------------------------------------------------------------------

_INPUT_FILES = ("net-file", "route-files", "additional-files")


def _input_files(root: ET.Element) -> list[ET.Element]:
    """The options that name files the simulation reads: the net, routes and
    additionals wherever they are, and any other ``*-file(s)`` option of the <input> and
    <gui_only> sections (SUMO's shipped scenarios name a gui-settings-file, which the
    copy must still find)."""
    named = [el for el in root.iter() if el.tag in _INPUT_FILES]
    for section in root:
        if section.tag in ("input", "gui_only"):
            named += [el for el in section if el.tag.endswith(("-file", "-files"))
                      and el.tag not in _INPUT_FILES]  # fmt: skip
    return [el for el in named if el.get("value")]


def write_scaled_sumocfg(sumocfg: Path, scale: float, folder: Path, ego_id: str = "ego") -> Path:
    """A copy of ``sumocfg`` in ``folder`` with absolute paths and the demand scaled.

    The scale is SUMO's own (vehicles dropped or duplicated at random, from the run's
    seed), set as the ``scale`` attribute of every vehicle type in copies of the route
    files, except the ego's: a global ``--scale`` would drop or duplicate the ego too.
    If the ego's type is shared with other vehicles, the ego gets its own copy of it.
    """
    sumocfg = Path(sumocfg).resolve()
    folder.mkdir(parents=True, exist_ok=True)
    root = ET.parse(sumocfg).getroot()
    for el in _input_files(root):
        paths = [(sumocfg.parent / p.strip()).resolve() for p in el.get("value").split(",")]
        if el.tag == "route-files" and scale != 1.0:
            paths = [_scaled_routes(p, scale, folder / f"scaled{i}.{p.name.removesuffix('.gz')}",
                                    ego_id) for i, p in enumerate(paths)]  # fmt: skip
        el.set("value", ",".join(str(p) for p in paths))
    out = folder / sumocfg.name
    ET.ElementTree(root).write(out, encoding="UTF-8", xml_declaration=True)
    return out


def _scaled_routes(src: Path, scale: float, dst: Path, ego_id: str) -> Path:
    """A plain-XML copy of route file ``src`` (plain or gzip) with the types scaled."""
    with open_xml(src) as f:
        tree = ET.parse(f)
    root = tree.getroot()
    ego_type = None
    users: dict[str, int] = {}
    for el in root.iter():
        if el.tag in ("vehicle", "flow", "trip", "person") and el.get("type"):
            users[el.get("type")] = users.get(el.get("type"), 0) + 1
            if el.tag == "vehicle" and el.get("id") == ego_id:
                ego_type = el.get("type")
    for vt in list(root.iter("vType")):
        if vt.get("id") == ego_type:
            if users.get(ego_type, 0) > 1:  # shared: the ego gets an unscaled copy
                clone = ET.Element("vType", dict(vt.attrib))
                clone.set("id", f"{ego_type}__ego")
                clone.set("scale", "1")
                root.insert(list(root).index(vt) + 1, clone)
                for veh in root.iter("vehicle"):
                    if veh.get("id") == ego_id:
                        veh.set("type", clone.get("id"))
                vt.set("scale", repr(scale))
            continue
        vt.set("scale", repr(float(vt.get("scale", 1.0)) * scale))
    tree.write(dst, encoding="UTF-8", xml_declaration=True)
    return dst
