"""Build tests/data/osm_streets/: a synthetic OpenStreetMap extract converted the
way OSM Web Wizard converts a real one (gzipped network, trips, its netconvert options).

    python tools/build_osm_streets.py [--out DIR]

The extract (``synthetic.osm``, written here) has what real town maps have and the
other test roads lack: a curved 2-lane motorway with an on-ramp (``--ramps.guess``
makes its acceleration lane) and an exit, a 4 x 4 block grid of residential streets
tagged ``lanes=1`` for both directions (SUMO builds them as two 1.6 m lanes, narrower
than two cars) with signals at alternate crossings, a roundabout, and netconvert's
default turnarounds at every junction. Trips come from randomTrips (validated), as
OSM Web Wizard makes them; vehicles are ``0``, ``1``, ...
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path

import sumolib

OUT = Path(__file__).resolve().parents[1] / "tests" / "data" / "osm_streets"
LAT0, LON0 = 52.50, 13.40  # [deg] where the extract lies (any place would do)
# OSM Web Wizard's netconvert options for a car-only network
NETCONVERT = ("--geometry.remove", "--ramps.guess", "--junctions.join", "--tls.guess-signals",
              "--tls.discard-simple", "--tls.join", "--tls.default-type", "actuated",
              "--roundabouts.guess", "--output.street-names",
              "--output.original-names")  # fmt: skip
SUMOCFG = """<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="osm.net.xml.gz"/>
        <route-files value="osm.passenger.trips.xml"/>
    </input>
    <processing>
        <ignore-route-errors value="true"/>
        <tls.actuated.jam-threshold value="30"/>
    </processing>
    <routing>
        <device.rerouting.adaptation-steps value="18"/>
        <device.rerouting.adaptation-interval value="10"/>
    </routing>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
"""


class Extract:
    """Nodes and ways of an OSM file, placed in metres east / north of (LAT0, LON0)."""

    def __init__(self) -> None:
        self.nodes: dict[int, tuple[float, float, dict]] = {}
        self.ways: list[tuple[list[int], dict]] = []

    def node(self, x: float, y: float, **tags: str) -> int:
        nid = len(self.nodes) + 1
        lat = LAT0 + y / 111320.0
        lon = LON0 + x / (111320.0 * math.cos(math.radians(LAT0)))
        self.nodes[nid] = (lat, lon, tags)
        return nid

    def way(self, nodes: list[int], **tags: str) -> list[int]:
        self.ways.append((nodes, tags))
        return nodes

    def xml(self) -> str:
        def tags(t: dict) -> str:
            return "".join(f'<tag k="{k}" v="{v}"/>' for k, v in t.items())

        lines = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6">']
        for nid, (lat, lon, t) in self.nodes.items():
            lines.append(f'<node id="{nid}" lat="{lat:.7f}" lon="{lon:.7f}" version="1">'
                         f"{tags(t)}</node>")  # fmt: skip
        for wid, (nodes, t) in enumerate(self.ways, start=1000):
            refs = "".join(f'<nd ref="{n}"/>' for n in nodes)
            lines.append(f'<way id="{wid}" version="1">{refs}{tags(t)}</way>')
        lines.append("</osm>")
        return "\n".join(lines) + "\n"


def extract() -> Extract:
    osm = Extract()
    motorway = {"highway": "motorway", "lanes": "2", "oneway": "yes", "maxspeed": "100"}
    link = {"highway": "motorway_link", "lanes": "1", "oneway": "yes", "maxspeed": "60"}
    # the motorway: an arc of radius 800 m over 1.2 rad, eastbound
    arc = [osm.node(1000 + 800 * math.sin(a), -300 + 800 * (1 - math.cos(a)))
           for a in (-0.6 + 1.2 * k / 40 for k in range(41))]  # fmt: skip
    osm.way([osm.node(-100, -300), arc[0]], **motorway)
    osm.way(arc, **motorway)
    ramp = osm.way([osm.node(700, -150), osm.node(760, -200), osm.node(820, -240), arc[15]],
                   **link)  # fmt: skip
    exit_ = osm.way([arc[30], osm.node(1500, -250), osm.node(1550, -180),
                     osm.node(1580, -100)], **link)  # fmt: skip
    # the town: 4 x 4 blocks of 150 m, signals at alternate inner crossings
    grid = {}
    for i in range(5):
        for j in range(5):
            signal = 0 < i < 4 and 0 < j < 4 and (i + j) % 2 == 0
            grid[i, j] = osm.node(100 + 150 * i, -150 + 150 * j,
                                  **({"highway": "traffic_signals"} if signal else {}))  # fmt: skip
    for j in range(5):  # west-east: a primary road, residential streets with lanes=1
        tags = ({"highway": "primary", "lanes": "2"} if j == 0 else
                {"highway": "residential", "lanes": "1"})  # fmt: skip
        osm.way([grid[i, j] for i in range(5)], maxspeed="50", **tags)
    for i in range(5):  # south-north
        osm.way([grid[i, j] for j in range(5)], maxspeed="50",
                highway="secondary" if i == 2 else "residential")  # fmt: skip
    osm.way([grid[4, 0], ramp[0]], highway="primary", lanes="2", maxspeed="50")
    east = osm.way([exit_[-1], osm.node(1580, 200), osm.node(1300, 450)],
                   highway="primary", maxspeed="70")  # fmt: skip
    north = osm.way([grid[4, 4], osm.node(900, 450), osm.node(1100, 450)],
                    highway="primary", maxspeed="50")  # fmt: skip
    ring = [osm.node(1200 + 25 * math.cos(a), 450 + 25 * math.sin(a))
            for a in (2 * math.pi * k / 12 for k in range(12))]  # fmt: skip
    osm.way([*ring, ring[0]], highway="primary", junction="roundabout", oneway="yes")
    osm.way([north[-1], ring[6]], highway="primary", maxspeed="50")
    osm.way([east[-1], ring[0]], highway="primary", maxspeed="70")
    osm.way([ring[3], osm.node(1200, 700)], highway="residential")
    return osm


def build(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "synthetic.osm").write_text(extract().xml())
    subprocess.run([sumolib.checkBinary("netconvert"), "--osm-files", "synthetic.osm",
                    "-o", "osm.net.xml.gz", *NETCONVERT], cwd=out, check=True,
                   capture_output=True)  # fmt: skip
    import sumo  # the eclipse-sumo wheel: its tools folder

    random_trips = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
    subprocess.run([sys.executable, str(random_trips), "-n", "osm.net.xml.gz",
                    "--fringe-factor", "5", "-p", "1.5", "-o", "osm.passenger.trips.xml",
                    "--validate", "--seed", "7", "--end", "600", "--min-distance", "300"],
                   cwd=out, check=True, capture_output=True)  # fmt: skip
    (out / "routes.rou.xml").unlink(missing_ok=True)  # --validate's intermediate routes
    (out / "osm.sumocfg").write_text(SUMOCFG)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=OUT, help="output folder")
    build(parser.parse_args(argv).out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
