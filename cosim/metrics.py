"""Pursuit metrics: the paper's RC / IC / MTE / CD, the leaderboard's IS / DS, and extras.

Pure numpy/scipy, no SUMO. Each metric is a plain function over arrays; `LostTracker` is the one
online piece (the loop feeds it every frame). `summarize_episode` turns a finished episode into a
flat dict of JSON-ready numbers. Formulas and which variant is the paper's or the released code's:
docs/metrics.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from .geometry import wrap_angle
from .scenario import MetricsConfig

# The released code's infraction coefficients (paper IC).
IC_LANE_INVASION = 0.8
IC_COLLISION = 0.5

# CARLA leaderboard coefficients (the fork TransFuser uses), for the infraction score IS.
IS_PEDESTRIAN = 0.50
IS_VEHICLE = 0.60
IS_STATIC = 0.65  # also used for off-road events
IS_RED_LIGHT = 0.70
IS_STOP_SIGN = 0.80

DEFAULT_SPEED_EDGES_MPS = (0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, math.inf)


# --------------------------------------------------------------------------------- lost / frame RC

class LostTracker:
    """The released code's 'lost' rule, applied online, one call per frame.

    A frame is lost when the cars are >= lost_distance_m apart, or the ego is slower than
    lost_ego_speed_mps while the target is faster than lost_target_speed_mps. Counts never reset;
    the episode ends at the max_lost_frames-th count. After that, updates change nothing.
    """

    def __init__(self, config: MetricsConfig = MetricsConfig()):
        self.config = config
        self.lost_count = 0
        self.frames_seen = 0
        self._ended_at_frames: int | None = None

    @property
    def ended(self) -> bool:
        return self._ended_at_frames is not None

    @property
    def frames_survived(self) -> int:
        """Frames up to and including the one that ended the episode (all frames seen if none did)."""
        return self._ended_at_frames if self._ended_at_frames is not None else self.frames_seen

    def is_lost(self, distance_m: float, ego_speed_mps: float, target_speed_mps: float) -> bool:
        c = self.config
        return bool(distance_m >= c.lost_distance_m
                    or (ego_speed_mps < c.lost_ego_speed_mps and target_speed_mps > c.lost_target_speed_mps))

    def update(self, distance_m: float, ego_speed_mps: float, target_speed_mps: float) -> bool:
        """Count this frame; return whether it was lost. A no-op (False) once the episode ended."""
        if self.ended:
            return False
        self.frames_seen += 1
        lost = self.is_lost(distance_m, ego_speed_mps, target_speed_mps)
        if lost:
            self.lost_count += 1
            if self.lost_count >= self.config.max_lost_frames:
                self._ended_at_frames = self.frames_seen
        return lost


def route_completion_frames(frames_survived: int, total_frames: int) -> float:
    """Released RC: frames survived / total frames, clipped to [0, 1]."""
    if total_frames <= 0:
        raise ValueError(f"total_frames must be > 0, got {total_frames}")
    if frames_survived < 0:
        raise ValueError(f"frames_survived must be >= 0, got {frames_survived}")
    return min(1.0, frames_survived / total_frames)


# --------------------------------------------------------------------------------- distance RC

@dataclass(frozen=True)
class RouteProgress:
    route_length_m: float  # target path length minus end_gap_m (0 when degenerate)
    covered_m: float  # furthest contiguous arc length the ego reached
    fraction: float  # min(1, covered / route_length); see route_progress for the degenerate rule
    degenerate: bool  # the target's path was not longer than end_gap_m


def _as_xy(name: str, xy) -> np.ndarray:
    arr = np.asarray(xy, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must have shape (n, 2), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains non-finite values")
    return arr


def _drop_repeats(xy: np.ndarray) -> np.ndarray:
    if len(xy) < 2:
        return xy
    keep = np.concatenate([[True], np.linalg.norm(np.diff(xy, axis=0), axis=1) > 1e-9])
    return xy[keep]


def _point_polyline_distance(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distance of each point (M,2) to a polyline (K,2)."""
    if len(poly) == 1:
        return np.linalg.norm(points - poly[0], axis=1)
    a, b = poly[:-1], poly[1:]
    ab = b - a
    ab2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18)
    ap = points[:, None, :] - a[None, :, :]
    t = np.clip(np.einsum("mkj,kj->mk", ap, ab) / ab2, 0.0, 1.0)
    closest = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(points[:, None, :] - closest, axis=2).min(axis=1)


def _truncate_and_densify(path: np.ndarray, length_m: float, spacing_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Points every <= spacing_m along the first length_m of the path, with their arc lengths."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    s_vertices = np.concatenate([[0.0], np.cumsum(seg)])
    points, arcs = [path[:1]], [np.zeros(1)]
    for i, seg_len in enumerate(seg):
        s0 = s_vertices[i]
        if s0 >= length_m:
            break
        s1 = min(s_vertices[i + 1], length_m)
        n = max(1, int(math.ceil((s1 - s0) / spacing_m)))
        frac = np.arange(1, n + 1) / n * (s1 - s0) / seg_len
        points.append(path[i] + frac[:, None] * (path[i + 1] - path[i]))
        arcs.append(s0 + frac * seg_len)
    return np.concatenate(points), np.concatenate(arcs)


# Progress along the target's path may advance at most this many times the ego's own travel.
JUMP_FACTOR = 1.5


def route_progress(target_xy, ego_xy, end_gap_m: float, tolerance_m: float = 5.0) -> RouteProgress:
    """Distance-based route completion with details; see route_completion_distance."""
    target_xy, ego_xy = _as_xy("target_xy", target_xy), _as_xy("ego_xy", ego_xy)
    if len(target_xy) == 0:
        raise ValueError("target_xy is empty")
    if end_gap_m < 0:
        raise ValueError(f"end_gap_m must be >= 0, got {end_gap_m}")
    if tolerance_m <= 0:
        raise ValueError(f"tolerance_m must be > 0, got {tolerance_m}")
    path = _drop_repeats(target_xy)
    path_length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0
    route_length = path_length - end_gap_m
    if len(ego_xy) == 0:
        return RouteProgress(max(route_length, 0.0), 0.0, 0.0, route_length <= 1e-6)

    if route_length <= 1e-6:
        # Nothing to drive: full marks if the ego stayed in the corridor from its start to the target.
        corridor = np.concatenate([ego_xy[:1], path])
        stayed = bool(np.all(_point_polyline_distance(ego_xy, corridor) <= tolerance_m))
        return RouteProgress(0.0, 0.0, 1.0 if stayed else 0.0, True)

    points, arcs = _truncate_and_densify(path, route_length, min(0.5, tolerance_m / 4.0))
    tol2 = tolerance_m * tolerance_m
    covered = 0.0  # arc length of the furthest route point reached so far
    travelled = 0.0  # ego distance driven since it last was on the route
    for k, p in enumerate(ego_xy):
        if k:
            travelled += float(np.linalg.norm(p - ego_xy[k - 1]))
        # Progress may not run ahead of what the ego drove: a shortcut earns nothing.
        lo = int(np.searchsorted(arcs, covered, side="left"))
        hi = int(np.searchsorted(arcs, covered + JUMP_FACTOR * travelled + tolerance_m, side="right"))
        window = points[lo:hi]
        if not len(window):
            continue
        d2 = np.sum((window - p) ** 2, axis=1)
        nearest = int(np.argmin(d2))
        if d2[nearest] > tol2:
            continue
        covered = max(covered, float(arcs[lo + nearest]))
        travelled = 0.0
    return RouteProgress(route_length, covered, min(1.0, covered / route_length), False)


def route_completion_distance(target_xy, ego_xy, end_gap_m: float, tolerance_m: float = 5.0) -> float:
    """Fraction of the target's path (minus the final following gap) the ego drove, contiguously.

    The route is the polyline of all target positions (whole episode duration), cut end_gap_m short
    of its end so that a follower ending end_gap_m behind the target scores 1. Progress s advances
    to route points within tolerance_m of an ego sample (samples in time order), but never by more
    than JUMP_FACTOR times the distance the ego drove since it was last on the route (plus
    tolerance_m), so cutting across the path earns nothing while a wide detour that rejoins does.
    Result = min(1, s / route_length). Degenerate route (path length <= end_gap_m): 1.0 if every ego
    sample stayed within tolerance_m of the polyline (ego start, target positions...), else 0.0.
    No ego samples: 0.0.
    """
    return route_progress(target_xy, ego_xy, end_gap_m, tolerance_m).fraction


# --------------------------------------------------------------------------------- infractions

def _check_counts(**counts) -> None:
    for name, value in counts.items():
        if value < 0:
            raise ValueError(f"{name} must be >= 0, got {value}")


def infraction_coefficient(lane_invasions: int, collisions: int) -> float:
    """Paper IC = 0.8^lane_invasions · 0.5^collisions."""
    _check_counts(lane_invasions=lane_invasions, collisions=collisions)
    return IC_LANE_INVASION ** lane_invasions * IC_COLLISION ** collisions


def relative_counts(ego_count: int, target_count: int) -> int:
    """Ego count minus target count, floored at 0 (the released 'relative' infraction)."""
    return max(0, int(ego_count) - int(target_count))


def infraction_coefficient_relative(ego_lane_invasions: int, ego_collisions: int,
                                    target_lane_invasions: int, target_collisions: int) -> float:
    return infraction_coefficient(relative_counts(ego_lane_invasions, target_lane_invasions),
                                  relative_counts(ego_collisions, target_collisions))


def infraction_score(collisions_vehicle: int, collisions_static: int, offroad: int, red_lights: int,
                     pedestrians: int = 0, stop_signs: int = 0) -> float:
    """Leaderboard IS = 0.60^vehicle · 0.65^(static + offroad) · 0.70^red · 0.50^ped · 0.80^stop."""
    _check_counts(collisions_vehicle=collisions_vehicle, collisions_static=collisions_static, offroad=offroad,
                  red_lights=red_lights, pedestrians=pedestrians, stop_signs=stop_signs)
    return (IS_VEHICLE ** collisions_vehicle * IS_STATIC ** (collisions_static + offroad)
            * IS_RED_LIGHT ** red_lights * IS_PEDESTRIAN ** pedestrians * IS_STOP_SIGN ** stop_signs)


def driving_score(route_completion: float, infraction_score_value: float) -> float:
    """Leaderboard DS of one route = RC · IS (both fractions)."""
    return float(route_completion) * float(infraction_score_value)


# --------------------------------------------------------------------------------- MTE / CD

@dataclass(frozen=True)
class MTEResult:
    value: float  # m ('code') or m² ('paper'); NaN when nothing was matched
    pairs: np.ndarray  # (K, 2) int: (ego index, target index), ego indices in the original numbering
    n: int  # K
    start_index: int  # first ego sample used (closest to the target's first pose)


def _as_poses(name: str, arr, width: int) -> np.ndarray:
    arr = np.asarray(arr, dtype=float)
    if arr.ndim != 2 or arr.shape[1] < width:
        raise ValueError(f"{name} must have shape (n, >={width}), got {arr.shape}")
    return arr


def pose_distance_matrix(a_xyyaw: np.ndarray, b_xyyaw: np.ndarray) -> np.ndarray:
    """sqrt(dx² + dy² + wrap(dyaw)²) between every pose of a (M,3) and b (N,3)."""
    from scipy.spatial.distance import cdist

    d2 = cdist(a_xyyaw[:, :2], b_xyyaw[:, :2], "sqeuclidean")
    dyaw = wrap_angle(a_xyyaw[:, 2][:, None] - b_xyyaw[:, 2][None, :])
    return np.sqrt(d2 + dyaw * dyaw)


def ego_start_index(ego_xyyaw, target_xyyaw) -> int:
    """The ego sample closest (pose distance) to the target's first pose."""
    ego = _as_poses("ego_xyyaw", ego_xyyaw, 3)
    target = _as_poses("target_xyyaw", target_xyyaw, 3)
    if len(ego) == 0 or len(target) == 0:
        raise ValueError("ego and target trajectories must be non-empty")
    return int(np.argmin(pose_distance_matrix(ego[:, :3], target[:1, :3])[:, 0]))


def matched_translation_errors(ego_xyyaw, target_xyyaw, pairs) -> np.ndarray:
    """|T_i| per matched pair (ego i, target j): the translation of target pose j seen from ego pose i.

    The rotation into the ego frame keeps the norm, so |T_i| = |p_target_j - p_ego_i|.
    """
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    ego, target = np.asarray(ego_xyyaw, dtype=float), np.asarray(target_xyyaw, dtype=float)
    return np.linalg.norm(ego[pairs[:, 0], :2] - target[pairs[:, 1], :2], axis=1)


def mean_translation_error(ego_xyyaw, target_xyyaw, variant: str = "code", method: str = "auto") -> MTEResult:
    """MTE over Hungarian-matched poses.

    Start at the ego sample closest to the target's first pose; match ego[start:] to all target poses
    with a minimum-cost assignment on the pose distance (x, y, wrapped yaw); T_i is the translation of
    the target pose in the matched ego pose's frame, so |T_i| = |p_target - p_ego|.
    'code' (released): mean |T_i| [m]. 'paper' (its Eq. MTE): mean |T_i|² [m²].
    `method`: 'dense' (scipy's linear_sum_assignment on the full matrix, as released), 'sparse' (the
    same optimum in memory linear in the frames, `min_cost_pose_matching`), 'auto' (dense up to
    DENSE_MATCH_MAX_ENTRIES cells, sparse above).
    """
    if variant not in ("code", "paper"):
        raise ValueError(f"variant must be 'code' or 'paper', got {variant!r}")
    ego = _as_poses("ego_xyyaw", ego_xyyaw, 3)[:, :3]
    target = _as_poses("target_xyyaw", target_xyyaw, 3)[:, :3]
    if len(ego) == 0 or len(target) == 0:
        return MTEResult(math.nan, np.zeros((0, 2), dtype=int), 0, 0)
    start = ego_start_index(ego, target)
    rows, cols = min_cost_pose_matching(ego[start:], target, method)
    pairs = np.stack([rows + start, cols], axis=1).astype(int)
    translation = matched_translation_errors(ego, target, pairs)
    value = float(np.mean(translation if variant == "code" else translation ** 2))
    return MTEResult(value, pairs, len(pairs), start)


# The dense matrix is used up to this many cells (32 MB of float64, a 200 s episode at 0.1 s); above,
# the sparse matching, which finds the same optimum in memory linear in the number of frames.
DENSE_MATCH_MAX_ENTRIES = 4_000_000
SPARSE_MATCH_MAX_EDGES = 40_000_000  # candidate edges (about 1 GB with the solver's copies)
_SPARSE_K0 = 16  # first candidates per pose: its nearest poses of the other trajectory
_SPARSE_GROWTH = 4  # an unsure row's candidates grow by this factor per round
_SPARSE_SPREAD = 8  # ... and so do those of the rows this many frames before and after it


class MatchingTooLarge(Exception):
    """The sparse matching would need more candidate edges than SPARSE_MATCH_MAX_EDGES."""


def pose_pair_cost(a_xyyaw: np.ndarray, b_xyyaw: np.ndarray) -> np.ndarray:
    """Pose distance of row k of a to row k of b (the diagonal of pose_distance_matrix)."""
    dx, dy = a_xyyaw[:, 0] - b_xyyaw[:, 0], a_xyyaw[:, 1] - b_xyyaw[:, 1]
    dyaw = wrap_angle(a_xyyaw[:, 2] - b_xyyaw[:, 2])
    return np.sqrt(dx * dx + dy * dy + dyaw * dyaw)


def min_cost_pose_matching(a_xyyaw, b_xyyaw, method: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """Rows of a matched to rows of b, min(len a, len b) pairs, minimising the summed pose distance.

    Returns (ia, ib), sorted by ia, as scipy's linear_sum_assignment on pose_distance_matrix(a, b).
    """
    if method not in ("auto", "dense", "sparse"):
        raise ValueError(f"method must be 'auto', 'dense' or 'sparse', got {method!r}")
    a, b = np.asarray(a_xyyaw, dtype=float)[:, :3], np.asarray(b_xyyaw, dtype=float)[:, :3]
    if len(a) == 0 or len(b) == 0:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    if method == "dense" or (method == "auto" and len(a) * len(b) <= DENSE_MATCH_MAX_ENTRIES):
        from scipy.optimize import linear_sum_assignment

        rows, cols = linear_sum_assignment(pose_distance_matrix(a, b))
        return rows.astype(int), cols.astype(int)
    if len(a) <= len(b):
        return _sparse_matching(a, b)
    ib, ia = _sparse_matching(b, a)
    order = np.argsort(ia, kind="stable")
    return ia[order], ib[order]


def _periodic_poses(poses: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """(x, y) from `origin` and yaw in [0, 2π): the coordinates of the k-d tree that wraps yaw."""
    out = np.empty((len(poses), 3))
    out[:, :2] = poses[:, :2] - origin
    yaw = np.mod(poses[:, 2], 2.0 * np.pi)
    yaw[yaw >= 2.0 * np.pi] = 0.0  # np.mod of a tiny negative number rounds up to 2π
    out[:, 2] = yaw
    return out


def _sparse_matching(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The assignment of every row of a (len a <= len b) to a distinct row of b of least total cost.

    Candidate edges: each row's k nearest poses of b (a periodic k-d tree: its distance is the pose
    distance) plus the time-aligned edge, which makes a full matching exist. scipy's LAPJVsp solves
    that sparse problem; shortest paths then give LP duals (u for rows, v <= 0 for columns, tight on
    the matched edges). A missing edge (i, j) costs at least row i's k-th neighbour distance r_i, so
    if u_i < r_i for every row, no missing edge can have a negative reduced cost: the sparse optimum
    is the dense one. Rows that fail the test get twice as many neighbours, until none does.
    """
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import min_weight_full_bipartite_matching
    from scipy.spatial import cKDTree

    n_a, n_b = len(a), len(b)
    both = np.concatenate([a[:, :2], b[:, :2]])
    origin = both.min(axis=0)
    extent = both.max(axis=0) - origin
    # A box three times the extent: wrapping x or y never yields a shorter distance; yaw wraps at 2π.
    box = [3.0 * extent[0] + 1.0, 3.0 * extent[1] + 1.0, 2.0 * np.pi]
    pa = _periodic_poses(a, origin)
    tree = cKDTree(_periodic_poses(b, origin), boxsize=box)
    k = np.full(n_a, min(_SPARSE_K0, n_b))
    radius = np.full(n_a, np.inf)
    edge_rows = [np.arange(n_a)]
    edge_cols = [np.arange(n_a) + (n_b - n_a)]  # the time-aligned pairs: a full matching exists

    def add_neighbours(rows: np.ndarray) -> None:
        for kk in np.unique(k[rows]):
            group = rows[k[rows] == kk]
            dist, idx = tree.query(pa[group], k=int(kk))
            dist, idx = np.asarray(dist).reshape(len(group), -1), np.asarray(idx).reshape(len(group), -1)
            radius[group] = dist[:, -1] if kk < n_b else np.inf
            edge_rows.append(np.repeat(group, idx.shape[1]))
            edge_cols.append(idx.ravel())

    add_neighbours(np.arange(n_a))
    while True:
        key = np.unique(np.concatenate(edge_rows).astype(np.int64) * n_b + np.concatenate(edge_cols))
        if len(key) > SPARSE_MATCH_MAX_EDGES:
            raise MatchingTooLarge(f"the matching needs more than {SPARSE_MATCH_MAX_EDGES} candidate edges")
        edge_rows, edge_cols = [key // n_b], [key % n_b]
        rows, cols = edge_rows[0], edge_cols[0]
        cost = pose_pair_cost(a[rows], b[cols])
        # Every full matching has n_a edges, so a constant added to all costs changes no choice; it
        # keeps zero-cost edges, which a sparse matrix would drop.
        shift = 1.0 + float(cost.max())
        graph = csr_matrix((cost + shift, (rows, cols)), shape=(n_a, n_b))
        match_rows, match_cols = min_weight_full_bipartite_matching(graph)
        match = np.empty(n_a, dtype=np.int64)
        match[match_rows] = match_cols
        matched_cost = pose_pair_cost(a, b[match])
        tol = 1e-9 * shift
        # First widen the rows matched outside their own neighbours (cheap); then certify with duals.
        unsure = np.flatnonzero(matched_cost >= radius)
        if not len(unsure):
            v = _column_potentials(rows, cols, cost, match, matched_cost, n_b, tol)
            u = matched_cost - v[match]
            unsure = np.flatnonzero(u + tol >= radius)
        if not len(unsure):
            return np.arange(n_a), match.astype(int)
        # Unsure rows come in runs (a stop, a loop back): widen their neighbours in time too.
        spread = np.unique(np.clip(unsure[:, None] + np.arange(-_SPARSE_SPREAD, _SPARSE_SPREAD + 1), 0, n_a - 1))
        grow = spread[k[spread] < np.minimum(_SPARSE_GROWTH * k[unsure].max(), n_b)]
        k[grow] = np.minimum(_SPARSE_GROWTH * k[grow], n_b)
        add_neighbours(grow)


def _column_potentials(rows, cols, cost, match, matched_cost, n_cols: int, tol: float) -> np.ndarray:
    """Column duals v <= 0 of an optimal sparse matching: v_j <= v_m(i) + c_ij - c_im(i) on every edge,
    v = 0 on unmatched columns; the largest such v, by Bellman-Ford from v = 0 (active set)."""
    src = match[rows]
    weight = cost - matched_cost[rows]
    keep = cols != src
    src, dst, weight = src[keep], cols[keep], weight[keep]
    order = np.argsort(src, kind="stable")
    src, dst, weight = src[order], dst[order], weight[order]
    starts = np.searchsorted(src, np.arange(n_cols + 1))
    matched = np.zeros(n_cols, dtype=bool)
    matched[match] = True
    v = np.zeros(n_cols)
    active = np.flatnonzero(matched)
    for _ in range(n_cols + 1):
        counts = starts[active + 1] - starts[active]
        if not counts.sum():
            return v
        first = np.repeat(starts[active] - np.cumsum(counts) + counts, counts) + np.arange(counts.sum())
        candidate = v[src[first]] + weight[first]
        better = candidate < v[dst[first]] - tol
        if not better.any():
            return v
        targets = dst[first][better]
        if not matched[targets].all():  # a cheaper augmenting path: the matching was not optimal
            raise MatchingTooLarge("the sparse matching did not converge (unmatched column improved)")
        np.minimum.at(v, targets, candidate[better])
        active = np.unique(targets)
    raise MatchingTooLarge("the sparse matching did not converge (negative cycle)")


def control_difference(ego_controls, target_controls, pairs) -> float:
    """CD = mean over matched pairs (i, j) of |(throttle, steer)_ego[i] - (throttle, steer)_target[j]|."""
    ego = _as_poses("ego_controls", ego_controls, 2)[:, :2]
    target = _as_poses("target_controls", target_controls, 2)[:, :2]
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    if len(pairs) == 0:
        return math.nan
    if pairs[:, 0].max() >= len(ego) or pairs[:, 1].max() >= len(target) or pairs.min() < 0:
        raise ValueError("pairs index outside the control arrays")
    return float(np.mean(np.linalg.norm(ego[pairs[:, 0]] - target[pairs[:, 1]], axis=1)))


def released_control_timing(controls) -> np.ndarray:
    """Row k = the control that moved the car into frame k (row 0 = (0, 0)), as the released code
    logged it; cosim's own rows are the control leaving frame k. (M, 2) -> (M, 2)."""
    controls = _as_poses("controls", np.asarray(controls, dtype=float).reshape(-1, 2), 2)[:, :2]
    return np.concatenate([np.zeros((min(1, len(controls)), 2)), controls[:-1]], axis=0)


def target_equivalent_controls(model, target_xyyawv, dt: float) -> np.ndarray:
    """(N, 2) controls that make `model` (PaperModel/BicycleModel) reproduce the target's trajectory.

    model.inverse gives N-1 rows (control k moves sample k to k+1); the last row repeats the one
    before it (zeros when N == 1).
    """
    traj = _as_poses("target_xyyawv", target_xyyawv, 4)
    if dt <= 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    if len(traj) == 0:
        return np.zeros((0, 2))
    if len(traj) == 1:
        return np.zeros((1, 2))
    u = np.asarray(model.inverse(traj[:, 0], traj[:, 1], traj[:, 2], traj[:, 3], dt), dtype=float)
    return np.concatenate([u, u[-1:]], axis=0)


# --------------------------------------------------------------------------------- speed ranges

@dataclass(frozen=True)
class RangeStat:
    lo: float  # target speed bin [lo, hi), m/s
    hi: float
    n: int  # target samples in the bin
    mean_abs_dv: float  # m/s; NaN if n == 0
    mean_abs_da: float  # m/s²; NaN if n == 0


def speed_accel_difference_by_range(ego_xy, ego_v, target_xy, target_v, dt: float,
                                    speed_edges: Sequence[float] = DEFAULT_SPEED_EDGES_MPS,
                                    ego_start: int | None = None) -> list[RangeStat]:
    """The paper's Fig. vel_acc_plot: |Δv| and |Δa| between target and ego, binned by target speed.

    Each target sample j is matched to its nearest ego sample (position) among ego[ego_start:]
    (default start: the ego sample nearest the target's first position). Accelerations are
    np.gradient(v, dt) of each car's own speed series (central differences, one-sided at the ends).
    """
    from scipy.spatial import cKDTree

    ego_xy, target_xy = _as_xy("ego_xy", ego_xy), _as_xy("target_xy", target_xy)
    ego_v, target_v = np.asarray(ego_v, dtype=float).ravel(), np.asarray(target_v, dtype=float).ravel()
    if len(ego_v) != len(ego_xy) or len(target_v) != len(target_xy):
        raise ValueError("speeds and positions must have the same length")
    edges = np.asarray(speed_edges, dtype=float)
    if len(edges) < 2 or np.any(np.diff(edges) <= 0):
        raise ValueError(f"speed_edges must be strictly increasing with >= 2 entries, got {speed_edges}")
    if dt <= 0:
        raise ValueError(f"dt must be > 0, got {dt}")
    empty = [RangeStat(float(lo), float(hi), 0, math.nan, math.nan) for lo, hi in zip(edges[:-1], edges[1:])]
    if len(ego_xy) == 0 or len(target_xy) == 0:
        return empty
    if ego_start is None:
        ego_start = int(np.argmin(np.linalg.norm(ego_xy - target_xy[0], axis=1)))
    if not 0 <= ego_start < len(ego_xy):
        raise ValueError(f"ego_start {ego_start} outside [0, {len(ego_xy)})")

    def accel(v):
        return np.gradient(v, dt) if len(v) > 1 else np.zeros_like(v)

    ego_a, target_a = accel(ego_v), accel(target_v)
    _, nearest = cKDTree(ego_xy[ego_start:]).query(target_xy)
    nearest = np.asarray(nearest, dtype=int) + ego_start
    dv = np.abs(target_v - ego_v[nearest])
    da = np.abs(target_a - ego_a[nearest])
    stats = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        in_bin = (target_v >= lo) & (target_v < hi)
        n = int(in_bin.sum())
        stats.append(RangeStat(float(lo), float(hi), n,
                               float(dv[in_bin].mean()) if n else math.nan,
                               float(da[in_bin].mean()) if n else math.nan))
    return stats


# --------------------------------------------------------------------------------- episode summary

_COUNT_FIELDS = ("collisions_vehicle", "collisions_static", "offroad", "red_lights", "lane_invasions")


def _counts(name: str, counts) -> dict[str, int]:
    """The five per-car counts from any object that has them (cosim.infractions.InfractionCounts)."""
    out = {}
    for field_name in _COUNT_FIELDS:
        if not hasattr(counts, field_name):
            raise ValueError(f"{name} has no {field_name!r} count")
        value = int(getattr(counts, field_name))
        if value < 0:
            raise ValueError(f"{name}.{field_name} must be >= 0, got {value}")
        out[field_name] = value
    out["collisions"] = out["collisions_vehicle"] + out["collisions_static"]
    # The released counting (frames touching a marking); None from objects that do not keep it.
    ticks = getattr(counts, "lane_invasion_ticks", None)
    out["lane_invasion_ticks"] = None if ticks is None else int(ticks)
    return out


def _released_lane_invasions(ego: dict, target: dict) -> dict:
    """IC with the released lane-invasion counting (one per frame in contact); None where the
    counts do not keep it."""
    ego_ticks, target_ticks = ego["lane_invasion_ticks"], target["lane_invasion_ticks"]
    if ego_ticks is None or target_ticks is None:
        return dict.fromkeys(("lane_invasions_code", "target_lane_invasions_code", "infraction_coefficient_code",
                              "infraction_coefficient_relative_code"))
    return {
        "lane_invasions_code": ego_ticks,
        "target_lane_invasions_code": target_ticks,
        "infraction_coefficient_code": infraction_coefficient(ego_ticks, ego["collisions"]),
        "infraction_coefficient_relative_code": infraction_coefficient_relative(
            ego_ticks, ego["collisions"], target_ticks, target["collisions"]),
    }


def _json_number(value: float):
    value = float(value)
    return value if math.isfinite(value) else None


def summarize_episode(*, ego_xyyaw, ego_v, ego_controls, target_xyyawv,
                      frames_survived: int, total_frames: int, ego_counts, target_counts,
                      end_gap_m: float, model, dt: float, tolerance_m: float = 5.0,
                      speed_edges: Sequence[float] = DEFAULT_SPEED_EDGES_MPS) -> dict:
    """All metrics of a finished episode as a flat dict of JSON-ready numbers (None = undefined).

    ego_xyyaw (M,3), ego_v (M,), ego_controls (M,2) = (throttle, steer) applied at each frame;
    target_xyyawv (N,4) with N >= M. Frame k of the ego is the same instant as frame k of the target;
    the ego's arrays end when the episode ended, the target's cover the whole duration (it keeps
    driving after an early end). The distance RC uses the target's whole path; MTE, CD, gaps and
    speed ranges use its first M frames, as the released evaluation did (it stopped recording at the
    end). ego_counts / target_counts: objects with the five int counts collisions_vehicle,
    collisions_static, offroad, red_lights, lane_invasions (cosim.infractions.InfractionCounts).
    The target's (throttle, steer) come from inverting `model`. Keys: docs/metrics.md.
    """
    ego_pose = _as_poses("ego_xyyaw", ego_xyyaw, 3)[:, :3]
    m = len(ego_pose)
    ego_v = np.asarray(ego_v, dtype=float).ravel()
    ego_controls = _as_poses("ego_controls", np.asarray(ego_controls, dtype=float).reshape(-1, 2), 2)
    target = _as_poses("target_xyyawv", target_xyyawv, 4)[:, :4]
    n = len(target)
    if len(ego_v) != m or len(ego_controls) != m:
        raise ValueError(f"ego_v ({len(ego_v)}) and ego_controls ({len(ego_controls)}) must have M = {m} rows")
    if n == 0:
        raise ValueError("target_xyyawv is empty")
    if n < m:
        raise ValueError(f"target_xyyawv ({n} frames) is shorter than the ego's arrays ({m})")
    ego = np.column_stack([ego_pose, ego_v, ego_controls])  # x, y, yaw, v, throttle, steer
    target_seen = target[:m]
    ego_infractions, target_infractions = _counts("ego_counts", ego_counts), _counts("target_counts", target_counts)

    rc = route_completion_frames(frames_survived, total_frames)
    progress = route_progress(target[:, :2], ego[:, :2], end_gap_m, tolerance_m)
    ic = infraction_coefficient(ego_infractions["lane_invasions"], ego_infractions["collisions"])
    ic_rel = infraction_coefficient_relative(ego_infractions["lane_invasions"], ego_infractions["collisions"],
                                             target_infractions["lane_invasions"], target_infractions["collisions"])
    is_ = infraction_score(ego_infractions["collisions_vehicle"], ego_infractions["collisions_static"],
                           ego_infractions["offroad"], ego_infractions["red_lights"])

    mte = mean_translation_error(ego[:, :3], target_seen[:, :3], "code")
    # The paper's variant over the same matching: one Hungarian solve, not two.
    errors = matched_translation_errors(ego[:, :3], target_seen[:, :3], mte.pairs)
    mte_paper = float(np.mean(errors ** 2)) if len(errors) else math.nan
    if m:
        target_controls = target_equivalent_controls(model, target_seen, dt)
        cd = control_difference(ego[:, 4:6], target_controls, mte.pairs)
        # The released timing for both cars: row k is the control that moved the car into frame k.
        cd_code = control_difference(released_control_timing(ego[:, 4:6]),
                                     released_control_timing(target_controls), mte.pairs)
        gaps = np.linalg.norm(ego[:, :2] - target_seen[:, :2], axis=1)
        mean_gap, mean_dv = float(gaps.mean()), float(np.abs(ego[:, 3] - target_seen[:, 3]).mean())
        ranges = speed_accel_difference_by_range(ego[:, :2], ego[:, 3], target_seen[:, :2], target_seen[:, 3],
                                                 dt, speed_edges, ego_start=mte.start_index)
    else:
        cd = cd_code = mean_gap = mean_dv = math.nan
        ranges = speed_accel_difference_by_range(np.zeros((0, 2)), [], target_seen[:, :2], target_seen[:, 3],
                                                 dt, speed_edges)

    return {
        "route_completion": rc,
        "route_completion_distance": progress.fraction,
        "route_length_m": progress.route_length_m,
        "route_covered_m": progress.covered_m,
        "frames_survived": int(frames_survived),
        "total_frames": int(total_frames),
        "infraction_coefficient": ic,
        "infraction_coefficient_relative": ic_rel,
        "infraction_score": is_,
        "driving_score": driving_score(rc, is_),
        "driving_score_distance": driving_score(progress.fraction, is_),
        "mte": _json_number(mte.value),
        "mte_paper": _json_number(mte_paper),
        "mte_pairs": mte.n,
        "cd": _json_number(cd),
        "cd_code": _json_number(cd_code),
        "collisions": ego_infractions["collisions"],
        "collisions_vehicle": ego_infractions["collisions_vehicle"],
        "collisions_static": ego_infractions["collisions_static"],
        "lane_invasions": ego_infractions["lane_invasions"],
        "offroad_events": ego_infractions["offroad"],
        "red_light_violations": ego_infractions["red_lights"],
        "target_collisions": target_infractions["collisions"],
        "target_lane_invasions": target_infractions["lane_invasions"],
        **_released_lane_invasions(ego_infractions, target_infractions),
        "mean_gap_m": _json_number(mean_gap),
        "mean_abs_speed_diff_mps": _json_number(mean_dv),
        "speed_ranges": [
            {"lo_mps": r.lo, "hi_mps": _json_number(r.hi), "n": r.n,
             "mean_abs_dv_mps": _json_number(r.mean_abs_dv), "mean_abs_da_mps2": _json_number(r.mean_abs_da)}
            for r in ranges
        ],
    }
