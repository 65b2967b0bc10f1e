"""Write the plain-XML sources of the built-in networks (nodes, edges, types).

The committed .nod.xml/.edg.xml files are the sources that networks/build.py feeds to netconvert.
They are generated here because round roundabouts and bends need many shape points that nobody
should type by hand. Edit this file, run it, then run build.py:

    python networks/author_sources.py            # rewrite every source
    python networks/author_sources.py --check    # exit 1 if a committed source differs

Coordinates are metres, x east, y north; netconvert shifts them so the network starts at (0, 0).
Right-hand traffic: roundabouts circulate counter-clockwise.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent

TOWN_SPEED_MPS = 13.89  # 50 km/h
# Rings and the hairpin are slower so that lateral acceleration stays near 3 m/s^2
# (SUMO drivers do not slow down for curvature inside an edge).
SLOW_SPEED_MPS = 8.33  # 30 km/h
LANE_WIDTH_M = 3.3
ARC_STEP_DEG = 5.0

TYPES = (
    # id, lanes, speed, priority
    ("town1", 1, TOWN_SPEED_MPS, 2),
    ("town2", 2, TOWN_SPEED_MPS, 3),
    ("ring1", 1, SLOW_SPEED_MPS, 4),
    ("ring2", 2, SLOW_SPEED_MPS, 4),
    ("slow1", 1, SLOW_SPEED_MPS, 2),
)


@dataclass
class Edge:
    id: str
    from_node: str
    to_node: str
    type: str
    shape: list[tuple[float, float]] | None = None
    priority: int | None = None
    spread_center: bool = False


@dataclass
class NetSource:
    name: str
    nodes: dict[str, tuple[float, float, str]] = field(default_factory=dict)
    edges: list[Edge] = field(default_factory=list)
    roundabouts: list[tuple[list[str], list[str]]] = field(default_factory=list)

    def node(self, node_id: str, x: float, y: float, kind: str = "priority") -> str:
        if node_id in self.nodes:
            raise ValueError(f"{self.name}: duplicate node {node_id}")
        self.nodes[node_id] = (x, y, kind)
        return node_id

    def road(self, a: str, b: str, type_id: str, shape: list[tuple[float, float]] | None = None,
             priority: int | None = None) -> None:
        """A two-way road: one edge each way, lanes laid to the right of the shared centre line."""
        self.edges.append(Edge(f"{a}_{b}", a, b, type_id, shape, priority))
        self.edges.append(Edge(f"{b}_{a}", b, a, type_id, shape[::-1] if shape else None, priority))

    def roundabout(self, prefix: str, cx: float, cy: float, radius_m: float,
                   arms: dict[str, float], type_id: str) -> dict[str, str]:
        """A counter-clockwise ring with one node per arm (angle in degrees), round arc edges between."""
        order = sorted(arms.items(), key=lambda kv: kv[1] % 360.0)
        node_ids = {}
        for arm, angle in order:
            rad = math.radians(angle)
            node_ids[arm] = self.node(f"{prefix}{arm}", cx + radius_m * math.cos(rad), cy + radius_m * math.sin(rad))
        ring_nodes, ring_edges = [], []
        for i, (arm, angle) in enumerate(order):
            next_arm, next_angle = order[(i + 1) % len(order)]
            start = angle % 360.0
            end = next_angle % 360.0
            if end <= start:
                end += 360.0
            edge_id = f"{node_ids[arm]}_{node_ids[next_arm]}"
            self.edges.append(Edge(edge_id, node_ids[arm], node_ids[next_arm], type_id,
                                   arc(cx, cy, radius_m, start, end), spread_center=True))
            ring_nodes.append(node_ids[arm])
            ring_edges.append(edge_id)
        self.roundabouts.append((ring_nodes, ring_edges))
        return node_ids


def arc(cx: float, cy: float, radius_m: float, start_deg: float, end_deg: float) -> list[tuple[float, float]]:
    """Points on a circle from start to end angle (counter-clockwise if end > start), ends included."""
    steps = max(2, int(math.ceil(abs(end_deg - start_deg) / ARC_STEP_DEG)))
    pts = []
    for k in range(steps + 1):
        a = math.radians(start_deg + (end_deg - start_deg) * k / steps)
        pts.append((cx + radius_m * math.cos(a), cy + radius_m * math.sin(a)))
    return pts


def roundabout_net() -> NetSource:
    """Single-lane ring (R 22 m), four 228 m approaches, a 500 m square loop joining their ends."""
    net = NetSource("roundabout")
    ring = net.roundabout("r", 0.0, 0.0, 22.0, {"E": 0.0, "N": 90.0, "W": 180.0, "S": 270.0}, "ring1")
    outer = {"E": (250.0, 0.0), "N": (0.0, 250.0), "W": (-250.0, 0.0), "S": (0.0, -250.0)}
    for arm, (x, y) in outer.items():
        net.node(f"o{arm}", x, y)
        net.road(f"o{arm}", ring[arm], "town1")
    corners = {"NE": (250.0, 250.0), "NW": (-250.0, 250.0), "SW": (-250.0, -250.0), "SE": (250.0, -250.0)}
    for name, (x, y) in corners.items():
        net.node(f"c{name}", x, y)
    for a, c, b in (("E", "NE", "N"), ("N", "NW", "W"), ("W", "SW", "S"), ("S", "SE", "E")):
        net.road(f"o{a}", f"c{c}", "town1")
        net.road(f"c{c}", f"o{b}", "town1")
    return net


def roundabout2_net() -> NetSource:
    """Two-lane ring (R 30 m), five two-lane 250 m approaches, a pentagon loop joining their ends."""
    net = NetSource("roundabout2")
    angles = {f"{k}": 90.0 + 72.0 * k for k in range(5)}
    ring = net.roundabout("r", 0.0, 0.0, 30.0, angles, "ring2")
    outer_r = 280.0
    for arm, angle in angles.items():
        rad = math.radians(angle)
        net.node(f"o{arm}", outer_r * math.cos(rad), outer_r * math.sin(rad))
        net.road(f"o{arm}", ring[arm], "town2")
    for k in range(5):
        net.road(f"o{k}", f"o{(k + 1) % 5}", "town1")
    return net


def grid_net() -> NetSource:
    """4x4 junctions, 170 m blocks; the 4 inner junctions are signalised, the border ones priority.

    Row y=170 and column x=340 have two lanes per direction, the other streets one.
    """
    net = NetSource("grid")
    block = 170.0
    n = 4
    for i in range(n):
        for j in range(n):
            inner = 0 < i < n - 1 and 0 < j < n - 1
            net.node(f"g{i}{j}", i * block, j * block, "traffic_light" if inner else "priority")
    for j in range(n):
        for i in range(n - 1):
            net.road(f"g{i}{j}", f"g{i + 1}{j}", "town2" if j == 1 else "town1")
    for i in range(n):
        for j in range(n - 1):
            net.road(f"g{i}{j}", f"g{i}{j + 1}", "town2" if i == 2 else "town1")
    return net


def town_net() -> NetSource:
    """Two roundabouts joined by a signalised two-lane avenue, a priority street loop to the north,
    a southern street and a hairpin road, with 90-degree corners. See docs/networks.md for a sketch."""
    net = NetSource("town")
    ra = net.roundabout("ra", 0.0, 0.0, 22.0, {"E": 0.0, "N": 90.0, "S": 270.0}, "ring1")
    rb = net.roundabout("rb", 1200.0, 0.0, 25.0, {"N": 90.0, "W": 180.0, "S": 270.0}, "ring1")
    net.node("t1", 400.0, 0.0, "traffic_light")
    net.node("t2", 800.0, 0.0, "traffic_light")
    net.node("p1", 400.0, 400.0)
    net.node("p2", 800.0, 400.0)
    net.node("s2", 400.0, -300.0)
    net.node("s3", 800.0, -300.0)
    net.node("cNW", 0.0, 400.0)
    net.node("cNE", 1200.0, 400.0)
    net.node("cSW", 0.0, -300.0)
    net.node("h", 1200.0, -200.0)
    # Avenue: roundabout A - two traffic lights - roundabout B.
    net.road(ra["E"], "t1", "town2")
    net.road("t1", "t2", "town2")
    net.road("t2", rb["W"], "town2")
    # Northern street with two priority T-junctions and two 90-degree corners.
    for a, b in ((ra["N"], "cNW"), ("cNW", "p1"), ("p1", "p2"), ("p2", "cNE"), ("cNE", rb["N"])):
        net.road(a, b, "town1", priority=2)
    # Cross streets through the signals.
    for a, b in (("t1", "p1"), ("t2", "p2"), ("t1", "s2"), ("t2", "s3")):
        net.road(a, b, "town1", priority=1)
    # Southern street with a 90-degree corner.
    for a, b in ((ra["S"], "cSW"), ("cSW", "s2"), ("s2", "s3")):
        net.road(a, b, "town1", priority=2)
    # Hairpin: east along y=-300, a 180-degree bend of radius 25 m, back west, then a right-hand
    # quarter circle of radius 30 m up to h.
    hairpin = [(800.0, -300.0)]
    hairpin += arc(1300.0, -275.0, 25.0, -90.0, 90.0)
    hairpin += arc(1230.0, -220.0, 30.0, -90.0, -180.0)
    hairpin += [(1200.0, -200.0)]
    net.road("s3", "h", "slow1", shape=hairpin)
    net.road("h", rb["S"], "town1", priority=2)
    return net


NETWORKS = {"roundabout": roundabout_net, "roundabout2": roundabout2_net, "grid": grid_net, "town": town_net}


def _num(v: float) -> str:
    return f"{round(v, 2) + 0.0:.2f}"  # + 0.0 turns -0.0 into 0.0


def _shape(points: list[tuple[float, float]]) -> str:
    return " ".join(f"{_num(x)},{_num(y)}" for x, y in points)


def render_types() -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- Written by networks/author_sources.py; edit that file, not this one. -->",
             "<types>"]
    for type_id, lanes, speed, prio in TYPES:
        lines.append(f'    <type id="{type_id}" numLanes="{lanes}" speed="{speed:.2f}" priority="{prio}" '
                     f'width="{LANE_WIDTH_M:.2f}"/>')
    lines.append("</types>")
    return "\n".join(lines) + "\n"


def render_nodes(net: NetSource) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- Written by networks/author_sources.py; edit that file, not this one. -->",
             "<nodes>"]
    for node_id, (x, y, kind) in net.nodes.items():
        lines.append(f'    <node id="{node_id}" x="{_num(x)}" y="{_num(y)}" type="{kind}"/>')
    lines.append("</nodes>")
    return "\n".join(lines) + "\n"


def render_edges(net: NetSource) -> str:
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- Written by networks/author_sources.py; edit that file, not this one. -->",
             "<edges>"]
    for e in net.edges:
        attrs = f'id="{e.id}" from="{e.from_node}" to="{e.to_node}" type="{e.type}"'
        if e.priority is not None:
            attrs += f' priority="{e.priority}"'
        if e.spread_center:
            attrs += ' spreadType="center"'
        if e.shape:
            attrs += f' shape="{_shape(e.shape)}"'
        lines.append(f"    <edge {attrs}/>")
    for nodes, edges in net.roundabouts:
        lines.append(f'    <roundabout nodes="{" ".join(nodes)}" edges="{" ".join(edges)}"/>')
    lines.append("</edges>")
    return "\n".join(lines) + "\n"


def sources() -> dict[Path, str]:
    """Every source file this script owns, path -> text."""
    out = {HERE / "common.typ.xml": render_types()}
    for name, make in NETWORKS.items():
        net = make()
        out[HERE / name / f"{name}.nod.xml"] = render_nodes(net)
        out[HERE / name / f"{name}.edg.xml"] = render_edges(net)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only compare with the committed files")
    args = parser.parse_args(argv)
    stale = []
    for path, text in sources().items():
        current = path.read_text(encoding="utf-8") if path.exists() else None
        if current == text:
            continue
        if args.check:
            stale.append(path)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(path)
        print(f"wrote {path.relative_to(HERE.parent)}")
    for path in stale:
        print(f"stale: {path.relative_to(HERE.parent)}", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
