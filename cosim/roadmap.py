"""Road geometry of a SUMO network: lane surfaces, junctions, painted markings, signals.

Coordinates are SUMO's network x/y (metres) unchanged: `world_to_roadmap` is the identity.
Built once per network file with sumolib + shapely 2 and cached in-process by (path, mtime).

Markings (non-internal lanes only, so nothing is painted inside junctions):
- `lane_divider` (dashed): between two adjacent passenger lanes of one edge, at the left border
  of the lower-index lane (its centreline offset by width/2 toward the neighbour).
- `road_edge` (solid): right border of the rightmost passenger lane, and left border of the
  leftmost passenger lane when the edge has no opposite-direction partner.
- `centre_line` (solid): left border of the leftmost passenger lane when an opposite edge exists
  (same end nodes reversed, left borders within `_CENTRE_PAIR_MAX_GAP_M`); one per pair.
Lanes that forbid passenger cars (sidewalks, cycle paths) get no markings and are not drivable.
Right-hand traffic is assumed (SUMO's default; lefthand networks would mirror the edge lines).

Networks are flat (z = 0 in OSM imports), so bridges appear as roads overlapping without a
junction; `grade_separated` lists, per marking, the edges that pass over/under it.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple, Optional, Sequence

import numpy as np

from .errors import NetworkError
from .geometry import OrientedBox

MARKING_WIDTH_M = 0.15
_CENTRE_PAIR_MAX_GAP_M = 1.0  # left borders of opposite edges farther apart than this are separate roads
_MIN_POLYGON_AREA_M2 = 0.5
_CHAIN_MAX_LATERAL_M = 0.75


def world_to_roadmap(x: float, y: float) -> tuple[float, float]:
    """cosim uses SUMO network coordinates directly."""
    return float(x), float(y)


@dataclass(frozen=True, eq=False)
class LaneGeom:
    id: str
    edge_id: str
    index: int
    centerline: np.ndarray  # (N, 2), in driving direction
    width_m: float
    polygon: object  # shapely Polygon of the lane surface (always a single Polygon)
    is_internal: bool
    allows_passenger: bool
    speed_mps: float
    length_m: float
    surface: str = "road"  # "road" | "sidewalk" | "bike" | "crossing" | "other" (for rendering)


@dataclass(frozen=True, eq=False)
class JunctionGeom:
    id: str
    polygon: object  # shapely Polygon, or MultiPolygon where SUMO's shape is self-intersecting
    kind: str  # SUMO junction type, e.g. "priority", "traffic_light"


@dataclass(frozen=True, eq=False)
class Marking:
    id: str
    polyline: np.ndarray  # (N, 2), in the driving direction of the lane it was derived from
    kind: str  # "dashed" | "solid"
    role: str  # "lane_divider" | "road_edge" | "centre_line"
    width_m: float
    edge_id: str = ""


class TlsLink(NamedTuple):
    """One signalised connection leaving an incoming lane."""

    tls_id: str
    link_index: int
    via_lane_id: str  # internal lane the link drives through ("" if none)
    to_lane_id: str
    via_chain: tuple[str, ...] = ()  # via lane and the internal lanes after it (internal junctions)


@dataclass(frozen=True)
class MarkingContinuity:
    """`chain_of[marking_id]` -> chain number; `linked_start` holds markings whose first point continues another."""

    chain_of: dict
    linked_start: frozenset
    linked_end: frozenset


def offset_polyline(points: np.ndarray, distance_m: float, miter_limit: float = 4.0) -> np.ndarray:
    """Shift a polyline sideways: positive = left of the driving direction.

    Per-vertex normal = normalised average of the adjacent segment normals, scaled by
    1/cos(half turn angle) so straight parallel segments stay exactly `distance_m` away;
    the scale is capped at `miter_limit` to keep hairpins bounded. Keeps point count and order.
    """
    pts = _dedupe(np.asarray(points, dtype=float))
    if len(pts) < 2:
        return pts.copy()
    seg = np.diff(pts, axis=0)
    seg /= np.linalg.norm(seg, axis=1, keepdims=True)
    normals = np.column_stack([-seg[:, 1], seg[:, 0]])
    vertex_normals = np.empty_like(pts)
    vertex_normals[0] = normals[0]
    vertex_normals[-1] = normals[-1]
    if len(pts) > 2:
        mid = normals[:-1] + normals[1:]
        norm = np.linalg.norm(mid, axis=1, keepdims=True)
        # a 180-degree reversal has no bisector; fall back to the incoming normal
        safe = np.where(norm > 1e-9, mid / np.maximum(norm, 1e-12), normals[:-1])
        cos_half = np.clip(np.sum(safe * normals[:-1], axis=1, keepdims=True), 1.0 / miter_limit, 1.0)
        vertex_normals[1:-1] = safe / cos_half
    return pts + distance_m * vertex_normals


def _dedupe(pts: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    if len(pts) < 2:
        return pts
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > eps
    return pts[keep]


def _surface_of(lane, function: str) -> str:
    if function == "crossing":
        return "crossing"
    if lane.allows("passenger"):
        return "road"
    if lane.allows("bicycle") and not lane.allows("pedestrian"):
        return "bike"
    if lane.allows("pedestrian"):
        return "sidewalk"
    return "other"


class RoadMap:
    """Lanes, junctions, markings and signal data of one SUMO network, with spatial queries."""

    def __init__(self, lanes: Sequence[LaneGeom], junctions: Sequence[JunctionGeom],
                 markings: Sequence[Marking], tls_links: dict[str, list[TlsLink]],
                 stop_lines: dict[str, tuple[tuple[float, float], tuple[float, float]]],
                 source: str = "", edge_nodes: Optional[dict[str, tuple[str, str]]] = None):
        import shapely
        from shapely import STRtree

        self.source = source
        self.lanes: tuple[LaneGeom, ...] = tuple(lanes)
        self.junctions: tuple[JunctionGeom, ...] = tuple(junctions)
        self.markings: tuple[Marking, ...] = tuple(markings)
        self.tls_links = tls_links
        self.stop_lines = stop_lines
        self._lane_by_id = {lane.id: lane for lane in self.lanes}
        self._marking_by_id = {m.id: m for m in self.markings}

        pieces = [lane.polygon for lane in self.lanes if lane.allows_passenger]
        pieces += [j.polygon for j in self.junctions]
        drivable = shapely.union_all(pieces) if pieces else shapely.Polygon()
        self.drivable = shapely.make_valid(drivable)
        shapely.prepare(self.drivable)

        all_geoms = [lane.polygon for lane in self.lanes] + [j.polygon for j in self.junctions]
        if all_geoms:
            b = shapely.total_bounds(all_geoms)
            self.bounds: tuple[float, float, float, float] = tuple(float(v) for v in b)
        else:
            self.bounds = (0.0, 0.0, 0.0, 0.0)

        self._lane_tree = STRtree([lane.polygon for lane in self.lanes])
        self._marking_lines = [shapely.LineString(m.polyline) for m in self.markings]
        self._marking_tree = STRtree(self._marking_lines)
        self._stop_line_lanes = list(self.stop_lines)
        self._stop_line_tree = STRtree([shapely.LineString(self.stop_lines[k]) for k in self._stop_line_lanes])
        self._buffered_drivable: dict[float, object] = {}
        self.edge_nodes: dict[str, tuple[str, str]] = dict(edge_nodes or {})
        self.grade_separated = self._grade_separated_edges()
        self._continuity: dict[tuple[float, float], MarkingContinuity] = {}

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_net(cls, path) -> "RoadMap":
        """Parse a .net.xml (cached by resolved path and mtime)."""
        p = Path(path)
        if not p.is_file():
            raise NetworkError(f"{p}: SUMO network file not found")
        st = p.stat()
        return _cached_from_net(str(p.resolve()), st.st_mtime_ns, st.st_size)

    @classmethod
    def _build(cls, path: str) -> "RoadMap":
        import sumolib

        try:
            net = sumolib.net.readNet(path, withInternal=True)
        except Exception as exc:  # sumolib raises plain exceptions on malformed XML
            raise NetworkError(f"{path}: cannot be read as a SUMO network: {exc}") from exc
        lanes = _build_lanes(net)
        lane_by_id = {lane.id: lane for lane in lanes}
        junctions = _build_junctions(net, lane_by_id)
        markings = _build_markings(net, lane_by_id)
        tls_links, stop_lines = _build_signals(net, lane_by_id)
        edge_nodes = {e.getID(): (e.getFromNode().getID(), e.getToNode().getID())
                      for e in net.getEdges(withInternal=False) if e.getFunction() == ""}
        from .networks import route_graph_of_net

        roadmap = cls(lanes, junctions, markings, tls_links, stop_lines, source=path, edge_nodes=edge_nodes)
        # Where random routes go and what they pass (largest strongly connected part, roundabout
        # rings, intersections), from the net parsed here already.
        roadmap.route_graph = route_graph_of_net(net)
        roadmap.passenger_core = roadmap.route_graph.core
        return roadmap

    def _grade_separated_edges(self) -> dict[str, frozenset[str]]:
        """marking id -> edges whose lanes its line crosses without sharing a node with its edge.

        Networks are flat (z = 0), so a bridge shows up as two roads overlapping with no junction.
        """
        out: dict[str, frozenset[str]] = {}
        if not self.edge_nodes:
            return out
        for m, line in zip(self.markings, self._marking_lines):
            own = set(self.edge_nodes.get(m.edge_id, ()))
            if not own:
                continue
            crossed = set()
            for i in self._lane_tree.query(line, predicate="intersects"):
                lane = self.lanes[i]
                if lane.is_internal or not lane.allows_passenger or lane.edge_id == m.edge_id:
                    continue
                nodes = self.edge_nodes.get(lane.edge_id)
                if nodes and not own.intersection(nodes):
                    crossed.add(lane.edge_id)
            if crossed:
                out[m.id] = frozenset(crossed)
        return out

    def aligned_lanes_at(self, x: float, y: float, yaw: float, max_angle_deg: float = 45.0) -> list[tuple[str, float]]:
        """(lane id, angle in degrees) of passenger lanes containing the point whose direction there
        is within `max_angle_deg` of yaw or of yaw + pi; best aligned first."""
        import shapely

        pt = shapely.Point(x, y)
        out = []
        for i in self._lane_tree.query(pt, predicate="intersects"):
            lane = self.lanes[i]
            if len(lane.centerline) < 2 or not lane.allows_passenger:
                continue
            cos = min(1.0, abs(tangent_cos(shapely.LineString(lane.centerline), pt, yaw)))
            angle = math.degrees(math.acos(cos))
            if angle <= max_angle_deg:
                out.append((lane.id, angle))
        out.sort(key=lambda item: item[1])
        return out

    def road_at(self, x: float, y: float, yaw: float, slack_deg: float = 10.0) -> set[str]:
        """Edges the vehicle is driving along: those of the best-aligned lanes under it (within
        `slack_deg` of the best); empty when no lane under it is within 45 degrees."""
        aligned = self.aligned_lanes_at(x, y, yaw)
        if not aligned:
            return set()
        best = aligned[0][1]
        return {self._lane_by_id[lane_id].edge_id for lane_id, angle in aligned if angle <= best + slack_deg}

    # ------------------------------------------------------------------ lookups
    def lane(self, lane_id: str) -> LaneGeom:
        return self._lane_by_id[lane_id]

    def marking(self, marking_id: str) -> Marking:
        return self._marking_by_id[marking_id]

    def drivable_buffered(self, tolerance_m: float):
        """Drivable area grown by `tolerance_m` (cached, prepared)."""
        import shapely

        key = round(float(tolerance_m), 6)
        geom = self._buffered_drivable.get(key)
        if geom is None:
            geom = self.drivable if key == 0.0 else shapely.make_valid(self.drivable.buffer(key))
            shapely.prepare(geom)
            self._buffered_drivable[key] = geom
        return geom

    # ------------------------------------------------------------------ queries
    def is_on_road(self, box: OrientedBox, tolerance_m: float = 0.3) -> bool:
        """True when the whole footprint lies within the drivable area grown by `tolerance_m`."""
        import shapely

        return bool(shapely.contains(self.drivable_buffered(tolerance_m), box_polygon(box)))

    def distance_outside(self, x: float, y: float) -> float:
        """Distance from a point to the drivable area (0 inside)."""
        import shapely

        return float(shapely.distance(self.drivable, shapely.Point(x, y)))

    def markings_touching(self, box: OrientedBox) -> set[str]:
        """Ids of markings whose line intersects the footprint."""
        idx = self._marking_tree.query(box_polygon(box), predicate="intersects")
        return {self.markings[i].id for i in idx}

    def markings_touching_geometry(self, geom) -> list[int]:
        """Indices into `.markings` of lines intersecting a shapely geometry."""
        return [int(i) for i in self._marking_tree.query(geom, predicate="intersects")]

    def marking_line(self, index: int):
        return self._marking_lines[index]

    def lane_at(self, x: float, y: float) -> Optional[str]:
        """Lane whose surface contains the point; non-internal lanes win, then the nearest centreline."""
        ids = self.lanes_at(x, y)
        return ids[0] if ids else None

    def lanes_at(self, x: float, y: float) -> list[str]:
        """All lanes containing the point, best first (non-internal, then nearest centreline)."""
        import shapely

        pt = shapely.Point(x, y)
        idx = self._lane_tree.query(pt, predicate="intersects")
        if len(idx) == 0:
            return []
        cands = [self.lanes[i] for i in idx]
        cands.sort(key=lambda ln: (ln.is_internal, shapely.distance(shapely.LineString(ln.centerline), pt)))
        return [ln.id for ln in cands]

    def lanes_containing(self, x: float, y: float) -> set[str]:
        import shapely

        idx = self._lane_tree.query(shapely.Point(x, y), predicate="intersects")
        return {self.lanes[i].id for i in idx}

    def stop_lines_crossed(self, x0: float, y0: float, x1: float, y1: float,
                           max_angle_deg: float = 60.0) -> list[str]:
        """Signalised incoming lanes whose stop line the step (x0,y0)->(x1,y1) crosses forwards.

        Forwards: the step points within `max_angle_deg` of the lane's final direction.
        """
        import shapely

        if not self._stop_line_lanes or (x0 == x1 and y0 == y1):
            return []
        step = shapely.LineString([(x0, y0), (x1, y1)])
        out = []
        for i in self._stop_line_tree.query(step, predicate="intersects"):
            lane_id = self._stop_line_lanes[i]
            cl = self._lane_by_id[lane_id].centerline
            direction = cl[-1] - cl[-2]
            cos = (direction[0] * (x1 - x0) + direction[1] * (y1 - y0)) / (
                math.hypot(direction[0], direction[1]) * math.hypot(x1 - x0, y1 - y0))
            if cos >= math.cos(math.radians(max_angle_deg)):
                out.append(lane_id)
        return out


    def marking_continuity(self, max_gap_m: float = 4.0, max_turn_deg: float = 35.0) -> "MarkingContinuity":
        """Chains of markings that continue each other across small node gaps (cached).

        Two markings of the same role are linked when an endpoint of one lies within `max_gap_m`
        of an endpoint of the other and their end tangents are parallel or anti-parallel within
        `max_turn_deg` (centre lines may be stored in either direction).
        """
        key = (round(max_gap_m, 6), round(max_turn_deg, 6))
        cached = self._continuity.get(key)
        if cached is None:
            cached = _marking_continuity(self.markings, max_gap_m, max_turn_deg)
            self._continuity[key] = cached
        return cached


@functools.lru_cache(maxsize=8)
def _cached_from_net(path: str, mtime_ns: int, size: int) -> RoadMap:
    return RoadMap._build(path)


def tangent_cos(line, point, yaw: float) -> float:
    """cos of the angle between heading `yaw` and the line's direction at the point nearest `point`."""
    s = line.project(point)
    a = line.interpolate(max(0.0, s - 0.5))
    b = line.interpolate(min(line.length, s + 0.5))
    dx, dy = b.x - a.x, b.y - a.y
    norm = math.hypot(dx, dy)
    if norm < 1e-9:
        return 1.0
    return (dx * math.cos(yaw) + dy * math.sin(yaw)) / norm


def box_polygon(box: OrientedBox):
    import shapely

    return shapely.polygons(box.corners())


# ---------------------------------------------------------------------- builders
def _lane_polygon(centerline: np.ndarray, width_m: float):
    import shapely

    if len(centerline) < 2:
        return shapely.Point(centerline[0]).buffer(width_m / 2.0)
    line = shapely.LineString(centerline)
    poly = line.buffer(width_m / 2.0, cap_style="flat", join_style="round")
    if poly.geom_type != "Polygon" or not poly.is_valid:
        # flat caps on very short, curved internal lanes can split into slivers: round caps cannot
        poly = line.buffer(width_m / 2.0)
    return poly


def _build_lanes(net) -> list[LaneGeom]:
    lanes = []
    for edge in net.getEdges(withInternal=True):
        function = edge.getFunction()
        if function == "walkingarea":  # shape is an outline, not a centreline
            continue
        for lane in edge.getLanes():
            pts = _dedupe(np.asarray(lane.getShape(), dtype=float)[:, :2])
            if len(pts) == 0:
                continue
            width = float(lane.getWidth())
            lanes.append(LaneGeom(
                id=lane.getID(), edge_id=edge.getID(), index=int(lane.getIndex()), centerline=pts,
                width_m=width, polygon=_lane_polygon(pts, width), is_internal=function != "",
                allows_passenger=bool(lane.allows("passenger")) and function != "crossing",
                speed_mps=float(lane.getSpeed()), length_m=float(lane.getLength()),
                surface=_surface_of(lane, function),
            ))
    return lanes


def _build_junctions(net, lane_by_id: dict[str, LaneGeom]) -> list[JunctionGeom]:
    import shapely

    out = []
    for node in net.getNodes():
        poly = None
        shape = node.getShape()
        if shape and len(shape) >= 3:
            cand = shapely.make_valid(shapely.Polygon([p[:2] for p in shape]))
            if cand.area >= _MIN_POLYGON_AREA_M2:
                poly = cand
        if poly is None:
            # SUMO omits or flattens shapes of trivial nodes: hull of the lane ends meeting there
            pts = []
            for edges, end in ((node.getIncoming(), -1), (node.getOutgoing(), 0)):
                for edge in edges:
                    for ln in edge.getLanes():
                        geom = lane_by_id.get(ln.getID())
                        if geom is not None and len(geom.centerline) >= 2:
                            pts.append(_left_border(geom)[end])
                            pts.append(_right_border(geom)[end])
            if len(pts) >= 3:
                cand = shapely.MultiPoint(pts).convex_hull
                if cand.geom_type == "Polygon" and cand.area >= _MIN_POLYGON_AREA_M2:
                    poly = cand
        if poly is None:
            continue
        if poly.geom_type not in ("Polygon", "MultiPolygon"):
            poly = shapely.union_all([g for g in getattr(poly, "geoms", []) if g.geom_type in ("Polygon", "MultiPolygon")])
            if poly.is_empty:
                continue
        out.append(JunctionGeom(id=node.getID(), polygon=poly, kind=str(node.getType())))
    return out


def _passenger_lanes(edge, lane_by_id) -> list[LaneGeom]:
    lanes = [lane_by_id[ln.getID()] for ln in edge.getLanes() if ln.getID() in lane_by_id]
    lanes = [ln for ln in lanes if ln.allows_passenger and len(ln.centerline) >= 2]
    return sorted(lanes, key=lambda ln: ln.index)


def _left_border(lane: LaneGeom) -> np.ndarray:
    return offset_polyline(lane.centerline, lane.width_m / 2.0)


def _right_border(lane: LaneGeom) -> np.ndarray:
    return offset_polyline(lane.centerline, -lane.width_m / 2.0)


def _mean_gap(a: np.ndarray, b: np.ndarray) -> float:
    """Mean distance from samples of polyline a to polyline b."""
    import shapely

    line_a, line_b = shapely.LineString(a), shapely.LineString(b)
    samples = [line_a.interpolate(f, normalized=True) for f in (0.1, 0.5, 0.9)]
    return float(np.mean([line_b.distance(s) for s in samples]))


def _build_markings(net, lane_by_id: dict[str, LaneGeom]) -> list[Marking]:
    markings: list[Marking] = []
    centre_done: set[frozenset[str]] = set()
    for edge in net.getEdges(withInternal=False):
        if edge.getFunction() != "":
            continue
        lanes = _passenger_lanes(edge, lane_by_id)
        if not lanes:
            continue
        eid = edge.getID()
        markings.append(Marking(f"edge:{lanes[0].id}:right", _right_border(lanes[0]), "solid", "road_edge",
                                MARKING_WIDTH_M, eid))
        for lo, hi in zip(lanes[:-1], lanes[1:]):
            if hi.index != lo.index + 1:  # a non-passenger lane sits between them
                markings.append(Marking(f"edge:{lo.id}:left", _left_border(lo), "solid", "road_edge",
                                        MARKING_WIDTH_M, eid))
                markings.append(Marking(f"edge:{hi.id}:right", _right_border(hi), "solid", "road_edge",
                                        MARKING_WIDTH_M, eid))
                continue
            markings.append(Marking(f"div:{lo.id}|{hi.id}", _left_border(lo), "dashed", "lane_divider",
                                    MARKING_WIDTH_M, eid))
        leftmost = lanes[-1]
        left = _left_border(leftmost)
        partner = _opposite_partner(edge, left, lane_by_id)
        if partner is None:
            markings.append(Marking(f"edge:{leftmost.id}:left", left, "solid", "road_edge", MARKING_WIDTH_M, eid))
            continue
        pair = frozenset((eid, partner.getID()))
        if pair in centre_done:
            continue
        centre_done.add(pair)
        a, b = sorted(pair)
        markings.append(Marking(f"centre:{a}|{b}", left, "solid", "centre_line", MARKING_WIDTH_M, eid))
    return markings


def _opposite_partner(edge, left_border: np.ndarray, lane_by_id):
    """The reverse-direction edge sharing this edge's left border, if any."""
    best, best_gap = None, _CENTRE_PAIR_MAX_GAP_M
    for other in edge.getToNode().getOutgoing():
        if other.getFunction() != "" or other.getToNode() is not edge.getFromNode() or other is edge:
            continue
        other_lanes = _passenger_lanes(other, lane_by_id)
        if not other_lanes:
            continue
        gap = _mean_gap(left_border, _left_border(other_lanes[-1]))
        if gap <= best_gap:
            best, best_gap = other, gap
    return best


def _via_chain(net, via: str) -> tuple[str, ...]:
    chain: list[str] = []
    while via and via not in chain and len(chain) < 8:
        chain.append(via)
        try:
            outgoing = net.getLane(via).getOutgoing()
        except KeyError:
            break
        via = next((str(c.getViaLaneID()) for c in outgoing if c.getViaLaneID()), "")
    return tuple(chain)


def _build_signals(net, lane_by_id: dict[str, LaneGeom]):
    tls_links: dict[str, list[TlsLink]] = {}
    stop_lines: dict[str, tuple[tuple[float, float], tuple[float, float]]] = {}
    for edge in net.getEdges(withInternal=False):
        if edge.getFunction() != "":
            continue
        for lane in edge.getLanes():
            links = []
            for conn in lane.getOutgoing():
                tls = conn.getTLSID()
                if tls:
                    via = str(conn.getViaLaneID() or "")
                    links.append(TlsLink(str(tls), int(conn.getTLLinkIndex()), via, conn.getToLane().getID(),
                                         _via_chain(net, via)))
            if not links:
                continue
            tls_links[lane.getID()] = links
            geom = lane_by_id.get(lane.getID())
            if geom is None or len(geom.centerline) < 2:
                continue
            end = geom.centerline[-1]
            d = end - geom.centerline[-2]
            d = d / np.linalg.norm(d)
            n = np.array([-d[1], d[0]]) * geom.width_m / 2.0
            stop_lines[lane.getID()] = (tuple(map(float, end + n)), tuple(map(float, end - n)))
    return tls_links, stop_lines


def _marking_continuity(markings: Sequence[Marking], max_gap_m: float, max_turn_deg: float) -> MarkingContinuity:
    from shapely import STRtree
    import shapely

    parent = list(range(len(markings)))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    # endpoints: (marking index, is_start, point, unit tangent pointing along the line)
    ends = []
    for i, m in enumerate(markings):
        pl = m.polyline
        if len(pl) < 2:
            continue
        t0 = pl[1] - pl[0]
        t1 = pl[-1] - pl[-2]
        ends.append((i, True, pl[0], t0 / max(np.linalg.norm(t0), 1e-12)))
        ends.append((i, False, pl[-1], t1 / max(np.linalg.norm(t1), 1e-12)))
    linked_start, linked_end = set(), set()
    if ends:
        tree = STRtree(shapely.points([e[2] for e in ends]))
        cos_min = math.cos(math.radians(max_turn_deg))
        for a, (i, a_start, p, ta) in enumerate(ends):
            for b in tree.query(shapely.Point(p).buffer(max_gap_m)):
                j, b_start, q, tb = ends[b]
                if j == i or markings[i].role != markings[j].role:
                    continue
                if np.linalg.norm(q - p) > max_gap_m or abs(float(ta @ tb)) < cos_min:
                    continue
                # parallel neighbours (dividers of adjacent lanes) are offset sideways; chains are not
                d = q - p
                if abs(float(ta[0] * d[1] - ta[1] * d[0])) > _CHAIN_MAX_LATERAL_M:
                    continue
                parent[find(i)] = find(j)
                for idx, is_start in ((i, a_start), (j, b_start)):
                    (linked_start if is_start else linked_end).add(markings[idx].id)
    chain_of = {m.id: find(i) for i, m in enumerate(markings)}
    return MarkingContinuity(chain_of, frozenset(linked_start), frozenset(linked_end))
