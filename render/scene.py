"""Static scenery of a SUMO network as tiled triangle soups, built once and cached on disk.

What is built (heights above the road surface, z = 0 is asphalt):
- ground: grass in 20 m cells of slightly varying shade (z = -0.06) so that motion shows;
- road: the drivable area (passenger lanes and junctions, unioned) at z = 0;
- pavement: a 2 m band around the drivable area plus the network's sidewalk/bike lanes, raised
  to z = 0.12 with kerb walls;
- markings: `RoadMap.markings` as 0.15 m flat quads at z = 0.02 (dashed: 3 m on, 6 m off), stop
  lines at signalised lanes;
- roadside objects from a numpy Generator seeded by the scenario seed: street lights on the
  pavement, trees 4.5-20 m from the road, buildings 9 m or more back; none on the drivable area.

Everything is split into square tiles (TILE_SIZE_M) so the session can draw only the tiles in the
camera frustum; each tile keeps its thin detail (poles, trunks, kerbs, markings) in a second mesh
that is drawn only near the camera. The result is cached under `$COSIM_CACHE_DIR/scenes` or
`~/.cache/cosim/scenes`, keyed by the SHA-256 of the .net.xml bytes, SCENE_VERSION, the seed and
the tile size.
"""

from __future__ import annotations

import hashlib
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from cosim.errors import NetworkError

from .meshes import MeshData, bipyramids, boxes, flat_polygon, offset_sides, polyline_pieces, ring_walls, strip

SCENE_VERSION = 6
TILE_SIZE_M = 100.0
GROUND_MARGIN_M = 300.0
GROUND_CELL_M = 20.0

SKY = (172, 203, 236)
GRASS = (96, 136, 70)
FAR_GRASS = (92, 130, 68)
ASPHALT = (82, 84, 88)
PAVEMENT = (158, 155, 148)
KERB = (185, 182, 175)
MARKING = (236, 236, 232)
CENTRE_LINE = (232, 204, 86)
POLE = (118, 120, 124)
TRUNK = (96, 72, 48)
CROWNS = np.array([(50, 108, 46), (68, 124, 54), (40, 94, 44), (86, 130, 58), (60, 100, 40)], float)
FACADES = np.array([(198, 182, 160), (172, 162, 152), (212, 202, 186), (152, 112, 92),
                    (186, 186, 192), (162, 142, 122), (140, 150, 160)], float)

Z_GROUND = -0.06
Z_ROAD = 0.0
Z_MARKING = 0.02
Z_PAVEMENT = 0.12
KERB_BAND_M = 2.0
DASH_ON_M = 3.0
DASH_OFF_M = 6.0


@dataclass(frozen=True, eq=False)
class Tile:
    """One square of scenery. `detail` (poles, trunks, kerbs, markings) is drawn only near the camera."""

    key: tuple[int, int]
    mesh: MeshData
    lo: np.ndarray  # (3,) axis-aligned bounds of both meshes' vertices
    hi: np.ndarray
    detail: MeshData = MeshData.empty()

    @property
    def n_triangles(self) -> int:
        return self.mesh.n_triangles + self.detail.n_triangles


def _pack(meshes: list[MeshData]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    counts = np.array([len(m.positions) for m in meshes], dtype=np.int64)
    positions = np.concatenate([m.positions for m in meshes]) if meshes else np.zeros((0, 3), np.float32)
    colors = np.concatenate([m.colors for m in meshes]) if meshes else np.zeros((0, 4), np.uint8)
    return counts, positions, colors


def _unpack(counts: np.ndarray, positions: np.ndarray, colors: np.ndarray) -> list[MeshData]:
    ends = np.cumsum(counts)
    return [MeshData(positions[a:b], colors[a:b]) for a, b in zip(ends - counts, ends)]


@dataclass(frozen=True, eq=False)
class SceneGeometry:
    tiles: tuple[Tile, ...]
    bounds: tuple[float, float, float, float]  # network bounds (x0, y0, x1, y1)
    net_sha256: str = ""
    seed: int = 0
    tile_size_m: float = TILE_SIZE_M

    @property
    def n_triangles(self) -> int:
        return sum(t.n_triangles for t in self.tiles)

    @staticmethod
    def empty(bounds=(0.0, 0.0, 0.0, 0.0)) -> "SceneGeometry":
        return SceneGeometry((), tuple(bounds))

    # -------------------------------------------------------------- disk format
    def save(self, path: Path) -> None:
        """Write atomically: a temp file in the same folder, then rename."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        counts, positions, colors = _pack([t.mesh for t in self.tiles])
        d_counts, d_positions, d_colors = _pack([t.detail for t in self.tiles])
        arrays = dict(
            version=np.array(SCENE_VERSION),
            keys=np.array([t.key for t in self.tiles], dtype=np.int64).reshape(-1, 2),
            lo=np.array([t.lo for t in self.tiles], dtype=np.float64).reshape(-1, 3),
            hi=np.array([t.hi for t in self.tiles], dtype=np.float64).reshape(-1, 3),
            counts=counts, positions=positions, colors=colors,
            detail_counts=d_counts, detail_positions=d_positions, detail_colors=d_colors,
            bounds=np.array(self.bounds, dtype=np.float64),
            sha=np.array(self.net_sha256),
            seed=np.array(self.seed),
            tile_size=np.array(self.tile_size_m),
        )
        fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "wb") as fh:
                np.savez(fh, **arrays)
            os.chmod(tmp, 0o644)  # a shared cache: mkstemp makes 0600
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    @staticmethod
    def load(path: Path) -> "SceneGeometry":
        with np.load(path, allow_pickle=False) as data:
            if int(data["version"]) != SCENE_VERSION:
                raise ValueError(f"scene cache version {int(data['version'])} != {SCENE_VERSION}")
            meshes = _unpack(data["counts"], data["positions"], data["colors"])
            details = _unpack(data["detail_counts"], data["detail_positions"], data["detail_colors"])
            tiles = tuple(Tile((int(k[0]), int(k[1])), m, lo, hi, d)
                          for k, m, d, lo, hi in zip(data["keys"], meshes, details, data["lo"], data["hi"]))
            return SceneGeometry(tiles, tuple(float(v) for v in data["bounds"]), str(data["sha"]),
                                 int(data["seed"]), float(data["tile_size"]))


# ---------------------------------------------------------------------- cache
def cache_dir() -> Path:
    env = os.environ.get("COSIM_CACHE_DIR")
    base = Path(env) if env else Path.home() / ".cache" / "cosim"
    return base / "scenes"


def file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def cache_path(net_path: Path, seed: int, tile_size_m: float = TILE_SIZE_M,
               directory: Optional[Path] = None) -> Path:
    sha = file_sha256(net_path)
    return Path(directory or cache_dir()) / f"{sha[:24]}_v{SCENE_VERSION}_s{seed}_t{tile_size_m:g}.npz"


def load_scene_geometry(net_path: Path, seed: int, tile_size_m: float = TILE_SIZE_M,
                        directory: Optional[Path] = None, use_cache: bool = True) -> SceneGeometry:
    """The scene of a network: from the disk cache when present, else built (and cached)."""
    net_path = Path(net_path)
    if not net_path.is_file():
        raise NetworkError(f"SUMO network file not found: {net_path}")
    path = cache_path(net_path, seed, tile_size_m, directory)
    if use_cache and path.is_file():
        try:
            return SceneGeometry.load(path)
        except (ValueError, KeyError, OSError, EOFError):
            pass  # stale or torn file: rebuild below and overwrite it
    geometry = build_scene_geometry(net_path, seed, tile_size_m)
    if use_cache:
        try:
            geometry.save(path)
        except OSError:
            pass  # a read-only cache must not stop rendering
    return geometry


# ---------------------------------------------------------------------- build
def build_scene_geometry(net_path: Path, seed: int, tile_size_m: float = TILE_SIZE_M) -> SceneGeometry:
    import shapely

    from cosim.roadmap import RoadMap

    roadmap = RoadMap.from_net(net_path)
    rng = np.random.default_rng(seed)
    drivable = roadmap.drivable
    x0, y0, x1, y1 = roadmap.bounds

    sidewalk_lanes = [lane.polygon for lane in roadmap.lanes if lane.surface in ("sidewalk", "bike")]
    pavement = shapely.union_all([drivable.buffer(KERB_BAND_M, quad_segs=4)] + sidewalk_lanes)
    pavement = shapely.make_valid(pavement.difference(drivable)).simplify(0.05)
    pavement = _polygons_only(pavement)

    flat_layers = [(drivable, Z_ROAD, ASPHALT), (pavement, Z_PAVEMENT, PAVEMENT)]
    # assigned to tiles by triangle centroid; `detail` is what a distant camera can skip
    base_objects, detail_objects = _roadside_objects(roadmap, rng)
    detail = [
        # kerbs only where the pavement meets the road; its grass side is a step too low to matter
        ring_walls(pavement, Z_ROAD, Z_PAVEMENT, KERB, only_near=drivable),
        _markings_mesh(roadmap),
    ] + detail_objects

    gx0, gy0 = x0 - GROUND_MARGIN_M, y0 - GROUND_MARGIN_M
    gx1, gy1 = x1 + GROUND_MARGIN_M, y1 + GROUND_MARGIN_M
    ix0, iy0 = math.floor(gx0 / tile_size_m), math.floor(gy0 / tile_size_m)
    ix1, iy1 = math.ceil(gx1 / tile_size_m), math.ceil(gy1 / tile_size_m)
    keys = [(ix, iy) for ix in range(ix0, ix1) for iy in range(iy0, iy1)]
    squares = [shapely.box(ix * tile_size_m, iy * tile_size_m, (ix + 1) * tile_size_m, (iy + 1) * tile_size_m)
               for ix, iy in keys]

    per_tile: dict[tuple[int, int], list[MeshData]] = {k: [] for k in keys}
    tree = shapely.STRtree(squares)
    for polygon, z, colour in flat_layers:
        if polygon.is_empty:
            continue
        for i in tree.query(polygon, predicate="intersects"):
            part = _polygons_only(shapely.intersection(polygon, squares[i]))
            if not part.is_empty:
                per_tile[keys[i]].append(flat_polygon(part, z, colour))

    grid = (ix0, iy0, ix1, iy1, tile_size_m)
    base_split = _split_by_tile(MeshData.merge(base_objects + [_ground_cells((gx0, gy0, gx1, gy1), rng)]), grid)
    detail_split = _split_by_tile(MeshData.merge(detail), grid)
    tiles = []
    for i, key in enumerate(keys):
        mesh = MeshData.merge(per_tile[key] + [base_split.get(i)])
        extra = detail_split.get(i) or MeshData.empty()
        if mesh.n_triangles + extra.n_triangles == 0:
            continue
        both = np.concatenate([mesh.positions, extra.positions])
        tiles.append(Tile(key, mesh, both.min(axis=0).astype(float), both.max(axis=0).astype(float), extra))
    return SceneGeometry(tuple(tiles), (x0, y0, x1, y1), file_sha256(Path(net_path)), int(seed), tile_size_m)


def _split_by_tile(merged: MeshData, grid) -> dict[int, MeshData]:
    """Triangles grouped by the tile holding their centroid: {flat tile index: mesh}."""
    ix0, iy0, ix1, iy1, size = grid
    if merged.n_triangles == 0:
        return {}
    centroids = merged.positions.reshape(-1, 3, 3).mean(axis=1)
    tx = np.clip(np.floor(centroids[:, 0] / size).astype(np.int64), ix0, ix1 - 1)
    ty = np.clip(np.floor(centroids[:, 1] / size).astype(np.int64), iy0, iy1 - 1)
    flat_index = (tx - ix0) * (iy1 - iy0) + (ty - iy0)
    order = np.argsort(flat_index, kind="stable")
    vertex_order = (order[:, None] * 3 + np.arange(3)).ravel()
    positions, colors = merged.positions[vertex_order], merged.colors[vertex_order]
    sorted_index = flat_index[order]
    starts = np.flatnonzero(np.r_[True, sorted_index[1:] != sorted_index[:-1]])
    ends = np.r_[starts[1:], len(sorted_index)]
    return {int(sorted_index[a]): MeshData(positions[3 * a:3 * b], colors[3 * a:3 * b]) for a, b in zip(starts, ends)}


def _polygons_only(geom):
    import shapely

    if geom.is_empty:
        return geom
    parts = [p for p in shapely.get_parts(geom) if p.geom_type == "Polygon" and p.area > 1e-4]
    if not parts:
        return shapely.Polygon()
    return shapely.MultiPolygon(parts) if len(parts) > 1 else parts[0]


def _ground_cells(bounds, rng: np.random.Generator) -> MeshData:
    """Grass in GROUND_CELL_M cells of slightly different shade, over the whole ground rectangle."""
    x0, y0, x1, y1 = bounds
    x0, y0 = math.floor(x0 / GROUND_CELL_M) * GROUND_CELL_M, math.floor(y0 / GROUND_CELL_M) * GROUND_CELL_M
    xs = np.arange(x0, x1, GROUND_CELL_M)
    ys = np.arange(y0, y1, GROUND_CELL_M)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    a = np.stack([gx.ravel(), gy.ravel()], 1)
    b = a + [GROUND_CELL_M, 0]
    c = a + [GROUND_CELL_M, GROUND_CELL_M]
    d = a + [0, GROUND_CELL_M]
    # the two triangles of a cell stay together so both land in the same tile
    tri2 = np.stack([np.stack([a, b, c], 1), np.stack([a, c, d], 1)], 1).reshape(-1, 3, 2)
    tri3 = np.concatenate([tri2, np.full(tri2.shape[:2] + (1,), Z_GROUND)], axis=2)
    shade = np.repeat(rng.uniform(0.9, 1.08, size=len(a)), 2)
    albedo = np.asarray(GRASS, float)[None] * shade[:, None]
    rgba = np.concatenate([np.clip(albedo, 0, 255), np.full((len(albedo), 1), 255.0)], 1).astype(np.uint8)
    return MeshData(tri3.reshape(-1, 3).astype(np.float32), np.repeat(rgba, 3, axis=0))


def _markings_mesh(roadmap) -> MeshData:
    parts = []
    for marking in roadmap.markings:
        if len(marking.polyline) < 2:
            continue
        colour = CENTRE_LINE if marking.role == "centre_line" else MARKING
        half = marking.width_m / 2.0
        lines = (polyline_pieces(marking.polyline, DASH_ON_M, DASH_OFF_M) if marking.kind == "dashed"
                 else [marking.polyline])
        for line in lines:
            if len(line) >= 2:
                left, right = offset_sides(line, half)
                parts.append(strip(left, right, Z_MARKING, colour))
    for a, b in roadmap.stop_lines.values():
        a, b = np.asarray(a, float), np.asarray(b, float)
        across = b - a
        back = np.array([across[1], -across[0]])  # a is the left end, so this points against travel
        back = 0.4 * back / max(np.linalg.norm(back), 1e-9)
        # stop bar 0.4 m deep ending at the lane end, listed in the travel direction
        parts.append(strip(np.array([a + back, a]), np.array([b + back, b]), Z_MARKING, MARKING))
    return MeshData.merge(parts)


def _sample_along(boundary, spacing_m: tuple[float, float], rng: np.random.Generator):
    """Points spaced U(spacing) apart along every line of a boundary, with unit tangents."""
    import shapely

    points, tangents = [], []
    for line in shapely.get_parts(boundary):
        xy = shapely.get_coordinates(line)
        if len(xy) < 2:
            continue
        seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
        arc = np.concatenate([[0.0], np.cumsum(seg)])
        length = arc[-1]
        if length < spacing_m[0]:
            continue
        steps = rng.uniform(*spacing_m, size=int(length / spacing_m[0]) + 2)
        s = np.cumsum(steps) - rng.uniform(0, spacing_m[0])
        s = s[(s > 0) & (s < length)]
        if len(s) == 0:
            continue
        p = np.column_stack([np.interp(s, arc, xy[:, 0]), np.interp(s, arc, xy[:, 1])])
        k = np.clip(np.searchsorted(arc, s, side="right") - 1, 0, len(seg) - 1)
        t = (xy[k + 1] - xy[k]) / np.maximum(seg[k], 1e-9)[:, None]
        points.append(p)
        tangents.append(t)
    if not points:
        return np.zeros((0, 2)), np.zeros((0, 2))
    return np.concatenate(points), np.concatenate(tangents)


class _Occupancy:
    """Footprints placed so far, on a coarse grid, so objects do not overlap each other.

    Circles (poles, trees) are checked numerically; rectangles (buildings) with shapely.
    """

    def __init__(self, cell_m: float = 30.0):
        self.cell = cell_m
        self.circles: dict[tuple[int, int], list[tuple[float, float, float]]] = {}
        self.polygons: dict[tuple[int, int], list] = {}

    def _cells(self, x0, y0, x1, y1):
        for ix in range(math.floor(x0 / self.cell), math.floor(x1 / self.cell) + 1):
            for iy in range(math.floor(y0 / self.cell), math.floor(y1 / self.cell) + 1):
                yield ix, iy

    def circle_free(self, x: float, y: float, r: float) -> bool:
        import shapely

        for c in self._cells(x - r, y - r, x + r, y + r):
            for cx, cy, cr in self.circles.get(c, ()):
                if (cx - x) ** 2 + (cy - y) ** 2 < (cr + r) ** 2:
                    return False
            polys = self.polygons.get(c)
            if polys and shapely.dwithin(shapely.Point(x, y), polys, r).any():
                return False
        return True

    def polygon_free(self, footprint) -> bool:
        import shapely

        x0, y0, x1, y1 = footprint.bounds
        for c in self._cells(x0, y0, x1, y1):
            polys = self.polygons.get(c)
            if polys and shapely.intersects(footprint, polys).any():
                return False
            for cx, cy, cr in self.circles.get(c, ()):
                if shapely.dwithin(footprint, shapely.Point(cx, cy), cr):
                    return False
        return True

    def add_circle(self, x: float, y: float, r: float) -> None:
        for c in self._cells(x - r, y - r, x + r, y + r):
            self.circles.setdefault(c, []).append((x, y, r))

    def add_polygon(self, footprint) -> None:
        for c in self._cells(*footprint.bounds):
            self.polygons.setdefault(c, []).append(footprint)


def _oriented_boundary(geom):
    """The outward side of a buffer's boundary is the right of travel once polygons are oriented."""
    import shapely

    return shapely.orient_polygons(geom).boundary


def _roadside_objects(roadmap, rng: np.random.Generator) -> tuple[list[MeshData], list[MeshData]]:
    """(buildings and tree crowns, poles and trunks): the second list is thin detail."""
    import shapely

    drivable = roadmap.drivable
    occupancy = _Occupancy()
    meshes: list[MeshData] = []
    detail: list[MeshData] = []

    # street lights on the pavement band, arm reaching over the road
    points, tangents = _sample_along(_oriented_boundary(drivable.buffer(1.0, quad_segs=4)), (28.0, 40.0), rng)
    if len(points):
        ok = ~shapely.dwithin(drivable, shapely.points(points), 0.6)
        points, tangents = points[ok], tangents[ok]
    if len(points):
        inward = np.column_stack([-tangents[:, 1], tangents[:, 0]])  # left of travel = toward the road
        yaw = np.arctan2(inward[:, 1], inward[:, 0])
        n = len(points)
        detail.append(boxes(points, Z_PAVEMENT, np.tile([0.18, 0.18, 7.0], (n, 1)), yaw, POLE))
        detail.append(boxes(points + 0.8 * inward, 6.9, np.tile([1.6, 0.14, 0.12], (n, 1)), yaw, POLE))
        for x, y in points:
            occupancy.add_circle(x, y, 0.5)

    # buildings facing the street, set back from the road
    for setback, spacing in ((9.0, (16.0, 30.0)), (30.0, (20.0, 38.0))):
        points, tangents = _sample_along(_oriented_boundary(drivable.buffer(setback, quad_segs=4)), spacing, rng)
        n = len(points)
        if n == 0:
            continue
        frontage = rng.uniform(8.0, 18.0, n)
        depth = rng.uniform(8.0, 16.0, n)
        height = rng.uniform(5.0, 24.0, n) * np.where(rng.uniform(size=n) < 0.15, 1.8, 1.0)
        colour = FACADES[rng.integers(0, len(FACADES), n)] * rng.uniform(0.9, 1.05, (n, 1))
        keep = rng.uniform(size=n) < 0.8
        outward = np.column_stack([tangents[:, 1], -tangents[:, 0]])
        centres = points + outward * (depth / 2.0)[:, None]
        yaw = np.arctan2(tangents[:, 1], tangents[:, 0])
        footprints = shapely.polygons(np.stack([_rect(centres[i], yaw[i], frontage[i], depth[i])
                                                for i in range(n)]))
        keep &= ~shapely.dwithin(drivable, footprints, 6.0)
        chosen = []
        for i in np.flatnonzero(keep):
            if occupancy.polygon_free(footprints[i]):
                occupancy.add_polygon(footprints[i])
                chosen.append(i)
        if chosen:
            c = np.array(chosen)
            meshes.append(boxes(centres[c], Z_GROUND, np.column_stack([frontage[c], depth[c], height[c]]),
                                yaw[c], colour[c]))

    # trees in two loose rows, then a few scattered further back
    for setback, spacing in ((4.5, (8.0, 18.0)), (7.5, (10.0, 22.0)), (18.0, (14.0, 30.0))):
        points, tangents = _sample_along(_oriented_boundary(drivable.buffer(setback, quad_segs=4)), spacing, rng)
        n = len(points)
        if n == 0:
            continue
        normal = np.column_stack([tangents[:, 1], -tangents[:, 0]])
        points = points + normal * rng.uniform(0.0, 1.5, (n, 1))
        crown_r = rng.uniform(1.3, 2.8, n)
        crown_h = rng.uniform(3.5, 7.0, n)
        trunk_h = rng.uniform(1.6, 2.8, n)
        crown_colour = CROWNS[rng.integers(0, len(CROWNS), n)] * rng.uniform(0.85, 1.1, (n, 1))
        keep = rng.uniform(size=n) < 0.85
        # the crown (radius r) must stay 1.5 m clear of the drivable area
        keep &= ~shapely.dwithin(drivable, shapely.points(points), crown_r + 1.5)
        chosen = []
        for i in np.flatnonzero(keep):
            r = 0.7 * crown_r[i]
            if occupancy.circle_free(points[i, 0], points[i, 1], r):
                occupancy.add_circle(points[i, 0], points[i, 1], r)
                chosen.append(i)
        if chosen:
            c = np.array(chosen)
            k = len(c)
            detail.append(boxes(points[c], Z_GROUND, np.column_stack([np.full(k, 0.35), np.full(k, 0.35),
                                                                       trunk_h[c] + 0.5]), 0.0, TRUNK,
                                top=False))  # the crown hides the top
            meshes.append(bipyramids(points[c], trunk_h[c], crown_r[c], crown_h[c], crown_colour[c]))
    return meshes, detail


def _rect(centre, yaw, length, width) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    local = np.array([[length, width], [-length, width], [-length, -width], [length, -width]]) / 2.0
    return local @ np.array([[c, s], [-s, c]]) + centre
