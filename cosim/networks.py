"""Find SUMO networks by name, path or `sumo:<folder>`, and summarise them.

Specs accepted by `resolve_network`:
- a built-in name (`roundabout`, `grid`, ...): `networks/<name>/<name>.net.xml` in this repository;
- a path to a `.net.xml` or `.net.xml.gz` (scenario files hand it over already absolute);
- `sumo:<folder>`: a network shipped with the installed eclipse-sumo package under
  `<sumo.SUMO_HOME>/tools/game/<folder>` (e.g. `sumo:A10KW`, `sumo:DRT`). The folder is found through
  the `sumo` Python package, never through the SUMO_HOME environment variable.
"""

from __future__ import annotations

import difflib
import gzip
import xml.etree.ElementTree as ET
import xml.parsers.expat
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from cosim.errors import NetworkError

BUILTIN_DIR = Path(__file__).resolve().parents[1] / "networks"
SUMO_PREFIX = "sumo:"
NetworkKind = Literal["builtin", "file", "sumo"]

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
            raise NetworkError(f"{path} is not a SUMO network: the file is empty") from None
        raise NetworkError(f"{path} is not a SUMO network: not well-formed XML ({exc})") from None
    except (OSError, EOFError, zlib.error) as exc:  # bad gzip data, unreadable file
        raise NetworkError(f"{path} cannot be read as a SUMO network: {exc}") from None
    raise NetworkError(f"{path} is not a SUMO network: no XML element in its first {read} bytes")


def _check_is_network(path: Path, spec: str) -> None:
    tag = _root_element(path)
    if tag != "net":
        raise NetworkError(f"{spec}: {path} is not a SUMO network (root element <{tag}>, expected <net>)")


def resolve_network(spec: str) -> NetworkRef:
    """Resolve a built-in name, a .net.xml path or `sumo:<folder>`; raises NetworkError naming the spec."""
    if not isinstance(spec, str) or not spec.strip():
        raise NetworkError(f"network spec must be a non-empty string, got {spec!r}")
    spec = spec.strip()
    if spec.startswith(SUMO_PREFIX):
        return _resolve_sumo(spec)
    if looks_like_path(spec):
        path = Path(spec).expanduser()
        if not path.exists():
            raise NetworkError(f"network file not found: {spec}")
        if not path.is_file():
            raise NetworkError(f"network path is not a file: {spec}")
        _check_is_network(path, spec)
        return NetworkRef(name=_strip_net_suffix(path.name), path=path.resolve(), kind="file")
    return _resolve_builtin(spec)


def _resolve_builtin(name: str) -> NetworkRef:
    names = builtin_names()
    if name not in names:
        near = difflib.get_close_matches(name, names, n=1)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        raise NetworkError(f"unknown network {name!r}{hint} built-in networks: {', '.join(names)}; "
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
        raise NetworkError(f"unknown SUMO network {spec!r}{hint} folders of {game} with a .net.xml: "
                           f"{', '.join(available) or 'none'}")
    path = _pick_net_file(candidate)
    if path is None:
        raise NetworkError(f"{spec}: {candidate} holds no .net.xml; folders with one: {', '.join(available)}")
    _check_is_network(path, spec)
    return NetworkRef(name=f"{SUMO_PREFIX}{folder}", path=path, kind="sumo")


def list_networks() -> list[NetworkRef]:
    """The built-in networks that are built, then the `sumo:` folders that hold a .net.xml."""
    refs = []
    for name in builtin_names():
        path = BUILTIN_DIR / name / f"{name}.net.xml"
        if path.exists():
            refs.append(NetworkRef(name=name, path=path, kind="builtin"))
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
        raise NetworkError(f"{path} cannot be read as a SUMO network: {exc}") from None
    return NetworkStats(name=name, junctions=junctions, roundabouts=roundabouts, traffic_lights=tls,
                        lane_km=round(lane_m / 1000.0, 3), edges=edges)


def format_network_table(stats: list[NetworkStats]) -> str:
    """A plain text table: name left-aligned, numbers right-aligned, one row per network."""
    header = ("name", "junctions", "roundabouts", "traffic lights", "lane km")
    rows = [(s.name, str(s.junctions), str(s.roundabouts), str(s.traffic_lights), f"{s.lane_km:.1f}")
            for s in stats]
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
        raise NetworkError(f"{path} cannot be read as a SUMO network: {exc}") from None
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
    return _tarjan(sorted(ids), succ)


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
