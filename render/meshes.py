"""Triangle-soup geometry in numpy: polygons, strips, boxes, trees, cars. No GL here.

Every mesh is a triangle soup (3 vertices per triangle, none shared) with one RGBA colour per
vertex, so faces keep flat colours. Lighting is baked into those colours once (a fixed sun), and
the renderer draws them unlit: on a CPU rasteriser that is far cheaper than per-pixel lighting.
All triangles wind counter-clockwise seen from outside, so back faces can be culled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SUN_DIRECTION = np.array([-0.35, -0.45, 0.82]) / np.linalg.norm([-0.35, -0.45, 0.82])
AMBIENT = 0.58
DIFFUSE = 0.42
BRAKE_LIGHT = (255, 40, 30)


@dataclass(frozen=True, eq=False)
class MeshData:
    positions: np.ndarray  # (3T, 3) float32
    colors: np.ndarray  # (3T, 4) uint8

    @property
    def n_triangles(self) -> int:
        return len(self.positions) // 3

    @staticmethod
    def empty() -> "MeshData":
        return MeshData(np.zeros((0, 3), np.float32), np.zeros((0, 4), np.uint8))

    @staticmethod
    def merge(parts) -> "MeshData":
        parts = [p for p in parts if p is not None and len(p.positions)]
        if not parts:
            return MeshData.empty()
        return MeshData(np.concatenate([p.positions for p in parts]).astype(np.float32, copy=False),
                        np.concatenate([p.colors for p in parts]))

    def transformed(self, matrix: np.ndarray) -> "MeshData":
        p = self.positions @ matrix[:3, :3].T + matrix[:3, 3]
        return MeshData(p.astype(np.float32), self.colors)

    def indexed(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(positions (V, 3), colors (V, 4), indices (3T,) uint32) with identical vertices shared.

        A CPU rasteriser shades each distinct index once, so sharing cuts vertex work 1.5-3x.
        """
        if len(self.positions) == 0:
            return self.positions, self.colors, np.zeros(0, np.uint32)
        rows = np.concatenate([np.ascontiguousarray(self.positions, np.float32).view(np.uint8),
                               np.ascontiguousarray(self.colors, np.uint8)], axis=1)
        keys = np.ascontiguousarray(rows).view(np.dtype((np.void, rows.shape[1]))).ravel()
        _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
        order = np.argsort(first)  # keep vertices in first-use order (cache friendly, deterministic)
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        keep = first[order]
        return self.positions[keep], self.colors[keep], rank[inverse.ravel()].astype(np.uint32)

    def select(self, triangle_mask: np.ndarray) -> "MeshData":
        keep = np.repeat(np.asarray(triangle_mask, bool), 3)
        return MeshData(self.positions[keep], self.colors[keep])


def shade(triangles: np.ndarray, albedo: np.ndarray) -> np.ndarray:
    """Per-vertex RGBA for (T, 3, 3) triangles: albedo (T, 3) or (3,) lit by the fixed sun."""
    normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    norm = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = normals / np.maximum(norm, 1e-12)
    light = AMBIENT + DIFFUSE * np.clip(normals @ SUN_DIRECTION, 0.0, 1.0)
    albedo = np.broadcast_to(np.asarray(albedo, dtype=float), (len(triangles), 3))
    rgb = np.clip(albedo * light[:, None], 0, 255)
    rgba = np.concatenate([rgb, np.full((len(triangles), 1), 255.0)], axis=1).astype(np.uint8)
    return np.repeat(rgba, 3, axis=0)


def _soup(triangles: np.ndarray, albedo, lit: bool = True) -> MeshData:
    triangles = np.asarray(triangles, dtype=float).reshape(-1, 3, 3)
    if lit:
        colors = shade(triangles, albedo)
    else:
        albedo = np.broadcast_to(np.asarray(albedo, dtype=float), (len(triangles), 3))
        rgba = np.concatenate([albedo, np.full((len(triangles), 1), 255.0)], axis=1).astype(np.uint8)
        colors = np.repeat(rgba, 3, axis=0)
    return MeshData(triangles.reshape(-1, 3).astype(np.float32), colors)


# ---------------------------------------------------------------------- flat ground pieces
def triangulate(polygon) -> np.ndarray:
    """(T, 3, 2) counter-clockwise triangles exactly covering a shapely (Multi)Polygon, holes respected."""
    import shapely

    if polygon is None or polygon.is_empty:
        return np.zeros((0, 3, 2))
    tris = shapely.get_parts(shapely.constrained_delaunay_triangles(polygon))
    if len(tris) == 0:
        return np.zeros((0, 3, 2))
    coords = shapely.get_coordinates(shapely.get_exterior_ring(tris)).reshape(len(tris), 4, 2)[:, :3]
    e1, e2 = coords[:, 1] - coords[:, 0], coords[:, 2] - coords[:, 0]
    cross = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    coords = coords[np.abs(cross) > 1e-9]
    cross = cross[np.abs(cross) > 1e-9]
    flip = cross < 0
    coords[flip] = coords[flip][:, ::-1]
    return coords


def flat_polygon(polygon, z: float, albedo) -> MeshData:
    """A horizontal surface at height z, facing up, unlit colour (flat ground reads better unlit)."""
    tri2 = triangulate(polygon)
    tri3 = np.concatenate([tri2, np.full(tri2.shape[:2] + (1,), z)], axis=2)
    return _soup(tri3, albedo, lit=False)


def ring_walls(polygon, z_bottom: float, z_top: float, albedo, only_near=None, near_m: float = 0.05) -> MeshData:
    """Vertical walls along every ring of a polygon, facing outward from the polygon's interior.

    With `only_near` (a shapely geometry), only segments whose midpoint lies within `near_m` of it.
    """
    import shapely

    if polygon is None or polygon.is_empty:
        return MeshData.empty()
    quads = []
    for part in shapely.get_parts(polygon):
        if part.geom_type != "Polygon":
            continue
        # shapely orients exteriors CCW, holes CW after `orient_polygons`: outward = right of travel
        oriented = shapely.orient_polygons(part)
        rings = [oriented.exterior] + list(oriented.interiors)
        for ring in rings:
            xy = np.asarray(ring.coords)[:, :2]
            if len(xy) < 2:
                continue
            a, b = xy[:-1], xy[1:]
            keep = np.linalg.norm(b - a, axis=1) > 1e-6
            if only_near is not None and keep.any():
                keep &= shapely.dwithin(only_near, shapely.points(0.5 * (a + b)), near_m)
            a, b = a[keep], b[keep]
            lo_a = np.column_stack([a, np.full(len(a), z_bottom)])
            lo_b = np.column_stack([b, np.full(len(b), z_bottom)])
            hi_a = np.column_stack([a, np.full(len(a), z_top)])
            hi_b = np.column_stack([b, np.full(len(b), z_top)])
            # travelling a->b with the interior on the left, the outward side is the right
            quads.append(np.stack([lo_a, lo_b, hi_b], axis=1))
            quads.append(np.stack([lo_a, hi_b, hi_a], axis=1))
    if not quads:
        return MeshData.empty()
    return _soup(np.concatenate(quads), albedo)


def strip(left: np.ndarray, right: np.ndarray, z: float, albedo) -> MeshData:
    """A horizontal band between two polylines of equal length (left/right of the travel direction)."""
    left, right = np.asarray(left, float), np.asarray(right, float)
    if len(left) < 2:
        return MeshData.empty()
    zs = np.full((len(left), 1), z)
    l3, r3 = np.hstack([left, zs]), np.hstack([right, zs])
    tri_a = np.stack([r3[:-1], r3[1:], l3[1:]], axis=1)
    tri_b = np.stack([r3[:-1], l3[1:], l3[:-1]], axis=1)
    return _soup(np.concatenate([tri_a, tri_b]), albedo, lit=False)


def polyline_pieces(points: np.ndarray, on_m: float, off_m: float, phase_m: float = 0.0) -> list[np.ndarray]:
    """Sub-polylines of `points` covering [k(on+off)+phase, k(on+off)+phase+on] in arc length."""
    pts = np.asarray(points, float)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    if total <= 0:
        return []
    period = on_m + off_m
    pieces = []
    start = phase_m
    while start < total:
        a, b = max(start, 0.0), min(start + on_m, total)
        if b - a > 0.2:
            inner = (s > a) & (s < b)
            pa = np.array([np.interp(a, s, pts[:, 0]), np.interp(a, s, pts[:, 1])])
            pb = np.array([np.interp(b, s, pts[:, 0]), np.interp(b, s, pts[:, 1])])
            pieces.append(np.vstack([pa, pts[inner], pb]))
        start += period
    return pieces


def offset_sides(points: np.ndarray, half_width_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Left and right borders of a band of half width around a polyline (mitred, capped)."""
    pts = np.asarray(points, float)
    seg = np.diff(pts, axis=0)
    seg = seg / np.maximum(np.linalg.norm(seg, axis=1, keepdims=True), 1e-12)
    normals = np.column_stack([-seg[:, 1], seg[:, 0]])
    vn = np.empty_like(pts)
    vn[0], vn[-1] = normals[0], normals[-1]
    if len(pts) > 2:
        mid = normals[:-1] + normals[1:]
        n = np.linalg.norm(mid, axis=1, keepdims=True)
        mid = np.where(n > 1e-9, mid / np.maximum(n, 1e-12), normals[:-1])
        cos_half = np.clip(np.sum(mid * normals[:-1], axis=1, keepdims=True), 0.25, 1.0)
        vn[1:-1] = mid / cos_half
    return pts + half_width_m * vn, pts - half_width_m * vn


# ---------------------------------------------------------------------- solids
_BOX_CORNERS = np.array([[x, y, z] for z in (0, 1) for y in (-0.5, 0.5) for x in (-0.5, 0.5)])
# corner index = x + 2y + 4z (each 0/1); faces CCW seen from outside
_BOX_FACES = np.array([
    [4, 5, 7], [4, 7, 6],  # top
    [0, 2, 3], [0, 3, 1],  # bottom
    [1, 3, 7], [1, 7, 5],  # +x
    [0, 4, 6], [0, 6, 2],  # -x
    [2, 6, 7], [2, 7, 3],  # +y
    [0, 1, 5], [0, 5, 4],  # -y
])
_BOX_FACES_NO_BOTTOM = np.delete(_BOX_FACES, [2, 3], axis=0)
_BOX_SIDES = np.delete(_BOX_FACES, [0, 1, 2, 3], axis=0)


def boxes(centres_xy: np.ndarray, z_bottom: np.ndarray, sizes: np.ndarray, yaws: np.ndarray,
          albedo: np.ndarray, bottom: bool = False, top: bool = True) -> MeshData:
    """Many boxes at once: footprint centres (N, 2), bottoms (N,), sizes (N, 3) = (along yaw, across, up)."""
    centres_xy = np.asarray(centres_xy, float).reshape(-1, 2)
    n = len(centres_xy)
    if n == 0:
        return MeshData.empty()
    sizes = np.asarray(sizes, float).reshape(n, 3)
    yaws = np.broadcast_to(np.asarray(yaws, float), (n,))
    z_bottom = np.broadcast_to(np.asarray(z_bottom, float), (n,))
    local = _BOX_CORNERS[None] * sizes[:, None, :]  # (N, 8, 3)
    c, s = np.cos(yaws)[:, None], np.sin(yaws)[:, None]
    world = np.empty_like(local)
    world[..., 0] = c * local[..., 0] - s * local[..., 1] + centres_xy[:, :1]
    world[..., 1] = s * local[..., 0] + c * local[..., 1] + centres_xy[:, 1:2]
    world[..., 2] = local[..., 2] + z_bottom[:, None]
    faces = _BOX_FACES if bottom else (_BOX_FACES_NO_BOTTOM if top else _BOX_SIDES)
    tris = world[:, faces]  # (N, F, 3, 3)
    albedo = np.broadcast_to(np.asarray(albedo, float).reshape(-1, 3), (n, 3))
    return _soup(tris.reshape(-1, 3, 3), np.repeat(albedo, len(faces), axis=0))


def bipyramids(centres_xy: np.ndarray, z_bottom: np.ndarray, radius: np.ndarray, height: np.ndarray,
               albedo: np.ndarray, sides: int = 5, waist: float = 0.4) -> MeshData:
    """Low-poly tree crowns: an n-sided bipyramid, widest at `waist` of its height."""
    centres_xy = np.asarray(centres_xy, float).reshape(-1, 2)
    n = len(centres_xy)
    if n == 0:
        return MeshData.empty()
    radius = np.broadcast_to(np.asarray(radius, float), (n,))
    height = np.broadcast_to(np.asarray(height, float), (n,))
    z_bottom = np.broadcast_to(np.asarray(z_bottom, float), (n,))
    ang = np.arange(sides) * 2 * math.pi / sides
    ring = np.stack([np.cos(ang), np.sin(ang)], axis=1)  # (S, 2)
    ring_xy = centres_xy[:, None] + radius[:, None, None] * ring[None]  # (N, S, 2)
    ring_z = (z_bottom + waist * height)[:, None].repeat(sides, axis=1)
    ring3 = np.concatenate([ring_xy, ring_z[..., None]], axis=2)
    top = np.concatenate([centres_xy, (z_bottom + height)[:, None]], axis=1)[:, None]
    bot = np.concatenate([centres_xy, z_bottom[:, None]], axis=1)[:, None]
    nxt = np.roll(np.arange(sides), -1)
    up = np.stack([ring3, ring3[:, nxt], np.repeat(top, sides, axis=1)], axis=2)  # CCW from outside
    down = np.stack([ring3, np.repeat(bot, sides, axis=1), ring3[:, nxt]], axis=2)
    tris = np.concatenate([up, down], axis=1)  # (N, 2S, 3, 3)
    albedo = np.broadcast_to(np.asarray(albedo, float).reshape(-1, 3), (n, 3))
    return _soup(tris.reshape(-1, 3, 3), np.repeat(albedo, 2 * sides, axis=0))


# ---------------------------------------------------------------------- cars
@dataclass(frozen=True, eq=False)
class CarMeshes:
    body: MeshData  # body, cabin, wheels, dim rear lights, in the car frame
    brake_lights: MeshData  # bright rear lights, just behind the dim ones; shown when braking


def prism_xz(profile_xz: np.ndarray, half_width_m: float, side_albedo, top_albedo=None,
             centre_y: float = 0.0) -> MeshData:
    """A convex side profile (K, 2) in (x, z), counter-clockwise, extruded across y.

    Faces whose outward normal points mostly up get `top_albedo` (e.g. a roof), the rest `side_albedo`.
    """
    prof = np.asarray(profile_xz, float)
    k = len(prof)
    y0, y1 = centre_y - half_width_m, centre_y + half_width_m

    def at(i, y):
        return [prof[i % k, 0], y, prof[i % k, 1]]

    tris = []
    for i in range(1, k - 1):
        tris.append([at(0, y0), at(i, y0), at(i + 1, y0)])  # -y side: CCW seen from -y
        tris.append([at(0, y1), at(i + 1, y1), at(i, y1)])  # +y side: mirrored
    for i in range(k):
        a_lo, b_lo, a_hi, b_hi = at(i, y0), at(i + 1, y0), at(i, y1), at(i + 1, y1)
        tris.append([a_lo, b_hi, b_lo])
        tris.append([a_lo, a_hi, b_hi])
    tris = np.array(tris)
    normals = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    albedo = np.tile(np.asarray(side_albedo, float), (len(tris), 1))
    if top_albedo is not None:
        albedo[normals[:, 2] > 0.9] = top_albedo
    return _soup(tris, albedo)


def car_meshes(length_m: float, width_m: float, height_m: float, color: tuple[int, int, int]) -> CarMeshes:
    """A low-poly hatchback in its own frame: x forward, y left, z up, origin at the footprint centre.

    It fills its length x width x height box closely (sloped glass cabin nearly as long as the car),
    so the box's projection is a tight outline of the car's pixels.
    """
    L, W, H = float(length_m), float(width_m), max(float(height_m), 0.6)
    wheel_r = min(0.34, 0.22 * H + 0.02, 0.15 * L)  # wheels stay inside the box even for odd sizes
    body_bottom = 0.08  # a low skirt: the box outline stays a tight fit from behind
    body_top = max(body_bottom + 0.3, 0.55 * H)
    body = np.asarray(color, float)
    glass = np.array([38.0, 46.0, 58.0])
    dark = np.array([22.0, 22.0, 22.0])
    cabin = np.array([[-0.49 * L, body_top], [0.47 * L, body_top], [0.26 * L, H], [-0.47 * L, H]])
    parts = [
        boxes([[0.0, 0.0]], body_bottom, [[L - 0.04, W, body_top - body_bottom]], 0.0, body),
        prism_xz(cabin, 0.49 * W, glass, top_albedo=body),
    ]
    wx, wy = 0.34 * L, 0.5 * W - 0.13
    wheel_pos = np.array([[wx, wy], [wx, -wy], [-wx, wy], [-wx, -wy]])
    parts.append(boxes(wheel_pos, 0.0, np.tile([2 * wheel_r, 0.26, 2 * wheel_r], (4, 1)), 0.0, dark))
    light_h = 0.16
    light_z = body_top - 0.08 - light_h
    light_size = np.tile([0.02, 0.22 * W, light_h], (2, 1))
    # lights stand 1 cm proud of a body 4 cm shorter than the car; brake lights reach the box's
    # rear face exactly and cover the dim ones when shown: nothing leaves the L x W x H box
    rear = np.array([[-L / 2 + 0.02, 0.33 * W], [-L / 2 + 0.02, -0.33 * W]])
    front = np.array([[L / 2 - 0.02, 0.33 * W], [L / 2 - 0.02, -0.33 * W]])
    parts.append(_soup(boxes(rear, light_z, light_size, 0.0, [0, 0, 0]).positions.reshape(-1, 3, 3),
                       [110.0, 20.0, 20.0], lit=False))
    parts.append(_soup(boxes(front, light_z, light_size, 0.0, [0, 0, 0]).positions.reshape(-1, 3, 3),
                       [235.0, 235.0, 210.0], lit=False))
    bright_pos = rear - np.array([0.01, 0.0])
    bright = _soup(boxes(bright_pos, light_z - 0.02, light_size * [1, 1.1, 1.25], 0.0, [0, 0, 0])
                   .positions.reshape(-1, 3, 3), BRAKE_LIGHT, lit=False)
    return CarMeshes(MeshData.merge(parts), bright)


def bonnet_mesh(length_m: float, width_m: float, mount_forward_m: float, color) -> MeshData:
    """The ego's bonnet: the part of its body ahead of the camera, seen from inside."""
    front = length_m / 2.0
    start = mount_forward_m + 0.6
    if start >= front:
        return MeshData.empty()
    return boxes([[(start + front) / 2.0, 0.0]], 0.3, [[front - start, width_m, 0.9]], 0.0, color)
