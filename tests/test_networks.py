import dataclasses
import gzip
import math
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import sumolib

from cosim.errors import NetworkError, UserError
from cosim.networks import (
    BUILTIN_DIR,
    USABLE_MIN_DRIVE_S,
    format_network_listing,
    paper_ego_top_speed_mps,
    route_graph,
    usability,
    user_networks_dir,
    NetworkRef,
    NetworkStats,
    _tarjan,
    builtin_names,
    format_network_table,
    is_strongly_connected,
    list_networks,
    network_stats,
    resolve_network,
    strong_components,
)

BUILTINS = ["roundabout", "roundabout2", "grid", "town"]
REPO = Path(__file__).resolve().parents[1]


def _sources(name):
    nodes = ET.parse(BUILTIN_DIR / name / f"{name}.nod.xml").getroot()
    edges = ET.parse(BUILTIN_DIR / name / f"{name}.edg.xml").getroot()
    return nodes, edges


def test_builtin_dir_is_repo_networks_folder():
    assert BUILTIN_DIR == REPO / "networks"
    assert builtin_names() == sorted(BUILTINS)


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_resolves_to_committed_net(name):
    ref = resolve_network(name)
    assert ref == NetworkRef(name=name, path=BUILTIN_DIR / name / f"{name}.net.xml", kind="builtin")
    assert ET.parse(ref.path).getroot().tag == "net"
    # The name of a built-in resolves back to the same network.
    assert resolve_network(ref.name) == ref


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_strongly_connected_for_passenger_cars(name):
    assert is_strongly_connected(BUILTIN_DIR / name / f"{name}.net.xml", "passenger")


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_stats_match_sources(name):
    nodes, edges = _sources(name)
    stats = network_stats(resolve_network(name))
    assert stats.name == name
    # No node is a dead end, so every source node is counted as a junction.
    assert stats.junctions == len(nodes.findall("node"))
    assert stats.roundabouts == len(edges.findall("roundabout"))
    assert stats.traffic_lights == sum(n.get("type") == "traffic_light" for n in nodes.findall("node"))
    assert stats.edges == len(edges.findall("edge"))
    # Lane length from the sources (node-to-node or shape length times lanes) minus what junctions
    # cut off the edge ends: the built network can be shorter, never longer.
    lanes_by_type = {t.get("id"): int(t.get("numLanes")) for t in ET.parse(BUILTIN_DIR / "common.typ.xml").getroot()}
    pos = {n.get("id"): (float(n.get("x")), float(n.get("y"))) for n in nodes.findall("node")}
    source_m = 0.0
    for e in edges.findall("edge"):
        if e.get("shape"):
            pts = [tuple(map(float, p.split(","))) for p in e.get("shape").split()]
        else:
            pts = [pos[e.get("from")], pos[e.get("to")]]
        source_m += lanes_by_type[e.get("type")] * sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
    assert 0.85 * source_m / 1000 < stats.lane_km <= source_m / 1000


def test_builtin_features():
    stats = {n: network_stats(resolve_network(n)) for n in BUILTINS}
    assert stats["roundabout"].roundabouts == 1
    assert stats["roundabout2"].roundabouts == 1
    assert stats["town"].roundabouts >= 2
    assert stats["grid"].traffic_lights == 4
    assert stats["town"].traffic_lights >= 1
    assert stats["town"].lane_km >= 5.0


def _ring_geometry(net, roundabout):
    """Least-squares circle through the ring's lane points (Kasa fit): mean radius and radius spread."""
    points = [p for eid in roundabout.getEdges() for lane in net.getEdge(eid).getLanes() for p in lane.getShape()]
    xy = np.array(points)
    a = np.column_stack([2 * xy[:, 0], 2 * xy[:, 1], np.ones(len(xy))])
    cx, cy, _ = np.linalg.lstsq(a, (xy ** 2).sum(axis=1), rcond=None)[0]
    radii = [math.dist(p, (cx, cy)) for p in points]
    return sum(radii) / len(radii), max(radii) - min(radii)


@pytest.mark.parametrize("name, lanes, radius_m", [("roundabout", 1, 22.0), ("roundabout2", 2, 30.0)])
def test_roundabout_rings_are_round_with_expected_lanes(name, lanes, radius_m):
    net = sumolib.net.readNet(str(resolve_network(name).path))
    (ring,) = net.getRoundabouts()
    assert all(net.getEdge(e).getLaneNumber() == lanes for e in ring.getEdges())
    mean_r, spread = _ring_geometry(net, ring)
    # Lane centre lines lie on circles around the design radius (two lanes: at +-1.65 m).
    assert mean_r == pytest.approx(radius_m, abs=0.5)
    assert spread < 3.3 * (lanes - 1) + 0.5


def test_town_roundabouts_are_round():
    net = sumolib.net.readNet(str(resolve_network("town").path))
    rings = net.getRoundabouts()
    assert len(rings) == 2
    radii = []
    for ring in rings:
        mean_r, spread = _ring_geometry(net, ring)
        radii.append(mean_r)
        assert spread < 0.5
    assert sorted(radii) == pytest.approx([22.0, 25.0], abs=0.5)


@pytest.mark.parametrize("name", BUILTINS)
def test_builtin_lane_widths_speeds_and_edge_lengths(name):
    net = sumolib.net.readNet(str(resolve_network(name).path))
    ring_edges = {e for r in net.getRoundabouts() for e in r.getEdges()}
    for edge in net.getEdges():
        assert edge.getSpeed() <= 13.89 + 1e-9
        for lane in edge.getLanes():
            assert 3.2 <= lane.getWidth() <= 3.5
        if edge.getID() not in ring_edges:
            # Room to start the ego 10-20 m behind the target on any first edge.
            assert edge.getLength() >= 60.0, edge.getID()
    assert max(e.getSpeed() for e in net.getEdges()) == pytest.approx(13.89)
    assert all(n.getType() != "dead_end" for n in net.getNodes())


def test_grid_has_two_lane_streets_and_signals_at_inner_junctions():
    net = sumolib.net.readNet(str(resolve_network("grid").path))
    assert {e.getLaneNumber() for e in net.getEdges()} == {1, 2}
    signalised = sorted(n.getID() for n in net.getNodes() if n.getType() == "traffic_light")
    assert signalised == ["g11", "g12", "g21", "g22"]


def test_sumo_a10kw_resolves_and_has_a_roundabout():
    ref = resolve_network("sumo:A10KW")
    assert ref.kind == "sumo" and ref.name == "sumo:A10KW" and ref.path.name == "osm.net.xml"
    assert ref.path.parent.name == "A10KW"
    stats = network_stats(ref)
    assert stats.name == "sumo:A10KW"
    assert network_stats(ref.path) == dataclasses.replace(stats, name="osm")  # named after the file
    assert network_stats(ref.path, name="A10KW").name == "A10KW"
    assert stats.roundabouts >= 1
    assert stats.junctions > 50 and stats.lane_km > 10
    # A motorway junction cut out of a larger map: it has dead ends, so it is not strongly connected.
    assert not is_strongly_connected(ref.path)
    assert len(strong_components(ref.path)) > 1


def test_sumo_networks_found_through_package_not_env(monkeypatch, tmp_path):
    monkeypatch.setenv("SUMO_HOME", str(tmp_path))
    assert resolve_network("sumo:DRT").path.name == "osm.net.xml"


def test_drt_stats():
    stats = network_stats(resolve_network("sumo:DRT"))
    assert stats.edges > 1000 and stats.traffic_lights > 0


def test_list_networks_has_builtins_then_sumo_folders(monkeypatch, tmp_path):
    monkeypatch.setenv("COSIM_NETWORKS_DIR", str(tmp_path))  # no imported networks
    refs = list_networks()
    names = [r.name for r in refs]
    assert names[: len(BUILTINS)] == sorted(BUILTINS)
    assert "sumo:A10KW" in names and "sumo:DRT" in names
    assert all(r.kind == ("builtin" if r.name in BUILTINS else "sumo") for r in refs)
    assert all(r.path.is_file() for r in refs)


def test_path_specs_plain_and_gzipped(tmp_path):
    src = resolve_network("town").path
    ref = resolve_network(str(src))
    assert ref == NetworkRef(name="town", path=src, kind="file")
    gz = tmp_path / "town_copy.net.xml.gz"
    gz.write_bytes(gzip.compress(src.read_bytes()))
    gz_ref = resolve_network(str(gz))
    assert gz_ref.kind == "file" and gz_ref.name == "town_copy"
    plain, zipped = network_stats(ref), network_stats(gz_ref)
    assert (zipped.junctions, zipped.roundabouts, zipped.traffic_lights, zipped.lane_km, zipped.edges) == (
        plain.junctions, plain.roundabouts, plain.traffic_lights, plain.lane_km, plain.edges)


def _expect_error(spec, *fragments):
    with pytest.raises(NetworkError) as info:
        resolve_network(spec)
    message = str(info.value)
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message
    assert isinstance(info.value, UserError) and info.value.exit_code == 2
    return message


def test_unknown_builtin_lists_names_and_suggests_nearest():
    message = _expect_error("roundabut", "roundabut", "did you mean 'roundabout'", "grid", "town")
    assert "roundabout2" in message
    _expect_error("nothing_like_it", "nothing_like_it", "grid")


def test_unknown_sumo_folder_lists_available():
    _expect_error("sumo:NoSuchFolder", "sumo:NoSuchFolder", "A10KW", "DRT")
    _expect_error("sumo:A10kw", "did you mean 'sumo:A10KW'")
    _expect_error("sumo:../game", "sumo:../game")
    _expect_error("sumo:images", "sumo:images")  # a folder without a network


def test_missing_file(tmp_path):
    missing = tmp_path / "missing.net.xml"
    _expect_error(str(missing), str(missing), "not found")


@pytest.mark.parametrize("filename, content, why", [
    ("routes.net.xml", b'<?xml version="1.0"?>\n<routes><vehicle id="v"/></routes>\n', "<routes>"),
    ("garbage.net.xml", b"this is <not <<< xml &&&", "not well-formed"),
    ("binary.net.xml", bytes(range(256)) * 4, "not well-formed"),
    ("empty.net.xml", b"", "empty"),
    ("comment_only.net.xml", b'<?xml version="1.0"?>\n<!-- nothing here -->\n', "not well-formed"),
    ("badzip.net.xml.gz", b"\x1f\x8b\x08\x00garbage-after-gzip-magic", "cannot be read"),
    ("routes.net.xml.gz", gzip.compress(b"<routes/>"), "<routes>"),
])
def test_non_network_files_raise_network_error(tmp_path, filename, content, why):
    path = tmp_path / filename
    path.write_bytes(content)
    _expect_error(str(path), str(path), why)


def test_directory_is_not_a_network(tmp_path):
    folder = tmp_path / "dir.net.xml"
    folder.mkdir()
    _expect_error(str(folder), str(folder))


def test_format_network_table_aligns_columns():
    stats = [NetworkStats("town", 16, 2, 2, 14.957, 40), NetworkStats("sumo:DRT", 667, 0, 15, 135.754, 1943)]
    lines = format_network_table(stats).splitlines()
    assert lines[0].split() == ["name", "junctions", "roundabouts", "traffic", "lights", "lane", "km"]
    assert lines[2].split() == ["town", "16", "2", "2", "15.0"]
    assert lines[3].split() == ["sumo:DRT", "667", "0", "15", "135.8"]
    # Right-aligned numbers: every row ends at the same column, the header's last column too.
    assert len({len(line) for line in lines}) == 1
    assert lines[2].index("16") + 2 == lines[3].index("667") + 3


def test_tarjan_on_a_hand_made_graph():
    succ = {"a": ["b"], "b": ["c"], "c": ["a", "d"], "d": ["e"], "e": ["d"], "f": []}
    comps = _tarjan(sorted(succ), succ)
    assert comps == [frozenset("abc"), frozenset("de"), frozenset("f")]


def test_tarjan_handles_long_chains_without_recursion():
    n = 20000
    succ = {str(i): [str(i + 1)] for i in range(n - 1)}
    succ[str(n - 1)] = ["0"]
    assert _tarjan(sorted(succ), succ) == [frozenset(succ)]


def test_build_script_reproduces_committed_networks(tmp_path):
    proc = subprocess.run([sys.executable, str(BUILTIN_DIR / "build.py"), "--out-dir", str(tmp_path)],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    for name in BUILTINS:
        built = tmp_path / name / f"{name}.net.xml"
        assert built.read_bytes() == (BUILTIN_DIR / name / f"{name}.net.xml").read_bytes(), name
    assert not list(tmp_path.rglob(".*.net.xml"))  # no temp files left behind


def test_build_script_rejects_unknown_name(tmp_path):
    proc = subprocess.run([sys.executable, str(BUILTIN_DIR / "build.py"), "--out-dir", str(tmp_path), "nope"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "nope" in proc.stderr
    assert not list(tmp_path.rglob("*.net.xml"))


def test_sources_match_their_generator():
    proc = subprocess.run([sys.executable, str(BUILTIN_DIR / "author_sources.py"), "--check"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr


def test_libsumo_drives_a_car_on_every_builtin():
    import libsumo
    import sumo

    binary = str(Path(sumo.SUMO_HOME) / "bin" / "sumo")
    for name in BUILTINS:
        path = resolve_network(name).path
        libsumo.start([binary, "-n", str(path), "--no-step-log", "true", "--no-warnings", "true"])
        try:
            edges = sorted(e for e in libsumo.edge.getIDList() if not e.startswith(":"))
            routes = [libsumo.simulation.findRoute(edges[0], e) for e in edges[1:]]
            assert all(r.edges for r in routes), name  # every edge reachable from the first
            longest = max(routes, key=lambda r: r.length)
            libsumo.route.add("r", longest.edges)
            libsumo.vehicle.add("v", "r")
            for _ in range(40):
                libsumo.simulationStep()
            assert "v" in libsumo.vehicle.getIDList(), name
            # 40 s at up to 13.89 m/s, through junctions: well past the first edge.
            assert 200.0 < libsumo.vehicle.getDistance("v") <= 40 * 13.89, name
        finally:
            libsumo.close()


# ------------------------------------------------------------------ route graph, usability, user:

def test_route_graph_of_the_roundabout_network():
    """Ring rE rN rW rS; approaches o*_r* and r*_o*; the square's corners c* join o* nodes."""
    graph = route_graph(resolve_network("roundabout").path)
    _, edges = _sources("roundabout")
    ring = set(edges.find("roundabout").get("edges").split())
    assert graph.roundabout_edges == ring
    assert graph.roundabout_exits == {f"r{d}_o{d}" for d in "ENWS"}
    # Intersections join 3 roads: the ring nodes (two ring neighbours and an approach) and the
    # approach ends on the square (approach and two corners); the corners are bends.
    assert graph.junction_edges == {e.get("id") for e in edges.findall("edge") if not e.get("to").startswith("c")}
    assert graph.cyclic and graph.core == graph.random_edges and len(graph.core) == 28
    route = ["cSE_oS", "oS_rS", "rS_rE", "rE_rN", "rN_oN", "oN_cNW"]
    assert graph.roundabouts_entered(route) == 1
    assert graph.roundabouts_entered(["rS_rE", "rE_rN", "rN_oN"]) == 0  # already on the ring
    assert graph.junctions_crossed(route) == 5  # oS, rS, rE, rN, oN (not the end of the last edge)


def test_one_way_chain_is_usable_for_as_long_as_its_route_lasts(tmp_path):
    from netbuild import build_net

    nodes = "".join(f'<node id="n{i}" x="{200 * i}" y="0"/>' for i in range(4))
    edges = "".join(f'<edge id="e{i}" from="n{i}" to="n{i + 1}" numLanes="1" speed="13.89"/>' for i in range(3))
    net = build_net(tmp_path, "chain", nodes, edges)
    graph = route_graph(net)
    assert not graph.cyclic and graph.random_edges == {"e0", "e1", "e2"}
    lengths = [graph.lengths[f"e{i}"] for i in range(3)]
    expected_s = sum(lengths) / 13.89 / 0.6  # from the first edge to the end at 0.6 of the limit
    assert graph.longest_drive_s(["e0"]) == pytest.approx(expected_s, rel=1e-6)
    u = usability(net)
    assert u.usable == (expected_s >= USABLE_MIN_DRIVE_S) and u.routes == f"up to {expected_s:.0f} s"
    short = build_net(tmp_path, "stub", '<node id="a" x="0" y="0"/><node id="b" x="120" y="0"/>',
                      '<edge id="s" from="a" to="b" numLanes="1" speed="13.89"/>')
    u = usability(short)
    assert not u.usable and "longest route lasts 14 s" in u.reason


def test_usability_of_the_shipped_networks():
    for name in BUILTINS + ["sumo:A10KW", "sumo:fkk_in"]:
        u = usability(resolve_network(name))
        assert u.usable and u.routes == "endless", name
    u = usability(resolve_network("sumo:corridor"))  # one-way: routes end at the border
    assert u.usable and u.routes.startswith("up to ")
    u = usability(resolve_network("sumo:racing"))
    assert not u.usable and u.reason == "no road that passenger cars may use"
    u = usability(resolve_network("sumo:highway"))
    assert not u.usable and u.target_kmh / 3.6 > paper_ego_top_speed_mps()
    assert "set target.speed_factor: 0.3" in u.reason  # 0.95 * 14.06 / 44.44 m/s, floored


def test_user_networks_resolve_list_and_print(monkeypatch, tmp_path):
    from netbuild import build_net

    monkeypatch.setenv("COSIM_NETWORKS_DIR", str(tmp_path / "nets"))
    assert user_networks_dir() == tmp_path / "nets"
    folder = tmp_path / "nets" / "bikes"
    folder.mkdir(parents=True)
    build_net(folder, "bikes", '<node id="a" x="0" y="0"/><node id="b" x="300" y="0"/>',
              '<edge id="p" from="a" to="b" numLanes="1" speed="5" allow="bicycle"/>')
    (tmp_path / "nets" / "empty").mkdir()  # no net file: not a network
    ref = resolve_network("user:bikes")
    assert ref == NetworkRef(name="user:bikes", path=folder / "bikes.net.xml", kind="user")
    names = [r.name for r in list_networks()]
    assert names.index("user:bikes") == len(BUILTINS) and "user:empty" not in names
    with pytest.raises(NetworkError, match=r"unknown imported network 'user:bike'; did you mean 'user:bikes'\?"):
        resolve_network("user:bike")
    listing = format_network_listing([resolve_network("town"), ref])
    lines = listing.splitlines()
    assert lines[0].split()[-1] == "routes" and lines[2].split()[0] == "town" and lines[2].split()[-1] == "endless"
    assert lines[-2] == "not usable with the default scenario:"
    assert lines[-1].split(None, 1) == ["user:bikes", "no road that passenger cars may use"]


def test_network_errors_name_the_file_first_and_separate_their_parts(tmp_path):
    from cosim.errors import NetworkError
    from cosim.networks import resolve_network

    with pytest.raises(NetworkError, match=r"unknown SUMO network 'sumo:nosuch'; folders of "):
        resolve_network("sumo:nosuch")
    with pytest.raises(NetworkError, match=r"unknown network 'nosuch'; built-in networks: "):
        resolve_network("nosuch")
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<routes/>")
    with pytest.raises(NetworkError, match=rf"^{bad}: not a SUMO network"):
        resolve_network(str(bad))
    with pytest.raises(NetworkError, match=rf"^{tmp_path / 'none.net.xml'}: network file not found"):
        resolve_network(str(tmp_path / "none.net.xml"))
