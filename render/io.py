"""Write one camera frame to disk: RGB PNG, colour-mapped depth PNG, metric depth .npy (atomic)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from .frame import Frame

DEPTH_COLORMAP_RANGE_M = (0.0, 80.0)  # turbo colour map from near (blue) to 80 m (red); inf is black


def depth_colormap(depth: np.ndarray, range_m: tuple[float, float] = DEPTH_COLORMAP_RANGE_M,
                   label: bool = True) -> np.ndarray:
    """(H, W) metres -> (H, W, 3) RGB uint8 (turbo); beyond the range saturates, inf (no hit) is black.

    With `label`, images at least 240 x 40 px get the range written in their bottom-left corner.
    """
    import cv2

    lo, hi = range_m
    finite = np.isfinite(depth)
    scaled = np.clip((np.where(finite, depth, hi) - lo) / (hi - lo), 0.0, 1.0)
    bgr = cv2.applyColorMap((scaled * 255).astype(np.uint8), cv2.COLORMAP_TURBO)
    bgr[~finite] = 0
    if label and depth.shape[1] >= 240 and depth.shape[0] >= 40:  # the range, written on the image
        from .frame import draw_label

        draw_label(bgr, f"z-depth {lo:g}-{hi:g} m, black: no hit", (6, depth.shape[0] - 8))
    return bgr[..., ::-1].copy()


def _atomic_write(path: Path, write) -> None:
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o644)  # mkstemp makes 0600; results are for sharing
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _write_png(path: Path, rgb: np.ndarray) -> None:
    import cv2

    ok, data = cv2.imencode(".png", np.ascontiguousarray(rgb[..., ::-1]))
    if not ok:
        raise OSError(f"PNG encoding failed for {path}")
    _atomic_write(path, lambda tmp: Path(tmp).write_bytes(data.tobytes()))


def write_frame_images(frame: Frame, out_dir: Path, stem: str) -> list[Path]:
    """Writes <stem>_rgb.png, <stem>_depth_colormap.png and <stem>_depth_m.npy (float32, inf = no hit)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rgb_path = out_dir / f"{stem}_rgb.png"
    cmap_path = out_dir / f"{stem}_depth_colormap.png"
    npy_path = out_dir / f"{stem}_depth_m.npy"
    _write_png(rgb_path, frame.rgb)
    _write_png(cmap_path, depth_colormap(frame.depth))

    def save_npy(tmp):
        with open(tmp, "wb") as fh:
            np.save(fh, np.asarray(frame.depth, dtype=np.float32))

    _atomic_write(npy_path, save_npy)
    return [rgb_path, cmap_path, npy_path]
