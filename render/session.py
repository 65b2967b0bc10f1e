"""RenderSession: one network's scenery, the cars of each snapshot, and the ego's cameras.

    with RenderSession(net_path, scenario.sensors.camera, seed=scenario.seed) as cams:
        frame = cams.render(snapshot)                       # main 1200x352 RGB + z-depth
        policy = cams.render(snapshot, which="policy")      # the paper's 128x128 crop, rendered directly
        pair = cams.render_rig(snapshot, ("stereo_left", "stereo_right"))

All sessions of a process draw with one shared OffscreenRenderer (one OpenGL context, see
render.gl.shared_renderer); each session has its own pyrender scene and frees its meshes on
close. Image sizes switch by viewport, with one framebuffer per size kept.

Per frame: cars are placed (pooled nodes), the scenery tiles are culled against the camera
frustum and the draw distance (a radius on the ground, also clipped in the shader so culling never
changes a pixel), the survivors are drawn near to far, and RGB and metric z-depth read back.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path
from typing import Optional, Sequence

import numpy as np

from cosim.errors import RenderError
from cosim.world import WorldSnapshot

from . import gl
from .camera import CAMERA_NAMES, CameraSpec, Intrinsics, camera_pose_world, camera_rig, world_to_camera_cv
from .frame import Frame
from .meshes import MeshData
from .scene import FAR_GRASS, SKY, SceneGeometry, load_scene_geometry
from .vehicles import VehiclePool, to_pyrender_mesh, vehicle_pose

NEAR_CLIP_M = 0.25
_FAR_GROUND_HALF_M = 20000.0
_FAR_GROUND_Z = -0.12
_render_lock = threading.Lock()  # the shared context is current in one thread at a time


class RenderSession:
    """Renders first-person camera frames of a network for a stream of world snapshots.

    net_path: the .net.xml (None: an empty world of sky and grass, for tests); camera: a
    `cosim.scenario.CameraConfig`; seed: seeds the roadside objects (scene cached per seed).
    """

    def __init__(self, net_path: Optional[Path], camera, seed: int = 0, *,
                 geometry: Optional[SceneGeometry] = None, cache_dir: Optional[Path] = None,
                 use_cache: bool = True):
        self.camera = camera
        self.rig: dict[str, CameraSpec] = camera_rig(camera)
        self.seed = int(seed)
        t0 = time.perf_counter()
        if geometry is None:
            geometry = (load_scene_geometry(Path(net_path), seed, directory=cache_dir, use_cache=use_cache)
                        if net_path is not None else SceneGeometry.empty())
        self.geometry = geometry
        self.scene_load_s = time.perf_counter() - t0

        self._pyrender = pr = gl.load_pyrender()
        self._renderer = gl.shared_renderer(camera.width_px, camera.height_px)
        self._scene = pr.Scene(bg_color=np.array(SKY + (255,)) / 255.0, ambient_light=np.ones(3))
        self._camera = pr.IntrinsicsCamera(1.0, 1.0, 0.5, 0.5, znear=NEAR_CLIP_M, zfar=camera.draw_distance_m)
        self._camera_node = self._scene.add(self._camera, pose=np.eye(4))

        # a huge plain field under everything, so the horizon never shows sky below it
        h, z = _FAR_GROUND_HALF_M, _FAR_GROUND_Z
        cx = 0.5 * (geometry.bounds[0] + geometry.bounds[2])
        cy = 0.5 * (geometry.bounds[1] + geometry.bounds[3])
        quad = np.array([[cx - h, cy - h, z], [cx + h, cy - h, z], [cx + h, cy + h, z],
                         [cx - h, cy - h, z], [cx + h, cy + h, z], [cx - h, cy + h, z]], np.float32)
        colour = np.tile(np.array(FAR_GRASS + (255,), np.uint8), (6, 1))
        self._far_ground = self._scene.add(to_pyrender_mesh(pr, MeshData(quad, colour)), name="far_ground")
        self._far_ground.cosim_unclipped = True  # its corners are 20 km away: exempt from the radial clip

        self._tile_nodes = [self._scene.add(to_pyrender_mesh(pr, t.mesh), name=f"tile{t.key[0]}_{t.key[1]}")
                            for t in geometry.tiles]
        self._detail_nodes = [self._scene.add(to_pyrender_mesh(pr, t.detail), name=f"detail{t.key[0]}_{t.key[1]}")
                              if t.detail.n_triangles else None for t in geometry.tiles]
        for node in self._tile_nodes + [n for n in self._detail_nodes if n is not None]:
            node.mesh.is_visible = False
        self._shown_tiles: list = []
        self._tile_triangles = np.array([t.mesh.n_triangles for t in geometry.tiles], dtype=np.int64)
        self._detail_triangles = np.array([t.detail.n_triangles for t in geometry.tiles], dtype=np.int64)
        lo = np.array([t.lo for t in geometry.tiles]).reshape(-1, 3)
        hi = np.array([t.hi for t in geometry.tiles]).reshape(-1, 3)
        corner_bits = np.array([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)], bool)
        self._tile_corners = np.where(corner_bits[None], hi[:, None, :], lo[:, None, :])  # (T, 8, 3)
        self._tile_centres_xy = 0.5 * (lo[:, :2] + hi[:, :2])
        self._tile_half_diag = 0.5 * np.linalg.norm(hi[:, :2] - lo[:, :2], axis=1)

        self._vehicles = VehiclePool(pr, self._scene)
        self._ego_slot = None
        self._placed: list = []
        self._closed = False
        self.culling = True  # False draws every tile (to check that culling changes no pixel)
        self.last_stats: dict = {}

    # ------------------------------------------------------------------ public API
    def render(self, snapshot: WorldSnapshot, which: str = "main") -> Frame:
        """One camera's RGB + depth for this snapshot; `which` is one of CAMERA_NAMES."""
        spec = self._spec(which)
        self._update_vehicles(snapshot)
        pose = camera_pose_world(snapshot.ego, spec.mount)
        return self._draw(pose, spec.intrinsics, which, snapshot.frame, snapshot.time_s)

    def render_rig(self, snapshot: WorldSnapshot, names: Sequence[str] = ("main",)) -> dict[str, Frame]:
        """Several cameras of the same instant (cars placed once)."""
        specs = [self._spec(n) for n in names]
        self._update_vehicles(snapshot)
        return {s.name: self._draw(camera_pose_world(snapshot.ego, s.mount), s.intrinsics, s.name,
                                   snapshot.frame, snapshot.time_s) for s in specs}

    def render_view(self, pose_world: np.ndarray, intrinsics: Intrinsics,
                    snapshot: Optional[WorldSnapshot] = None, name: str = "custom") -> Frame:
        """Any camera: pose 4x4 camera-to-world in OpenGL axes (x right, y up, looking -z), any intrinsics."""
        self._check_open()
        if snapshot is not None:
            self._update_vehicles(snapshot)
        frame = 0 if snapshot is None else snapshot.frame
        t = 0.0 if snapshot is None else snapshot.time_s
        return self._draw(np.asarray(pose_world, float), intrinsics, name, frame, t)

    def info(self) -> dict:
        """GL platform and renderer strings, tile and triangle counts, scene load time."""
        with _render_lock:
            out = gl.gl_info(self._renderer)
        out.update(tiles=len(self._tile_nodes),
                   scene_triangles=int(self._tile_triangles.sum() + self._detail_triangles.sum()),
                   scene_load_s=round(self.scene_load_s, 3))
        return out

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        try:
            with _render_lock:
                gl.release_scene(self._renderer, self._scene)
        except Exception:  # the context may already be gone at interpreter exit
            pass
        self._scene = None

    def __enter__(self) -> "RenderSession":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    # ------------------------------------------------------------------ internals
    def _check_open(self):
        if self._closed:
            raise RenderError("this RenderSession is closed")

    def _spec(self, which: str) -> CameraSpec:
        self._check_open()
        spec = self.rig.get(which)
        if spec is None:
            raise RenderError(f"unknown camera {which!r}; choose one of {', '.join(CAMERA_NAMES)}")
        return spec

    def _update_vehicles(self, snapshot: WorldSnapshot) -> None:
        self._placed = self._vehicles.update(snapshot)
        if self.camera.bonnet:  # the ego's own body; from 2.3 m up only its bonnet can show
            ego = snapshot.ego
            if self._ego_slot is None:
                self._ego_slot = self._vehicles.new_slot(
                    (round(ego.length_m, 2), round(ego.width_m, 2), round(ego.height_m, 2), tuple(ego.color)))
            self._scene.set_pose(self._ego_slot.body, vehicle_pose(ego))
            self._scene.set_pose(self._ego_slot.lights, vehicle_pose(ego))
            self._placed = self._placed + [(self._ego_slot, ego)]

    @staticmethod
    def _frustum_planes(k: Intrinsics) -> np.ndarray:
        """Inward unit normals (4, 3) of the side planes through the camera, OpenCV camera frame."""
        planes = np.array([
            [k.fx, 0.0, k.cx],  # u >= 0
            [-k.fx, 0.0, k.width_px - k.cx],  # u <= W
            [0.0, k.fy, k.cy],  # v >= 0
            [0.0, -k.fy, k.height_px - k.cy],  # v <= H
        ])
        return planes / np.linalg.norm(planes, axis=1, keepdims=True)

    def _cull_tiles(self, pose: np.ndarray, planes: np.ndarray, far: float) -> tuple[np.ndarray, np.ndarray]:
        """Indices of tiles that may show, nearest first, and which of them get their detail."""
        if not len(self._tile_nodes):
            return np.zeros(0, np.int64), np.zeros(0, bool)
        ground_dist = np.linalg.norm(self._tile_centres_xy - pose[:2, 3], axis=1)
        # detail by the tile's nearest possible point: the same choice for every camera at a pose
        with_detail = ground_dist - self._tile_half_diag <= float(self.camera.detail_distance_m)
        if not self.culling:
            order = np.argsort(ground_dist, kind="stable")
            return order, with_detail[order]
        # beyond the draw radius on the ground (the shader clips the same radius)
        near = np.flatnonzero(ground_dist - self._tile_half_diag <= far)
        cam = world_to_camera_cv(pose, self._tile_corners[near].reshape(-1, 3)).reshape(-1, 8, 3)
        outside = (cam[..., 2] < NEAR_CLIP_M).all(axis=1) | (cam[..., 2] > far).all(axis=1)
        outside |= ((cam @ planes.T) < 0).all(axis=1).any(axis=1)  # all 8 corners outside one plane
        visible = near[~outside]
        order = visible[np.argsort(ground_dist[visible], kind="stable")]
        return order, with_detail[order]

    def _draw(self, pose: np.ndarray, intrinsics: Intrinsics, name: str, frame: int, time_s: float) -> Frame:
        far = float(self.camera.draw_distance_m)
        planes = self._frustum_planes(intrinsics)

        # cars: bounding spheres against the frustum, nearest first
        cars = []
        for slot, v in self._placed:
            centre = world_to_camera_cv(pose, np.array([[v.x, v.y, 0.5 * v.height_m]]))[0]
            r = slot.radius_m + 0.5 * v.height_m
            shown = not (centre[2] < NEAR_CLIP_M - r or centre[2] > far + r or (planes @ centre < -r).any())
            slot.body.mesh.is_visible = shown
            slot.lights.mesh.is_visible = shown and v.braking
            if shown:
                cars.append((centre[2], id(slot), slot))
        cars.sort(key=lambda c: (c[0], c[1]))
        draw = []
        triangles = 0
        for _, _, slot in cars:
            for node in (slot.body, slot.lights):
                if node.mesh.is_visible:
                    draw.append(node)
                    triangles += slot.triangles[node is slot.lights]

        order, detail = self._cull_tiles(pose, planes, far)
        nodes = []
        for i, d in zip(order.tolist(), detail.tolist()):
            nodes.append(self._tile_nodes[i])
            if d and self._detail_nodes[i] is not None:
                nodes.append(self._detail_nodes[i])
        shown = set(map(id, nodes))
        for node in self._shown_tiles:
            if id(node) not in shown:
                node.mesh.is_visible = False
        for node in nodes:
            node.mesh.is_visible = True
        self._shown_tiles = nodes
        draw.extend(nodes)
        triangles += int(self._tile_triangles[order].sum() + self._detail_triangles[order][detail].sum()) + 2
        draw.append(self._far_ground)

        self._camera.fx, self._camera.fy = intrinsics.fx, intrinsics.fy
        self._camera.cx, self._camera.cy = intrinsics.cx, intrinsics.cy
        self._camera.zfar = far
        self._scene.set_pose(self._camera_node, pose)
        r = self._renderer
        with _render_lock:
            if (r.viewport_width, r.viewport_height) != (intrinsics.width_px, intrinsics.height_px):
                r.viewport_width, r.viewport_height = intrinsics.width_px, intrinsics.height_px
            r._renderer.cosim_draw_list = draw
            r._renderer.cosim_radial_far = far
            try:
                rgb, depth = r.render(self._scene, flags=self._pyrender.RenderFlags.FLAT)
            except RenderError:
                raise
            except Exception as exc:  # PyOpenGL raises its own types
                raise RenderError(f"rendering failed: {type(exc).__name__}: {exc}") from exc
            finally:
                r._renderer.cosim_draw_list = None
        self.last_stats = {"tiles_drawn": len(order), "cars_drawn": len(cars), "triangles_drawn": triangles}
        return Frame(rgb, depth, name, intrinsics, pose.copy(), int(frame), float(time_s), triangles)
