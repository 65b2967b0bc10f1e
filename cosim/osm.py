"""`cosim networks import FILE.osm --name NAME`: an OpenStreetMap export as a network scenarios can name.

The import runs the installed eclipse-sumo's netconvert with options that suit pursuit
(`NETCONVERT_OPTIONS`, documented in docs/networks.md) and stores, under
`user_networks_dir()/NAME/` (see cosim.networks):

    NAME.net.xml      the network (scenarios: `network: user:NAME`)
    source.osm        a copy of the input, so that the import can be redone
    import.json       netconvert's version, options and input
    netconvert.log    what netconvert printed (warnings about the OSM data)

The folder appears complete or not at all (built in a temporary sibling, then renamed).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
import xml.parsers.expat
from pathlib import Path

from .errors import NetworkError
from .networks import (USER_PREFIX, NetworkRef, check_user_name, network_stats, route_graph,
                       user_networks_dir)

# Each option and why (docs/networks.md has the same list for users).
NETCONVERT_OPTIONS = (
    "--geometry.remove",  # nodes that only shape a road become shape points: longer edges, same curves
    "--roundabouts.guess",  # OSM rings become SUMO roundabouts (right of way, route preference)
    "--ramps.guess",  # motorway on/off ramps get their acceleration lanes
    "--junctions.join",  # the clusters of nodes OSM draws for one intersection become one junction
    "--tls.guess-signals",  # traffic_signals nodes around an intersection control it
    "--tls.discard-simple",  # ... but not a lone pedestrian signal on a plain road
    "--tls.join",  # nearby signalised nodes share one program
    "--tls.default-type", "static",  # fixed programs, as the built-in networks have
    "--keep-edges.by-vclass", "passenger",  # roads cars may use: no footways, cycle paths, rails
    "--remove-edges.isolated",  # no unreachable scraps of road
    "--no-turnarounds",  # the target never turns back onto the ego (dead ends leave the random routes)
    "--junctions.corner-detail", "5",  # rounded kerbs at junctions, for rendering
    "--output.street-names",  # street names kept in the network
    "--output.original-names",  # and the OSM ids of edges and nodes, to look them up
)
_TIMEOUT_S = 600
_MAX_ERROR_CHARS = 300


def netconvert_binary() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME) / "bin" / "netconvert"


def _netconvert_env() -> dict:
    import sumo

    # netconvert finds its type maps and PROJ's data through SUMO_HOME (the installed package's).
    return {**os.environ, "SUMO_HOME": sumo.SUMO_HOME, "PROJ_DATA": str(Path(sumo.SUMO_HOME) / "data" / "proj")}


def _type_map() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME) / "data" / "typemap" / "osmNetconvert.typ.xml"


class _Root(Exception):
    def __init__(self, tag: str):
        self.tag = tag


def check_osm_file(path: Path) -> None:
    """The file exists and its first element is <osm> (reading only its start); NetworkError otherwise."""
    if not path.exists():
        raise NetworkError(f"{path}: OSM file not found")
    if not path.is_file():
        raise NetworkError(f"{path}: not a file")
    parser = xml.parsers.expat.ParserCreate()

    def start(tag, _attrs):
        raise _Root(tag)

    parser.StartElementHandler = start
    try:
        with open(path, "rb") as f:
            head = f.read(1 << 20)
        parser.Parse(head, len(head) < (1 << 20))
    except _Root as root:
        if root.tag != "osm":
            raise NetworkError(f"{path}: not an OpenStreetMap file (root element <{root.tag}>, expected <osm>)") from None
        return
    except xml.parsers.expat.ExpatError as exc:
        raise NetworkError(f"{path}: not an OpenStreetMap file (not well-formed XML: {exc})") from None
    except OSError as exc:
        raise NetworkError(f"{path}: cannot be read ({exc})") from None
    raise NetworkError(f"{path}: not an OpenStreetMap file (it is empty or holds no XML element)")


def _first_error(text: str) -> str:
    for line in text.splitlines():
        if line.strip().lower().startswith("error"):
            return line.strip()[:_MAX_ERROR_CHARS]
    tail = [line.strip() for line in text.splitlines() if line.strip()]
    return (tail[-1] if tail else "no message")[:_MAX_ERROR_CHARS]


def netconvert_version() -> str:
    proc = subprocess.run([str(netconvert_binary()), "--version"], capture_output=True, text=True,
                          env=_netconvert_env(), timeout=60)
    first = (proc.stdout or proc.stderr).strip().splitlines()
    return first[0] if first else "unknown"


def import_osm(osm_path: Path | str, name: str, replace: bool = False) -> NetworkRef:
    """Convert an OSM export into `user:NAME` and return its NetworkRef. `replace`: overwrite an
    earlier import of that name (otherwise that is an error)."""
    osm_path = Path(osm_path)
    name = check_user_name(name)
    check_osm_file(osm_path)
    root = user_networks_dir()
    final = root / name
    if final.exists() and not replace:
        raise NetworkError(f"{USER_PREFIX}{name} exists already ({final}); pass --force to replace it")
    root.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=root))
    work.chmod(0o755)  # mkdtemp makes it private; the imported network is an ordinary folder
    try:
        net = work / f"{name}.net.xml"
        options = ["--type-files", str(_type_map()), *NETCONVERT_OPTIONS]
        cmd = [str(netconvert_binary()), "--osm-files", str(osm_path.resolve()), "--output-file", str(net), *options]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, env=_netconvert_env(), timeout=_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            raise NetworkError(f"{osm_path}: netconvert did not finish in {_TIMEOUT_S} s") from None
        (work / "netconvert.log").write_text(proc.stdout + proc.stderr)
        if proc.returncode != 0 or not net.is_file():
            raise NetworkError(f"{osm_path}: netconvert failed: {_first_error(proc.stderr + proc.stdout)}")
        graph = route_graph(net)
        if not graph.lengths:
            raise NetworkError(f"{osm_path}: the export holds no road that passenger cars may use")
        shutil.copyfile(osm_path, work / "source.osm")
        (work / "import.json").write_text(json.dumps({
            "source": str(osm_path.resolve()), "netconvert": netconvert_version(),
            "options": ["--type-files", "<SUMO_HOME>/data/typemap/osmNetconvert.typ.xml", *NETCONVERT_OPTIONS],
        }, indent=1) + "\n")
        old = None
        if final.exists():  # replace: move the old one aside first, so a failed rename loses nothing
            old = root / f".{name}.old"
            shutil.rmtree(old, ignore_errors=True)
            final.rename(old)
        work.rename(final)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    ref = NetworkRef(name=f"{USER_PREFIX}{name}", path=final / f"{name}.net.xml", kind="user")
    network_stats(ref)  # readable
    return ref
