"""RenderSession: one network's scenery, the cars of each snapshot, and the ego's cameras.

    with RenderSession(net_path, scenario.sensors.camera, seed=scenario.seed) as cams:
        frame = cams.render(snapshot)                       # main 1200x352 RGB + z-depth
        policy = cams.render(snapshot, which="policy")      # the paper's 128x128 crop, rendered directly
        pair = cams.render_rig(snapshot, ("stereo_left", "stereo_right"))

Each session owns one OffscreenRenderer (an OpenGL context); pyrender binds meshes to the
context that first drew them, so meshes are never shared between sessions. Different image sizes
reuse that renderer with one framebuffer per size.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Iterable, Optional, Sequence

import numpy as np

from cosim.errors import RenderError
from cosim.world import VehicleState, WorldSnapshot

from . import gl
from .camera import CAMERA_NAMES, CameraSpec, Intrinsics, camera_pose_world, camera_rig, world_to_camera_cv
from .frame import Frame
from .meshes import MeshData
from .scene import FAR_GRASS, SKY, SceneGeometry, load_scene_geometry
from .vehicles import VehiclePool, to_pyrender_mesh

NEAR_CLIP_M = 0.25
_FAR_GROUND_HALF_M = 20000.0
_FAR_GROUND_Z = -0.12


class RenderSession:
    """Renders first-person camera frames of a network for a stream of world snapshots."""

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

        self._pyrender = gl.load_pyrender()
        self._renderer = gl.create_renderer(camera.width_px, camera.height_px)
        pr = self._pyrender
        self._scene = pr.Scene(bg_color=np.array(SKY + (255,)) / 255.0, ambient_light=np.ones(3))
        self._camera = pr.IntrinsicsCamera(1.0, 1.0, 0.5, 0.5, znear=NEAR_CLIP_M, zfar=camera.draw_distance_m)
        self._camera_node = self._scene.add(self._camera, pose=np.eye(4))

        # a huge plain field under everything, so the horizon never shows sky below it
        half = _FAR_GROUND_HALF_M
        cx = 0.5 * (geometry.bounds[0] + geometry.bounds[2])
        cy = 0.5 * (geometry.bounds[1] + geometry.bounds[3])
        quad = np.array([[cx - half, cy - half, _FAR_GROUND_Z], [cx + half, cy - half, _FAR_GROUND_Z],
                         [cx + half, cy + half, _FAR_GROUND_Z], [cx - half, cy - half, _FAR_GROUND_Z],
                         [cx + half, cy + half, _FAR_GROUND_Z], [cx - half, cy + half, _FAR_GROUND_Z]],
                        np.float32)
        colour = np.tile(np.array(FAR_GRASS + (255,), np.uint8), (6, 1))
        self._far_ground = self._scene.add(to_pyrender_mesh(pr, MeshData(quad, colour)), name="far_ground")

        self._tile_nodes = [self._scene.add(to_pyrender_mesh(pr, t.mesh), name=f"tile{t.key[0]}_{t.key[1]}")
                            for t in geometry.tiles]
        self._tile_triangles = np.array([t.mesh.n_triangles for t in geometry.tiles], dtype=np.int64)
        if geometry.tiles:
            lo = np.array([t.lo for t in geometry.tiles])
            hi = np.array([t.hi for t in geometry.tiles])
            idx = np.array([[i & 1, (i >> 1) & 1, (i >> 2) & 1] for i in range(8)], bool)
            self._tile_corners = np.where(idx[None], hi[:, None, :], lo[:, None, :])  # (T, 8, 3)
            self._tile_centres = 0.5 * (lo + hi)
        else:
            self._tile_corners = np.zeros((0, 8, 3))
            self._tile_centres = np.zeros((0, 3))
        for node in self._tile_nodes:
            node.mesh.is_visible = False
        self._shown_tiles: set[int] = set()
        self._vehicles = VehiclePool(pr, self._scene)
        self._ego_slot = None
        self._placed: list = []
        self._closed = False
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
        """Any camera pose (4x4 camera-to-world, OpenGL axes) with any intrinsics."""
        self._check_open()
        if snapshot is not None:
            self._update_vehicles(snapshot)
        frame = 0 if snapshot is None else snapshot.frame
        t = 0.0 if snapshot is None else snapshot.time_s
        return self._draw(np.asarray(pose_world, float), intrinsics, name, frame, t)

    def info(self) -> dict:
        out = gl.gl_info(self._renderer)
        out.update(tiles=len(self._tile_nodes), scene_triangles=int(self._tile_triangles.sum()),
                   scene_load_s=round(self.scene_load_s, 3))
        return out

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        try:
            self._renderer.delete()
        except Exception:  # a context already torn down at interpreter exit
            pass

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
        if self.camera.bonnet:
            ego = snapshot.ego
            if self._ego_slot is None:
                self._ego_slot = self._vehicles._new_slot(
                    (round(ego.length_m, 2), round(ego.width_m, 2), round(ego.height_m, 2), tuple(ego.color)))
            from .vehicles import vehicle_pose
            self._scene.set_pose(self._ego_slot.body, vehicle_pose(ego))
            self._scene.set_pose(self._ego_slot.lights, vehicle_pose(ego))
            self._placed = self._placed + [(self._ego_slot, VehicleState(
                "ego", ego.x, ego.y, ego.yaw, ego.v, ego.length_m, ego.width_m, ego.height_m, "ego",
                braking=ego.braking))]

    def _frustum_planes(self, intrinsics: Intrinsics) -> np.ndarray:
        """Inward unit normals (4, 3) of the side planes, OpenCV camera frame, through the origin."""
        k = intrinsics
        planes = np.array([
            [k.fx, 0.0, k.cx],  # left:   u >= 0
            [-k.fx, 0.0, k.width_px - k.cx],  # right:  u <= W
            [0.0, k.fy, k.cy],  # top:    v >= 0
            [0.0, -k.fy, k.height_px - k.cy],  # bottom: v <= H
        ])
        return planes / np.linalg.norm(planes, axis=1, keepdims=True)

    def _draw(self, pose: np.ndarray, intrinsics: Intrinsics, name: str, frame: int, time_s: float) -> Frame:
        far = float(self.camera.draw_distance_m)
        planes = self._frustum_planes(intrinsics)

        draw: list = []
        triangles = 0
        # cars: bounding spheres against the frustum
        cars = []
        for slot, v in self._placed:
            centre = world_to_camera_cv(pose, np.array([[v.x, v.y, 0.5 * v.height_m]]))[0]
            r = slot.radius_m + 0.5 * v.height_m
            if centre[2] < NEAR_CLIP_M - r or centre[2] > far + r or (planes @ centre < -r).any():
                continue
            cars.append((centre[2], slot, v))
        cars.sort(key=lambda c: c[0])
        for _, slot, v in cars:
            draw.append(slot.body)
            triangles += slot.body.mesh.primitives[0].positions.shape[0] // 3
            if v.braking:
                draw.append(slot.lights)
                triangles += slot.lights.mesh.primitives[0].positions.shape[0] // 3
        for slot, v in self._placed:
            on = v.braking and any(slot is s for _, s, _ in cars)
            slot.lights.mesh.is_visible = on
            slot.body.mesh.is_visible = any(slot is s for _, s, _ in cars)

        # tiles: axis-aligned boxes, culled when all 8 corners are outside one plane
        if len(self._tile_nodes):
            cam = world_to_camera_cv(pose, self._tile_corners.reshape(-1, 3)).reshape(-1, 8, 3)
            outside = (cam[..., 2] < NEAR_CLIP_M).all(axis=1) | (cam[..., 2] > far).all(axis=1)
            side = np.einsum("tkc,pc->tkp", cam, planes)
            outside |= (side < 0).all(axis=1).any(axis=1)
            # and beyond the draw distance in the ground plane (the far plane is not round)
            centre_xy = self._tile_centres[:, :2] - pose[:2, 3]
            half_diag = 0.5 * np.linalg.norm(self._tile_corners[:, 7, :2] - self._tile_corners[:, 0, :2], axis=1)
            outside |= np.linalg.norm(centre_xy, axis=1) - half_diag > far
            visible = np.flatnonzero(~outside)
            order = visible[np.argsort(np.linalg.norm(centre_xy[visible], axis=1), kind="stable")]
            for i in order:
                draw.append(self._tile_nodes[i])
            triangles += int(self._tile_triangles[order].sum())
            # the draw list decides what is drawn; is_visible mirrors it for anyone inspecting the scene
            shown = set(order.tolist())
            for i in self._shown_tiles - shown:
                self._tile_nodes[i].mesh.is_visible = False
            for i in shown - self._shown_tiles:
                self._tile_nodes[i].mesh.is_visible = True
            self._shown_tiles = shown
        draw.append(self._far_ground)
        triangles += 2

        self._camera.fx, self._camera.fy = intrinsics.fx, intrinsics.fy
        self._camera.cx, self._camera.cy = intrinsics.cx, intrinsics.cy
        self._camera.zfar = far
        self._scene.set_pose(self._camera_node, pose)
        r = self._renderer
        if (r.viewport_width, r.viewport_height) != (intrinsics.width_px, intrinsics.height_px):
            r.viewport_width, r.viewport_height = intrinsics.width_px, intrinsics.height_px
        r._renderer.cosim_draw_list = draw
        flags = self._pyrender.RenderFlags.FLAT
        try:
            rgb, depth = r.render(self._scene, flags=flags)
        except RenderError:
            raise
        except Exception as exc:
            raise RenderError(f"rendering failed: {type(exc).__name__}: {exc}") from exc
        self.last_stats = {"tiles_drawn": len(draw) - 1 - len(cars), "cars_drawn": len(cars),
                           "triangles_drawn": triangles}
        return Frame(rgb, depth, name, intrinsics, pose.copy(), int(frame), float(time_s), triangles)
