"""A classical 3D vehicle detector for point clouds in the ego frame, and the followed target's track.

Pure numpy/scipy (no GL, no SUMO). Ego frame: origin at the ego's footprint centre on the road, x
forward, y left, z up (as `learning.collect.target_in_ego`). The pipeline per sweep:

1. ground removal: a RANSAC plane through the low points, refit by least squares; points less than
   `ground_clearance_m` or more than `max_point_height_m` above it are dropped;
2. clustering: the remaining points' 2D cells (`cell_m`) joined when closer than `cluster_radius_m`
   (single linkage = DBSCAN with min_samples 1), on a KD-tree;
3. vehicle-shaped clusters only: top between `min_top_m` and `max_top_m` above the ground (trees,
   poles and buildings reach higher), largest extent in `[min_extent_m, max_length_m]`, a body
   (0.3-1.0 m up) at least `min_body_extent_m` across, and for a LiDAR not reaching its top ray;
4. oriented box: L-shape fitting (Zhang et al. 2017, closeness criterion) gives the box axes; the
   side of the box the sensor cannot see is completed with the class prior size
   (`prior_length_m` x `prior_width_m`), so a car seen only from behind still gets its centre;
   which axis is the length, and which way it faces, is chosen nearest to a yaw prior (the track's
   prediction, else twice the bearing: a pursued car drives away along the ego's path);
   overlapping boxes keep the one with more points;
5. the paper's distance heuristic against false positives: boxes beyond `max_distance_m` from the
   ego or behind it are pruned, and the target is the box nearest the ego (first frame) or nearest
   the track's prediction within `gate_m`;
6. `TargetTracker`: heading from the boxes (alpha-beta), position and speed from a Kalman filter
   moving the car along that heading, in world coordinates (the target's speed and heading come
   from the track, not from the simulator), coasting up to `coast_frames` missed sweeps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .errors import FieldError
from .geometry import OrientedBox, wrap_angle


@dataclass(frozen=True)
class LidarConfig:
    """The simulated spinning LiDAR (`sensors.lidar`); defaults: a Velodyne HDL-64E as KITTI mounts it."""

    enabled: bool = False
    channels: int = 64
    upper_fov_deg: float = 2.0
    lower_fov_deg: float = -24.9
    azimuth_steps: int = 2048  # rays per channel per revolution
    range_m: float = 120.0
    min_range_m: float = 0.9
    rate_hz: float = 10.0  # one sweep every 1/rate_hz s; between sweeps the last one is returned
    mount_height_m: float = 1.73  # above the road (KITTI's Velodyne)
    mount_forward_m: float = 0.0  # from the ego's footprint centre
    range_noise_m: float = 0.02  # 1-sigma Gaussian range noise (HDL-64E: < 2 cm)
    dropout: float = 0.0  # probability that a return is lost

    def __post_init__(self):
        if self.channels < 1:
            raise FieldError("channels", f"must be >= 1, got {self.channels}")
        if self.azimuth_steps < 1:
            raise FieldError("azimuth_steps", f"must be >= 1, got {self.azimuth_steps}")
        if not -90.0 <= self.lower_fov_deg <= self.upper_fov_deg <= 90.0:
            raise FieldError("lower_fov_deg", f"need -90 <= lower_fov_deg <= upper_fov_deg <= 90, got "
                             f"{self.lower_fov_deg} and {self.upper_fov_deg}")
        if self.range_m <= 0:
            raise FieldError("range_m", f"must be > 0, got {self.range_m}")
        if not 0 <= self.min_range_m < self.range_m:
            raise FieldError("min_range_m", f"must be in [0, range_m), got {self.min_range_m}")
        if self.rate_hz <= 0:
            raise FieldError("rate_hz", f"must be > 0, got {self.rate_hz}")
        if self.mount_height_m <= 0:
            raise FieldError("mount_height_m", f"must be > 0, got {self.mount_height_m}")
        if self.range_noise_m < 0:
            raise FieldError("range_noise_m", f"must be >= 0, got {self.range_noise_m}")
        if not 0 <= self.dropout < 1:
            raise FieldError("dropout", f"must be in [0, 1), got {self.dropout}")

    @property
    def n_rays(self) -> int:
        return self.channels * self.azimuth_steps

    def elevations_rad(self) -> np.ndarray:
        """Channel elevations, top first, evenly spaced over the vertical field of view."""
        return np.radians(np.linspace(self.upper_fov_deg, self.lower_fov_deg, self.channels))

    def azimuths_rad(self) -> np.ndarray:
        """Ray azimuths CCW from the ego's forward axis, starting straight ahead."""
        return np.arange(self.azimuth_steps) * (2.0 * np.pi / self.azimuth_steps)


@dataclass(frozen=True)
class DetectorConfig:
    """The classical detector and the target's track (`perception.lidar`)."""

    ground_clearance_m: float = 0.25
    max_point_height_m: float = 3.5  # points higher than this never belong to a car
    ground_inlier_m: float = 0.12  # RANSAC inlier band around the ground plane
    cell_m: float = 0.1  # 2D cells the clustering works on
    cluster_radius_m: float = 0.6  # cells closer than this join one cluster
    min_points: int = 5
    min_top_m: float = 0.7  # a cluster's highest point above the ground: cars reach 1.2-2 m
    max_top_m: float = 2.6
    min_extent_m: float = 0.8  # largest horizontal extent (poles and trunks are thinner)
    # a car's body fills its footprint low down; a tree near the sensor (crown above the +2 degree
    # top ring) or a pole is only a trunk there
    body_band_m: tuple[float, ...] = (0.3, 1.0)
    min_body_extent_m: float = 1.0
    ceiling_margin_m: float = 0.15  # see detect_vehicles(ceiling=...)
    max_length_m: float = 7.0
    max_width_m: float = 3.2
    prior_length_m: float = 4.7  # class prior completing the unseen side (the project's default car)
    prior_width_m: float = 1.9
    closeness_floor_m: float = 0.05  # d0 of the L-shape closeness criterion
    max_distance_m: float = 40.0  # distance heuristic: boxes farther from the ego are pruned
    min_forward_m: float = 0.0  # and boxes whose centre is behind this x (ego frame)
    gate_m: float = 4.5  # a box within this of the track's prediction updates it (SUMO changes lanes in one step)
    coast_frames: int = 5  # missed sweeps the track coasts through before it is dropped
    position_noise_m: float = 0.1  # Kalman measurement noise (1 sigma)
    accel_noise_mps2: float = 3.0  # Kalman process noise (white acceleration, 1 sigma)
    yaw_gain: float = 0.7  # alpha of the heading filter
    yaw_rate_gain: float = 0.1  # beta of the heading filter

    def required_sensors(self) -> tuple[str, ...]:
        return ("lidar",)

    def __post_init__(self):
        positive = ("ground_clearance_m", "ground_inlier_m", "cell_m", "cluster_radius_m", "max_length_m",
                    "max_width_m", "prior_length_m", "prior_width_m", "closeness_floor_m", "max_distance_m",
                    "gate_m", "position_noise_m", "accel_noise_mps2")
        for name in positive:
            if getattr(self, name) <= 0:
                raise FieldError(name, f"must be > 0, got {getattr(self, name)}")
        if self.max_point_height_m <= self.ground_clearance_m:
            raise FieldError("max_point_height_m", f"must be > ground_clearance_m ({self.ground_clearance_m})")
        if len(self.body_band_m) != 2 or not 0 <= self.body_band_m[0] < self.body_band_m[1]:
            raise FieldError("body_band_m",
                             f"must be [low, high] heights with 0 <= low < high, got {list(self.body_band_m)}")
        if not self.min_top_m < self.max_top_m:
            raise FieldError("min_top_m", f"must be < max_top_m ({self.max_top_m}), got {self.min_top_m}")
        if self.min_points < 1:
            raise FieldError("min_points", f"must be >= 1, got {self.min_points}")
        if self.coast_frames < 0:
            raise FieldError("coast_frames", f"must be >= 0, got {self.coast_frames}")
        for name in ("yaw_gain", "yaw_rate_gain"):
            if not 0 < getattr(self, name) <= 1:
                raise FieldError(name, f"must be in (0, 1], got {getattr(self, name)}")


@dataclass(frozen=True)
class Box:
    """One detected vehicle in the ego frame: centre, heading (CCW from x), size, evidence."""

    x: float
    y: float
    yaw: float
    length_m: float
    width_m: float
    top_m: float
    n_points: int

    @property
    def distance_m(self) -> float:
        return math.hypot(self.x, self.y)


# ------------------------------------------------------------------------------------ ground

def fit_ground(points: np.ndarray, config: DetectorConfig, iterations: int = 40, sample_size: int = 4000) -> np.ndarray:
    """Plane (a, b, c) with ground height z = a x + b y + c; RANSAC then least squares, on a sample.

    The sample and the hypotheses come from a fixed seed, so the same cloud gives the same plane.
    Only near-horizontal planes are accepted; without enough low points the ego frame's road plane
    z = 0 is returned."""
    rng = np.random.default_rng(0)
    pts = points if len(points) <= sample_size else points[rng.choice(len(points), sample_size, replace=False)]
    pts = np.asarray(pts, np.float64)
    if len(pts) < 3:
        return np.zeros(3)
    low = pts[pts[:, 2] <= np.percentile(pts[:, 2], 60)] if len(pts) > 50 else pts
    if len(low) < 3:
        return np.zeros(3)
    best, best_count = np.zeros(3), -1
    for _ in range(iterations):
        p = low[rng.choice(len(low), 3, replace=False)]
        normal = np.cross(p[1] - p[0], p[2] - p[0])
        norm = np.linalg.norm(normal)
        if norm < 1e-9 or abs(normal[2]) / norm < 0.97:  # within ~14 degrees of horizontal
            continue
        a, b = -normal[0] / normal[2], -normal[1] / normal[2]
        c = p[0, 2] - a * p[0, 0] - b * p[0, 1]
        count = int((np.abs(low[:, 2] - (a * low[:, 0] + b * low[:, 1] + c)) < config.ground_inlier_m).sum())
        if count > best_count:
            best, best_count = np.array([a, b, c]), count
    if best_count < 3:
        return np.zeros(3)
    a, b, c = best
    inliers = low[np.abs(low[:, 2] - (a * low[:, 0] + b * low[:, 1] + c)) < config.ground_inlier_m]
    if len(inliers) >= 3:
        design = np.column_stack([inliers[:, 0], inliers[:, 1], np.ones(len(inliers))])
        best = np.linalg.lstsq(design, inliers[:, 2], rcond=None)[0]
    return best


def height_above_ground(points: np.ndarray, plane: np.ndarray) -> np.ndarray:
    return points[:, 2] - (plane[0] * points[:, 0] + plane[1] * points[:, 1] + plane[2])


# ------------------------------------------------------------------------------------ clusters

def cluster_cells(xy: np.ndarray, cell_m: float, radius_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Single-linkage clusters of 2D points via their occupied cells.

    Returns (label per point, number of points per label); labels are 0..K-1 in order of first cell."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    if len(xy) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    keys = np.floor(np.asarray(xy, np.float64) / cell_m).astype(np.int64) + (1 << 20)  # non-negative
    packed, inverse = np.unique((keys[:, 0] << 21) | keys[:, 1], return_inverse=True)  # 1D: far faster
    inverse = inverse.ravel()
    cells = np.column_stack([packed >> 21, packed & ((1 << 21) - 1)]) - (1 << 20)
    centres = (cells + 0.5) * cell_m
    pairs = cKDTree(centres).query_pairs(radius_m, output_type="ndarray")
    n = len(cells)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, cell_label = connected_components(graph, directed=False)
    labels = cell_label[inverse]
    return labels, np.bincount(labels)


def lshape_yaw(xy: np.ndarray, floor_m: float, coarse_deg: float = 1.0, fine_deg: float = 0.1) -> float:
    """The box orientation in [0, pi/2) that best explains the points (closeness criterion)."""

    def score(thetas: np.ndarray) -> np.ndarray:
        c, s = np.cos(thetas)[:, None], np.sin(thetas)[:, None]
        c1 = xy[:, 0][None] * c + xy[:, 1][None] * s
        c2 = -xy[:, 0][None] * s + xy[:, 1][None] * c
        d1 = np.minimum(c1.max(1, keepdims=True) - c1, c1 - c1.min(1, keepdims=True))
        d2 = np.minimum(c2.max(1, keepdims=True) - c2, c2 - c2.min(1, keepdims=True))
        return (1.0 / np.maximum(np.minimum(d1, d2), floor_m)).sum(1)

    coarse = np.radians(np.arange(0.0, 90.0, coarse_deg))
    best = coarse[int(np.argmax(score(coarse)))]
    fine = best + np.radians(np.arange(-coarse_deg, coarse_deg + 1e-9, fine_deg))
    return float(np.mod(fine[int(np.argmax(score(fine)))], np.pi / 2))


def _complete_axis(lo: float, hi: float, sensor: float, prior: float) -> tuple[float, float]:
    """Centre and size along one box axis: the seen interval [lo, hi] completed to `prior` away from the sensor."""
    seen = hi - lo
    if seen >= prior:
        return 0.5 * (lo + hi), seen
    if sensor <= lo:  # the near face is at lo: the car extends beyond hi
        return lo + 0.5 * prior, prior
    if sensor >= hi:
        return hi - 0.5 * prior, prior
    return 0.5 * (lo + hi), prior  # the sensor is alongside: no side to prefer


def fit_box(xy: np.ndarray, top_m: float, config: DetectorConfig, sensor_xy=(0.0, 0.0),
            yaw_prior: Optional[float] = None) -> Box:
    """Oriented box of one cluster's points (ego frame)."""
    if len(xy) > 600:  # a strided subsample keeps the criterion cheap and deterministic
        xy = xy[:: int(math.ceil(len(xy) / 600))]
    theta = lshape_yaw(xy, config.closeness_floor_m)
    axes = np.array([[math.cos(theta), math.sin(theta)], [-math.sin(theta), math.cos(theta)]])
    proj = xy @ axes.T
    lo, hi = proj.min(0), proj.max(0)
    extent = hi - lo
    centroid = xy.mean(0)
    if yaw_prior is None:
        # a pursued car drives away along the ego's path; on an arc of that path its heading is
        # twice the bearing (the chord halves the turn), on a straight both are 0
        yaw_prior = 2.0 * math.atan2(centroid[1] - sensor_xy[1], centroid[0] - sensor_xy[0])
    # the length axis is the longer one once a side is clearly longer than any car is wide
    if extent.max() > config.prior_width_m + 0.5:
        long_axis = int(np.argmax(extent))
        candidates = [(long_axis, theta + long_axis * np.pi / 2 + k * np.pi) for k in (0, 1)]
    else:
        candidates = [(axis, theta + axis * np.pi / 2 + k * np.pi) for axis in (0, 1) for k in (0, 1)]
    axis, yaw = min(candidates, key=lambda c: abs(float(wrap_angle(c[1] - yaw_prior))))
    sensor_proj = axes @ np.asarray(sensor_xy, float)
    length_axis, width_axis = axis, 1 - axis
    c_len, length = _complete_axis(lo[length_axis], hi[length_axis], sensor_proj[length_axis], config.prior_length_m)
    c_wid, width = _complete_axis(lo[width_axis], hi[width_axis], sensor_proj[width_axis], config.prior_width_m)
    centre_proj = np.zeros(2)
    centre_proj[length_axis], centre_proj[width_axis] = c_len, c_wid
    centre = centre_proj @ axes
    return Box(float(centre[0]), float(centre[1]), float(wrap_angle(yaw)), float(length), float(width),
               float(top_m), int(len(xy)))


# ------------------------------------------------------------------------------------ detector

def detect_vehicles(points: np.ndarray, config: DetectorConfig = DetectorConfig(), sensor_xy=(0.0, 0.0),
                    yaw_priors: Optional[Sequence[tuple[float, float, float]]] = None,
                    ceiling: Optional[tuple[float, float]] = None) -> list[Box]:
    """Every vehicle-shaped box in a point cloud (N x >=3, ego frame), nearest first.

    `yaw_priors`: (x, y, yaw) of tracked objects; a box within `gate_m` of one takes its yaw as prior.
    `ceiling`: (sensor height m, upper field of view rad) of a LiDAR: a cluster that reaches its top
    ray (within `ceiling_margin_m`) may be taller than it looks, e.g. a wall close by, and is no car.
    Overlapping boxes (a car split in two by a pole in front of it) keep the one with more points.
    Only boxes within `max_distance_m` of the ego are searched for (the crop also bounds the work)."""
    pts = np.asarray(points)[:, :3]
    reach = config.max_distance_m + config.max_length_m
    x, y = pts[:, 0], pts[:, 1]
    pts = pts[(np.abs(x) < reach) & (np.abs(y) < reach) & np.isfinite(pts[:, 2])]  # NaN fails the tests too
    if len(pts) < config.min_points:
        return []
    plane = fit_ground(pts, config)
    h = height_above_ground(pts, plane)
    keep = (h > config.ground_clearance_m) & (h < config.max_point_height_m)
    pts, h = pts[keep].astype(np.float64), h[keep]
    labels, counts = cluster_cells(pts[:, :2], config.cell_m, config.cluster_radius_m)
    boxes = []
    if not len(counts):
        return boxes
    order = np.argsort(labels, kind="stable")
    starts = np.r_[0, np.cumsum(counts)[:-1]]
    for k in np.flatnonzero(counts >= config.min_points):
        idx = order[starts[k]:starts[k] + counts[k]]
        top = float(h[idx].max())
        if not config.min_top_m <= top <= config.max_top_m:
            continue
        xy = pts[idx, :2]
        span = xy.max(0) - xy.min(0)
        if span.max() < config.min_extent_m or math.hypot(*span) > math.hypot(config.max_length_m,
                                                                              config.max_width_m):
            continue
        body = xy[(h[idx] >= config.body_band_m[0]) & (h[idx] <= config.body_band_m[1])]
        if len(body) < config.min_points or np.hypot(*(body.max(0) - body.min(0))) < config.min_body_extent_m:
            continue
        prior = None
        if yaw_priors:
            c = xy.mean(0)
            near = [p for p in yaw_priors if math.hypot(p[0] - c[0], p[1] - c[1]) < config.gate_m + 2.5]
            if near:
                prior = near[0][2]
        if ceiling is not None:
            nearest = float(np.hypot(xy[:, 0] - sensor_xy[0], xy[:, 1] - sensor_xy[1]).min())
            if top >= ceiling[0] + nearest * math.tan(ceiling[1]) - plane[2] - config.ceiling_margin_m:
                continue
        box = fit_box(xy, top, config, sensor_xy, prior)
        if box.length_m > config.max_length_m or box.width_m > config.max_width_m:
            continue
        boxes.append(box)
    kept: list[Box] = []
    for box in sorted(boxes, key=lambda b: -b.n_points):
        shape = OrientedBox(box.x, box.y, box.yaw, box.length_m, box.width_m)
        if not any(shape.overlaps(OrientedBox(k.x, k.y, k.yaw, k.length_m, k.width_m)) for k in kept):
            kept.append(box)
    kept.sort(key=lambda b: b.distance_m)
    return kept


def prune_by_distance(boxes: Sequence[Box], config: DetectorConfig) -> list[Box]:
    """The paper's heuristic: drop boxes farther than `max_distance_m` from the ego or behind it."""
    return [b for b in boxes if b.distance_m <= config.max_distance_m and b.x >= config.min_forward_m]


def select_target(boxes: Sequence[Box], config: DetectorConfig,
                  predicted: Optional[tuple[float, float]] = None) -> Optional[Box]:
    """The followed car: the pruned box nearest the ego, or, with a track, the box nearest its prediction
    within the gate (then a box beside or behind the ego counts too: a target making a U-turn passes it)."""
    if predicted is None:
        boxes = prune_by_distance(boxes, config)
        return min(boxes, key=lambda b: b.distance_m) if boxes else None
    boxes = [b for b in boxes if b.distance_m <= config.max_distance_m]
    if not boxes:
        return None
    best = min(boxes, key=lambda b: math.hypot(b.x - predicted[0], b.y - predicted[1]))
    return best if math.hypot(best.x - predicted[0], best.y - predicted[1]) <= config.gate_m else None


# ------------------------------------------------------------------------------------ tracking

def ego_to_world(ego_x: float, ego_y: float, ego_yaw: float, x, y):
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    return ego_x + c * np.asarray(x) - s * np.asarray(y), ego_y + s * np.asarray(x) + c * np.asarray(y)


def world_to_ego(ego_x: float, ego_y: float, ego_yaw: float, x, y):
    c, s = math.cos(ego_yaw), math.sin(ego_yaw)
    dx, dy = np.asarray(x) - ego_x, np.asarray(y) - ego_y
    return c * dx + s * dy, -s * dx + c * dy


class TargetTracker:
    """The followed car in world coordinates. Its heading comes from the boxes (alpha-beta filter on
    yaw and yaw rate), its position and speed from a Kalman filter that moves it along that heading
    (state x, y, v): a car turning hard keeps its speed, unlike with a constant-velocity model.
    `predict()` once per control step, then `update(box or None, ego pose)` when a sweep arrives."""

    def __init__(self, config: DetectorConfig, dt_s: float):
        self.config = config
        self.dt = float(dt_s)
        self.reset()

    def reset(self) -> None:
        self.state: Optional[np.ndarray] = None  # x, y (world), v along the heading
        self.cov = np.eye(3)
        self.yaw = 0.0
        self.yaw_rate = 0.0
        self.length_m = self.config.prior_length_m
        self.width_m = self.config.prior_width_m
        self.misses = 0
        self.speed_prev: Optional[float] = None
        self.accel = 0.0
        self._since_update = 0.0

    @property
    def active(self) -> bool:
        return self.state is not None

    def predict(self, dt: Optional[float] = None) -> None:
        if self.state is None:
            return
        dt = self.dt if dt is None else dt
        heading = self.yaw + 0.5 * self.yaw_rate * dt
        c, s = math.cos(heading), math.sin(heading)
        f = np.array([[1.0, 0.0, c * dt], [0.0, 1.0, s * dt], [0.0, 0.0, 1.0]])
        g = np.array([c * 0.5 * dt * dt, s * 0.5 * dt * dt, dt])
        side = np.array([-s, c, 0.0])  # heading errors show as sideways motion
        q = self.config.accel_noise_mps2 ** 2 * np.outer(g, g) + (0.5 * dt) ** 2 * np.outer(side, side)
        self.state = f @ self.state
        self.cov = f @ self.cov @ f.T + q
        self.yaw = float(wrap_angle(self.yaw + self.yaw_rate * dt))
        self._since_update += dt

    def predicted_in_ego(self, ego_x: float, ego_y: float, ego_yaw: float) -> Optional[tuple[float, float, float]]:
        """Where the track expects the target now, in the ego frame (after `predict`)."""
        if self.state is None:
            return None
        x, y = world_to_ego(ego_x, ego_y, ego_yaw, self.state[0], self.state[1])
        return float(x), float(y), float(wrap_angle(self.yaw - ego_yaw))

    def update(self, box: Optional[Box], ego_x: float, ego_y: float, ego_yaw: float) -> None:
        cfg = self.config
        if box is None:
            if self.state is not None:
                self.misses += 1
                if self.misses > cfg.coast_frames:
                    self.reset()
            return
        wx, wy = ego_to_world(ego_x, ego_y, ego_yaw, box.x, box.y)
        yaw_w = float(wrap_angle(box.yaw + ego_yaw))
        self.length_m, self.width_m = box.length_m, box.width_m
        if self.state is None:
            self.state = np.array([float(wx), float(wy), 0.0])
            self.cov = np.diag([cfg.position_noise_m ** 2] * 2 + [25.0])  # speed unknown: 5 m/s sigma
            self.yaw, self.yaw_rate, self.misses = yaw_w, 0.0, 0
            self.speed_prev, self.accel, self._since_update = None, 0.0, 0.0
            return
        dt = max(self._since_update, 1e-3)
        h = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        r = np.eye(2) * cfg.position_noise_m ** 2
        innovation = np.array([wx, wy]) - h @ self.state
        gain = self.cov @ h.T @ np.linalg.inv(h @ self.cov @ h.T + r)
        self.state = self.state + gain @ innovation
        self.cov = (np.eye(3) - gain @ h) @ self.cov
        residual = float(wrap_angle(yaw_w - self.yaw))
        if abs(residual) > np.pi / 2:  # the box's heading is ambiguous by pi: take the side nearer the track
            residual = float(wrap_angle(residual + np.pi))
        self.yaw = float(wrap_angle(self.yaw + cfg.yaw_gain * residual))
        self.yaw_rate += cfg.yaw_rate_gain * residual / dt
        self.misses = 0
        # a box is symmetric front to back: a car "reversing" at speed faces the other way
        if self.state[2] < -1.0:
            self.yaw = float(wrap_angle(self.yaw + np.pi))
            self.state[2] = -self.state[2]
            self.yaw_rate = 0.0
        speed = self.speed
        if self.speed_prev is not None:
            self.accel += 0.3 * ((speed - self.speed_prev) / dt - self.accel)
        self.speed_prev = speed
        self._since_update = 0.0

    @property
    def speed(self) -> float:
        return 0.0 if self.state is None else max(0.0, float(self.state[2]))
