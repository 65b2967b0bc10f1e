"""Tiny networks built with the real netconvert, shared by the tests."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import sumo

NETCONVERT = Path(sumo.SUMO_HOME) / "bin" / "netconvert"


def build_net(directory: Path, name: str, nodes: str, edges: str, keep_offsets: bool = True) -> Path:
    """Write plain-XML nodes/edges and run netconvert; coordinates are kept as given unless
    keep_offsets is False (then netconvert shifts the network to start at the origin)."""
    nod, edg, out = directory / f"{name}.nod.xml", directory / f"{name}.edg.xml", directory / f"{name}.net.xml"
    nod.write_text(f"<nodes>{nodes}</nodes>")
    edg.write_text(f"<edges>{edges}</edges>")
    subprocess.run([str(NETCONVERT), "--node-files", str(nod), "--edge-files", str(edg), "-o", str(out),
                    *(["--offset.disable-normalization"] if keep_offsets else []), "--no-turnarounds", "--no-warnings"],
                   check=True, capture_output=True, env={**os.environ, "SUMO_HOME": sumo.SUMO_HOME})
    return out


def write_osm(path: Path, lat0: float = 52.0, lon0: float = 13.0) -> Path:
    """A small OpenStreetMap extract (metres east/north of lat0/lon0 converted to degrees): a
    roundabout of radius 25 m (12 nodes, junction=roundabout, 30 km/h) whose four arms end 250 m out
    on a 500 m square, and a street crossing the square's east side at a node tagged
    traffic_signals; 50 km/h elsewhere."""
    import math

    m_lat = 1.0 / 111_195.0
    m_lon = m_lat / math.cos(math.radians(lat0))
    nodes: list[tuple[int, float, float, dict]] = []
    ways: list[tuple[list[int], dict]] = []

    def node(x: float, y: float, **tags) -> int:
        nodes.append((len(nodes) + 1, lat0 + y * m_lat, lon0 + x * m_lon, tags))
        return len(nodes)

    ring = [node(25 * math.cos(2 * math.pi * k / 12), 25 * math.sin(2 * math.pi * k / 12)) for k in range(12)]
    ways.append((ring + [ring[0]], {"highway": "secondary", "junction": "roundabout", "maxspeed": "30", "name": "Ring"}))
    ends = {}
    for k, (dx, dy) in zip((0, 3, 6, 9), ((1, 0), (0, 1), (-1, 0), (0, -1))):  # counter-clockwise ring
        ends[k] = node(250 * dx, 250 * dy)
        ways.append(([ring[k], node(140 * dx, 140 * dy), ends[k]],
                     {"highway": "secondary", "maxspeed": "50", "name": f"Arm {k}"}))
    signal = node(250, 125, highway="traffic_signals")
    corners = [node(250, 250), node(-250, 250), node(-250, -250), node(250, -250)]
    ways.append(([ends[0], signal, corners[0], ends[3], corners[1], ends[6], corners[2], ends[9], corners[3],
                  ends[0]], {"highway": "residential", "maxspeed": "50", "name": "Square"}))
    ways.append(([node(400, 125), signal, node(100, 125)], {"highway": "residential", "maxspeed": "50", "name": "Cross"}))
    out = ['<?xml version="1.0" encoding="UTF-8"?>', '<osm version="0.6" generator="cosim tests">']
    for nid, lat, lon, tags in nodes:
        inner = "".join(f'<tag k="{k}" v="{v}"/>' for k, v in tags.items())
        out.append(f'<node id="{nid}" version="1" lat="{lat:.7f}" lon="{lon:.7f}">{inner}</node>')
    for wid, (refs, tags) in enumerate(ways, start=1000):
        inner = "".join(f'<nd ref="{r}"/>' for r in refs) + "".join(f'<tag k="{k}" v="{v}"/>' for k, v in tags.items())
        out.append(f'<way id="{wid}" version="1">{inner}</way>')
    out.append("</osm>")
    Path(path).write_text("\n".join(out) + "\n")
    return Path(path)
