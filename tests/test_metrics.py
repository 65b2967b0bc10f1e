import itertools
import json
import math
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import pytest

from cosim.ego import Control, EgoState, PaperModel
from cosim.metrics import (
    LostTracker,
    control_difference,
    driving_score,
    infraction_coefficient,
    infraction_coefficient_relative,
    infraction_score,
    mean_translation_error,
    pose_distance_matrix,
    relative_counts,
    released_control_timing,
    route_completion_distance,
    route_completion_frames,
    route_progress,
    speed_accel_difference_by_range,
    summarize_episode,
    target_equivalent_controls,
)
from cosim.scenario import MetricsConfig


def straight(n, spacing=1.0, y=0.0, yaw=0.0):
    x = np.arange(n) * spacing
    return np.stack([x, np.full(n, y), np.full(n, yaw)], axis=1)


# ------------------------------------------------------------------------------------- lost tracker

def test_lost_tracker_ten_frame_sequence():
    # (distance, ego v, target v) per frame; L marks lost frames by the released rule.
    frames = [
        (10, 5, 5),     # ok
        (30, 5, 5),     # L: distance >= 30 (boundary counts)
        (29.9, 5, 5),   # ok
        (10, 0.2, 1.5),  # L: ego stopped while target moves
        (10, 0.2, 1.0),  # ok: target not faster than 1.0
        (10, 0.3, 5),   # ok: ego not slower than 0.3
        (10, 5, 5),     # ok (counts never reset)
        (40, 0.0, 0.0),  # L: third count -> ended
        (50, 0, 5),     # after the end: ignored
        (10, 5, 5),
    ]
    tracker = LostTracker(MetricsConfig())
    lost = [tracker.update(*f) for f in frames]
    assert lost == [False, True, False, True, False, False, False, True, False, False]
    assert tracker.lost_count == 3
    assert tracker.ended
    assert tracker.frames_survived == 8  # the released code: frame index of the 3rd count + 1
    assert route_completion_frames(tracker.frames_survived, 1000) == pytest.approx(0.008)


def test_lost_tracker_never_ends_and_config_respected():
    tracker = LostTracker(MetricsConfig(lost_distance_m=5.0, max_lost_frames=2))
    assert tracker.update(6.0, 5, 5) is True
    assert not tracker.ended
    for _ in range(5):
        tracker.update(1.0, 5, 5)
    assert tracker.lost_count == 1 and not tracker.ended
    assert tracker.frames_survived == 6
    tracker.update(5.0, 5, 5)
    assert tracker.ended and tracker.frames_survived == 7


def test_route_completion_frames():
    assert route_completion_frames(1000, 1000) == 1.0
    assert route_completion_frames(250, 1000) == 0.25
    assert route_completion_frames(1200, 1000) == 1.0
    with pytest.raises(ValueError):
        route_completion_frames(1, 0)


# ------------------------------------------------------------------------------------- distance RC

def test_rc_distance_perfect_follower_and_halfway_stop():
    target = np.stack([np.linspace(0, 200, 2001), np.zeros(2001)], axis=1)
    gap = 10.0
    # Perfect follower: starts 14 m behind the target's start, ends gap behind its end.
    follower = np.stack([np.linspace(-14, 200 - gap, 1000), np.zeros(1000)], axis=1)
    assert route_completion_distance(target, follower, gap) == pytest.approx(1.0, abs=1e-9)
    # Stops halfway along the 190 m route.
    stopper = np.stack([np.linspace(-14, 95, 1000), np.full(1000, 0.5)], axis=1)
    progress = route_progress(target, stopper, gap)
    assert progress.route_length_m == pytest.approx(190.0)
    assert progress.fraction == pytest.approx(0.5, rel=0.01)


def test_rc_distance_ego_that_never_reaches_the_route():
    target = np.stack([np.linspace(0, 100, 101), np.zeros(101)], axis=1)
    ego = np.stack([np.full(50, -20.0), np.zeros(50)], axis=1)
    assert route_completion_distance(target, ego, 5.0) == 0.0
    # A parallel lane 3.2 m over is within the 5 m tolerance, 8 m over is not.
    lane = np.stack([np.linspace(0, 95, 200), np.full(200, 3.2)], axis=1)
    assert route_completion_distance(target, lane, 5.0) == pytest.approx(1.0)
    far = np.stack([np.linspace(0, 95, 200), np.full(200, 8.0)], axis=1)
    assert route_completion_distance(target, far, 5.0) == 0.0


def u_path():
    up = np.stack([np.zeros(51), np.linspace(0, 50, 51)], axis=1)  # north along x=0
    ang = np.linspace(np.pi, 0, 32)
    arc = np.stack([10 + 10 * np.cos(ang), 50 + 10 * np.sin(ang)], axis=1)  # over to x=20
    down = np.stack([np.full(51, 20.0), np.linspace(50, 0, 51)], axis=1)  # back south
    return np.concatenate([up, arc[1:], down[1:]])


def test_rc_distance_shortcut_across_u_gets_no_credit():
    target = u_path()
    route_len = 50 + np.pi * 10 + 50  # gap 0
    # Drives up the left arm to y=20, cuts straight across to the right arm, drives it south.
    ego = np.concatenate([
        np.stack([np.zeros(21), np.linspace(0, 20, 21)], axis=1),
        np.stack([np.linspace(0, 20, 21), np.full(21, 20.0)], axis=1),
        np.stack([np.full(21, 20.0), np.linspace(20, 0, 21)], axis=1),
    ])
    rc = route_completion_distance(target, ego, 0.0)
    # Credit only for the 20 m of the left arm (plus at most the tolerance while crossing).
    assert rc <= (20 + 5) / route_len
    assert rc >= 19 / route_len
    # Driving the whole U gets full credit.
    assert route_completion_distance(target, target, 0.0) == pytest.approx(1.0)


def test_rc_distance_degenerate_stationary_target():
    target = np.tile([[0.0, 0.0]], (100, 1))
    behind = np.stack([np.linspace(-14, -8, 100), np.zeros(100)], axis=1)
    progress = route_progress(target, behind, 6.0)
    assert progress.degenerate and progress.fraction == 1.0
    wandered = np.stack([np.linspace(-14, -8, 100), np.linspace(0, 10, 100)], axis=1)
    assert route_completion_distance(target, wandered, 6.0) == 0.0
    # Target moved less than the end gap: still degenerate.
    short = np.stack([np.linspace(0, 3, 100), np.zeros(100)], axis=1)
    assert route_progress(short, behind, 6.0).degenerate


# ------------------------------------------------------------------------------------- infractions

def test_infraction_coefficient_products():
    assert infraction_coefficient(0, 0) == 1.0
    assert infraction_coefficient(2, 1) == pytest.approx(0.8 * 0.8 * 0.5)
    assert infraction_coefficient(3, 2) == pytest.approx(0.512 * 0.25)
    assert relative_counts(2, 5) == 0 and relative_counts(5, 2) == 3
    assert infraction_coefficient_relative(3, 1, 1, 2) == pytest.approx(0.8 ** 2)
    with pytest.raises(ValueError):
        infraction_coefficient(-1, 0)


def test_infraction_score_and_driving_score():
    assert infraction_score(0, 0, 0, 0) == 1.0
    assert infraction_score(1, 0, 0, 0) == pytest.approx(0.60)
    assert infraction_score(0, 1, 1, 0) == pytest.approx(0.65 ** 2)
    assert infraction_score(1, 1, 0, 2) == pytest.approx(0.60 * 0.65 * 0.49)
    assert infraction_score(0, 0, 0, 0, pedestrians=1, stop_signs=1) == pytest.approx(0.5 * 0.8)
    assert driving_score(0.5, 0.6) == pytest.approx(0.3)


# ------------------------------------------------------------------------------------- MTE / CD

def test_mte_identical_is_zero():
    traj = straight(50)
    res = mean_translation_error(traj, traj)
    assert res.value == pytest.approx(0.0, abs=1e-12)
    assert res.n == 50
    assert np.array_equal(res.pairs[:, 0], res.pairs[:, 1])


@pytest.mark.parametrize("shift, code, paper", [(1.0, 1.0, 1.0), (2.0, 2.0, 4.0)])
def test_mte_lateral_shift(shift, code, paper):
    target = straight(60, spacing=1.5)
    ego = straight(60, spacing=1.5, y=shift)
    assert mean_translation_error(ego, target, "code").value == pytest.approx(code)
    assert mean_translation_error(ego, target, "paper").value == pytest.approx(paper)


def test_mte_starts_at_ego_sample_nearest_target_start():
    target = straight(30)
    ego = np.concatenate([straight(10, y=0.0) - [10, 0, 0], target])  # 10 samples before the start
    res = mean_translation_error(ego, target)
    assert res.start_index == 10
    assert res.value == pytest.approx(0.0, abs=1e-12)
    assert res.pairs[:, 0].min() == 10


def test_hungarian_matches_brute_force():
    rng = np.random.default_rng(7)
    ego = np.column_stack([rng.uniform(0, 5, (5, 2)), rng.uniform(-np.pi, np.pi, 5)])
    target = np.column_stack([rng.uniform(0, 5, (5, 2)), rng.uniform(-np.pi, np.pi, 5)])
    target[0] = ego[0]  # so the start index is 0 and all ego samples are used
    res = mean_translation_error(ego, target)
    assert res.start_index == 0
    cost = pose_distance_matrix(ego, target)
    best = min(itertools.permutations(range(5)), key=lambda p: sum(cost[i, p[i]] for i in range(5)))
    assert sorted(map(tuple, res.pairs)) == [(i, best[i]) for i in range(5)]
    trans = np.linalg.norm(ego[:, :2] - target[list(best), :2], axis=1)
    assert res.value == pytest.approx(trans.mean())


def test_pose_distance_wraps_yaw():
    a = np.array([[0.0, 0.0, np.pi - 0.1]])
    b = np.array([[3.0, 4.0, -np.pi + 0.1]])
    assert pose_distance_matrix(a, b)[0, 0] == pytest.approx(math.sqrt(25 + 0.04))


def test_mte_on_1000_by_1000():
    t = np.linspace(0, 100, 1000)
    target = np.column_stack([t * 10, np.sin(t) * 20, np.cos(t)])
    ego = target + [0.3, -0.2, 0.01]
    res = mean_translation_error(ego, target)
    assert res.n == 1000
    assert res.value == pytest.approx(math.hypot(0.3, 0.2), rel=1e-6)


def test_control_difference():
    u = np.array([[0.5, 0.1], [0.2, -0.3], [1.0, 0.0]])
    pairs = np.array([[0, 0], [1, 1], [2, 2]])
    assert control_difference(u, u, pairs) == 0.0
    ego = np.array([[0.5, 0.1], [0.5, 0.4]])
    target = np.array([[0.2, 0.5], [0.5, 0.4]])
    # |(0.3, -0.4)| = 0.5 and 0 -> mean 0.25; and a crossed pairing.
    assert control_difference(ego, target, [[0, 0], [1, 1]]) == pytest.approx(0.25)
    assert control_difference(ego, target, [[1, 0]]) == pytest.approx(math.hypot(0.3, 0.1))
    assert math.isnan(control_difference(ego, target, np.zeros((0, 2), dtype=int)))


def test_released_control_timing_shifts_by_one_frame():
    u = np.array([[0.5, 0.1], [0.7, -0.2], [0.2, 0.0]])
    np.testing.assert_array_equal(released_control_timing(u), [[0.0, 0.0], [0.5, 0.1], [0.7, -0.2]])
    assert released_control_timing(np.zeros((0, 2))).shape == (0, 2)
    # Pairs (ego 1, target 0), (ego 2, target 1). cosim: |e1 - t0| = 0, |e2 - t1| = 0.5 -> 0.25.
    # Released: |e0 - (0, 0)| = 1, |e1 - t0| = 0 -> 0.5.
    ego = np.array([[1.0, 0.0], [0.0, 0.0], [0.5, 0.0]])
    target = np.zeros((3, 2))
    pairs = [(1, 0), (2, 1)]
    assert control_difference(ego, target, pairs) == pytest.approx(0.25)
    assert control_difference(released_control_timing(ego), released_control_timing(target), pairs) == 0.5


def test_inverse_model_round_trip():
    model = PaperModel()
    dt = 0.1
    rng = np.random.default_rng(3)
    controls = np.column_stack([rng.uniform(0.2, 0.9, 40), rng.uniform(-0.5, 0.5, 40)])
    state = EgoState(0.0, 0.0, 0.3, 6.0)
    traj = [state.as_array()]
    for thr, steer in controls:
        state = model.step(state, Control(thr, steer), dt)
        traj.append(state.as_array())
    traj = np.array(traj)
    recovered = target_equivalent_controls(model, traj, dt)
    assert recovered.shape == (41, 2)
    np.testing.assert_allclose(recovered[:-1], controls, atol=1e-9)
    np.testing.assert_array_equal(recovered[-1], recovered[-2])


# ------------------------------------------------------------------------------------- speed ranges

def test_speed_ranges_on_a_ramp():
    dt = 0.1
    n = 140
    v_target = np.linspace(0, 13.9, n)  # ramp through all bins, accel 1 m/s^2
    target_xy = np.column_stack([np.cumsum(v_target) * dt, np.zeros(n)])
    v_ego = v_target - 1.0  # same positions, 1 m/s slower, same accel
    stats = speed_accel_difference_by_range(target_xy.copy(), v_ego, target_xy, v_target, dt)
    assert [s.lo for s in stats] == [0, 2, 4, 6, 8, 10, 12]
    assert stats[-1].hi == math.inf
    assert sum(s.n for s in stats) == n
    assert stats[0].n == 20  # v = 0.0 .. 1.9
    for s in stats:
        assert s.mean_abs_dv == pytest.approx(1.0)
        assert s.mean_abs_da == pytest.approx(0.0, abs=1e-9)
    # Ego with double the accel on the same positions: |da| = 1 m/s^2 everywhere.
    stats = speed_accel_difference_by_range(target_xy.copy(), 2 * v_target, target_xy, v_target, dt)
    assert all(s.mean_abs_da == pytest.approx(1.0) for s in stats)
    assert stats[1].mean_abs_dv == pytest.approx(np.mean(v_target[(v_target >= 2) & (v_target < 4)]))


def test_speed_ranges_empty_bins_are_nan():
    xy = np.column_stack([np.arange(10.0), np.zeros(10)])
    stats = speed_accel_difference_by_range(xy, np.ones(10), xy, np.ones(10), 0.1, speed_edges=(0, 2, 5))
    assert stats[0].n == 10 and stats[1].n == 0 and math.isnan(stats[1].mean_abs_dv)


# ------------------------------------------------------------------------------------- summary

@dataclass(frozen=True)
class Counts:  # the shape of cosim.infractions.InfractionCounts
    collisions_vehicle: int = 0
    collisions_static: int = 0
    offroad: int = 0
    red_lights: int = 0
    lane_invasions: int = 0


def _episode(n_total=200, n_ego=200, gap=12.0):
    """Target at 8 m/s along +x; the ego drives the same line `gap` metres behind."""
    dt, v = 0.1, 8.0
    t = np.arange(n_total) * dt
    target = np.column_stack([v * t, np.zeros(n_total), np.zeros(n_total), np.full(n_total, v)])
    te = np.arange(n_ego) * dt
    p = PaperModel().p
    thr = p.drag_per_s * v / p.accel_per_throttle_mps2  # holds v constant
    ego = dict(ego_xyyaw=np.column_stack([v * te - gap, np.zeros(n_ego), np.zeros(n_ego)]).reshape(-1, 3),
               ego_v=np.full(n_ego, v), ego_controls=np.column_stack([np.full(n_ego, thr), np.zeros(n_ego)]))
    return dt, target, ego


def test_summarize_episode_perfect_follower():
    dt, target, ego = _episode()
    summary = summarize_episode(**ego, target_xyyawv=target, frames_survived=200, total_frames=200,
                                ego_counts=Counts(lane_invasions=1), target_counts=Counts(lane_invasions=1),
                                end_gap_m=12.0, model=PaperModel(), dt=dt)
    json.dumps(summary, allow_nan=False)
    assert summary["route_completion"] == 1.0
    assert summary["route_completion_distance"] == pytest.approx(1.0, abs=1e-9)
    assert summary["infraction_coefficient"] == pytest.approx(0.8)
    assert summary["infraction_coefficient_relative"] == 1.0
    assert summary["infraction_score"] == 1.0 and summary["driving_score"] == 1.0
    # Matched poses coincide along the path (the ego drives the target's poses 1.5 s later).
    assert summary["mte"] == pytest.approx(0.0, abs=1e-9) and summary["mte_paper"] == pytest.approx(0.0, abs=1e-9)
    assert summary["cd"] == pytest.approx(0.0, abs=1e-9)
    assert summary["mean_gap_m"] == pytest.approx(12.0)
    assert summary["mean_abs_speed_diff_mps"] == 0.0
    assert {"lo_mps", "hi_mps", "n", "mean_abs_dv_mps", "mean_abs_da_mps2"} <= set(summary["speed_ranges"][0])
    for key in ("collisions", "lane_invasions", "offroad_events", "red_light_violations", "driving_score_distance"):
        assert key in summary


@dataclass(frozen=True)
class TickCounts(Counts):  # with the released lane-invasion counting, as InfractionCounts keeps it
    lane_invasion_ticks: int = 0


def test_summarize_episode_released_variants():
    """Hand-computed: the released counting and control timing ('_code' keys)."""
    dt, target, ego = _episode()
    summary = summarize_episode(**ego, target_xyyawv=target, frames_survived=200, total_frames=200,
                                ego_counts=TickCounts(lane_invasions=1, lane_invasion_ticks=12, collisions_vehicle=1),
                                target_counts=TickCounts(lane_invasions=1, lane_invasion_ticks=4),
                                end_gap_m=12.0, model=PaperModel(), dt=dt)
    assert summary["lane_invasions"] == 1 and summary["lane_invasions_code"] == 12
    assert summary["target_lane_invasions_code"] == 4
    assert summary["infraction_coefficient"] == pytest.approx(0.8 * 0.5)
    assert summary["infraction_coefficient_code"] == pytest.approx(0.8 ** 12 * 0.5)
    assert summary["infraction_coefficient_relative_code"] == pytest.approx(0.8 ** 8 * 0.5)
    # The ego runs 12 m = 15 frames behind: MTE starts at ego frame 15, matched to target frames
    # 0..184 (185 pairs). Both cars hold the same throttle, so CD is 0; in the released timing the
    # target's control 0 is (0, 0) while the ego's matched control (frame 15) is the throttle.
    thr = ego["ego_controls"][0, 0]
    assert summary["mte_pairs"] == 185
    assert summary["cd"] == pytest.approx(0.0, abs=1e-9)
    assert summary["cd_code"] == pytest.approx(thr / 185, rel=1e-6)
    # Counts without the released counting: those keys are null.
    plain = summarize_episode(**ego, target_xyyawv=target, frames_survived=200, total_frames=200,
                              ego_counts=Counts(), target_counts=Counts(), end_gap_m=12.0, model=PaperModel(), dt=dt)
    assert plain["lane_invasions_code"] is None and plain["infraction_coefficient_code"] is None


def test_summarize_episode_early_end():
    dt, target, ego = _episode(n_total=200, n_ego=100)
    summary = summarize_episode(**ego, target_xyyawv=target, frames_survived=100, total_frames=200,
                                ego_counts=Counts(collisions_vehicle=1), target_counts=Counts(),
                                end_gap_m=12.0, model=PaperModel(), dt=dt)
    json.dumps(summary, allow_nan=False)
    assert summary["route_completion"] == 0.5
    # Target path 159.2 m, route 147.2 m; the ego covered up to x = 7.92 m ... 79.2 - 12 = 67.2 m.
    assert summary["route_completion_distance"] == pytest.approx(67.2 / 147.2, rel=1e-3)
    assert summary["infraction_score"] == pytest.approx(0.6)
    assert summary["driving_score"] == pytest.approx(0.3)
    assert summary["infraction_coefficient"] == pytest.approx(0.5)
    assert summary["collisions"] == 1


def test_summarize_episode_rejects_mismatched_arrays():
    dt, target, ego = _episode(n_total=50, n_ego=60)
    with pytest.raises(ValueError):
        summarize_episode(**ego, target_xyyawv=target, frames_survived=50, total_frames=50,
                          ego_counts=Counts(), target_counts=Counts(),
                          end_gap_m=5.0, model=PaperModel(), dt=dt)


def test_summarize_episode_without_ego_frames_gives_nulls():
    dt, target, ego = _episode(n_total=20, n_ego=0)
    summary = summarize_episode(**ego, target_xyyawv=target, frames_survived=0, total_frames=20,
                                ego_counts=Counts(), target_counts=Counts(),
                                end_gap_m=5.0, model=PaperModel(), dt=dt)
    json.dumps(summary, allow_nan=False)
    assert summary["route_completion"] == 0.0 and summary["route_completion_distance"] == 0.0
    assert summary["mte"] is None and summary["cd"] is None and summary["mean_gap_m"] is None
    assert all(r["n"] == 0 for r in summary["speed_ranges"])


def test_summarize_episode_rejects_incomplete_counts():
    dt, target, ego = _episode(n_total=20, n_ego=20)
    with pytest.raises(ValueError, match="red_lights"):
        summarize_episode(**ego, target_xyyawv=target, frames_survived=20, total_frames=20,
                          ego_counts=SimpleNamespace(collisions_vehicle=0, collisions_static=0, offroad=0,
                                                     lane_invasions=0),
                          target_counts=Counts(), end_gap_m=5.0, model=PaperModel(), dt=dt)


# ------------------------------------------------------------------ MTE matching in linear memory

def _pursuit(n, seed, stop_at=None, lag=12, wobble_m=0.3):
    """A target on a smooth looping path (speed changes, an optional stop) and an ego `lag` frames
    behind on the same path, with a slow lateral wobble: the shape of a real pursuit log."""
    rng = np.random.default_rng(seed)
    t = np.arange(n + lag) * 0.1
    v = 7.0 + 3.0 * np.sin(t / rng.uniform(5, 9))
    if stop_at is not None:
        v[(t > stop_at) & (t < stop_at + 8)] = 0.0
    s = np.cumsum(v) * 0.1
    ang = s / 55.0
    x, y = 55 * np.cos(ang) + 25 * np.cos(2.3 * ang), 55 * np.sin(ang) + 10 * np.sin(1.7 * ang)
    yaw = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    path = np.stack([x, y, yaw], axis=1)
    target = path[lag:].copy()
    target[:, 2] = (target[:, 2] + np.pi) % (2 * np.pi) - np.pi  # SUMO's yaw is wrapped, the ego's is not
    ego = path[:n].copy()
    side = wobble_m * np.sin(t[:n] / 3.0)
    ego[:, 0] -= side * np.sin(ego[:, 2])
    ego[:, 1] += side * np.cos(ego[:, 2])
    return ego, target


def _matched_cost(a, b, rows, cols):
    from cosim.metrics import pose_pair_cost

    return float(pose_pair_cost(a[rows], b[cols]).sum())


@pytest.mark.parametrize("n, seed, stop_at", [(300, 0, None), (900, 1, 20.0), (1500, 2, 60.0), (2500, 3, 5.0)])
def test_sparse_matching_equals_dense_on_synthetic_pursuits(n, seed, stop_at):
    from cosim.metrics import min_cost_pose_matching

    ego, target = _pursuit(n, seed, stop_at)
    for a, b in ((ego[37:], target), (target, ego[37:])):  # both shapes of the rectangle
        dense = min_cost_pose_matching(a, b, "dense")
        sparse = min_cost_pose_matching(a, b, "sparse")
        assert len(sparse[0]) == len(dense[0]) == min(len(a), len(b))
        assert len(set(sparse[1])) == len(sparse[1])  # a matching: no pose used twice
        assert _matched_cost(a, b, *sparse) == pytest.approx(_matched_cost(a, b, *dense), rel=1e-12)
    d, s = mean_translation_error(ego, target, method="dense"), mean_translation_error(ego, target, method="sparse")
    assert s.start_index == d.start_index
    assert s.value == pytest.approx(d.value, rel=1e-12)


def test_sparse_matching_equals_dense_on_random_clouds():
    """No pursuit structure at all (the sparse candidates are a poor guess): still the same optimum."""
    from cosim.metrics import min_cost_pose_matching

    rng = np.random.default_rng(5)
    a = np.column_stack([rng.uniform(0, 30, (400, 2)), rng.uniform(-np.pi, np.pi, 400)])
    b = np.column_stack([rng.uniform(0, 30, (450, 2)), rng.uniform(-np.pi, np.pi, 450)])
    a[:50] = a[0]  # fifty identical poses: ties and a crowded neighbourhood
    dense, sparse = min_cost_pose_matching(a, b, "dense"), min_cost_pose_matching(a, b, "sparse")
    assert _matched_cost(a, b, *sparse) == pytest.approx(_matched_cost(a, b, *dense), rel=1e-12)


def test_sparse_matching_equals_dense_on_real_logs(tmp_path):
    """Real episodes (cosim.run, SUMO and the MPC): a plain one and a perturbed one."""
    import cosim
    from pathlib import Path

    repo = Path(__file__).resolve().parents[1]
    for i, overrides in enumerate((["duration_s=45", "seed=1"], ["duration_s=45", "seed=2", "perturbation.level=0.5"])):
        cosim.run(cosim.load_scenario(repo / "scenarios" / "roundabout.yaml", overrides), tmp_path / f"r{i}")
        log = np.load(tmp_path / f"r{i}" / "log.npz")
        ego = np.stack([log["ego_x"], log["ego_y"], log["ego_yaw"]], axis=1)
        n = len(ego)
        target = np.stack([log["target_track_x"], log["target_track_y"], log["target_track_yaw"]], axis=1)[:n]
        d, s = mean_translation_error(ego, target, method="dense"), mean_translation_error(ego, target, method="sparse")
        assert n > 400 and s.n == d.n
        assert s.value == pytest.approx(d.value, rel=1e-12)
        summary = json.loads((tmp_path / f"r{i}" / "summary.json").read_text())
        assert summary["mte"] == pytest.approx(s.value, rel=1e-12)


def test_mte_memory_grows_linearly():
    """12,000 frames (a 20-minute episode): the dense matrix alone would take 1.15 GB."""
    import tracemalloc

    ego, target = _pursuit(12_000, 4, stop_at=300.0)
    tracemalloc.start()
    try:
        res = mean_translation_error(ego, target)  # 'auto' picks the sparse matching at this size
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert res.n == 12_000 - res.start_index
    assert peak < 150e6, f"peak {peak / 1e6:.0f} MB"
    assert res.value == pytest.approx(0.3 * 2 / np.pi, abs=0.1)  # mean |wobble| + the lag's residual
