"""Pinhole cameras on the ego: intrinsics, mount poses, the rig, and the paper's crop-resize.

Conventions:
- World: SUMO network metres, x east, y north, z up; the road surface is z = 0.
- Camera frame for projection (OpenCV): x right, y down, z forward; pixel (u, v) = (column, row)
  with the centre of pixel (i, j) at (i + 0.5, j + 0.5), so cx = width/2 is the exact image centre.
- Poses handed to pyrender are camera-to-world in the OpenGL convention (x right, y up, looking -z).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.errors import FieldError
from cosim.world import VehicleState

# Paper / released code: centre crop of 350 rows x 600 columns, then area-resize to 128 x 128.
PAPER_CROP_WIDTH_PX = 600
PAPER_CROP_HEIGHT_PX = 350
PAPER_POLICY_SIZE_PX = 128

# OpenCV camera axes (x right, y down, z forward) expressed in OpenGL camera axes (x right, y up, -z fwd)
_CV_TO_GL = np.diag([1.0, -1.0, -1.0])


@dataclass(frozen=True)
class Intrinsics:
    width_px: int
    height_px: int
    fx: float
    fy: float
    cx: float
    cy: float

    def __post_init__(self):
        if self.width_px < 1 or self.height_px < 1:
            raise FieldError("width_px", f"image must be at least 1x1, got {self.width_px}x{self.height_px}")
        if self.fx <= 0 or self.fy <= 0:
            raise FieldError("fx", f"focal lengths must be > 0, got fx={self.fx}, fy={self.fy}")

    @classmethod
    def from_fov(cls, width_px: int, height_px: int, horizontal_fov_deg: float) -> "Intrinsics":
        """Square pixels: fx = fy = (w/2)/tan(fov/2), principal point at the image centre."""
        if not 0 < horizontal_fov_deg < 180:
            raise FieldError("fov_deg", f"must be in (0, 180), got {horizontal_fov_deg}")
        fx = (width_px / 2.0) / math.tan(math.radians(horizontal_fov_deg) / 2.0)
        return cls(width_px, height_px, fx, fx, width_px / 2.0, height_px / 2.0)

    @property
    def horizontal_fov_deg(self) -> float:
        return math.degrees(math.atan(self.cx / self.fx) + math.atan((self.width_px - self.cx) / self.fx))

    @property
    def vertical_fov_deg(self) -> float:
        return math.degrees(math.atan(self.cy / self.fy) + math.atan((self.height_px - self.cy) / self.fy))

    @property
    def matrix(self) -> np.ndarray:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def crop(self, x0_px: float, y0_px: float, width_px: int, height_px: int) -> "Intrinsics":
        """The intrinsics of the sub-image whose top-left corner is (x0, y0)."""
        return Intrinsics(width_px, height_px, self.fx, self.fy, self.cx - x0_px, self.cy - y0_px)

    def resize(self, width_px: int, height_px: int) -> "Intrinsics":
        """The intrinsics after scaling the whole image to width x height (pixels may become non-square)."""
        sx, sy = width_px / self.width_px, height_px / self.height_px
        return Intrinsics(width_px, height_px, self.fx * sx, self.fy * sy, self.cx * sx, self.cy * sy)

    def project(self, points_cam: np.ndarray) -> np.ndarray:
        """(N, 3) points in the OpenCV camera frame -> (N, 2) pixel coordinates (u, v)."""
        p = np.asarray(points_cam, dtype=float).reshape(-1, 3)
        z = p[:, 2]
        return np.stack([self.fx * p[:, 0] / z + self.cx, self.fy * p[:, 1] / z + self.cy], axis=1)


def centre_crop_box(width_px: int, height_px: int, crop_width_px: int = PAPER_CROP_WIDTH_PX,
                    crop_height_px: int = PAPER_CROP_HEIGHT_PX) -> tuple[int, int, int, int]:
    """(x0, y0, w, h) of the centre crop, as the released code slices it (integer offsets)."""
    if crop_width_px > width_px or crop_height_px > height_px:
        raise FieldError("policy_crop_width_px",
                         f"crop {crop_width_px}x{crop_height_px} is larger than the image {width_px}x{height_px}")
    return (width_px - crop_width_px) // 2, (height_px - crop_height_px) // 2, crop_width_px, crop_height_px


def crop_resize(image: np.ndarray, crop_width_px: int = PAPER_CROP_WIDTH_PX,
                crop_height_px: int = PAPER_CROP_HEIGHT_PX,
                size_px: tuple[int, int] = (PAPER_POLICY_SIZE_PX, PAPER_POLICY_SIZE_PX)) -> np.ndarray:
    """The paper's network input: centre crop (rows x cols = 350 x 600), area-resize to 128 x 128.

    `size_px` is (width, height). Works for RGB (H, W, 3) and depth (H, W) images.
    """
    import cv2

    h, w = image.shape[:2]
    x0, y0, cw, ch = centre_crop_box(w, h, crop_width_px, crop_height_px)
    crop = image[y0:y0 + ch, x0:x0 + cw]
    if crop.dtype == np.float32 and not np.isfinite(crop).all():
        crop = np.where(np.isfinite(crop), crop, np.float32(0.0))  # INTER_AREA would spread inf
    return cv2.resize(np.ascontiguousarray(crop), size_px, interpolation=cv2.INTER_AREA)


def policy_intrinsics(main: Intrinsics, crop_width_px: int = PAPER_CROP_WIDTH_PX,
                      crop_height_px: int = PAPER_CROP_HEIGHT_PX,
                      size_px: tuple[int, int] = (PAPER_POLICY_SIZE_PX, PAPER_POLICY_SIZE_PX)) -> Intrinsics:
    """Intrinsics of a camera that renders `crop_resize(main image)` directly."""
    x0, y0, cw, ch = centre_crop_box(main.width_px, main.height_px, crop_width_px, crop_height_px)
    return main.crop(x0, y0, cw, ch).resize(*size_px)


@dataclass(frozen=True)
class Mount:
    """Where a camera sits on its car: metres from the footprint centre, above the road."""

    forward_m: float = 0.0
    left_m: float = 0.0
    height_m: float = 2.3
    yaw_rad: float = 0.0  # added to the car's yaw (CCW)
    pitch_rad: float = 0.0  # positive looks down


def camera_pose_world(vehicle: VehicleState, mount: Mount) -> np.ndarray:
    """4x4 camera-to-world pose in the OpenGL camera convention (for pyrender)."""
    c, s = math.cos(vehicle.yaw), math.sin(vehicle.yaw)
    position = np.array([
        vehicle.x + c * mount.forward_m - s * mount.left_m,
        vehicle.y + s * mount.forward_m + c * mount.left_m,
        mount.height_m,
    ])
    yaw = vehicle.yaw + mount.yaw_rad
    cy_, sy_ = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(mount.pitch_rad), math.sin(mount.pitch_rad)
    forward = np.array([cy_ * cp, sy_ * cp, -sp])
    right = np.array([sy_, -cy_, 0.0])
    up = np.cross(right, forward)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, up, -forward, position
    return pose


def world_to_camera_cv(pose_gl: np.ndarray, points_world: np.ndarray) -> np.ndarray:
    """World points (N, 3) into the OpenCV camera frame of a camera with OpenGL pose `pose_gl`."""
    rotation, position = pose_gl[:3, :3], pose_gl[:3, 3]
    p_gl = (np.asarray(points_world, dtype=float).reshape(-1, 3) - position) @ rotation
    return p_gl @ _CV_TO_GL


@dataclass(frozen=True)
class CameraSpec:
    name: str
    intrinsics: Intrinsics
    mount: Mount


CAMERA_NAMES = ("main", "policy", "stereo_left", "stereo_right", "left", "right")


def camera_rig(camera) -> dict[str, CameraSpec]:
    """Every named camera of a `cosim.scenario.CameraConfig`.

    - main: width x height, horizontal FOV, on the ego's centre line.
    - policy: the paper's 600x350 centre crop of main, rendered directly at 128x128.
    - stereo_left / stereo_right: main's intrinsics; left at main's position, right
      `stereo_baseline_m` to the ego's right (the released data had a 0.5 m pair).
    - left / right: the three-camera rig of the paper's baseline, `rig_lateral_m` either side.
    """
    main = Intrinsics.from_fov(camera.width_px, camera.height_px, camera.fov_deg)
    policy = policy_intrinsics(main, *camera.policy_crop_px,
                               (camera.policy_width_px, camera.policy_height_px))
    centre = Mount(forward_m=camera.mount_forward_m, height_m=camera.mount_height_m,
                   pitch_rad=math.radians(camera.pitch_deg))

    def shifted(left_m: float) -> Mount:
        return Mount(centre.forward_m, left_m, centre.height_m, centre.yaw_rad, centre.pitch_rad)

    return {
        "main": CameraSpec("main", main, centre),
        "policy": CameraSpec("policy", policy, centre),
        "stereo_left": CameraSpec("stereo_left", main, centre),
        "stereo_right": CameraSpec("stereo_right", main, shifted(-camera.stereo_baseline_m)),
        "left": CameraSpec("left", main, shifted(camera.rig_lateral_m)),
        "right": CameraSpec("right", main, shifted(-camera.rig_lateral_m)),
    }
