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


LABEL_FONT_SCALE = 0.42
LABEL_PAD_PX = 3


def draw_label(image: np.ndarray, text: str, origin: tuple[int, int], scale: float = LABEL_FONT_SCALE,
               colour: tuple[int, int, int] = (255, 255, 255), box: tuple[int, int, int] = (24, 24, 24)) -> np.ndarray:
    """Write `text` once, in one stroke width, on a filled box (in place; returns `image`).

    `origin` is the text's bottom-left (cv2's baseline origin). An outline drawn as a second, wider
    pass does not line up with the thin pass (Hershey glyphs advance by their thickness), which is
    what made the old captions unreadable.
    """
    import cv2

    (w, h), baseline = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, scale, 1)
    x, y = int(origin[0]), int(origin[1])
    cv2.rectangle(image, (x - LABEL_PAD_PX, y - h - LABEL_PAD_PX), (x + w + LABEL_PAD_PX, y + baseline),
                  box, thickness=-1)
    cv2.putText(image, text, (x, y), cv2.FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv2.LINE_AA)
    return image
