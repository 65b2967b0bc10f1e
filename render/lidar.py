"""Simulated spinning LiDAR: Embree ray casting against the scenery the camera draws, and every car.

    lidar = Lidar(LidarConfig(enabled=True), geometry=load_scene_geometry(net_path, seed), seed=seed)
    cloud = lidar.sweep(snapshot)      # (N, 4) float32 in the ego frame: x fwd, y left, z up, label

Why ray casting and not depth cubes from the GL renderer: a 64 x 2048 sweep costs 20-30 ms here
with Embree (BVH of the static scene built once per episode, a small one of the cars per sweep),
every ray's exact range comes back, per-ray hit ids give the label column for free, and no GL
context is needed. Depth cubes sampled at the rays are faster at 512 px faces (about 11 ms on
Mesa's llvmpipe) but put 13 % of the returns more than 10 cm off, and as slow at 1024 px while still
not exact; labels would need a segmentation pass. `bench_lidar` measures both (docs/perception.md).

The static scene is `render.scene`'s tiles (road, pavement, kerbs, markings, poles, trees,
buildings, grass), the same geometry and seed as the cameras; the cars are `render.meshes.car_meshes`
bodies at each snapshot's poses. The ego is not drawn. Points are in the ego frame (origin at the
footprint centre on the road); column 4 is a label id: 0 static scenery, 1 the target, 2 + i
`snapshot.others[i]`. Perception must not read it (it is ground truth); evaluation does.

Range noise (Gaussian) and dropout come from a Generator seeded with the scenario seed, restarted
at frame 0, so an episode is repeatable. The sensor spins at `rate_hz`: a sweep is taken when
`1/rate_hz` s have passed since the last one; in between the last sweep is returned. All rays of a
sweep are cast at the snapshot's instant (no motion distortion within a revolution).
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Mapping, Optional

import numpy as np

from cosim.detection import LidarConfig
from cosim.interfaces import Sensor
from cosim.world import VehicleState, WorldSnapshot

_MISS = np.float32(np.inf)


def _embree():
    try:
        import embreex.rtcore_scene as rtcs
        from embreex.mesh_construction import TriangleMesh
    except ImportError as exc:  # pragma: no cover - a dependency of the package
        from cosim.errors import UserError

        raise UserError(f"the LiDAR needs embreex, which cannot be imported ({exc}); "
                        "reinstall with: pip install -e .") from None
    return rtcs, TriangleMesh


class Lidar:
    """Casts one sweep per call to `sweep(snapshot)`; `scan(snapshot)` honours the rotation rate."""

    def __init__(self, config: LidarConfig, geometry=None, seed: int = 0, triangles: Optional[np.ndarray] = None):
        """geometry: a `render.scene.SceneGeometry` (all tiles and their detail are cast against);
        triangles: or an explicit (T, 3, 3) world-frame triangle soup (tests)."""
        rtcs, TriangleMesh = _embree()
        self.config = config
        self.seed = int(seed)
        if triangles is None:
            from .meshes import MeshData

            tiles = [] if geometry is None else geometry.tiles
            mesh = MeshData.merge([t.mesh for t in tiles] + [t.detail for t in tiles])
            triangles = mesh.positions.reshape(-1, 3, 3)
        triangles = np.asarray(triangles, np.float64).reshape(-1, 3, 3)
        # Embree works in float32: cast relative to the scene's centre to keep centimetres at km offsets
        self.origin = np.zeros(3)
        if len(triangles):
            lo, hi = triangles.reshape(-1, 3).min(0), triangles.reshape(-1, 3).max(0)
            self.origin[:2] = np.round(0.5 * (lo[:2] + hi[:2]))
        t0 = time.perf_counter()
        self._static = None
        if len(triangles):
            self._static = rtcs.EmbreeScene()
            TriangleMesh(self._static, (triangles - self.origin).astype(np.float32))
        self.build_s = time.perf_counter() - t0
        self.n_static_triangles = int(len(triangles))
        el, az = config.elevations_rad(), config.azimuths_rad()
        ce = np.cos(el)[:, None]
        # (channels, azimuth_steps, 3) unit rays in the sensor frame (x fwd, y left, z up), channel-major
        self.directions = np.stack([ce * np.cos(az)[None], ce * np.sin(az)[None],
                                    np.repeat(np.sin(el)[:, None], len(az), 1)], -1).reshape(-1, 3)
        self._directions_t = np.ascontiguousarray(self.directions.T, dtype=np.float32)  # (3, rays)
        self._origins = np.empty((len(self.directions), 3), np.float32)
        self._elevations, self._azimuth_step = el, 2.0 * np.pi / config.azimuth_steps
        self._pool = None
        self._car_cache: dict[tuple, np.ndarray] = {}
        self._rng = np.random.default_rng([self.seed, 17])
        self._last: Optional[np.ndarray] = None
        self._last_time: Optional[float] = None
        self.sweeps = 0
        self.last_ranges: Optional[np.ndarray] = None  # (channels, azimuth_steps), inf: no return
        self.last_labels: Optional[np.ndarray] = None
        self.last_stats: dict = {}

    # ------------------------------------------------------------------ public
    @property
    def n_rays(self) -> int:
        return len(self.directions)

    def sensor_pose(self, ego: VehicleState) -> tuple[np.ndarray, float]:
        """(world position (3,), yaw) of the sensor on this ego."""
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        f = self.config.mount_forward_m
        return np.array([ego.x + c * f, ego.y + s * f, self.config.mount_height_m]), float(ego.yaw)

    def scan(self, snapshot: WorldSnapshot) -> tuple[np.ndarray, bool]:
        """(cloud, new): a fresh sweep when 1/rate_hz has passed (or the episode restarted), else the last."""
        t = float(snapshot.time_s)
        restarted = self._last_time is None or t < self._last_time - 1e-9 or snapshot.frame == 0
        if restarted:
            self._rng = np.random.default_rng([self.seed, 17])
        if restarted or t - self._last_time >= 1.0 / self.config.rate_hz - 1e-6:
            self._last = self.sweep(snapshot)
            self._last_time = t
            return self._last, True
        return self._last, False

    def sweep(self, snapshot: WorldSnapshot) -> np.ndarray:
        """One full revolution at this instant: (N, 4) float32, ego frame, label in column 4."""
        cfg = self.config
        t0 = time.perf_counter()
        position, yaw = self.sensor_pose(snapshot.ego)
        c, s = math.cos(yaw), math.sin(yaw)
        d = self.directions
        world_dirs = np.empty_like(d, dtype=np.float32)
        world_dirs[:, 0] = c * d[:, 0] - s * d[:, 1]
        world_dirs[:, 1] = s * d[:, 0] + c * d[:, 1]
        world_dirs[:, 2] = d[:, 2]
        origins = self._origins
        origins[:] = (position - self.origin).astype(np.float32)
        ranges = np.full(len(d), cfg.range_m, np.float32)
        labels = np.zeros(len(d), np.int16)
        if self._static is not None:
            ranges = self._cast(self._static, origins, world_dirs, ranges)[0]
        t1 = time.perf_counter()
        cars = self._car_scene(snapshot, position)
        n_car_rays = 0
        if cars is not None:
            scene, ids, rays = cars
            n_car_rays = len(rays)
            if n_car_rays:
                near, geom = self._cast(scene, origins[rays], world_dirs[rays], ranges[rays].copy())
                car_hit = (geom >= 0) & (near < ranges[rays])
                ranges[rays[car_hit]] = near[car_hit]
                labels[rays[car_hit]] = ids[geom[car_hit]]
        t2 = time.perf_counter()
        valid = (ranges < cfg.range_m) & (ranges >= cfg.min_range_m)
        if cfg.dropout > 0:
            valid &= self._rng.random(len(d), dtype=np.float32) >= cfg.dropout
        index = np.flatnonzero(valid)
        r = ranges[index]
        if cfg.range_noise_m > 0:
            r = r + np.float32(cfg.range_noise_m) * self._rng.standard_normal(len(index), dtype=np.float32)
        image = np.full(len(d), _MISS, np.float32)
        image[index] = r
        self.last_ranges = image.reshape(cfg.channels, cfg.azimuth_steps)
        self.last_labels = labels.reshape(cfg.channels, cfg.azimuth_steps)
        cloud = np.empty((len(index), 4), np.float32)
        for k, offset in enumerate((cfg.mount_forward_m, 0.0, cfg.mount_height_m)):  # 1D gathers: 3x faster
            np.multiply(self._directions_t[k][index], r, out=cloud[:, k])
            if offset:
                cloud[:, k] += np.float32(offset)
        cloud[:, 3] = labels[index]
        self.sweeps += 1
        self.last_stats = {"static_ms": (t1 - t0) * 1e3, "cars_ms": (t2 - t1) * 1e3,
                           "post_ms": (time.perf_counter() - t2) * 1e3, "points": int(len(cloud)),
                           "cars": 0 if cars is None else int(len(cars[1])), "car_rays": n_car_rays}
        return cloud

    # ------------------------------------------------------------------ internals
    def _car_triangles(self, v: VehicleState) -> np.ndarray:
        from .meshes import car_meshes

        key = (round(v.length_m, 2), round(v.width_m, 2), round(v.height_m, 2))
        tri = self._car_cache.get(key)
        if tri is None:
            tri = car_meshes(*key, (128, 128, 128)).body.positions.astype(np.float64).reshape(-1, 3)
            self._car_cache[key] = tri
        return tri

    def _cast(self, scene, origins: np.ndarray, dirs: np.ndarray, ranges: np.ndarray):
        """(nearest range, geometry id) per ray; big batches in two threads (Embree releases the GIL)."""
        n = len(dirs)
        if n < 40000:
            hit = scene.run(origins, dirs, dists=ranges, output=1)
            return np.asarray(hit["tfar"], np.float32), np.asarray(hit["geomID"])
        if self._pool is None:
            from concurrent.futures import ThreadPoolExecutor

            self._pool = ThreadPoolExecutor(2, thread_name_prefix="lidar")
        half = n // 2
        parts = [slice(0, half), slice(half, n)]
        hits = list(self._pool.map(lambda sl: scene.run(np.ascontiguousarray(origins[sl]),
                                                         np.ascontiguousarray(dirs[sl]),
                                                         dists=np.ascontiguousarray(ranges[sl]), output=1), parts))
        return (np.concatenate([np.asarray(h["tfar"], np.float32) for h in hits]),
                np.concatenate([np.asarray(h["geomID"]) for h in hits]))

    def _car_scene(self, snapshot: WorldSnapshot, position: np.ndarray):
        """An Embree scene of the cars near the sensor (one geometry per car), their label ids and the
        indices of the rays that can reach them (each car's azimuth and elevation window)."""
        rtcs, TriangleMesh = _embree()
        cfg = self.config
        cars = [] if snapshot.target is None else [(1, snapshot.target)]
        cars += [(2 + i, v) for i, v in enumerate(snapshot.others)]
        scene, ids = None, []
        window = np.zeros((cfg.channels, cfg.azimuth_steps), bool)
        yaw = float(snapshot.ego.yaw)
        for label, v in cars:
            dx, dy = v.x - position[0], v.y - position[1]
            dist = math.hypot(dx, dy)
            radius = 0.5 * math.hypot(v.length_m, v.width_m) + 0.05
            if dist - radius > cfg.range_m:
                continue
            if dist > radius:  # azimuth window of the car's bounding circle, elevation of its cylinder
                bearing = math.atan2(dy, dx) - yaw
                half = math.asin(radius / dist) + self._azimuth_step
                near = dist - radius
                el_lo = math.atan2(-position[2], near)
                top = v.height_m - position[2]
                el_hi = math.atan2(top, near if top > 0 else dist + radius)
                rows = (self._elevations >= el_lo - 1e-3) & (self._elevations <= el_hi + 1e-3)
                cols = np.arange(int(math.floor((bearing - half) / self._azimuth_step)),
                                 int(math.ceil((bearing + half) / self._azimuth_step)) + 1) % cfg.azimuth_steps
                window[np.ix_(rows, cols)] = True
            else:  # the sensor is inside its bounding circle: every ray may hit it
                window[:] = True
            if scene is None:
                scene = rtcs.EmbreeScene()
            local = self._car_triangles(v)
            c, s = math.cos(v.yaw), math.sin(v.yaw)
            world = np.empty_like(local)
            world[:, 0] = v.x + c * local[:, 0] - s * local[:, 1] - self.origin[0]
            world[:, 1] = v.y + s * local[:, 0] + c * local[:, 1] - self.origin[1]
            world[:, 2] = local[:, 2]
            TriangleMesh(scene, world.reshape(-1, 3, 3).astype(np.float32))
            ids.append(label)
        if scene is None:
            return None
        return scene, np.asarray(ids, np.int16), np.flatnonzero(window.ravel())

    def close(self) -> None:
        self._static = None
        if self._pool is not None:
            self._pool.shutdown(wait=False)
            self._pool = None


class LidarSensor(Sensor):
    """The `lidar` sensor plug-in: `lidar` (N x 4 float32, ego frame) and `lidar_info` ([sensor x, y, z
    in the ego frame, sweep time s, 1 if this step brought a new sweep, upper field of view rad])."""

    names = ("lidar", "lidar_info")

    def __init__(self, config: LidarConfig, net_path: Optional[Path], seed: int):
        from .scene import SceneGeometry, load_scene_geometry

        geometry = load_scene_geometry(Path(net_path), seed) if net_path is not None else SceneGeometry.empty()
        self.lidar = Lidar(config, geometry, seed)
        self.config = config

    def capture(self, world: WorldSnapshot) -> Mapping[str, np.ndarray]:
        cloud, new = self.lidar.scan(world)
        cfg = self.config
        info = np.array([cfg.mount_forward_m, 0.0, cfg.mount_height_m, self.lidar._last_time, float(new),
                         math.radians(cfg.upper_fov_deg)])
        return {"lidar": cloud, "lidar_info": info}

    def close(self) -> None:
        self.lidar.close()


def make_lidar(config: LidarConfig, context) -> "LidarSensor":
    """Registry factory for `sensors.lidar`."""
    return LidarSensor(config, context.net_path, context.seed)


# ------------------------------------------------------------------------------------ bench

def bench_lidar(network: str = "town", n_sweeps: int = 60, seed: int = 0, warmup: int = 3) -> dict:
    """Median ms per 64 x 2048 sweep along real lanes (target and three cars in view), and the
    detector's ms on the same sweeps."""
    from cosim.detection import DetectorConfig, detect_vehicles

    from .bench import drive_along_lanes, resolve_net_path
    from .scene import load_scene_geometry

    net_path = resolve_net_path(network)
    t0 = time.perf_counter()
    geometry = load_scene_geometry(net_path, seed)
    config = LidarConfig(enabled=True)
    lidar = Lidar(config, geometry, seed)
    setup_s = time.perf_counter() - t0
    snapshots = drive_along_lanes(net_path, n_sweeps + warmup)
    walls, cpus, stats, points, detect = [], [], [], [], []
    det_cfg = DetectorConfig()
    for i, snap in enumerate(snapshots):
        t, c = time.perf_counter(), time.process_time()
        cloud = lidar.sweep(snap)
        wall, cpu = time.perf_counter() - t, time.process_time() - c
        t = time.perf_counter()
        detect_vehicles(cloud, det_cfg, sensor_xy=(config.mount_forward_m, 0.0),
                        ceiling=(config.mount_height_m, math.radians(config.upper_fov_deg)))
        det = time.perf_counter() - t
        if i >= warmup:
            walls.append(wall)
            cpus.append(cpu)
            stats.append(lidar.last_stats)
            points.append(len(cloud))
            detect.append(det)
    med = lambda xs: round(1000 * float(np.median(xs)), 2)  # noqa: E731
    return {
        "bench": "lidar", "network": network, "sweeps": len(walls), "rays_per_sweep": lidar.n_rays,
        "channels": config.channels, "azimuth_steps": config.azimuth_steps, "backend": "embree (embreex)",
        "ms_per_sweep_median": med(walls), "ms_per_sweep_p90": round(1000 * float(np.percentile(walls, 90)), 2),
        "cpu_ms_per_sweep_median": med(cpus),
        "static_ms_median": round(float(np.median([s["static_ms"] for s in stats])), 2),
        "cars_ms_median": round(float(np.median([s["cars_ms"] for s in stats])), 2),
        "post_ms_median": round(float(np.median([s["post_ms"] for s in stats])), 2),
        "points_median": int(np.median(points)), "static_triangles": lidar.n_static_triangles,
        "bvh_build_s": round(lidar.build_s, 3), "setup_s": round(setup_s, 3),
        "detect_ms_median": med(detect), "goal_ms": 30.0,
        "gl_depth_cube": _gl_cube_comparison(net_path, geometry, snapshots[warmup:], config, seed),
    }


def _gl_cube_comparison(net_path, geometry, snapshots, cfg: LidarConfig, seed: int,
                        face_px: int = 512) -> Optional[dict]:
    """The alternative: 4 GL depth faces (90 deg each) rendered at the sensor and sampled at the rays
    (nearest pixel). Its ms per sweep and its range error against the exact (noise-free) cast."""
    from dataclasses import replace

    from cosim.errors import RenderError
    from cosim.scenario import CameraConfig

    from .camera import Intrinsics, Mount, camera_pose_world
    from .session import RenderSession

    exact = Lidar(replace(cfg, range_noise_m=0.0, dropout=0.0), geometry, seed)
    f = face_px / 2.0
    tan_up = math.tan(math.radians(cfg.upper_fov_deg)) / math.cos(math.pi / 4)
    tan_down = -math.tan(math.radians(cfg.lower_fov_deg)) / math.cos(math.pi / 4)
    k = Intrinsics(face_px, int(math.ceil(f * (tan_up + tan_down))), f, f, face_px / 2.0, f * tan_up)
    el, az = np.meshgrid(cfg.elevations_rad(), cfg.azimuths_rad(), indexing="ij")
    face = (np.floor((az + math.pi / 4) / (math.pi / 2)) % 4).astype(int)
    rel = (az - face * math.pi / 2 + math.pi) % (2 * math.pi) - math.pi
    u = np.clip((k.cx - f * np.tan(rel)).astype(int), 0, k.width_px - 1)
    v = np.clip((k.cy - f * np.tan(el) / np.cos(rel)).astype(int), 0, k.height_px - 1)
    to_range = 1.0 / (np.cos(el) * np.cos(rel))
    camera = CameraConfig(enabled=True, draw_distance_m=cfg.range_m + 10.0, detail_distance_m=cfg.range_m)
    walls, errors = [], []
    try:
        with RenderSession(net_path, camera, seed) as session:
            for snap in snapshots:
                t = time.perf_counter()
                depth = np.stack([session.render_view(camera_pose_world(snap.ego, Mount(height_m=cfg.mount_height_m,
                                                                                        yaw_rad=i * math.pi / 2)),
                                                      k, snap if i == 0 else None).depth for i in range(4)])
                ranges = depth[face, v, u] * to_range
                walls.append(time.perf_counter() - t)
                exact.sweep(snap)
                truth = exact.last_ranges
                both = np.isfinite(truth) & (ranges < cfg.range_m)
                errors.append(np.abs(ranges[both] - truth[both]))
    except RenderError as exc:  # no OpenGL here: the comparison is left out
        return {"error": str(exc)}
    finally:
        exact.close()
    e = np.concatenate(errors)
    return {"face_px": [k.width_px, k.height_px], "ms_per_sweep_median": round(1000 * float(np.median(walls)), 2),
            "range_error_m_median": round(float(np.median(e)), 3),
            "range_error_m_p99": round(float(np.percentile(e, 99)), 3),
            "share_of_returns_off_by_more_than_0.1m": round(float((e > 0.1).mean()), 3)}
