"""Depth-based novel views of the ego camera (the paper's Sec. III-B) and their exact counterparts.

    offsets = sample_offsets(rng, target_speed_mps)                  # (K, 3); the last is the identity
    images, holes = warp(frame.rgb, frame.depth, frame.intrinsics, mount, offsets)  # (K, 128, 128, 3)
    labels = relabel(pose_target_in_ego, offsets)                     # the target seen from each ego'
    exact = rerender(session, snapshot, offsets)                      # the same views, rendered (GL)

Conventions
- Ego frame: x forward, y left, z up, origin on the road under the footprint centre; yaw CCW.
- An offset is (dx_m, dy_m, dyaw_rad): the pose of the off-trajectory ego' expressed in the ego's
  frame (the paper's T_ego^ego'). The camera rides on the ego as its `Mount` says, so moving the ego
  moves the camera rigidly with it: a yaw about the ego's centre also translates a camera mounted
  forward of the centre.
- Camera frame (OpenCV): x right, y down, z forward; the centre of pixel (i, j) is at (i + 0.5, j + 0.5).
- Depth: metric z-depth along the optical axis (not ray length), float, +inf (or NaN, or <= 0) where
  nothing was hit (sky), as `cosim.render.Frame.depth` has it.
- The scene is taken as static between the source and the novel view (other cars included); the
  ego's own bonnet (CameraConfig.bonnet) would be warped like scenery, so collect with it off.

The warp: forward-splat depth, backward-sample colour (docs/augmentation.md has the measurements)
1. Every `source_stride_px`-th source pixel is back-projected with its depth and projected into each
   view's sample grid (the paper's centre crop at `supersample` x the output size); a z-buffer keeps
   the nearest point per cell. Sky pixels are directions: only rotation moves them.
2. Cracks: a cell both of whose opposite neighbours (1-2 cells away) are nearer saw through a gap of a
   magnified surface: it takes that surface. Cells no point reached take the farthest surface around.
3. Backward: each sample's ray, at its cell's depth, goes into the source; `refine_iterations`
   fixed-point steps move the depth onto the source's surface there (sub-pixel accuracy on smooth
   surfaces instead of the cell's nearest point). A sample is a hole when it falls outside the
   source, when no depth reached it, or when the source sees something nearer there (disocclusion).
4. Colour: bilinear from the source pre-filtered with one sample's footprint (area sampling, like the
   crop-resize of the data). Sky samples read the source's sky, so sky stays sky.
5. Holes: horizontal runs up to `background_fill_px` wide take the colour of their farther end (a
   sideways move uncovers background), the rest push-pull (the mask-weighted average of the nearest
   valid pixels). `holes` reports every filled pixel.
6. With supersample > 1 the samples are area-averaged to the output size.

An exact identity offset (0, 0, 0) returns `crop_resize(rgb)` bit for bit (no holes).
"""

from __future__ import annotations

import math
import os
import statistics
import time
from dataclasses import dataclass, replace
from typing import NamedTuple, Optional, Sequence

import numpy as np

from cosim.errors import FieldError
from cosim.render.camera import (
    PAPER_CROP_HEIGHT_PX,
    PAPER_CROP_WIDTH_PX,
    PAPER_POLICY_SIZE_PX,
    Intrinsics,
    Mount,
    centre_crop_box,
    crop_resize,
    policy_intrinsics,
)
from cosim.world import VehicleState, WorldSnapshot

# ====================================================================== configuration
@dataclass(frozen=True)
class AugmentConfig:
    """How many novel views per frame and where (the released code's sampling by default).

    Lateral: a sweep `lateral_step_m` apart, centred on 0, each jittered by U(-j, j) with
    j = `lateral_jitter_m`. With `lateral_layout="centred"` (default) the K - 1 non-identity views sit
    at step * (i - (K - 2) / 2), i = 0..K-2: -3.0..+3.0 m for K = 32 (the paper's "every 0.2 m up to
    3 m on either side"), -2.0..+2.0 m for K = 22. `"released"` uses the released formula
    -K/10 + step * i, i = 0..K-1 (-3.2..+3.0 m for K = 32, 0.1 m off centre), its last view then
    replaced by the identity.
    Longitudinal ~ N(0, longitudinal_std_m), yaw ~ N(0, yaw_std_rad). The last view is the identity
    when `identity_last`.

    Not in the paper: `edge_views` of the non-identity views instead turn the ego so that the target
    lands at a bearing drawn from U(edge_bearing_deg) (ego frame, on the side it already is), the turn
    capped at `edge_max_yaw_rad`. Views of a target at the crop's edge (±47°) are rare on the trajectory,
    and the closed loop meets them in tight turns. The cap keeps the crop inside the 130° frame.
    """

    views_fast: int = 32
    views_slow: int = 22
    fast_speed_mps: float = 6.0  # target strictly faster than this: views_fast
    lateral_step_m: float = 0.2
    lateral_jitter_m: float = 0.05
    longitudinal_std_m: float = 2.0 / 3.0  # the paper writes 0.66
    yaw_std_rad: float = 0.05
    lateral_layout: str = "centred"  # "centred" | "released"
    identity_last: bool = True
    edge_views: int = 0  # of the non-identity views: yaw chosen to put the target near the crop's edge
    edge_bearing_deg: tuple[float, float] = (30.0, 50.0)
    edge_max_yaw_rad: float = 0.3  # (130° - 94°) / 2 = 18° = 0.31 rad of frame beyond the crop

    def __post_init__(self):
        for name in ("views_fast", "views_slow"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise FieldError(name, f"must be an integer >= 1, got {v!r}")
        for name in ("fast_speed_mps", "lateral_step_m", "lateral_jitter_m", "longitudinal_std_m", "yaw_std_rad"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)) or not math.isfinite(v):
                raise FieldError(name, f"must be a finite number, got {v!r}")
            if v < 0:
                raise FieldError(name, f"must be >= 0, got {v}")
        if self.lateral_layout not in ("centred", "released"):
            raise FieldError("lateral_layout", f"must be 'centred' or 'released', got {self.lateral_layout!r}")
        if not isinstance(self.identity_last, bool):
            raise FieldError("identity_last", f"must be true or false, got {self.identity_last!r}")
        ev = self.edge_views
        if isinstance(ev, bool) or not isinstance(ev, (int, np.integer)) or ev < 0:
            raise FieldError("edge_views", f"must be an integer >= 0, got {ev!r}")
        room = min(self.views_fast, self.views_slow) - (1 if self.identity_last else 0)
        if ev > room:
            raise FieldError("edge_views", f"must be <= {room} (the non-identity views of the smaller view count), "
                                           f"got {ev}")
        if isinstance(self.edge_bearing_deg, list):  # from YAML or JSON
            object.__setattr__(self, "edge_bearing_deg", tuple(self.edge_bearing_deg))
        eb = self.edge_bearing_deg
        if (not isinstance(eb, tuple) or len(eb) != 2
                or not all(isinstance(b, (int, float)) and not isinstance(b, bool) and math.isfinite(b) for b in eb)
                or not 0 <= eb[0] <= eb[1] < 90):
            raise FieldError("edge_bearing_deg", f"must be two angles 0 <= lo <= hi < 90 (deg), got {eb!r}")
        m = self.edge_max_yaw_rad
        if isinstance(m, bool) or not isinstance(m, (int, float)) or not 0 < m <= math.pi / 2:
            raise FieldError("edge_max_yaw_rad", f"must be in (0, pi/2] rad, got {m!r}")

    def views_for(self, target_speed_mps: float) -> int:
        return int(self.views_fast if float(target_speed_mps) > self.fast_speed_mps else self.views_slow)


@dataclass(frozen=True)
class WarpConfig:
    """Accuracy / speed knobs of `warp` (defaults measured in docs/augmentation.md)."""

    source_stride_px: tuple[int, int] = (2, 2)  # (rows, columns) between back-projected source pixels
    supersample: int = 1  # target samples per output pixel along each axis
    refine_iterations: int = 1  # fixed-point depth refinement steps per sample
    crack_fill_passes: int = 2  # 3x3 farthest-neighbour passes over empty z-buffer cells
    occlusion_tolerance: float = 0.05  # relative: the source sees something this much nearer -> hole
    close_cracks: bool = True  # cells that saw through a gap of a nearer surface take that surface
    fill_holes: bool = True  # fill holes (background fill, then push-pull); False leaves them black
    background_fill_px: int = 16  # widest row gap filled from its far end (0 or supersample > 1: push-pull only)
    near_m: float = 0.1  # points nearer than this to a target camera are dropped

    def __post_init__(self):
        stride = self.source_stride_px
        if (not isinstance(stride, tuple) or len(stride) != 2
                or not all(isinstance(s, (int, np.integer)) and not isinstance(s, bool) and s >= 1 for s in stride)):
            raise FieldError("source_stride_px", f"must be two integers >= 1 (rows, columns), got {stride!r}")
        for name, lo in (("supersample", 1), ("refine_iterations", 0), ("crack_fill_passes", 0),
                         ("background_fill_px", 0)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
                raise FieldError(name, f"must be an integer >= {lo}, got {v!r}")
        if self.supersample > 8:
            raise FieldError("supersample", f"must be <= 8, got {self.supersample}")
        if not (isinstance(self.occlusion_tolerance, (int, float)) and 0 < self.occlusion_tolerance < 1):
            raise FieldError("occlusion_tolerance", f"must be in (0, 1), got {self.occlusion_tolerance!r}")
        if not (isinstance(self.near_m, (int, float)) and 0 < self.near_m < 10):
            raise FieldError("near_m", f"must be in (0, 10) m, got {self.near_m!r}")
        for name in ("fill_holes", "close_cracks"):
            if not isinstance(getattr(self, name), bool):
                raise FieldError(name, f"must be true or false, got {getattr(self, name)!r}")


# ====================================================================== sampling and labels
def sample_offsets(rng: np.random.Generator, target_speed_mps: float,
                   config: Optional[AugmentConfig] = None, pose_ref_in_ego=None) -> np.ndarray:
    """(K, 3) offsets (dx_m forward, dy_m left, dyaw_rad) of one frame; K by the target's speed.

    `pose_ref_in_ego` (x, y, yaw), the frame's label, is needed only for `config.edge_views`."""
    if not isinstance(rng, np.random.Generator):
        raise FieldError("rng", f"must be a numpy.random.Generator, got {type(rng).__name__}")
    if not math.isfinite(float(target_speed_mps)):
        raise FieldError("target_speed_mps", f"must be finite, got {target_speed_mps!r}")
    cfg = config or AugmentConfig()
    k = cfg.views_for(target_speed_mps)
    if cfg.lateral_layout == "released":
        sweep = -k / 10.0 + cfg.lateral_step_m * np.arange(k)
    else:
        n = k - 1 if cfg.identity_last else k
        sweep = cfg.lateral_step_m * (np.arange(k) - (n - 1) / 2.0)
    lateral = sweep + rng.uniform(-cfg.lateral_jitter_m, cfg.lateral_jitter_m, k)
    longitudinal = rng.normal(0.0, cfg.longitudinal_std_m, k)
    yaw = rng.normal(0.0, cfg.yaw_std_rad, k)
    out = np.stack([longitudinal, lateral, yaw], axis=1)
    if cfg.identity_last:
        out[-1] = 0.0
    if cfg.edge_views:  # drawn after the rest, so that edge_views = 0 keeps the released sampling's numbers
        if pose_ref_in_ego is None:
            raise FieldError("pose_ref_in_ego", "edge_views needs the frame's target pose")
        px, py = (float(v) for v in np.asarray(pose_ref_in_ego, float)[:2])
        n = k - 1 if cfg.identity_last else k
        idx = rng.choice(n, cfg.edge_views, replace=False)
        lo, hi = np.radians(cfg.edge_bearing_deg)
        want = rng.uniform(lo, hi, cfg.edge_views)
        seen = np.arctan2(py - out[idx, 1], px - out[idx, 0])  # bearing from the shifted ego, before turning
        side = np.where(seen != 0.0, np.sign(seen), rng.choice([-1.0, 1.0], cfg.edge_views))
        out[idx, 2] = np.clip(seen - side * want, -cfg.edge_max_yaw_rad, cfg.edge_max_yaw_rad)
    return out


def _wrap(angle):
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def _se2(poses, name: str) -> np.ndarray:
    a = np.asarray(poses, dtype=float)
    if a.shape[-1:] != (3,):
        raise FieldError(name, f"must have a last axis of 3 (x, y, yaw), got shape {a.shape}")
    return a


def relabel(pose_ref_in_ego, offset) -> np.ndarray:
    """The target's pose in the off-trajectory ego' frame: T_ref^ego' = inverse(T_offset) . T_ref^ego.

    Both arguments are (..., 3) arrays of (x, y, yaw) and broadcast against each other: one label
    with (K, 3) offsets gives (K, 3) labels. Yaw is wrapped to [-pi, pi).
    """
    p, o = _se2(pose_ref_in_ego, "pose_ref_in_ego"), _se2(offset, "offset")
    c, s = np.cos(o[..., 2]), np.sin(o[..., 2])
    ex, ey = p[..., 0] - o[..., 0], p[..., 1] - o[..., 1]
    return np.stack([c * ex + s * ey, -s * ex + c * ey, _wrap(p[..., 2] - o[..., 2])], axis=-1)


def unrelabel(pose_ref_in_ego_prime, offset) -> np.ndarray:
    """The inverse of `relabel`: T_ref^ego = T_offset . T_ref^ego'."""
    p, o = _se2(pose_ref_in_ego_prime, "pose_ref_in_ego_prime"), _se2(offset, "offset")
    c, s = np.cos(o[..., 2]), np.sin(o[..., 2])
    return np.stack([o[..., 0] + c * p[..., 0] - s * p[..., 1], o[..., 1] + s * p[..., 0] + c * p[..., 1],
                     _wrap(p[..., 2] + o[..., 2])], axis=-1)


def offset_vehicle(vehicle: VehicleState, offset) -> VehicleState:
    """The vehicle moved by one (dx_m, dy_m, dyaw_rad) offset of its own frame (world frame result)."""
    dx, dy, dyaw = (float(v) for v in np.asarray(offset, dtype=float).reshape(3))
    c, s = math.cos(vehicle.yaw), math.sin(vehicle.yaw)
    return replace(vehicle, x=vehicle.x + c * dx - s * dy, y=vehicle.y + s * dx + c * dy,
                   yaw=float(_wrap(vehicle.yaw + dyaw)))


# ====================================================================== geometry
def paper_crop_px(width_px: int, height_px: int) -> tuple[int, int]:
    """The paper's 600 x 350 crop of 1200 x 352 scaled to an image, as CameraConfig.policy_crop_px."""
    return (max(1, round(width_px * PAPER_CROP_WIDTH_PX / 1200)),
            max(1, round(height_px * PAPER_CROP_HEIGHT_PX / 352)))


def _camera_in_ego(mount: Mount) -> tuple[np.ndarray, np.ndarray]:
    """(R, p): columns of R are the OpenCV camera axes in the ego frame; p the camera position."""
    cy_, sy_ = math.cos(mount.yaw_rad), math.sin(mount.yaw_rad)
    cp, sp = math.cos(mount.pitch_rad), math.sin(mount.pitch_rad)
    forward = np.array([cy_ * cp, sy_ * cp, -sp])
    right = np.array([sy_, -cy_, 0.0])
    up = np.cross(right, forward)
    return np.stack([right, -up, forward], axis=1), np.array([mount.forward_m, mount.left_m, mount.height_m])


def offset_camera_transforms(mount: Mount, offsets) -> tuple[np.ndarray, np.ndarray]:
    """(A, b), (K, 3, 3) and (K, 3): a point X in the source camera is A_k X + b_k in view k's camera."""
    o = np.asarray(offsets, dtype=float).reshape(-1, 3)
    r_ec, p_c = _camera_in_ego(mount)
    c, s = np.cos(o[:, 2]), np.sin(o[:, 2])
    rz_t = np.zeros((len(o), 3, 3))  # Rz(dyaw)^T
    rz_t[:, 0, 0], rz_t[:, 0, 1], rz_t[:, 1, 0], rz_t[:, 1, 1], rz_t[:, 2, 2] = c, s, -s, c, 1.0
    a = r_ec.T @ rz_t @ r_ec
    t = np.concatenate([o[:, :2], np.zeros((len(o), 1))], axis=1)
    b = (r_ec.T @ (np.einsum("kij,kj->ki", rz_t, p_c - t) - p_c).T).T
    return a, b


def gaze_offset(mount: Mount, yaw_rad: float) -> np.ndarray:
    """The ego offset (dx_m, dy_m, dyaw_rad) that turns the camera by `yaw_rad` (+ left) about its own
    centre: the camera stays where it is, so the turned view needs no depth (`rotated_crop`)."""
    px, py = mount.forward_m, mount.left_m
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return np.array([px - (c * px - s * py), py - (s * px + c * py), float(yaw_rad)])


def rotated_crop(image: np.ndarray, intrinsics: Intrinsics, mount: Mount, yaw_rad: float,
                 crop_px: tuple[int, int], size_px: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(policy image, ego offset): the centre crop of a camera turned by `yaw_rad` about its own centre,
    area-resized to `size_px` (width, height), from the main camera's `image` with `intrinsics`.

    The pure-rotation case of the warp, exact without depth: a homography of the main image. At 0 it is
    `crop_resize`. Where the turned crop reaches past the main image, the border pixels repeat. The
    offset relabels poses: `relabel(pose_in_ego, offset)` is the pose in the turned view's ego frame.
    """
    import cv2

    offset = gaze_offset(mount, yaw_rad)
    a, _ = offset_camera_transforms(mount, offset[None])
    x0, y0, cw, ch = centre_crop_box(intrinsics.width_px, intrinsics.height_px, *crop_px)
    view = intrinsics.crop(x0, y0, cw, ch)
    h = view.matrix @ a[0] @ np.linalg.inv(intrinsics.matrix)  # main pixel -> view pixel (centres at +0.5)
    shift = np.array([[1.0, 0.0, -0.5], [0.0, 1.0, -0.5], [0.0, 0.0, 1.0]])  # to OpenCV's integer centres
    h = shift @ h @ np.linalg.inv(shift)
    turned = cv2.warpPerspective(np.ascontiguousarray(image), h, (cw, ch), flags=cv2.INTER_LINEAR,
                                 borderMode=cv2.BORDER_REPLICATE)
    return cv2.resize(turned, tuple(size_px), interpolation=cv2.INTER_AREA), offset


def _check_offsets(offsets) -> np.ndarray:
    o = np.asarray(offsets, dtype=float)
    if o.ndim == 1 and o.shape == (3,):
        o = o[None]
    if o.ndim != 2 or o.shape[1] != 3:
        raise FieldError("offsets", f"must be (K, 3) rows of (dx_m, dy_m, dyaw_rad), got shape {o.shape}")
    if not np.isfinite(o).all():
        raise FieldError("offsets", "must be finite")
    return o


# ====================================================================== the warp
class Warped(NamedTuple):
    images: np.ndarray  # (K, H, W, 3) uint8
    holes: np.ndarray  # (K, H, W) bool: true where the colour was invented (filled), not seen by the source

    @property
    def hole_fraction(self) -> np.ndarray:
        """(K,) fraction of each view's pixels that are holes."""
        return self.holes.reshape(len(self.holes), -1).mean(axis=1)


_SKY_Z = np.float32(1e9)  # depth lookups: sky reads as this
_MAX_DEPTH_M = 1e6  # surfaces are clamped to this far (1000 km: a point at infinity for 3 m of baseline)
_SKY_DISTANCE_M = 1e7  # sky directions are splatted as points this far away (3 m of baseline: < 1e-4 px)
_SKY_INV_DEPTH = 3e-7  # z-buffer inverse depths below this (between the two above) are sky


def _box_kernel(width: float) -> np.ndarray:
    """A centred box of (fractional) `width` pixels sampled on the pixel grid, normalised."""
    width = max(float(width), 1.0)
    half = (width - 1.0) / 2.0
    n = int(math.ceil(half))
    taps = np.ones(2 * n + 1, dtype=np.float32)
    if n > 0:
        taps[0] = taps[-1] = np.float32(half - (n - 1))
    return taps / taps.sum()


def _affine_rows(h: np.ndarray) -> np.ndarray:
    """4x4 for cv2.perspectiveTransform: homogeneous rows (x, y, w) `h` (3x4) -> (x/w + 1, y/w + 1, 1/w)."""
    m = np.zeros((4, 4))
    m[0] = h[0] + h[2]
    m[1] = h[1] + h[2]
    m[2, 3] = 1.0
    m[3] = h[2]
    return m


def _lookup(image: np.ndarray, su: np.ndarray, sv: np.ndarray, shape: tuple[int, int],
            interpolation: int, border: int) -> np.ndarray:
    """`image` at pixel-centre coordinates (su, sv) (flat arrays of prod(shape)), flat."""
    import cv2

    return cv2.remap(image, (su - 0.5).reshape(shape), (sv - 0.5).reshape(shape), interpolation,
                     borderMode=border, borderValue=0.0).reshape(-1, *image.shape[2:])


def _close_cracks(surface: np.ndarray, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """Cells of (N, H, W) z-buffer depths (inf: sky or empty) that were seen through a gap.

    A cell is a crack when both its left and right (or upper and lower) neighbours, 1 or 2 cells
    away, are nearer by more than the tolerance: it saw past a surface whose points spread apart.
    Returns (mask, depth to give them: the farther of the bracketing pair, nearest over pairs).
    """
    n, h, w = surface.shape
    pad = np.pad(surface, ((0, 0), (2, 2), (2, 2)), constant_values=np.inf)
    limit = surface / np.float32(1.0 + 2.0 * tolerance)
    best = np.full(surface.shape, np.inf, np.float32)
    for axis in (1, 2):
        side = {}
        for d in (-2, -1, 1, 2):
            sl = [slice(None), slice(2, 2 + h), slice(2, 2 + w)]
            sl[axis] = slice(2 + d, 2 + d + (h if axis == 1 else w))
            side[d] = pad[tuple(sl)]
        for lo, hi in ((-1, 1), (-1, 2), (-2, 1)):
            pair = np.maximum(side[lo], side[hi])  # both nearer than the limit <=> the farther one is
            pair[pair >= limit] = np.inf
            np.minimum(best, pair, out=best)
    return np.isfinite(best), best


def _fill_from_background(image: np.ndarray, valid: np.ndarray, depth: np.ndarray, max_gap_px: int):
    """Fill horizontal runs of holes (at most `max_gap_px` wide) with the colour of their farther end.

    A camera moved sideways uncovers background beside each foreground edge: the hole belongs to the
    far side. Runs touching the image border or wider than `max_gap_px` are left (push-pull fills
    them). image (N, H, W, C), valid and depth (N, H, W); returns (image, still_invalid), in place.
    """
    n, h, w = valid.shape
    rows = np.flatnonzero(~valid.reshape(n * h, w).all(axis=1))
    if not len(rows) or max_gap_px <= 0:
        return image, ~valid
    ok = valid.reshape(n * h, w)[rows]
    cols = np.arange(w, dtype=np.int16)
    left = np.where(ok, cols, np.int16(-1))
    np.maximum.accumulate(left, axis=1, out=left)
    right = np.where(ok, cols, np.int16(w))[:, ::-1]
    right = np.minimum.accumulate(right, axis=1)[:, ::-1]
    fillable = ~ok & (left >= 0) & (right < w) & (right - left <= max_gap_px + 1)
    r, c = np.nonzero(fillable)
    if len(r):
        flat_rows = rows[r]
        li, ri = left[r, c].astype(np.intp), right[r, c].astype(np.intp)
        z = depth.reshape(n * h, w)
        take = np.where(z[flat_rows, li] >= z[flat_rows, ri], li, ri)
        img = image.reshape(n * h, w, -1)
        img[flat_rows, c] = img[flat_rows, take]
    still = ~valid
    still.reshape(n * h, w)[rows] &= ~fillable
    return image, still


def _push_pull(image: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Fill the invalid pixels of one (H, W, C) float32 image from the nearest valid ones, in place.

    A mask-weighted pyramid: going down, each level is the valid-weighted 2x2 average of the one
    above; coming back up, a pixel keeps its own average where it had valid samples and takes the
    coarser estimate (bilinear) where it had none.
    """
    import cv2

    h0, w0, c = image.shape
    buf = np.empty((h0, w0, c + 1), np.float32)
    np.multiply(image, valid[..., None], out=buf[..., :c])
    buf[..., c] = valid
    levels = [buf]
    while (levels[-1][..., c] <= 0).any() and max(levels[-1].shape[:2]) > 1:
        h, w = levels[-1].shape[:2]
        h2, w2 = max(1, (h + 1) // 2), max(1, (w + 1) // 2)
        # INTER_AREA averages; the ratio of the averaged colour and weight is the valid-weighted mean
        levels.append(cv2.resize(levels[-1], (w2, h2), interpolation=cv2.INTER_AREA).reshape(h2, w2, c + 1))
    top = levels[-1]
    est = top[..., :c] / np.maximum(top[..., c:], 1e-12)
    for level in range(len(levels) - 2, -1, -1):
        lv = levels[level]
        h, w = lv.shape[:2]
        up = cv2.resize(est, (w, h), interpolation=cv2.INTER_LINEAR).reshape(h, w, c)
        if level == 0:
            hole = ~valid
            image[hole] = up[hole]
            return image
        own = lv[..., c] > 0
        up[own] = lv[..., :c][own] / lv[..., c][own][:, None]
        est = up
    return image


def warp(rgb: np.ndarray, depth: np.ndarray, intrinsics: Intrinsics, mount: Mount, offsets,
         out_size: tuple[int, int] = (PAPER_POLICY_SIZE_PX, PAPER_POLICY_SIZE_PX),
         crop: Optional[tuple[int, int]] = None, config: Optional[WarpConfig] = None) -> Warped:
    """Novel views of one frame: (K, h, w, 3) uint8 images of the centre crop and their hole masks.

    rgb (H, W, 3) uint8 and depth (H, W) float metric z-depth (inf/NaN/<= 0: nothing hit) of the
    camera with `intrinsics` on `mount`; offsets (K, 3) of (dx_m, dy_m, dyaw_rad) in the ego frame;
    out_size (width, height); crop (width, height) of the source image that the output covers
    (default: the paper's 600 x 350 scaled to the image, as CameraConfig.policy_crop_px). An exact
    identity offset returns `crop_resize(rgb, *crop, out_size)` bit for bit.
    """
    import cv2

    cfg = config or WarpConfig()
    rgb = np.asarray(rgb)
    depth = np.asarray(depth)
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise FieldError("rgb", f"must be (H, W, 3) uint8, got {rgb.shape} {rgb.dtype}")
    h_src, w_src = rgb.shape[:2]
    if depth.shape != (h_src, w_src):
        raise FieldError("depth", f"must be (H, W) = {(h_src, w_src)} like rgb, got {depth.shape}")
    if not np.issubdtype(depth.dtype, np.floating):
        raise FieldError("depth", f"must be float metric z-depth, got {depth.dtype}")
    if not isinstance(intrinsics, Intrinsics) or (intrinsics.width_px, intrinsics.height_px) != (w_src, h_src):
        raise FieldError("intrinsics", f"must be the Intrinsics of the {w_src}x{h_src} image, got {intrinsics!r}")
    offsets = _check_offsets(offsets)
    out_w, out_h = (int(v) for v in out_size)
    if out_w < 1 or out_h < 1:
        raise FieldError("out_size", f"must be >= 1x1, got {out_size}")
    crop_w, crop_h = (int(v) for v in crop) if crop is not None else paper_crop_px(w_src, h_src)
    centre_crop_box(w_src, h_src, crop_w, crop_h)  # raises when the crop does not fit

    n_views = len(offsets)
    images = np.empty((n_views, out_h, out_w, 3), np.uint8)
    holes = np.zeros((n_views, out_h, out_w), bool)
    identity = np.all(offsets == 0.0, axis=1)
    if identity.any():
        images[identity] = crop_resize(rgb, crop_w, crop_h, (out_w, out_h))
    todo = np.flatnonzero(~identity)
    if not len(todo):
        return Warped(images, holes)

    ss = cfg.supersample
    k_t = policy_intrinsics(intrinsics, crop_w, crop_h, (out_w, out_h)).resize(out_w * ss, out_h * ss)
    tw, th = k_t.width_px, k_t.height_px
    nv = len(todo)
    a, b = offset_camera_transforms(mount, offsets[todo])
    ks, kt = intrinsics.matrix, k_t.matrix
    ks_inv = np.linalg.inv(ks)
    tol = float(cfg.occlusion_tolerance)

    # ---- per frame: source points (camera frame), lookups and the prefiltered colour, shared by all views
    z_src = depth.astype(np.float32, copy=False)
    sky_src = ~(np.isfinite(z_src) & (z_src > 0))
    z_lookup = np.where(sky_src, _SKY_Z, np.minimum(z_src, np.float32(_MAX_DEPTH_M))).astype(np.float32)
    sr, sc = cfg.source_stride_px
    rows, cols = np.arange(sr // 2, h_src, sr), np.arange(sc // 2, w_src, sc)
    uu, vv = np.meshgrid(cols + 0.5, rows + 0.5)
    zs = np.minimum(z_lookup[np.ix_(rows, cols)], np.float32(_SKY_DISTANCE_M))
    points = np.empty((zs.size, 1, 3), np.float32)
    points[:, 0, 0] = ((uu - ks[0, 2]) / ks[0, 0] * zs).ravel()  # pinhole without skew
    points[:, 0, 1] = ((vv - ks[1, 2]) / ks[1, 1] * zs).ravel()
    points[:, 0, 2] = zs.ravel()
    prefiltered = cv2.sepFilter2D(rgb.astype(np.float32), -1, _box_kernel(crop_w / (out_w * ss)),
                                  _box_kernel(crop_h / (out_h * ss)), borderType=cv2.BORDER_REPLICATE)
    jj, ii = np.meshgrid(np.arange(th) + 0.5, np.arange(tw) + 0.5, indexing="ij")
    rays = np.empty((th * tw, 1, 3), np.float32)  # the samples' rays at unit z-depth, view camera
    rays[:, 0, 0] = ((ii - k_t.cx) / k_t.fx).ravel()
    rays[:, 0, 1] = ((jj - k_t.cy) / k_t.fy).ravel()
    rays[:, 0, 2] = 1.0
    sky_rays = rays * np.float32(_SKY_DISTANCE_M)
    shape = (th, tw)
    wp = tw + 2
    near_inv = np.float32(1.0 / cfg.near_m)

    # ---- 1. forward: splat every view's z-buffer (nearest surface = largest inverse depth)
    inv_d = np.empty((nv, th, tw), np.float32)
    for n in range(nv):
        g = np.concatenate([a[n], b[n][:, None]], axis=1)  # source camera -> view camera (3x4)
        proj = cv2.perspectiveTransform(points, _affine_rows(kt @ g)).reshape(-1, 3)
        iu = proj[:, 0].astype(np.int32)  # u + 1: 0 and tw + 1 collect what falls outside
        iv = proj[:, 1].astype(np.int32)
        np.clip(iu, 0, tw + 1, out=iu)
        np.clip(iv, 0, th + 1, out=iv)
        idx = iv * wp
        idx += iu
        too_near = proj[:, 2] > near_inv
        if too_near.any():
            idx[too_near] = 0
        zb = np.zeros((th + 2) * wp, np.float32)  # 0: nothing; behind the camera (negative) never wins
        np.maximum.at(zb, idx, proj[:, 2])
        inv_d[n] = zb.reshape(th + 2, wp)[1:-1, 1:-1]

    # ---- 2. cracks, on all views at once
    sky_t = (inv_d > 0) & (inv_d < _SKY_INV_DEPTH)
    solid = inv_d >= _SKY_INV_DEPTH
    surface = np.full(inv_d.shape, np.inf, np.float32)  # depth of the nearest surface; inf: sky or empty
    np.divide(1.0, inv_d, out=surface, where=solid)
    if cfg.close_cracks:  # seen through a gap of a nearer surface: take that surface
        crack, crack_depth = _close_cracks(surface, tol)
        if crack.any():
            surface[crack] = crack_depth[crack]
            sky_t &= ~crack
    empty = ~sky_t & ~np.isfinite(surface)
    if cfg.crack_fill_passes and empty.any():  # empty cells: the farthest surface (or sky) around them
        kernel = np.ones((3, 3), np.uint8)
        stack = np.where(np.isfinite(surface), surface, np.float32(0.0))
        stack = np.pad(stack, ((0, 0), (0, 1), (0, 0)))  # a zero row between views: no bleeding across
        sky_stack = np.pad(sky_t, ((0, 0), (0, 1), (0, 0))).view(np.uint8)
        for _ in range(cfg.crack_fill_passes):
            grown = cv2.dilate(stack.reshape(-1, tw), kernel).reshape(nv, th + 1, tw)[:, :th]
            grown_sky = cv2.dilate(sky_stack.reshape(-1, tw), kernel).reshape(nv, th + 1, tw)[:, :th].view(bool)
            fill = empty & (grown > 0)
            to_sky = empty & ~fill & grown_sky
            surface[fill] = grown[fill]
            sky_t |= to_sky
            empty &= ~(fill | to_sky)
            if not empty.any():
                break
            stack[:, :th][fill] = grown[fill]
            sky_stack[:, :th][to_sky] = 1
    surface[~np.isfinite(surface)] = 0.0  # 0: no surface (sky or empty)

    # ---- 3. backward: each sample into the source, its depth refined on the source's surface
    samples = np.empty((nv, th, tw, 3), np.float32)
    valid = np.empty((nv, th, tw), bool)
    sample_depth = np.empty((nv, th, tw), np.float32)  # for the background fill; sky: _SKY_Z
    for n in range(nv):
        a_inv = np.linalg.inv(a[n])
        back4 = _affine_rows(np.concatenate([ks @ a_inv, -(ks @ a_inv @ b[n])[:, None]], axis=1))
        to_view_z = (a[n] @ ks_inv)[2]  # source (u z, v z, z) -> view camera z (plus b_z)
        zi = surface[n].ravel()
        sky_i = sky_t[n].ravel()

        def to_source(z):
            s = cv2.perspectiveTransform(rays * z.reshape(-1, 1, 1), back4).reshape(-1, 3)
            return s[:, 0] - 1.0, s[:, 1] - 1.0, s[:, 2]  # pixel-centre coordinates, inverse depth

        su, sv, s_inv = to_source(zi)
        for _ in range(cfg.refine_iterations):
            d_near = _lookup(z_lookup, su, sv, shape, cv2.INTER_NEAREST, cv2.BORDER_CONSTANT)
            d_lin = _lookup(z_lookup, su, sv, shape, cv2.INTER_LINEAR, cv2.BORDER_CONSTANT)
            sz = 1.0 / np.maximum(s_inv, np.float32(1e-12))
            usable = ((zi > 0) & (d_near > 0) & (d_near < _SKY_Z) & (np.abs(d_lin - d_near) < 0.05 * d_near)
                      & (np.abs(d_lin - sz) < 0.25 * sz))
            z_new = d_lin * (to_view_z[0] * su + to_view_z[1] * sv + to_view_z[2]) + np.float32(b[n][2])
            zi = np.where(usable & (z_new > cfg.near_m), z_new, zi).astype(np.float32)
            su, sv, s_inv = to_source(zi)
        if sky_i.any():  # sky samples: directions (translation does not move infinity)
            s = cv2.perspectiveTransform(sky_rays, back4).reshape(-1, 3)
            su = np.where(sky_i, s[:, 0] - 1.0, su)
            sv = np.where(sky_i, s[:, 1] - 1.0, sv)
        d_near = _lookup(z_lookup, su, sv, shape, cv2.INTER_NEAREST, cv2.BORDER_REPLICATE)
        sz = 1.0 / np.maximum(s_inv, np.float32(1e-12))
        inside = (su >= 0) & (su <= w_src) & (sv >= 0) & (sv <= h_src)
        visible = np.where(sky_i, d_near >= _SKY_Z, d_near > sz * np.float32(1.0 - tol))
        valid[n] = (inside & (sky_i | (zi > 0)) & visible).reshape(shape)
        sample_depth[n] = np.where(sky_i, _SKY_Z, zi).reshape(shape)
        # ---- 4. colour: bilinear from the area-prefiltered source
        samples[n] = _lookup(prefiltered, su, sv, shape, cv2.INTER_LINEAR, cv2.BORDER_REPLICATE).reshape(th, tw, 3)

    # ---- 5. holes: narrow disocclusions from their background side, the rest push-pull; 6. output size
    if cfg.fill_holes and ss == 1:
        _, rest = _fill_from_background(samples, valid, sample_depth, cfg.background_fill_px)
    else:
        rest = ~valid
    for n, i in enumerate(todo):
        img, ok = samples[n], ~rest[n]
        if ss > 1:  # valid-weighted area average of each output pixel's samples
            wsum = cv2.resize(ok.astype(np.float32), (out_w, out_h), interpolation=cv2.INTER_AREA)
            img = cv2.resize(img * ok[..., None], (out_w, out_h), interpolation=cv2.INTER_AREA)
            img = img / np.maximum(wsum, 1e-12)[..., None]
            holes[i] = cv2.resize((~valid[n]).astype(np.float32), (out_w, out_h), interpolation=cv2.INTER_AREA) > 0.5
            ok = wsum > 0
        else:
            holes[i] = ~valid[n]
        if not ok.all():
            if cfg.fill_holes:
                img = _push_pull(img, ok)
            else:
                img[~ok] = 0.0
        np.add(img, 0.5, out=img)
        np.clip(img, 0, 255, out=img)
        images[i] = img.astype(np.uint8)
    return Warped(images, holes)


# ====================================================================== exact views (GL)
def rerender(session, snapshot: WorldSnapshot, offsets, camera: str = "policy") -> np.ndarray:
    """The exact offset views: (K, h, w, 3) uint8, the ego moved by each offset and rendered.

    camera "policy": the session's policy camera, which renders the paper's crop directly at
    128 x 128 (point-sampled, as a deployed policy sees it); "main": the full main image rendered
    and `crop_resize`d, the same operation as the collected data and the warp's identity (area
    averaged). Other cars stay where the snapshot has them.
    """
    offsets = _check_offsets(offsets)
    if camera not in ("policy", "main"):
        raise FieldError("camera", f"must be 'policy' or 'main', got {camera!r}")
    cam = session.camera
    size = (cam.policy_width_px, cam.policy_height_px)
    out = np.empty((len(offsets), size[1], size[0], 3), np.uint8)
    for k, o in enumerate(offsets):
        moved = replace(snapshot, ego=offset_vehicle(snapshot.ego, o))
        frame = session.render(moved, camera)
        out[k] = frame.rgb if camera == "policy" else crop_resize(frame.rgb, *cam.policy_crop_px, size)
    return out


# ====================================================================== benchmarks
def synthetic_street(intrinsics: Intrinsics, mount: Mount, wall_distance_m: float = 40.0,
                     seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A GL-free test frame: tiled road plane, a tiled wall ahead, a red box at 12 m, sky. (rgb, z-depth)."""
    rng = np.random.default_rng(seed)
    h, w = intrinsics.height_px, intrinsics.width_px
    r_ec, p_c = _camera_in_ego(mount)
    uu, vv = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    d_cam = np.stack([(uu - intrinsics.cx) / intrinsics.fx, (vv - intrinsics.cy) / intrinsics.fy,
                      np.ones_like(uu)], axis=-1)  # unit z-depth rays, camera frame
    d_ego = d_cam @ r_ec.T
    depth = np.full((h, w), np.inf)
    rgb = np.empty((h, w, 3), np.uint8)
    rgb[:] = (172, 203, 236)
    palette = rng.integers(40, 230, size=(64, 3))

    def hit(t, mask, colour_of):
        nonlocal depth
        better = mask & (t > 0) & (t < depth)
        if better.any():
            pts = p_c + d_ego[better] * t[better][:, None]
            rgb[better] = colour_of(pts)
            depth = np.where(better, t, depth)

    with np.errstate(divide="ignore", invalid="ignore"):
        t_ground = -p_c[2] / d_ego[..., 2]
        hit(t_ground, d_ego[..., 2] < 0, lambda p: palette[((np.floor(p[:, 0] / 2) + 3 * np.floor(p[:, 1] / 2))
                                                              .astype(int)) % 64])
        t_wall = (wall_distance_m - p_c[0]) / d_ego[..., 0]  # 12 m high, 1 m tiles
        wall_z = p_c[2] + d_ego[..., 2] * t_wall
        hit(t_wall, (d_ego[..., 0] > 0) & (wall_z < 12.0),
            lambda p: palette[(np.floor(p[:, 1]).astype(int) * 7 + np.floor(p[:, 2]).astype(int)) % 64])
        t_box = (12.0 - p_c[0]) / d_ego[..., 0]  # the box's face: x = 12 m, |y| < 1, z < 1.5
        box_pts = p_c + d_ego * t_box[..., None]
        hit(t_box, (np.abs(box_pts[..., 1] - 0.5) < 1.0) & (box_pts[..., 2] < 1.5),
            lambda p: np.full((len(p), 3), (200, 40, 40)))
    return rgb, depth.astype(np.float32)


def bench_warp(rgb: Optional[np.ndarray] = None, depth: Optional[np.ndarray] = None,
               intrinsics: Optional[Intrinsics] = None, mount: Optional[Mount] = None, n_views: int = 32,
               repeats: int = 7, config: Optional[WarpConfig] = None, seed: int = 0) -> dict:
    """Novel views per second of `warp` (median over `repeats` calls of `n_views` views each).

    Without a frame it warps `synthetic_street` at the released camera (1200 x 352, 130 deg, 2.3 m):
    no GL needed. The views are `sample_offsets` of a fast target (the last, identity, one included).
    """
    if intrinsics is None:
        intrinsics = Intrinsics.from_fov(1200, 352, 130.0)
    mount = mount or Mount(height_m=2.3)
    source = "given"
    if rgb is None or depth is None:
        rgb, depth = synthetic_street(intrinsics, mount, seed=seed)
        source = "synthetic_street"
    rng = np.random.default_rng(seed)
    cfg = AugmentConfig(views_fast=int(n_views), views_slow=int(n_views))
    warp(rgb, depth, intrinsics, mount, sample_offsets(rng, 10.0, cfg), config=config)  # warm-up
    times, cpus, hole = [], [], []
    for _ in range(max(1, int(repeats))):
        offsets = sample_offsets(rng, 10.0, cfg)
        t0, c0 = time.perf_counter(), time.process_time()
        result = warp(rgb, depth, intrinsics, mount, offsets, config=config)
        times.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        hole.append(float(result.hole_fraction[:-1].mean()) if len(offsets) > 1 else 0.0)
    med = statistics.median(times)
    return {"what": "warp", "source": source, "size_px": [int(rgb.shape[1]), int(rgb.shape[0])],
            "views_per_call": int(n_views), "repeats": len(times), "ms_per_call_median": round(1000 * med, 2),
            "views_per_s": round(n_views / med, 1),
            "cpu_ms_per_call_median": round(1000 * statistics.median(cpus), 2),  # all threads of the process
            "hole_fraction_mean": round(float(np.mean(hole)), 4), "cpu_count": os.cpu_count()}


def bench_rerender(session, snapshots: Sequence[WorldSnapshot], n_views: int = 32, camera: str = "policy",
                   seed: int = 0) -> dict:
    """Exact views per second of `rerender` (median over the snapshots, `n_views` offsets each)."""
    rng = np.random.default_rng(seed)
    cfg = AugmentConfig(views_fast=int(n_views), views_slow=int(n_views))
    rerender(session, snapshots[0], sample_offsets(rng, 10.0, cfg)[:2], camera)  # warm-up
    times, cpus = [], []
    for snap in snapshots:
        offsets = sample_offsets(rng, 10.0, cfg)
        t0, c0 = time.perf_counter(), time.process_time()
        rerender(session, snap, offsets, camera)
        times.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
    med = statistics.median(times)
    return {"what": f"rerender:{camera}", "views_per_call": int(n_views), "repeats": len(times),
            "ms_per_call_median": round(1000 * med, 2), "views_per_s": round(n_views / med, 1),
            "cpu_ms_per_call_median": round(1000 * statistics.median(cpus), 2)}


def bench_augment(steps: int = 7, network: str = "town", **_) -> dict:
    """`cosim bench augment`: warp views/s on real frames of `network` (synthetic without GL) and
    rerender views/s (policy and main), one JSON-able dict."""
    from cosim.errors import CosimError
    from cosim.scenario import CameraConfig

    camera = CameraConfig(enabled=True)
    out: dict = {"bench": "augment", "network": network or "town", "repeats": int(steps)}
    try:
        from cosim.render.bench import drive_along_lanes, resolve_net_path
        from cosim.render.session import RenderSession

        net_path = resolve_net_path(network or "town")
        snapshots = drive_along_lanes(net_path, max(2, int(steps)) * 4)[::4][:max(2, int(steps))]
        with RenderSession(net_path, camera, seed=0) as session:
            spec = session.rig["main"]
            frame = session.render(snapshots[len(snapshots) // 2], "main")
            out["warp"] = bench_warp(frame.rgb, frame.depth, spec.intrinsics, spec.mount, repeats=steps)
            out["rerender_policy"] = bench_rerender(session, snapshots, camera="policy")
            out["rerender_main"] = bench_rerender(session, snapshots, camera="main")
            out["gl"] = {k: v for k, v in session.info().items() if k in ("platform", "renderer")}
    except (CosimError, ImportError, OSError) as exc:  # no GL here: the warp alone, on a synthetic frame
        out["warp"] = bench_warp(repeats=steps)
        out["rerender_error"] = f"{type(exc).__name__}: {exc}"
    out["views_per_s"] = out["warp"]["views_per_s"]
    return out
