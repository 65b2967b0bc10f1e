"""What a camera returns. Plain numpy, no GL, so logs and videos can use it without a context."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from .camera import Intrinsics


@dataclass(frozen=True, eq=False)
class Frame:
    rgb: np.ndarray  # (H, W, 3) uint8
    depth: np.ndarray  # (H, W) float32 metric z-depth along the optical axis; inf where nothing was hit
    camera: str = "main"
    intrinsics: Optional[Intrinsics] = None
    pose_world: Optional[np.ndarray] = None  # 4x4 camera-to-world, OpenGL axes (x right, y up, -z forward)
    frame: int = 0
    time_s: float = 0.0
    triangles_drawn: int = 0

    @property
    def height_px(self) -> int:
        return int(self.rgb.shape[0])

    @property
    def width_px(self) -> int:
        return int(self.rgb.shape[1])
