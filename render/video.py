"""Episode video: the first-person camera beside a top-down map that follows the ego.

Drawn with cv2 only (no matplotlib): the network's road surface and markings are rasterised
once into a north-up image; each frame crops a window of MAP_WINDOW_M around the ego out of it
with one affine warp (enough to recognise the junction or roundabout ahead), then draws the
target's route ahead, both cars' recent trails and the cars. The map panel is at least
MAP_MIN_PANEL_PX square; under a camera that is less tall, a band holds the caption and legend.
MP4 (H.264) is written by imageio-ffmpeg to a temporary name and renamed on `close()`.
"""

from __future__ import annotations

import math
import os
from collections import deque
from pathlib import Path
from typing import Optional, Sequence, Union

import numpy as np

from cosim.errors import RenderError
from cosim.world import VehicleState, WorldSnapshot

from .frame import Frame, draw_label

MAP_WINDOW_M = 300.0  # width of ground shown in the map panel: 150 m on each side of the ego
MAP_MIN_PANEL_PX = 600  # the map panel's side at least (0.5 m per pixel at the default window)
ROUTE_AHEAD_MAX_M = 400.0  # how much of the target's remaining route is drawn
MAP_MAX_RASTER_PX = 6000  # the pre-rasterised network is at most this many pixels on a side
MAP_MIN_M_PER_PX = 0.25
TRAIL_SECONDS = 20.0

_BG = (58, 92, 52)
_ROAD = (96, 98, 104)
_MARK = (210, 210, 205)
_EGO = (40, 130, 255)
_TARGET = (235, 30, 30)
_OTHER = (190, 190, 190)
_ROUTE = (255, 210, 60)
_LIDAR = (120, 255, 255)
_BAND = (24, 24, 24)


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
    """`add(snapshot, frame, route_ahead)` per step, `close()` at the end; a context manager too."""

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
        self._roadmap = roadmap
        self._raster = _NetworkRaster(roadmap, self.window_m)
        self._edge_lines: Optional[dict[str, np.ndarray]] = None
        self._trail_len = max(2, int(TRAIL_SECONDS * self.fps))
        self._trails: dict[str, deque] = {"ego": deque(maxlen=self._trail_len),
                                          "target": deque(maxlen=self._trail_len)}
        self._tmp = self.path.with_name(f".{self.path.stem}.partial{os.getpid()}.mp4")
        self._writer = None
        self._layout = None
        self.frames_written = 0
        self._closed = False

    # ------------------------------------------------------------------ public
    def add(self, snapshot: WorldSnapshot, frame: Optional[Frame] = None,
            route_ahead: Sequence[str] = (), lidar: Optional[np.ndarray] = None) -> None:
        """One video frame. `route_ahead`: the target's remaining route edges, its current one first;
        `lidar`: the LiDAR sweep (N x 4, ego frame), drawn on the map when given."""
        if self._closed:
            raise RenderError("this EpisodeVideo is closed")
        self._trails["ego"].append((snapshot.ego.x, snapshot.ego.y))
        if snapshot.target is not None:
            self._trails["target"].append((snapshot.target.x, snapshot.target.y))
        image = self.compose(snapshot, frame, route_ahead, lidar)
        if self._writer is None:
            self._start(image.shape[1], image.shape[0])
        self._writer.send(np.ascontiguousarray(image))
        self.frames_written += 1

    def compose(self, snapshot: WorldSnapshot, frame: Optional[Frame] = None,
                route_ahead: Sequence[str] = (), lidar: Optional[np.ndarray] = None) -> np.ndarray:
        """The video image for one step: camera panel (left, caption band below it when the map is
        taller) and map panel (right)."""
        import cv2

        width, height, cam_w = self._panel_layout(frame)
        out = np.zeros((height, width, 3), np.uint8)
        out[:] = _BAND
        cam_h = 0
        if frame is not None and cam_w:
            rgb = frame.rgb
            cam_h = min(height, int(round(rgb.shape[0] * cam_w / rgb.shape[1])))
            if rgb.shape[:2] != (cam_h, cam_w):
                rgb = cv2.resize(rgb, (cam_w, cam_h), interpolation=cv2.INTER_AREA)
            out[:cam_h, :cam_w] = rgb
        out[:, cam_w:] = self._map_panel(snapshot, width - cam_w, height, route_ahead, lidar)
        label = caption(snapshot)
        text_w = cv2.getTextSize(label, cv2.FONT_HERSHEY_SIMPLEX, 0.42, 1)[0][0]
        if height - cam_h >= 48 and cam_w >= text_w + 16:  # the band under the camera (a view: drawing stays inside)
            band = out[cam_h:, :cam_w]
            draw_label(band, label, (8, 20), box=_BAND)
            _legend(band, (8, 42))
        else:
            draw_label(out, label, (cam_w + 6, height - 8))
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
                height = max(frame.height_px, MAP_MIN_PANEL_PX)
                cam_w = frame.width_px
                width = cam_w + height
            else:
                width = height = MAP_MIN_PANEL_PX
                cam_w = 0
            # H.264 with yuv420p needs even sizes
            width += width % 2
            height += height % 2
            self._layout = (width, height, cam_w)
        return self._layout

    def _map_panel(self, snapshot: WorldSnapshot, w: int, h: int, route_ahead: Sequence[str] = (),
                   lidar: Optional[np.ndarray] = None) -> np.ndarray:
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

        if snapshot.target is not None and len(route_ahead):
            line = self.route_polyline(route_ahead, snapshot.target)
            if len(line) >= 2:
                cv2.polylines(panel, [to_panel(line)], False, _ROUTE, 2, cv2.LINE_AA)
        # the target's trail wider, under the ego's: the ego drives where the target drove
        for name, colour, width in (("target", _TARGET, 4), ("ego", _EGO, 2)):
            trail = self._trails[name]
            if len(trail) >= 2:
                cv2.polylines(panel, [to_panel(np.array(trail))], False, colour, width, cv2.LINE_AA)
        if lidar is not None and len(lidar):  # returns above the ground, seen from above
            pts = np.asarray(lidar)
            pts = pts[pts[:, 2] > 0.3]
            c, s = math.cos(ego.yaw), math.sin(ego.yaw)
            world = np.column_stack([ego.x + c * pts[:, 0] - s * pts[:, 1], ego.y + s * pts[:, 0] + c * pts[:, 1]])
            px = to_panel(world)
            inside = (px[:, 0] >= 0) & (px[:, 0] < w) & (px[:, 1] >= 0) & (px[:, 1] < h)
            panel[px[inside, 1], px[inside, 0]] = _LIDAR
        for v in snapshot.others:
            self._draw_car(panel, v, to_panel, _OTHER)
        if snapshot.target is not None:
            self._draw_car(panel, snapshot.target, to_panel, _TARGET)
        self._draw_car(panel, ego, to_panel, _EGO)
        return panel

    def route_polyline(self, edges: Sequence[str], target: VehicleState,
                       max_length_m: float = ROUTE_AHEAD_MAX_M) -> np.ndarray:
        """The centre line of the route's edges from the target's position on, at most max_length_m."""
        import shapely
        from shapely.ops import substring

        if self._edge_lines is None:  # one passenger lane's centre line per edge
            lines: dict[str, np.ndarray] = {}
            for lane in self._roadmap.lanes:
                if lane.allows_passenger and not lane.is_internal and lane.edge_id not in lines:
                    lines[lane.edge_id] = np.asarray(lane.centerline, float)
            self._edge_lines = lines
        parts = [self._edge_lines[e] for e in edges if e in self._edge_lines]
        if not parts:
            return np.zeros((0, 2))
        line = shapely.LineString(np.concatenate(parts))
        s0 = line.project(shapely.Point(target.x, target.y)) if edges[0] in self._edge_lines else 0.0
        piece = substring(line, s0, min(line.length, s0 + max_length_m))
        return np.asarray(piece.coords, float).reshape(-1, 2)

    @staticmethod
    def _draw_car(panel, v: VehicleState, to_panel, colour) -> None:
        import cv2

        corners = to_panel(v.box().corners())
        cv2.fillPoly(panel, [corners], colour, lineType=cv2.LINE_AA)
        cv2.polylines(panel, [corners], True, (20, 20, 20), 1, cv2.LINE_AA)  # apart from trails and roads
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


def caption(snapshot: WorldSnapshot) -> str:
    dist = ""
    if snapshot.target is not None:
        d = math.hypot(snapshot.target.x - snapshot.ego.x, snapshot.target.y - snapshot.ego.y)
        dist = f"  gap {d:5.1f} m"
    return f"t {snapshot.time_s:6.1f} s  ego {snapshot.ego.v:4.1f} m/s{dist}"


def _legend(image: np.ndarray, origin: tuple[int, int]) -> None:
    """Colour keys of the map: ego, target, target's route ahead."""
    import cv2

    x, y = origin
    for name, colour in (("ego", _EGO), ("target", _TARGET), ("route ahead", _ROUTE)):
        cv2.rectangle(image, (x, y - 9), (x + 16, y - 1), colour, thickness=-1)
        draw_label(image, name, (x + 22, y), box=_BAND)
        x += 22 + cv2.getTextSize(name, cv2.FONT_HERSHEY_SIMPLEX, 0.42, 1)[0][0] + 18
