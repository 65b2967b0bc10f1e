"""Find SUMO networks by name, path or `sumo:<folder>`, and summarise them.

Specs accepted by `resolve_network`:
- a built-in name (`roundabout`, `grid`, ...): `networks/<name>/<name>.net.xml` in this repository;
- a path to a `.net.xml` or `.net.xml.gz` (scenario files hand it over already absolute);
- `sumo:<folder>`: a network shipped with the installed eclipse-sumo package under
  `<sumo.SUMO_HOME>/tools/game/<folder>` (e.g. `sumo:A10KW`, `sumo:DRT`). The folder is found through
  the `sumo` Python package, never through the SUMO_HOME environment variable;
- `user:<name>`: a network imported with `cosim networks import` (cosim/osm.py), stored as
  `<user networks folder>/<name>/<name>.net.xml` (`user_networks_dir`: $COSIM_NETWORKS_DIR, else
  $XDG_DATA_HOME/cosim/networks, else ~/.local/share/cosim/networks).

Not every network can host a pursuit (`usability`): `cosim networks` lists those that cannot apart,
with the reason.
"""

from __future__ import annotations

import difflib
import functools
import gzip
import heapq
import math
import os
import re
import xml.etree.ElementTree as ET
import xml.parsers.expat
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Mapping, Optional

from cosim.errors import NetworkError

BUILTIN_DIR = Path(__file__).resolve().parents[1] / "networks"
SUMO_PREFIX = "sumo:"
USER_PREFIX = "user:"
USER_NETWORKS_ENV = "COSIM_NETWORKS_DIR"
NetworkKind = Literal["builtin", "file", "sumo", "user"]
_USER_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")

# What `usability` asks of a network, for a scenario with the default ego, gap and target:
# a start edge that holds them (1 + 3.7 + 10 + 4.7 + 5 m, see Traffic), and routes that last at
# least this long at the default target speed (0.6 of the speed limits) where they do not loop.
USABLE_START_EDGE_M = 25.0
USABLE_MIN_DRIVE_S = 30.0
DEFAULT_SPEED_FACTOR = 0.6
_FAST_ROAD_SHARE = 0.1  # a target faster than the ego on more of the roads than this loses it

_NET_SUFFIXES = (".net.xml", ".net.xml.gz")
_ROOT_SNIFF_LIMIT_BYTES = 1 << 20  # the root element follows netconvert's header comment, a few KB at most
_SNIFF_CHUNK_BYTES = 16 << 10


@dataclass(frozen=True)
class NetworkRef:
    """A resolved network. For built-ins and SUMO networks `name` is the spec that resolves back to it
    (`town`, `sumo:A10KW`); for files it is the file name without `.net.xml[.gz]`."""

    name: str
    path: Path
    kind: NetworkKind


@dataclass(frozen=True)
class NetworkStats:
    """Counts of one network.

    junctions: `<junction>` elements except `internal` ones and `dead_end` ones (every junction a
    vehicle can cross or turn at, including the 2-way nodes of curves and corners).
    roundabouts: `<roundabout>` elements. traffic_lights: `<tlLogic>` programs.
    edges / lane_km: normal edges only (no internal, crossing or walking-area edges) and the sum of
    their lanes' lengths in km.
    """

    name: str
    junctions: int
    roundabouts: int
    traffic_lights: int
    lane_km: float
    edges: int


def builtin_names() -> list[str]:
    """Built-in networks: folders of networks/ that hold their sources or a built `<name>.net.xml`."""
    if not BUILTIN_DIR.is_dir():
        return []
    return sorted(d.name for d in BUILTIN_DIR.iterdir()
                  if d.is_dir() and ((d / f"{d.name}.nod.xml").exists() or (d / f"{d.name}.net.xml").exists()))


def user_networks_dir() -> Path:
    """Where `cosim networks import` stores networks: $COSIM_NETWORKS_DIR, else
    $XDG_DATA_HOME/cosim/networks, else ~/.local/share/cosim/networks."""
    env = os.environ.get(USER_NETWORKS_ENV, "").strip()
    if env:
        return Path(env).expanduser()
    data = os.environ.get("XDG_DATA_HOME", "").strip() or "~/.local/share"
    return Path(data).expanduser() / "cosim" / "networks"


def user_network_names() -> list[str]:
    """Imported networks: folders of the user networks folder that hold `<name>.net.xml`."""
    root = user_networks_dir()
    if not root.is_dir():
        return []
    return sorted(d.name for d in root.iterdir() if d.is_dir() and (d / f"{d.name}.net.xml").is_file())


def check_user_name(name: str) -> str:
    """A name for an imported network: letters, digits, `_`, `.`, `-`, not starting with a dot."""
    if not isinstance(name, str) or not _USER_NAME.fullmatch(name):
        raise NetworkError(f"--name {name!r}: use letters, digits, '_', '.' or '-' (starting with a letter or digit)")
    return name


def _sumo_game_dir() -> Path:
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError as exc:
        raise NetworkError("sumo: networks need the eclipse-sumo package, which is not installed") from exc
    return Path(sumo.SUMO_HOME) / "tools" / "game"


def _net_files(folder: Path) -> list[Path]:
    return sorted(p for p in folder.iterdir() if p.is_file() and p.name.endswith(_NET_SUFFIXES))


def _pick_net_file(folder: Path) -> Path | None:
    files = _net_files(folder)
    if not files:
        return None
    for preferred in ("osm.net.xml", "osm.net.xml.gz"):
        for f in files:
            if f.name == preferred:
                return f
    return files[0]


def sumo_network_folders() -> list[str]:
    """Folders of the installed SUMO's tools/game that hold a .net.xml."""
    game = _sumo_game_dir()
    if not game.is_dir():
        return []
    return sorted(d.name for d in game.iterdir() if d.is_dir() and _net_files(d))


def looks_like_path(spec: str) -> bool:
    """Whether a network spec names a file rather than a built-in network (the one rule for it)."""
    return spec.endswith((".xml", ".xml.gz")) or "/" in spec or "\\" in spec or spec.startswith(".")


def _strip_net_suffix(name: str) -> str:
    for suffix in _NET_SUFFIXES + (".xml.gz", ".xml", ".gz"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


class _RootFound(Exception):
    def __init__(self, tag: str):
        self.tag = tag


def _root_element(path: Path) -> str:
    """Tag of the first element, reading only as much of the (possibly gzipped) file as needed."""
    parser = xml.parsers.expat.ParserCreate()

    def start(tag, _attrs):
        raise _RootFound(tag)

    parser.StartElementHandler = start
    read = 0
    try:
        with _open_net(path) as f:
            while read < _ROOT_SNIFF_LIMIT_BYTES:
                chunk = f.read(_SNIFF_CHUNK_BYTES)
                if not chunk:
                    parser.Parse(b"", True)
                    break
                read += len(chunk)
                parser.Parse(chunk, False)
    except _RootFound as found:
        return found.tag
    except xml.parsers.expat.ExpatError as exc:
        if read == 0:
            raise NetworkError(f"{path}: not a SUMO network: the file is empty") from None
        raise NetworkError(f"{path}: not a SUMO network: not well-formed XML ({exc})") from None
    except (OSError, EOFError, zlib.error) as exc:  # bad gzip data, unreadable file
        raise NetworkError(f"{path}: cannot be read as a SUMO network: {exc}") from None
    raise NetworkError(f"{path}: not a SUMO network: no XML element in its first {read} bytes")


def _check_is_network(path: Path, spec: str) -> None:
    tag = _root_element(path)
    if tag != "net":
        raise NetworkError(f"{path}: not a SUMO network (root element <{tag}>, expected <net>)")


def resolve_network(spec: str) -> NetworkRef:
    """Resolve a built-in name, a .net.xml path or `sumo:<folder>`; raises NetworkError naming the spec."""
    if not isinstance(spec, str) or not spec.strip():
        raise NetworkError(f"network spec must be a non-empty string, got {spec!r}")
    spec = spec.strip()
    if spec.startswith(SUMO_PREFIX):
        return _resolve_sumo(spec)
    if spec.startswith(USER_PREFIX):
        return _resolve_user(spec)
    if looks_like_path(spec):
        path = Path(spec).expanduser()
        if not path.exists():
            raise NetworkError(f"{spec}: network file not found")
        if not path.is_file():
            raise NetworkError(f"{spec}: network path is not a file")
        _check_is_network(path, spec)
        return NetworkRef(name=_strip_net_suffix(path.name), path=path.resolve(), kind="file")
    return _resolve_builtin(spec)


def _resolve_builtin(name: str) -> NetworkRef:
    names = builtin_names()
    if name not in names:
        near = difflib.get_close_matches(name, names, n=1)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        raise NetworkError(f"unknown network {name!r}{hint}; built-in networks: {', '.join(names)}; "
                           f"or give a path to a .net.xml, or sumo:<folder>")
    path = BUILTIN_DIR / name / f"{name}.net.xml"
    if not path.exists():
        raise NetworkError(f"built-in network {name!r} is not built ({path} is missing); "
                           f"run: python networks/build.py {name}")
    _check_is_network(path, name)
    return NetworkRef(name=name, path=path, kind="builtin")


def _resolve_sumo(spec: str) -> NetworkRef:
    folder = spec[len(SUMO_PREFIX):]
    game = _sumo_game_dir()
    available = sumo_network_folders()
    candidate = game / folder
    if not folder or folder in (".", "..") or "/" in folder or "\\" in folder or not candidate.is_dir():
        near = difflib.get_close_matches(folder, available, n=1)
        hint = f"; did you mean 'sumo:{near[0]}'?" if near else ""
        raise NetworkError(f"unknown SUMO network {spec!r}{hint}; folders of {game} with a .net.xml: "
                           f"{', '.join(available) or 'none'}")
    path = _pick_net_file(candidate)
    if path is None:
        raise NetworkError(f"{spec}: {candidate} holds no .net.xml; folders with one: {', '.join(available)}")
    _check_is_network(path, spec)
    return NetworkRef(name=f"{SUMO_PREFIX}{folder}", path=path, kind="sumo")


def _resolve_user(spec: str) -> NetworkRef:
    name = spec[len(USER_PREFIX):]
    root = user_networks_dir()
    available = user_network_names()
    if name not in available:
        near = difflib.get_close_matches(name, available, n=1)
        hint = f"; did you mean 'user:{near[0]}'?" if near else ""
        listed = ", ".join(available) if available else "none yet (cosim networks import FILE.osm --name NAME)"
        raise NetworkError(f"unknown imported network {spec!r}{hint}; networks in {root}: {listed}")
    path = root / name / f"{name}.net.xml"
    _check_is_network(path, spec)
    return NetworkRef(name=f"{USER_PREFIX}{name}", path=path, kind="user")


def list_networks() -> list[NetworkRef]:
    """The built-in networks that are built, the imported `user:` ones, then the `sumo:` folders that
    hold a .net.xml."""
    refs = []
    for name in builtin_names():
        path = BUILTIN_DIR / name / f"{name}.net.xml"
        if path.exists():
            refs.append(NetworkRef(name=name, path=path, kind="builtin"))
    for name in user_network_names():
        refs.append(NetworkRef(name=f"{USER_PREFIX}{name}", path=user_networks_dir() / name / f"{name}.net.xml",
                               kind="user"))
    game = _sumo_game_dir()
    for folder in sumo_network_folders():
        path = _pick_net_file(game / folder)
        if path is not None:
            refs.append(NetworkRef(name=f"{SUMO_PREFIX}{folder}", path=path, kind="sumo"))
    return refs


def _open_net(path: Path):
    with open(path, "rb") as raw:
        gzipped = raw.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gzipped else open(path, "rb")


def network_stats(net: NetworkRef | Path | str, name: str | None = None) -> NetworkStats:
    """Count junctions, roundabouts, traffic lights, edges and lane km with one streaming XML pass.

    `name` labels the result; by default the NetworkRef's name, or the file name without .net.xml.
    """
    if isinstance(net, NetworkRef):
        path = net.path
        name = name or net.name
    else:
        path = Path(net)
        name = name or _strip_net_suffix(path.name)
    junctions = roundabouts = tls = edges = 0
    lane_m = 0.0
    in_normal_edge = False
    try:
        with _open_net(path) as f:
            for event, elem in ET.iterparse(f, events=("start", "end")):
                tag = elem.tag
                if event == "start":
                    if tag == "edge":
                        in_normal_edge = elem.get("function", "normal") == "normal"
                        edges += in_normal_edge
                    elif tag == "lane" and in_normal_edge:
                        lane_m += float(elem.get("length", "0"))
                    continue
                if tag == "junction":
                    if elem.get("type") not in ("internal", "dead_end"):
                        junctions += 1
                elif tag == "roundabout":
                    roundabouts += 1
                elif tag == "tlLogic":
                    tls += 1
                elif tag == "edge":
                    in_normal_edge = False
                if tag in ("edge", "junction", "tlLogic", "connection", "roundabout", "request"):
                    elem.clear()  # keep memory flat on large networks
    except (ET.ParseError, OSError, EOFError, zlib.error, ValueError) as exc:
        raise NetworkError(f"{path}: cannot be read as a SUMO network: {exc}") from None
    return NetworkStats(name=name, junctions=junctions, roundabouts=roundabouts, traffic_lights=tls,
                        lane_km=round(lane_m / 1000.0, 3), edges=edges)


def format_network_table(stats: list[NetworkStats], routes: Optional[list[str]] = None) -> str:
    """A plain text table: name left-aligned, numbers right-aligned, one row per network; `routes`
    adds a last column (how long random routes last, `Usability.routes`)."""
    header = ("name", "junctions", "roundabouts", "traffic lights", "lane km")
    rows = [(s.name, str(s.junctions), str(s.roundabouts), str(s.traffic_lights), f"{s.lane_km:.1f}")
            for s in stats]
    if routes is not None:
        header += ("routes",)
        rows = [row + (r,) for row, r in zip(rows, routes)]
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]

    def line(cells):
        first = cells[0].ljust(widths[0])
        rest = [c.rjust(w) for c, w in zip(cells[1:], widths[1:])]
        return "  ".join([first, *rest]).rstrip()

    out = [line(header), line(tuple("-" * w for w in widths))]
    out += [line(r) for r in rows]
    return "\n".join(out)


def drivable_edges(net, vclass: str = "passenger") -> list:
    """Normal edges of a sumolib net with at least one lane that `vclass` may use."""
    return [e for e in net.getEdges(withInternal=False)
            if e.getFunction() in ("", "normal") and any(lane.allows(vclass) for lane in e.getLanes())]


def strong_components(path: Path | str, vclass: str = "passenger") -> list[frozenset[str]]:
    """Strongly connected components (edge ids) of the edge graph for `vclass`, largest first.

    An arc e -> f exists when a connection leads from a lane of e that vclass may use to a lane of f
    that it may use (turnarounds count only where the network has them).
    """
    import sumolib  # lazily: it parses the whole network

    try:
        net = sumolib.net.readNet(str(path), withInternal=False)
    except Exception as exc:  # sumolib raises SAX errors and others on bad files
        raise NetworkError(f"{path}: cannot be read as a SUMO network: {exc}") from None
    return components_of_net(net, vclass)


_largest_cache: dict[tuple[str, float, str], frozenset[str]] = {}


def largest_component(path: Path | str, vclass: str = "passenger") -> frozenset[str]:
    """Edges of the largest strongly connected component (cached per file and mtime): the one
    definition of where random routes may go."""
    path = Path(path)
    key = (str(path), path.stat().st_mtime, vclass)
    if key not in _largest_cache:
        _largest_cache[key] = largest_component_of_net(None, vclass, components=strong_components(path, vclass))
    return _largest_cache[key]


def largest_component_of_net(net, vclass: str = "passenger", components=None) -> frozenset[str]:
    """largest_component for an already parsed sumolib net (or for its components, largest first)."""
    components = components_of_net(net, vclass) if components is None else components
    return components[0] if components else frozenset()


def components_of_net(net, vclass: str = "passenger") -> list[frozenset[str]]:
    """strong_components for an already parsed sumolib net (with or without internal lanes)."""
    _, ids, succ = _successors(net, vclass)
    return _tarjan(sorted(ids), succ)


def _successors(net, vclass: str) -> tuple[list, set[str], dict[str, list[str]]]:
    """The drivable edges of `net` for `vclass`, their ids and, for each, the sorted edges it connects to."""
    edges = drivable_edges(net, vclass)
    ids = {e.getID() for e in edges}
    succ: dict[str, list[str]] = {}
    for e in edges:
        nxt = set()
        for to_edge, conns in e.getOutgoing().items():
            if to_edge.getID() in ids and any(c.getFromLane().allows(vclass) and c.getToLane().allows(vclass)
                                             for c in conns):
                nxt.add(to_edge.getID())
        succ[e.getID()] = sorted(nxt)
    return edges, ids, succ


def _tarjan(nodes: list[str], succ: dict[str, list[str]]) -> list[frozenset[str]]:
    """Iterative Tarjan SCC (networks have thousands of edges; recursion would overflow)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    comps: list[frozenset[str]] = []
    counter = 0
    for root in nodes:
        if root in index:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, i = work[-1]
            children = succ.get(v, [])
            if i < len(children):
                work[-1] = (v, i + 1)
                w = children[i]
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, 0))
                elif w in on_stack:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
            if low[v] == index[v]:
                comp = set()
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.add(w)
                    if w == v:
                        break
                comps.append(frozenset(comp))
    comps.sort(key=lambda c: (-len(c), min(c)))
    return comps


def is_strongly_connected(path: Path | str, vclass: str = "passenger") -> bool:
    """True when every edge `vclass` may drive on can be reached from every other one."""
    comps = strong_components(path, vclass)
    return len(comps) == 1


# ------------------------------------------------------------------------------------- route graph

@dataclass(frozen=True, eq=False)
class RouteGraph:
    """What random routes need to know about a network, for passenger cars (normal edges only).

    core: the largest strongly connected part. random_edges: where random routes start and go, the
    core when it holds a cycle (routes never end), else every drivable edge (one-way networks such as
    sumo:highway: routes end at the border). roundabout_edges: edges of the network's `<roundabout>`
    rings; roundabout_exits: the edges that leave them (a route to one passes through a ring).
    junction_edges: edges that end at an intersection, a node that joins 3 or more roads (not the
    2-way nodes of bends). successors: edge -> edges a car may continue on.
    """

    core: frozenset[str]
    random_edges: frozenset[str]
    roundabout_edges: frozenset[str]
    roundabout_exits: frozenset[str]
    junction_edges: frozenset[str]
    lengths: Mapping[str, float]
    speeds: Mapping[str, float]
    successors: Mapping[str, tuple[str, ...]]

    @property
    def cyclic(self) -> bool:
        return len(self.core) >= 2

    def roundabouts_entered(self, edges) -> int:
        """Times a route drives onto a roundabout ring from an edge that is not on one."""
        ring = [e in self.roundabout_edges for e in edges]
        return sum(b and not a for a, b in zip(ring, ring[1:]))

    def junctions_crossed(self, edges) -> int:
        """Intersections a route passes (the end of its last edge not counted)."""
        edges = list(edges)
        return sum(e in self.junction_edges for e in edges[:-1])

    def longest_drive_s(self, starts, speed_factor: float = DEFAULT_SPEED_FACTOR, limit: int = 200) -> float:
        """The longest of the fastest routes from `starts` (at most `limit` of them) to anywhere, in
        seconds at `speed_factor` of the speed limits; inf when a start lies on a cycle."""
        starts = sorted(starts)[:limit]
        if self.cyclic and any(s in self.core for s in starts):
            return math.inf
        best = 0.0
        for start in starts:
            done: dict[str, float] = {}
            heap = [(self.lengths[start] / self.speeds[start], start)]
            while heap:
                t, e = heapq.heappop(heap)
                if e in done:
                    continue
                done[e] = t
                for f in self.successors.get(e, ()):
                    if f not in done:
                        heapq.heappush(heap, (t + self.lengths[f] / self.speeds[f], f))
            best = max(best, max(done.values()))
        return best / speed_factor


def route_graph_of_net(net, vclass: str = "passenger") -> RouteGraph:
    """RouteGraph of a parsed sumolib net (with or without internal lanes)."""
    edges, ids, lists = _successors(net, vclass)
    succ: dict[str, tuple[str, ...]] = {k: tuple(v) for k, v in lists.items()}
    comps = _tarjan(sorted(ids), lists)
    core = comps[0] if comps else frozenset()
    neighbours: dict[str, set[str]] = {}
    for e in edges:
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        if a != b:
            neighbours.setdefault(a, set()).add(b)
            neighbours.setdefault(b, set()).add(a)
    junction_nodes = {n for n, around in neighbours.items() if len(around) >= 3}
    rings = {e for r in net.getRoundabouts() for e in r.getEdges()} & ids
    exits = {f for e in rings for f in succ.get(e, ()) if f not in rings}
    cyclic = len(core) >= 2
    return RouteGraph(
        core=core, random_edges=core if cyclic else frozenset(ids), roundabout_edges=frozenset(rings),
        roundabout_exits=frozenset(exits),
        junction_edges=frozenset(e.getID() for e in edges if e.getToNode().getID() in junction_nodes),
        lengths={e.getID(): float(e.getLength()) for e in edges},
        speeds={e.getID(): max(float(e.getSpeed()), 0.1) for e in edges}, successors=succ)


@functools.lru_cache(maxsize=16)
def _cached_route_graph(path: str, mtime_ns: int, size: int) -> RouteGraph:
    import sumolib  # lazily: it parses the whole network

    try:
        net = sumolib.net.readNet(path, withInternal=False)
    except Exception as exc:  # sumolib raises SAX errors and others on bad files
        raise NetworkError(f"{path}: cannot be read as a SUMO network: {exc}") from None
    return route_graph_of_net(net)


def route_graph(path: Path | str) -> RouteGraph:
    """RouteGraph of a network file (cached per file, mtime and size)."""
    p = Path(path).resolve()
    st = p.stat()
    return _cached_route_graph(str(p), st.st_mtime_ns, st.st_size)


@dataclass(frozen=True)
class Usability:
    """Whether a pursuit with the default scenario can run on a network. routes: 'endless' (they
    loop) or 'up to N s' (they end at the network's border); target_kmh: how fast the target drives
    on the fastest roads there (DEFAULT_SPEED_FACTOR of the speed limit that _FAST_ROAD_SHARE of the
    road length reaches); reason: why not."""

    usable: bool
    routes: str
    target_kmh: float = 0.0
    reason: str = ""


def paper_ego_top_speed_mps() -> float:
    """The default ego (paper model) at full throttle: accel_per_throttle / drag (14.1 m/s)."""
    from .ego import PaperModelParams

    p = PaperModelParams()
    return p.accel_per_throttle_mps2 / p.drag_per_s


def usability(net: NetworkRef | Path | str) -> Usability:
    """A network is usable when passenger cars may drive on it, an edge of the random-route part is
    long enough to start the ego and the target on (USABLE_START_EDGE_M), and routes from such edges
    either loop or last USABLE_MIN_DRIVE_S at the default target speed."""
    graph = route_graph(net.path if isinstance(net, NetworkRef) else net)
    if not graph.lengths:
        return Usability(False, "none", reason="no road that passenger cars may use")
    edges = sorted(graph.random_edges, key=lambda e: (graph.speeds[e], e))
    share, limit = _FAST_ROAD_SHARE * sum(graph.lengths[e] for e in edges), 0.0
    for e in reversed(edges):  # the limit that _FAST_ROAD_SHARE of the road length reaches
        limit, share = graph.speeds[e], share - graph.lengths[e]
        if share <= 0:
            break
    target_mps = DEFAULT_SPEED_FACTOR * limit
    kmh = round(target_mps * 3.6, 1)
    starts = [e for e in edges if graph.lengths[e] >= USABLE_START_EDGE_M]
    if not starts:
        return Usability(False, "none", kmh, f"no road long enough ({USABLE_START_EDGE_M:.0f} m) to start the ego "
                                             "and the target on")
    drive_s = graph.longest_drive_s(starts)
    routes = "endless" if math.isinf(drive_s) else f"up to {drive_s:.0f} s"
    if drive_s < USABLE_MIN_DRIVE_S:
        return Usability(False, routes, kmh, f"its longest route lasts {drive_s:.0f} s at the default target speed "
                                             f"(needs {USABLE_MIN_DRIVE_S:.0f} s)")
    top = paper_ego_top_speed_mps()
    if target_mps > top:
        fastest = max(graph.speeds[e] for e in edges)
        factor = math.floor(100.0 * 0.95 * top / fastest) / 100.0
        return Usability(False, routes, kmh, f"the target drives {kmh:.0f} km/h here, faster than the default ego "
                                             f"(paper model, {top * 3.6:.0f} km/h at full throttle) can follow: "
                                             f"set target.speed_factor: {factor:g}")
    return Usability(True, routes, kmh)


def format_network_listing(refs: list[NetworkRef]) -> str:
    """`cosim networks`: the usable networks as a table (with how long random routes last), then
    the ones a default pursuit cannot run on, one line each with the reason."""
    usable, unusable = [], []
    for ref in refs:
        u = usability(ref)
        (usable if u.usable else unusable).append((ref, u))
    out = []
    if usable:
        out.append(format_network_table([network_stats(ref) for ref, _ in usable], [u.routes for _, u in usable]))
    if unusable:
        width = max(len(ref.name) for ref, _ in unusable)
        out.append("" if usable else None)
        out.append("not usable with the default scenario:")
        out += [f"  {ref.name.ljust(width)}  {u.reason}" for ref, u in unusable]
    return "\n".join(line for line in out if line is not None)
