"""RoadMap on tiny netconvert networks (analytic oracles) and on SUMO's A10KW example."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import shapely
import sumo

from netbuild import build_net

from cosim.errors import NetworkError
from cosim.geometry import OrientedBox
from cosim.roadmap import RoadMap, offset_polyline

A10KW = Path(sumo.SUMO_HOME) / "tools" / "game" / "A10KW" / "osm.net.xml"
LANE_W = 3.2  # SUMO default lane width


@pytest.fixture(scope="module")
def straight(tmp_path_factory) -> RoadMap:
    """200 m, two lanes each way along +x; AB drives east below y=0, BA west above it."""
    d = tmp_path_factory.mktemp("straight")
    path = build_net(d, "s", '<node id="A" x="0" y="0"/><node id="B" x="200" y="0"/>',
                     '<edge id="AB" from="A" to="B" numLanes="2" speed="13.9"/>'
                     '<edge id="BA" from="B" to="A" numLanes="2" speed="13.9"/>')
    return RoadMap.from_net(path)


@pytest.fixture(scope="module")
def crossing(tmp_path_factory) -> RoadMap:
    d = tmp_path_factory.mktemp("cross")
    path = build_net(d, "x", CROSS_NODES, CROSS_EDGES)
    return RoadMap.from_net(path)


CROSS_NODES = ('<node id="C" x="0" y="0" type="traffic_light"/><node id="N" x="0" y="100"/>'
               '<node id="S" x="0" y="-100"/><node id="E" x="100" y="0"/><node id="W" x="-100" y="0"/>')
CROSS_EDGES = "".join(
    f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="{n}" speed="13.9"/>'
    for a, b, n in [("W", "C", 2), ("C", "W", 2), ("E", "C", 2), ("C", "E", 2),
                    ("N", "C", 1), ("C", "N", 1), ("S", "C", 1), ("C", "S", 1)])


def test_lane_polygon_area_is_length_times_width(straight, crossing):
    for rm in (straight, crossing):
        normal = [ln for ln in rm.lanes if not ln.is_internal]
        assert normal
        for ln in normal:
            assert ln.polygon.area == pytest.approx(ln.length_m * ln.width_m, rel=0.02), ln.id
    assert {ln.id for ln in straight.lanes if not ln.is_internal} == {"AB_0", "AB_1", "BA_0", "BA_1"}
    assert all(ln.allows_passenger for ln in straight.lanes)


def test_markings_at_analytic_offsets(straight):
    by_id = {m.id: m for m in straight.markings}
    # AB lane 0 centre y=-4.8, lane 1 y=-1.6: divider y=-3.2, right edge y=-6.4, centre line y=0
    div = by_id["div:AB_0|AB_1"]
    assert (div.kind, div.role) == ("dashed", "lane_divider")
    np.testing.assert_allclose(div.polyline[:, 1], -LANE_W, atol=1e-6)
    np.testing.assert_allclose(by_id["edge:AB_0:right"].polyline[:, 1], -2 * LANE_W, atol=1e-6)
    np.testing.assert_allclose(by_id["edge:BA_0:right"].polyline[:, 1], 2 * LANE_W, atol=1e-6)
    centre = [m for m in straight.markings if m.role == "centre_line"]
    assert len(centre) == 1  # one per opposite pair, not two
    assert centre[0].kind == "solid"
    np.testing.assert_allclose(centre[0].polyline[:, 1], 0.0, atol=1e-6)
    assert sorted(m.role for m in straight.markings) == [
        "centre_line", "lane_divider", "lane_divider", "road_edge", "road_edge"]
    # nothing is painted inside junctions: every marking spans exactly the 200 m edge
    for m in straight.markings:
        assert shapely.LineString(m.polyline).length == pytest.approx(200.0, abs=1e-6)


def test_markings_touching(straight):
    in_lane0 = OrientedBox(100.0, -4.8, 0.0, 4.5, 1.8)
    assert straight.markings_touching(in_lane0) == set()
    straddling = OrientedBox(100.0, -3.2, 0.0, 4.5, 1.8)
    assert straight.markings_touching(straddling) == {"div:AB_0|AB_1"}
    rotated_on_centre = OrientedBox(50.0, 0.0, 0.3, 4.5, 1.8)
    assert straight.markings_touching(rotated_on_centre) == {"centre:AB|BA"}


def test_on_road_and_lane_at(straight):
    assert straight.is_on_road(OrientedBox(100.0, -4.8, 0.0, 4.5, 1.8))
    assert not straight.is_on_road(OrientedBox(100.0, -16.4, 0.0, 4.5, 1.8))  # 10 m beyond the kerb
    # right edge at y=-6.4: footprint reaching 0.2 m over is within the 0.3 m tolerance, 0.5 m is not
    assert straight.is_on_road(OrientedBox(100.0, -6.4 + 0.9 - 0.2, 0.0, 4.5, 1.8))
    assert not straight.is_on_road(OrientedBox(100.0, -6.4 + 0.9 - 0.5, 0.0, 4.5, 1.8))
    assert straight.is_on_road(OrientedBox(100.0, -6.4 + 0.9 - 0.5, 0.0, 4.5, 1.8), tolerance_m=0.6)
    assert straight.lane_at(100.0, -4.8) == "AB_0"
    assert straight.lane_at(100.0, 1.0) == "BA_1"
    assert straight.lane_at(100.0, 20.0) is None
    assert straight.distance_outside(100.0, -10.4) == pytest.approx(4.0, abs=1e-6)
    xmin, ymin, xmax, ymax = straight.bounds
    assert xmin <= 0.0 and xmax >= 200.0 and ymin == pytest.approx(-6.4, abs=0.1) and ymax == pytest.approx(6.4, abs=0.1)


def test_signals_and_junctions(crossing):
    kinds = {j.id: j.kind for j in crossing.junctions}
    assert kinds["C"] == "traffic_light"
    centre = next(j for j in crossing.junctions if j.id == "C")
    assert centre.polygon.contains(shapely.Point(0.0, 0.0))
    # WC_0 (rightmost lane from the west) turns right to CS or goes straight to CE
    links = crossing.tls_links["WC_0"]
    assert {ln.to_lane_id for ln in links} == {"CS_0", "CE_0"}
    assert all(ln.tls_id == "C" and ln.via_lane_id.startswith(":C_") for ln in links)
    assert len({ln.link_index for ln in links}) == 2
    assert set(crossing.stop_lines) == {"WC_0", "WC_1", "EC_0", "EC_1", "NC_0", "SC_0"}
    (x0, y0), (x1, y1) = crossing.stop_lines["WC_0"]
    end = crossing.lane("WC_0").centerline[-1]
    assert x0 == pytest.approx(end[0]) and x1 == pytest.approx(end[0])
    assert abs(y1 - y0) == pytest.approx(LANE_W)
    # the drivable area joins approach, junction and exit into one piece
    assert crossing.drivable.geom_type == "Polygon"
    assert crossing.is_on_road(OrientedBox(0.0, 0.0, 0.7, 4.5, 1.8))
    # markings stop at the junction border
    for m in crossing.markings:
        assert not centre.polygon.buffer(-0.05).intersects(shapely.LineString(m.polyline)), m.id


def test_stop_line_crossing_direction(crossing):
    (x0, _), _ = crossing.stop_lines["WC_0"]
    assert crossing.stop_lines_crossed(x0 - 1.0, -4.8, x0 + 1.0, -4.8) == ["WC_0"]
    assert crossing.stop_lines_crossed(x0 + 1.0, -4.8, x0 - 1.0, -4.8) == []  # reversing over it
    assert crossing.stop_lines_crossed(x0 - 3.0, -4.8, x0 - 1.0, -4.8) == []


def test_offset_polyline_miter_corner():
    pts = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    out = offset_polyline(pts, 1.0)  # left of an east-then-north path
    np.testing.assert_allclose(out, [[0.0, 1.0], [9.0, 1.0], [9.0, 10.0]], atol=1e-12)
    np.testing.assert_allclose(offset_polyline(pts, -1.0), [[0.0, -1.0], [11.0, -1.0], [11.0, 10.0]], atol=1e-12)
    # duplicate points are dropped rather than producing NaN normals
    dup = np.array([[0.0, 0.0], [5.0, 0.0], [5.0, 0.0], [10.0, 0.0]])
    assert np.isfinite(offset_polyline(dup, 2.0)).all()


def test_from_net_caches_and_rejects_missing(straight, tmp_path):
    path = Path(straight.source)
    assert RoadMap.from_net(path) is straight
    copy = tmp_path / "copy.net.xml"
    copy.write_bytes(path.read_bytes())
    first = RoadMap.from_net(copy)
    assert RoadMap.from_net(copy) is first
    st = copy.stat()
    os.utime(copy, ns=(st.st_atime_ns, st.st_mtime_ns + 10**9))
    assert RoadMap.from_net(copy) is not first  # file changed: parsed again
    with pytest.raises(NetworkError):
        RoadMap.from_net(tmp_path / "missing.net.xml")
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='x'")
    with pytest.raises(NetworkError):
        RoadMap.from_net(bad)


def test_marking_continuity_links_consecutive_edges(tmp_path):
    # A -> M -> B straight with a plain node in between: the dividers of AM and MB form one chain
    path = build_net(tmp_path, "chain",
                     '<node id="A" x="0" y="0"/><node id="M" x="100" y="0"/><node id="B" x="200" y="0"/>',
                     '<edge id="AM" from="A" to="M" numLanes="2"/><edge id="MB" from="M" to="B" numLanes="2"/>')
    rm = RoadMap.from_net(path)
    cont = rm.marking_continuity()
    assert cont.chain_of["div:AM_0|AM_1"] == cont.chain_of["div:MB_0|MB_1"]
    assert cont.chain_of["div:AM_0|AM_1"] != cont.chain_of["edge:AM_0:right"]
    assert cont.chain_of["edge:AM_0:right"] == cont.chain_of["edge:MB_0:right"]
    assert "div:MB_0|MB_1" in cont.linked_start and "div:AM_0|AM_1" not in cont.linked_start


def test_a10kw_parses_and_markings_line_up():
    rm = RoadMap._build(str(A10KW))  # uncached: the real parse
    assert len(rm.junctions) > 100 and len(rm.markings) > 100 and rm.stop_lines
    assert any(ln.is_internal for ln in rm.lanes)
    # every divider lies half a lane width from both lanes it separates
    for m in rm.markings:
        if m.role != "lane_divider":
            continue
        lo_id, hi_id = m.id[len("div:"):].split("|")
        line = shapely.LineString(m.polyline)
        mid = line.interpolate(0.5, normalized=True)
        for lane_id in (lo_id, hi_id):
            lane = rm.lane(lane_id)
            dist = shapely.LineString(lane.centerline).distance(mid)
            assert dist == pytest.approx(lane.width_m / 2.0, abs=0.15), (m.id, lane_id)
    # road edges lie on the drivable area's boundary (a few OSM roads overlap, so not all)
    edges = [shapely.LineString(m.polyline) for m in rm.markings if m.role == "road_edge"]
    on_boundary = [rm.drivable.boundary.distance(e.interpolate(0.5, normalized=True)) < 0.05 for e in edges]
    assert np.mean(on_boundary) > 0.95
