"""`cosim networks import`: a hand-written OSM extract through the real netconvert, then an episode."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from netbuild import write_osm

from cosim.errors import NetworkError
from cosim.networks import network_stats, resolve_network, route_graph, usability

REPO = Path(__file__).resolve().parents[1]


def cosim(*args, env):
    return subprocess.run([sys.executable, "-m", "cosim", *map(str, args)], capture_output=True, text=True,
                          cwd=REPO, env=env, timeout=300)


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    """The extract imported as user:ring into a private networks folder (COSIM_NETWORKS_DIR)."""
    tmp = tmp_path_factory.mktemp("osm")
    env = {**os.environ, "COSIM_NETWORKS_DIR": str(tmp / "networks")}
    osm = write_osm(tmp / "map.osm")
    proc = cosim("networks", "import", osm, "--name", "ring", env=env)
    return tmp, env, osm, proc


def test_import_prints_the_stats_and_stores_the_network(imported, monkeypatch):
    tmp, env, osm, proc = imported
    assert proc.returncode == 0, proc.stderr
    monkeypatch.setenv("COSIM_NETWORKS_DIR", env["COSIM_NETWORKS_DIR"])
    ref = resolve_network("user:ring")
    assert ref.kind == "user" and ref.path == tmp / "networks" / "ring" / "ring.net.xml"
    stats = network_stats(ref)
    # The OSM ring became a SUMO roundabout, the traffic_signals node a signalised junction.
    assert stats.roundabouts == 1 and stats.traffic_lights == 1
    row = next(line for line in proc.stdout.splitlines() if line.startswith("user:ring"))
    assert row.split()[1:5] == [str(stats.junctions), "1", "1", f"{stats.lane_km:.1f}"]
    assert "network: user:ring" in proc.stdout
    # Lanes: 4 arms of ~225 m and a 2 km square, both ways, a ~157 m ring, a 300 m cross street.
    assert 5.5 < stats.lane_km < 7.0
    graph = route_graph(ref.path)
    assert len(graph.roundabout_edges) >= 4 and graph.cyclic
    assert usability(ref).usable
    folder = ref.path.parent
    assert {p.name for p in folder.iterdir()} == {"ring.net.xml", "source.osm", "import.json", "netconvert.log"}
    assert (folder / "source.osm").read_bytes() == osm.read_bytes()
    listing = cosim("networks", env=env)
    assert "user:ring" in listing.stdout


def test_an_episode_runs_on_the_import_through_its_roundabout(imported, tmp_path):
    _, env, _, proc = imported
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "run"
    run = cosim("run", REPO / "scenarios" / "roundabout.yaml", "--set", "network=user:ring", "--set", "duration_s=40",
                "--set", "seed=2", "--out", out, "--no-progress", env=env)
    assert run.returncode == 0, run.stderr
    import json

    import numpy as np
    import shapely

    from cosim.roadmap import RoadMap

    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["collisions"] == 0
    net = Path(env["COSIM_NETWORKS_DIR"]) / "ring" / "ring.net.xml"
    ring = shapely.union_all([lane.polygon for lane in RoadMap.from_net(net).lanes
                              if lane.edge_id in route_graph(net).roundabout_edges])
    log = np.load(out / "log.npz")
    assert shapely.contains_xy(ring, log["ego_x"], log["ego_y"]).any()


def test_import_refuses_a_second_time_without_force(imported):
    tmp, env, osm, proc = imported
    assert proc.returncode == 0, proc.stderr
    again = cosim("networks", "import", osm, "--name", "ring", env=env)
    assert again.returncode == 2 and "exists already" in again.stderr and "--force" in again.stderr
    assert len(again.stderr.strip().splitlines()) == 1
    forced = cosim("networks", "import", osm, "--name", "ring", "--force", env=env)
    assert forced.returncode == 0, forced.stderr
    leftovers = [p.name for p in (tmp / "networks").iterdir() if p.name.startswith(".")]
    assert leftovers == []  # no temporary folders left behind


@pytest.mark.parametrize("content, why", [
    ("", "not an OpenStreetMap file"),
    ("name: not xml\n", "not well-formed"),
    ('<?xml version="1.0"?>\n<net version="1.20"/>\n', "root element <net>, expected <osm>"),
    ('<?xml version="1.0"?>\n<osm version="0.6"><node id="1" lat="52" lon="13"/></osm>\n', "netconvert failed"),
    ('<?xml version="1.0"?>\n<osm version="0.6"><node id="1" lat="52" lon="13"/><node id="2" lat="52.001" lon="13"/>'
     '<way id="3"><nd ref="1"/><nd ref="2"/><tag k="highway" v="footway"/></way></osm>\n', ""),
], ids=["empty", "not-xml", "not-osm", "no-roads", "footway-only"])
def test_bad_osm_is_one_line_exit_2(tmp_path, content, why):
    env = {**os.environ, "COSIM_NETWORKS_DIR": str(tmp_path / "networks")}
    bad = tmp_path / "bad.osm"
    bad.write_text(content)
    proc = cosim("networks", "import", bad, "--name", "bad", env=env)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cosim: error: ") and str(bad) in lines[0] and why in lines[0]
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "networks" / "bad").exists()


def test_bad_name_and_missing_file(tmp_path):
    env = {**os.environ, "COSIM_NETWORKS_DIR": str(tmp_path / "networks")}
    osm = write_osm(tmp_path / "map.osm")
    proc = cosim("networks", "import", osm, "--name", "../up", env=env)
    assert proc.returncode == 2 and "--name '../up'" in proc.stderr
    proc = cosim("networks", "import", tmp_path / "nope.osm", "--name", "x", env=env)
    assert proc.returncode == 2 and "nope.osm: OSM file not found" in proc.stderr


def test_unknown_user_network_lists_the_folder(tmp_path, monkeypatch):
    monkeypatch.setenv("COSIM_NETWORKS_DIR", str(tmp_path))
    with pytest.raises(NetworkError, match=r"unknown imported network 'user:nope'.*none yet \(cosim networks import"):
        resolve_network("user:nope")
