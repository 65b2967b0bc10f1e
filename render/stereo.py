"""Stereo depth: OpenCV's semi-global block matching (Hirschmüller 2008) on the rendered stereo pair.

    depth = sgbm_depth(left_rgb, right_rgb, fx_px=intrinsics.fx, baseline_m=0.5)   # (H, W) float32

The rig (render.camera.camera_rig): `stereo_left` is the main camera, `stereo_right` the same
intrinsics `stereo_baseline_m` to the ego's right, both looking forward. The left image is the
reference, so the depth is aligned with the main camera: z = f·b / d with d the disparity in
pixels. Pixels without a reliable match (no texture, occluded in the right view, failed
uniqueness or left-right check, speckles, or farther than `max_depth_m`) are +inf, as the
renderer marks "nothing hit"; `learning.collect` stores both as 0 in its 16-bit PNG.

`depth_to_ego_points` back-projects any such z-depth (SGBM or the renderer's) into the ego frame,
for the detector (cosim.detection). Pure numpy apart from cv2; no GL here.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Optional

import numpy as np

from cosim.errors import FieldError


@dataclass(frozen=True)
class StereoConfig:
    num_disparities: int = 64  # search range (multiple of 16): nearest depth f·b/64 (2.2 m for the default rig)
    block_size: int = 7  # 5 to 9 all work; 7 found the most cars in cosim eval-detector
    uniqueness_ratio: int = 10
    speckle_window_px: int = 100
    speckle_range: int = 2
    disp12_max_diff_px: int = 1
    mode: str = "sgbm_3way"  # sgbm (5 paths), sgbm_3way (faster, threaded), hh (8 paths, slow)
    max_depth_m: float = 80.0  # farther matches (disparity < f·b/max) are marked invalid

    def __post_init__(self):
        if self.num_disparities < 16 or self.num_disparities % 16:
            raise FieldError("num_disparities", f"must be a positive multiple of 16, got {self.num_disparities}")
        if self.block_size < 1 or self.block_size % 2 == 0:
            raise FieldError("block_size", f"must be odd and >= 1, got {self.block_size}")
        if self.mode not in ("sgbm", "sgbm_3way", "hh"):
            raise FieldError("mode", f"must be 'sgbm', 'sgbm_3way' or 'hh', got {self.mode!r}")
        if self.max_depth_m <= 0:
            raise FieldError("max_depth_m", f"must be > 0, got {self.max_depth_m}")


_matchers: dict = {}


def _matcher(config: StereoConfig):
    import cv2

    m = _matchers.get(config)
    if m is None:
        channels, bs = 1, config.block_size
        mode = {"sgbm": cv2.STEREO_SGBM_MODE_SGBM, "sgbm_3way": cv2.STEREO_SGBM_MODE_SGBM_3WAY,
                "hh": cv2.STEREO_SGBM_MODE_HH}[config.mode]
        m = cv2.StereoSGBM_create(minDisparity=0, numDisparities=config.num_disparities, blockSize=bs,
                                  P1=8 * channels * bs * bs, P2=32 * channels * bs * bs,
                                  disp12MaxDiff=config.disp12_max_diff_px, uniquenessRatio=config.uniqueness_ratio,
                                  speckleWindowSize=config.speckle_window_px, speckleRange=config.speckle_range,
                                  mode=mode)
        _matchers[config] = m
    return m


def sgbm_disparity(left_rgb: np.ndarray, right_rgb: np.ndarray, config: StereoConfig = StereoConfig()) -> np.ndarray:
    """Disparity of the left image in pixels (float32); <= 0 where SGBM found no match."""
    import cv2

    if left_rgb.shape != right_rgb.shape or left_rgb.ndim not in (2, 3):
        raise FieldError("stereo", f"left and right images must have the same (H, W[, 3]) shape, got "
                         f"{left_rgb.shape} and {right_rgb.shape}")

    def gray(img):
        img = np.ascontiguousarray(img)
        return cv2.cvtColor(img, cv2.COLOR_RGB2GRAY) if img.ndim == 3 else img

    raw = _matcher(config).compute(gray(left_rgb), gray(right_rgb))  # int16, 1/16 px
    return raw.astype(np.float32) / 16.0


def sgbm_depth(left_rgb: np.ndarray, right_rgb: np.ndarray, fx_px: float, baseline_m: float,
               config: StereoConfig = StereoConfig()) -> np.ndarray:
    """Metric z-depth (H, W) float32 of the left camera from a rectified pair; +inf where invalid."""
    if fx_px <= 0 or baseline_m <= 0:
        raise FieldError("stereo", f"focal length and baseline must be > 0, got {fx_px} and {baseline_m}")
    disparity = sgbm_disparity(left_rgb, right_rgb, config)
    fb = float(fx_px) * float(baseline_m)
    valid = disparity >= fb / config.max_depth_m
    depth = np.full(disparity.shape, np.inf, np.float32)
    depth[valid] = fb / disparity[valid]
    return depth


def depth_to_ego_points(depth: np.ndarray, intrinsics, camera_pose_world: np.ndarray, ego, stride: int = 1,
                        max_depth_m: float = np.inf, max_edge_ratio: float = np.inf) -> np.ndarray:
    """(N, 3) ego-frame points (x fwd, y left, z up from the road) of a camera's z-depth image.

    intrinsics: render.camera.Intrinsics; camera_pose_world: 4x4 camera-to-world in OpenGL axes (as
    Frame.pose_world); ego: the ego's world pose (x, y, yaw attributes). Non-finite depths are skipped,
    and with `max_edge_ratio` the pixels whose 3x3 neighbourhood spans more than that fraction of
    their depth: stereo's "flying pixels" between a car and what is behind it."""
    full = np.asarray(depth, np.float32)
    if np.isfinite(max_edge_ratio):
        import cv2

        finite = np.where(np.isfinite(full), full, np.float32(1e6))
        kernel = np.ones((3, 3), np.uint8)
        spread = cv2.dilate(finite, kernel) - cv2.erode(finite, kernel)
        full = np.where(spread <= max_edge_ratio * finite, full, np.float32(np.inf))
    z = full[::stride, ::stride]
    h, w = full.shape
    v, u = np.mgrid[0:h:stride, 0:w:stride]
    ok = np.isfinite(z) & (z > 0) & (z <= max_depth_m)
    zc = z[ok].astype(np.float64)
    xc = (u[ok] + 0.5 - intrinsics.cx) / intrinsics.fx * zc
    yc = (v[ok] + 0.5 - intrinsics.cy) / intrinsics.fy * zc
    p_gl = np.stack([xc, -yc, -zc], 1)  # OpenCV camera axes -> OpenGL camera axes
    world = p_gl @ np.asarray(camera_pose_world)[:3, :3].T + np.asarray(camera_pose_world)[:3, 3]
    c, s = np.cos(ego.yaw), np.sin(ego.yaw)
    dx, dy = world[:, 0] - ego.x, world[:, 1] - ego.y
    return np.stack([c * dx + s * dy, -s * dx + c * dy, world[:, 2]], 1).astype(np.float32)


# ------------------------------------------------------------------------------------ bench

def bench_stereo(network: str = "town", repeats: int = 20, seed: int = 0,
                 config: Optional[StereoConfig] = None) -> dict:
    """Median ms of SGBM on one rendered 1200x352 pair (render time of the pair reported beside it)."""
    import cv2

    from cosim.scenario import CameraConfig

    from .bench import drive_along_lanes, resolve_net_path
    from .session import RenderSession

    config = config or StereoConfig()
    camera = CameraConfig(enabled=True, views=("stereo_left", "stereo_right"))
    net_path = resolve_net_path(network)
    snapshots = drive_along_lanes(net_path, 8)
    with RenderSession(net_path, camera, seed) as session:
        t = time.perf_counter()
        pair = session.render_rig(snapshots[-1], ("stereo_left", "stereo_right"))
        render_ms = (time.perf_counter() - t) * 1e3
    left, right = pair["stereo_left"], pair["stereo_right"]
    fx = left.intrinsics.fx
    sgbm_depth(left.rgb, right.rgb, fx, camera.stereo_baseline_m, config)  # warm-up (allocations)
    walls, cpus = [], []
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        depth = sgbm_depth(left.rgb, right.rgb, fx, camera.stereo_baseline_m, config)
        walls.append(time.perf_counter() - t)
        cpus.append(time.process_time() - c)
    gt = left.depth
    both = np.isfinite(depth) & np.isfinite(gt) & (gt < 30)
    rel = np.abs(depth[both] - gt[both]) / gt[both]
    return {"bench": "stereo", "network": network, "size_px": [left.width_px, left.height_px],
            "mode": config.mode, "num_disparities": config.num_disparities, "block_size": config.block_size,
            "repeats": repeats, "ms_per_pair_median": round(1000 * float(np.median(walls)), 2),
            "cpu_ms_per_pair_median": round(1000 * float(np.median(cpus)), 2),
            "opencv_threads": cv2.getNumThreads(), "render_pair_ms": round(render_ms, 2),
            "valid_fraction": round(float(np.isfinite(depth).mean()), 3),
            "median_rel_error_within_30m": round(float(np.median(rel)), 4) if len(rel) else None}
