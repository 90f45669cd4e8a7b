"""Reading a .sumocfg and running one SUMO simulation (libsumo, or traci + sumo-gui)."""

from __future__ import annotations

import gzip
import importlib.metadata
import xml.etree.ElementTree as ET
import zlib
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from xml.parsers import expat

import sumolib

from sumo_apf.errors import InputError, SimulationError


@dataclass(frozen=True)
class SumoConfig:
    path: Path  # the .sumocfg
    net_file: Path
    route_files: tuple[Path, ...]
    step_length: float  # [s]
    begin: float  # [s]
    end: float | None  # [s] None = until the ego's route ends


_GZIP_MAGIC = b"\x1f\x8b"
# what a truncated or corrupt gzip file raises while it is read
_GZIP_ERRORS = (gzip.BadGzipFile, EOFError, zlib.error)


def open_xml(path: Path):
    """``path`` opened for reading in binary, decompressed if it is gzip: SUMO and sumolib
    read both, and OSM Web Wizard writes its network as ``osm.net.xml.gz``."""
    if not Path(path).is_file():
        raise InputError(f"{path}: file does not exist")
    with open(path, "rb") as f:
        zipped = f.read(2) == _GZIP_MAGIC
    return gzip.open(path, "rb") if zipped else open(path, "rb")


def parse_xml(path: Path) -> ET.Element:
    """The root element of an XML file, plain or gzip; malformed: InputError."""
    try:
        with open_xml(path) as f:
            return ET.parse(f).getroot()
    except ET.ParseError as exc:
        raise InputError(f"{path}: malformed XML ({exc})") from exc
    except _GZIP_ERRORS as exc:
        raise InputError(f"{path}: not a readable gzip file ({exc})") from exc


def check_well_formed(path: Path) -> None:
    """InputError unless ``path`` (plain or gzip) is well-formed XML. expat alone, no tree:
    a 24 MB city network's tree took 1.5 s and its memory only to be thrown away."""
    parser = expat.ParserCreate()
    try:
        with open_xml(path) as f:
            parser.ParseFile(f)
    except expat.ExpatError as exc:
        raise InputError(f"{path}: malformed XML ({exc})") from exc
    except _GZIP_ERRORS as exc:
        raise InputError(f"{path}: not a readable gzip file ({exc})") from exc


def _option(root: ET.Element, name: str) -> str | None:
    for el in root.iter(name):
        return el.get("value")
    return None


def _float_option(root: ET.Element, path: Path, name: str, default: float | None):
    raw = _option(root, name)
    if raw is None:
        return default
    try:
        return float(raw)
    except ValueError:
        raise InputError(f"{path}: <{name} value={raw!r}> is not a number") from None


def read_sumocfg(path: Path) -> SumoConfig:
    """Parse and check a .sumocfg: the files it names exist and are well-formed XML."""
    path = Path(path)
    if path.suffix != ".sumocfg":
        raise InputError(f"{path}: expected a .sumocfg file")
    root = parse_xml(path)
    net = _option(root, "net-file")
    if not net:
        raise InputError(f"{path}: no <net-file> in <input>")
    base = path.parent
    net_file = (base / net).resolve()
    if not net_file.is_file():
        raise InputError(f"{path}: net-file '{net}' does not exist ({net_file})")
    routes = tuple(
        (base / r.strip()).resolve() for r in (_option(root, "route-files") or "").split(",") if r
    )
    for r in routes:
        if not r.is_file():
            raise InputError(f"{path}: route file '{r.name}' does not exist ({r})")
    for f in (net_file, *routes):
        check_well_formed(f)
    step = _float_option(root, path, "step-length", 1.0)
    if step <= 0:
        raise InputError(f"{path}: step-length {step} must be > 0")
    begin = _float_option(root, path, "begin", 0.0)
    end = _float_option(root, path, "end", None)
    if end is not None and end < 0:  # SUMO's -1: no end
        end = None
    return SumoConfig(path.resolve(), net_file, routes, step, begin, end)


class SumoSession:
    """One running simulation; ``api`` is the libsumo or traci module (same interface)."""

    def __init__(
        self,
        config: SumoConfig,
        seed: int,
        gui: bool = False,
        extra_args: tuple[str, ...] = (),
    ) -> None:
        self.config = config
        self.seed = seed
        self.gui = gui
        self.extra_args = extra_args
        self.api: ModuleType | None = None

    def command(self) -> list[str]:
        binary = sumolib.checkBinary("sumo-gui" if self.gui else "sumo")
        return [
            binary,
            "-c", str(self.config.path),
            "--seed", str(self.seed),
            # Report physical contact only, and remove nobody: the run goes on and counts it.
            "--collision.action", "warn",
            "--collision.mingap-factor", "0",
            "--collision.check-junctions", "true",
            "--no-step-log", "true",
            "--duration-log.disable", "true",
            "--verbose", "false",
            *self.extra_args,
        ]  # fmt: skip

    def __enter__(self) -> SumoSession:
        if self.gui:
            import traci as api
        else:
            import libsumo as api
        try:
            api.start(self.command())
        except Exception as exc:  # libsumo raises its own TraCIException/FatalTraCIError
            raise SimulationError(f"{self.config.path}: SUMO refused to start ({exc})") from exc
        self.api = api
        return self

    def __exit__(self, *exc) -> None:
        if self.api is not None:
            self.api.close()
            self.api = None


def sumo_version() -> str:
    """The installed SUMO release (eclipse-sumo, libsumo and sumolib are pinned together)."""
    return importlib.metadata.version("eclipse-sumo")
