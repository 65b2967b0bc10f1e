"""Episode video: the first-person camera beside a top-down map that follows the ego.

Drawn with cv2 only (no matplotlib): the network's road surface and markings are rasterised
once into a north-up image; each frame crops a window around the ego out of it with one affine
warp, then draws the recent trails and the cars as filled rectangles. MP4 (H.264) is written by
imageio-ffmpeg to a temporary name and renamed on `close()`.
"""

from __future__ import annotations

import math
import os
from collections import deque
from pathlib import Path
from typing import Optional, Union

import numpy as np

from cosim.errors import RenderError
from cosim.world import VehicleState, WorldSnapshot

from .frame import Frame

MAP_WINDOW_M = 140.0  # width of ground shown in the map panel
MAP_MAX_RASTER_PX = 6000  # the pre-rasterised network is at most this many pixels on a side
MAP_MIN_M_PER_PX = 0.25
TRAIL_SECONDS = 20.0

_BG = (58, 92, 52)
_ROAD = (96, 98, 104)
_MARK = (210, 210, 205)
_EGO = (40, 130, 255)
_TARGET = (235, 30, 30)
_OTHER = (190, 190, 190)


class _NetworkRaster:
    """The network drawn once, north up: pixel (col, row) = ((x - x0) / m_per_px, (y1 - y) / m_per_px)."""

    def __init__(self, roadmap, margin_m: float = MAP_WINDOW_M):
        import cv2
        import shapely

        x0, y0, x1, y1 = roadmap.bounds
        self.x0, self.y1 = x0 - margin_m, y1 + margin_m
        span = max(x1 - x0, y1 - y0) + 2 * margin_m
        self.m_per_px = max(MAP_MIN_M_PER_PX, span / MAP_MAX_RASTER_PX)
        w = int(math.ceil((x1 - x0 + 2 * margin_m) / self.m_per_px)) + 1
        h = int(math.ceil((y1 - y0 + 2 * margin_m) / self.m_per_px)) + 1
        image = np.empty((h, w, 3), np.uint8)
        image[:] = _BG
        for poly in shapely.get_parts(roadmap.drivable):
            if poly.geom_type != "Polygon":
                continue
            outer = [self.to_px(np.asarray(poly.exterior.coords))]
            cv2.fillPoly(image, outer, _ROAD, lineType=cv2.LINE_AA)
            holes = [self.to_px(np.asarray(r.coords)) for r in poly.interiors]
            if holes:
                cv2.fillPoly(image, holes, _BG, lineType=cv2.LINE_AA)
        thickness = 1
        for marking in roadmap.markings:
            if marking.role == "lane_divider":
                continue  # dashes are lost at map scale; edges and centre lines read better alone
            cv2.polylines(image, [self.to_px(marking.polyline)], False, _MARK, thickness, cv2.LINE_AA)
        self.image = image

    def to_px(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, float).reshape(-1, 2)
        return np.round(np.column_stack([(xy[:, 0] - self.x0) / self.m_per_px,
                                         (self.y1 - xy[:, 1]) / self.m_per_px])).astype(np.int32)


class EpisodeVideo:
    """`add(snapshot, frame)` per step, `close()` at the end; a context manager too."""

    def __init__(self, path: Path, fps: float, net_path: Union[Path, str, object],
                 size: Optional[tuple[int, int]] = None, window_m: float = MAP_WINDOW_M):
        from cosim.roadmap import RoadMap

        if fps <= 0:
            raise RenderError(f"video fps must be > 0, got {fps}")
        self.path = Path(path)
        self.fps = float(fps)
        self.size = size  # (width, height) of the whole video; None: camera width + square map
        self.window_m = float(window_m)
        roadmap = net_path if hasattr(net_path, "drivable") else RoadMap.from_net(Path(net_path))
        self._raster = _NetworkRaster(roadmap, self.window_m)
        self._trail_len = max(2, int(TRAIL_SECONDS * self.fps))
        self._trails: dict[str, deque] = {"ego": deque(maxlen=self._trail_len),
                                          "target": deque(maxlen=self._trail_len)}
        self._tmp = self.path.with_name(f".{self.path.stem}.partial{os.getpid()}.mp4")
        self._writer = None
        self._layout = None
        self.frames_written = 0
        self._closed = False

    # ------------------------------------------------------------------ public
    def add(self, snapshot: WorldSnapshot, frame: Optional[Frame] = None) -> None:
        if self._closed:
            raise RenderError("this EpisodeVideo is closed")
        self._trails["ego"].append((snapshot.ego.x, snapshot.ego.y))
        if snapshot.target is not None:
            self._trails["target"].append((snapshot.target.x, snapshot.target.y))
        image = self.compose(snapshot, frame)
        if self._writer is None:
            self._start(image.shape[1], image.shape[0])
        self._writer.send(np.ascontiguousarray(image))
        self.frames_written += 1

    def compose(self, snapshot: WorldSnapshot, frame: Optional[Frame] = None) -> np.ndarray:
        """The video image for one step: camera panel (left) and map panel (right)."""
        import cv2

        width, height, cam_w = self._panel_layout(frame)
        out = np.zeros((height, width, 3), np.uint8)
        if frame is not None:
            rgb = frame.rgb
            if rgb.shape[:2] != (height, cam_w):
                rgb = cv2.resize(rgb, (cam_w, height), interpolation=cv2.INTER_AREA)
            out[:, :cam_w] = rgb
        out[:, cam_w:] = self._map_panel(snapshot, width - cam_w, height)
        dist = ""
        if snapshot.target is not None:
            d = math.hypot(snapshot.target.x - snapshot.ego.x, snapshot.target.y - snapshot.ego.y)
            dist = f"  gap {d:5.1f} m"
        label = f"t {snapshot.time_s:6.1f} s  ego {snapshot.ego.v:4.1f} m/s{dist}"
        cv2.putText(out, label, (cam_w + 6, height - 8), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (0, 0, 0), 3, cv2.LINE_AA)
        cv2.putText(out, label, (cam_w + 6, height - 8), cv2.FONT_HERSHEY_SIMPLEX, 0.42, (255, 255, 255), 1,
                    cv2.LINE_AA)
        return out

    def close(self) -> Optional[Path]:
        """Finish the file and move it into place; returns its path (None when nothing was added)."""
        if self._closed:
            return self.path if self.frames_written else None
        self._closed = True
        if self._writer is None:
            return None
        try:
            self._writer.close()
        except Exception as exc:
            self._tmp.unlink(missing_ok=True)
            raise RenderError(f"ffmpeg failed finishing {self.path}: {exc}") from exc
        os.replace(self._tmp, self.path)
        return self.path

    def __enter__(self) -> "EpisodeVideo":
        return self

    def __exit__(self, exc_type, *rest) -> None:
        if exc_type is None:
            self.close()
        else:  # leave no half-written video behind
            self._closed = True
            if self._writer is not None:
                try:
                    self._writer.close()
                except Exception:
                    pass
            self._tmp.unlink(missing_ok=True)

    # ------------------------------------------------------------------ internals
    def _panel_layout(self, frame: Optional[Frame]) -> tuple[int, int, int]:
        if self._layout is None:
            if self.size is not None:
                width, height = (int(v) for v in self.size)
                cam_w = max(0, width - height) if frame is not None else 0
            elif frame is not None:
                height = frame.height_px
                cam_w = frame.width_px
                width = cam_w + height
            else:
                width = height = 480
                cam_w = 0
            # H.264 with yuv420p needs even sizes
            width += width % 2
            height += height % 2
            self._layout = (width, height, cam_w)
        return self._layout

    def _map_panel(self, snapshot: WorldSnapshot, w: int, h: int) -> np.ndarray:
        import cv2

        r = self._raster
        ego = snapshot.ego
        scale = (w / self.window_m) * r.m_per_px  # panel px per raster px
        centre = r.to_px(np.array([[ego.x, ego.y]]))[0].astype(float)
        matrix = np.array([[scale, 0.0, w / 2.0 - scale * centre[0]],
                           [0.0, scale, h / 2.0 - scale * centre[1]]])
        panel = cv2.warpAffine(r.image, matrix, (w, h), flags=cv2.INTER_LINEAR,
                               borderMode=cv2.BORDER_CONSTANT, borderValue=_BG)

        def to_panel(xy):
            px = r.to_px(np.asarray(xy, float)).astype(float)
            return np.round(px * scale + matrix[:, 2]).astype(np.int32)

        for name, colour in (("target", _TARGET), ("ego", _EGO)):
            trail = self._trails[name]
            if len(trail) >= 2:
                cv2.polylines(panel, [to_panel(np.array(trail))], False, colour, 1, cv2.LINE_AA)
        for v in snapshot.others:
            self._draw_car(panel, v, to_panel, _OTHER)
        if snapshot.target is not None:
            self._draw_car(panel, snapshot.target, to_panel, _TARGET)
        self._draw_car(panel, ego, to_panel, _EGO)
        return panel

    @staticmethod
    def _draw_car(panel, v: VehicleState, to_panel, colour) -> None:
        import cv2

        corners = to_panel(v.box().corners())
        cv2.fillPoly(panel, [corners], colour, lineType=cv2.LINE_AA)
        nose = to_panel(np.array([[v.x + 0.5 * v.length_m * math.cos(v.yaw),
                                   v.y + 0.5 * v.length_m * math.sin(v.yaw)]]))[0]
        cv2.circle(panel, tuple(int(c) for c in nose), 1, (255, 255, 255), -1)

    def _start(self, width: int, height: int) -> None:
        import imageio_ffmpeg

        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._writer = imageio_ffmpeg.write_frames(
                str(self._tmp), (width, height), pix_fmt_in="rgb24", fps=self.fps, codec="libx264",
                quality=6, macro_block_size=2, ffmpeg_log_level="error")
            self._writer.send(None)  # start ffmpeg
        except Exception as exc:
            raise RenderError(f"cannot start ffmpeg for {self.path}: {exc}") from exc
