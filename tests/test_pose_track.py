"""learning/pose_track.py: the pose held where the policy camera cannot see the target (numpy only)."""

from __future__ import annotations

import math

import pytest

from cosim.errors import FieldError, ScenarioError
from cosim.learning.pose_track import PoseTrack
from cosim.scenario import scenario_from_dict

DT = 0.1


def _in_ego(ego, target):
    """Target (x, y, yaw) in the frame of ego (x, y, yaw), by hand."""
    dx, dy = target[0] - ego[0], target[1] - ego[1]
    c, s = math.cos(ego[2]), math.sin(ego[2])
    return c * dx + s * dy, -s * dx + c * dy, target[2] - ego[2]


def test_poses_that_agree_with_the_track_pass_through_unchanged():
    track = PoseTrack()
    for k in range(50):  # both cars drive along +x at 8 m/s, 12 m apart; the CNN is off by up to 0.4 m
        t = k * DT
        ego = (8.0 * t, 0.0, 0.0)
        noisy = (12.0 + 0.4 * math.sin(k), 0.3 * math.cos(3 * k), 0.02 * math.sin(k))
        out = track.update(t, *ego, noisy, v_ref=8.0)
        assert out.measured and out.coast_s == 0.0
        assert (out.x, out.y, out.yaw) == noisy


def test_outside_the_field_of_view_the_pose_is_predicted_from_speed_and_odometry():
    """The target drives left (+y) at 5 m/s from (10, 5) while the ego turns right on the spot. Once it
    is beyond 47° the PoseCNN's poses (here: nonsense) are ignored and the prediction, exact for a target
    at constant velocity, is what comes out."""
    track = PoseTrack(fov_deg=47.0)
    predicted = 0
    for k in range(30):
        t = k * DT
        ego = (0.0, 0.0, -0.1 * t)
        truth = _in_ego(ego, (10.0, 5.0 + 5.0 * t, math.pi / 2))
        visible = abs(math.atan2(truth[1], truth[0])) <= math.radians(47.0)
        measured = truth if visible else (15.0, -3.0, 0.0)
        out = track.update(t, *ego, measured, v_ref=5.0)
        if visible:
            assert out.measured
        else:
            predicted += 1
            assert not out.measured and out.coast_s == pytest.approx(DT * predicted)
            assert out.bearing_deg > 47.0
        assert (out.x, out.y, out.yaw) == pytest.approx(truth, abs=1e-9)
    assert predicted >= 15


def test_a_jump_inside_the_view_is_held_until_it_persists():
    track = PoseTrack(gate_m=3.0, reacquire_s=0.5)
    track.update(0.0, 0.0, 0.0, 0.0, (12.0, 0.0, 0.0), v_ref=0.0)
    outs = [track.update(k * DT, 0.0, 0.0, 0.0, (12.0, -6.0, 0.0), v_ref=0.0) for k in range(1, 8)]
    # held for 0.4 s (the prediction: the target stands still), then the persistent pose wins
    assert [o.measured for o in outs] == [False] * 4 + [True] * 3
    assert all((o.x, o.y) == (12.0, 0.0) for o in outs[:4])
    assert all((o.x, o.y) == (12.0, -6.0) for o in outs[4:])
    # a single jump of less than the gate is kept
    assert track.update(0.8, 0.0, 0.0, 0.0, (12.0, -3.5, 0.0), v_ref=0.0).measured


def test_coasting_ends_after_max_coast_and_time_going_back_restarts():
    track = PoseTrack(max_coast_s=1.0)
    track.update(0.0, 0.0, 0.0, 0.0, (0.0, 10.0, 0.0), v_ref=0.0)  # 90° to the left: out of view from now on
    outs = [track.update(k * DT, 0.0, 0.0, 0.0, (12.0, 0.0, 0.0), v_ref=0.0) for k in range(1, 13)]
    assert [o.measured for o in outs[:10]] == [False] * 10
    assert outs[10].measured and (outs[10].x, outs[10].y) == (12.0, 0.0)
    # an episode that starts again (time goes back) takes its first pose as it is
    assert track.update(0.0, 5.0, 5.0, 0.0, (3.0, 40.0, 1.0), v_ref=0.0).measured


def test_a_nan_pose_is_never_kept():
    track = PoseTrack()
    track.update(0.0, 0.0, 0.0, 0.0, (12.0, 0.0, 0.0), v_ref=10.0)
    out = track.update(0.1, 0.0, 0.0, 0.0, (float("nan"), 0.0, 0.0), v_ref=10.0)
    assert not out.measured and (out.x, out.y) == pytest.approx((13.0, 0.0))


@pytest.mark.parametrize("kwargs, field", [({"fov_deg": 0.0}, "track_fov_deg"), ({"gate_m": 0.0}, "track_gate_m"),
                                           ({"reacquire_s": -1.0}, "track_reacquire_s"),
                                           ({"max_coast_s": 0.0}, "track_max_coast_s")])
def test_bad_parameters_name_the_field(kwargs, field):
    with pytest.raises(FieldError, match=field):
        PoseTrack(**kwargs)


def test_scenario_fields_are_checked():
    base = {"name": "x", "network": "roundabout",
            "sensors": {"camera": {"enabled": True, "views": ["policy"]}}}
    policy = {"type": "policy", "policy": {"pose": "p.pt", "control": "c.pt", "track": True}}
    s = scenario_from_dict({**base, "controller": policy})
    assert s.controller.params.track and s.controller.params.track_fov_deg == 47.0
    with pytest.raises(ScenarioError, match=r"controller\.policy\.track_gate_m: must be in \(0, 100\]"):
        scenario_from_dict({**base, "controller": {**policy, "policy": {**policy["policy"], "track_gate_m": 0}}})
    with pytest.raises(ScenarioError, match=r"controller\.policy\.track: needs policy\.pose"):
        scenario_from_dict({**base, "controller": {**policy, "policy": {"control": "c.pt", "track": True}}})


def test_a_turning_target_is_predicted_on_its_arc_out_of_view():
    """The target drives a circle of radius 10 m at 5 m/s (0.5 rad/s, left) round (0, 10) from the origin,
    seen by a still ego at (-4, 0) facing +x. The PoseCNN's poses are exact while the target is within
    47°, then nonsense. With the turning prediction the held pose follows the circle (to the 90° cap);
    with a constant heading it runs off along the tangent."""
    ego = (-4.0, 0.0, 0.0)
    rate = 0.5

    def truth(t):
        a = rate * t
        return _in_ego(ego, (10.0 * math.sin(a), 10.0 - 10.0 * math.cos(a), a))

    turning, straight = PoseTrack(motion="turning", turn_window_s=1.0, max_turn_deg=90.0), PoseTrack()
    last_seen, errs_turn, errs_straight = None, [], []
    for k in range(80):
        t = k * DT
        x, y, yaw = truth(t)
        visible = abs(math.atan2(y, x)) <= math.radians(47.0)
        measured = (x, y, yaw) if visible else (15.0, -3.0, 0.0)
        a, b = turning.update(t, *ego, measured, v_ref=5.0), straight.update(t, *ego, measured, v_ref=5.0)
        if visible:
            assert a.measured and (a.x, a.y, a.yaw) == (x, y, yaw)
            if k >= 10:  # a full window of headings
                assert a.turn_rate_radps == pytest.approx(rate, abs=1e-9)
            last_seen = t
        elif rate * (t - last_seen) <= math.pi / 2:  # within the cap
            assert not a.measured
            errs_turn.append(math.hypot(a.x - x, a.y - y))
            errs_straight.append(math.hypot(b.x - x, b.y - y))
    assert last_seen is not None and len(errs_turn) >= 10
    assert max(errs_turn) < 0.05  # the chord rule: O(step^2) per step
    assert max(errs_straight) > 3.0 and straight.update(4.0, *ego, (0.0, 0.0, 0.0), 5.0).turn_rate_radps == 0.0


def test_the_turn_of_the_prediction_is_capped():
    track = PoseTrack(motion="turning", turn_window_s=1.0, max_turn_deg=30.0, reacquire_s=60.0)
    for k in range(11):  # a target straight ahead turning left at 1 rad/s, seen exactly
        t = k * DT
        track.update(t, 0.0, 0.0, 0.0, (20.0, 0.0, 1.0 * t), v_ref=0.0)
    yaw0 = 1.0
    outs = [track.update(1.0 + k * DT, 0.0, 0.0, 0.0, (0.0, 20.0, 0.0), v_ref=0.0) for k in range(1, 15)]
    # the target stands at (20, 0) (v_ref 0), so a pose at (0, 20) is off the gate and never kept
    yaws = [o.yaw for o in outs if not o.measured]
    assert yaws and max(yaws) == pytest.approx(yaw0 + math.radians(30.0), abs=1e-9)
    assert yaws[0] == pytest.approx(yaw0 + 0.1, abs=1e-9)


def test_turn_parameters_are_checked():
    with pytest.raises(FieldError, match="track_turn_window_s"):
        PoseTrack(motion="turning", turn_window_s=0.0)
    with pytest.raises(FieldError, match="track_motion: must be one of straight, turning, both"):
        PoseTrack(motion="ctrv")
    with pytest.raises(FieldError, match="track_max_turn_deg"):
        PoseTrack(max_turn_deg=0.0)
    base = {"name": "x", "network": "roundabout", "sensors": {"camera": {"enabled": True, "views": ["policy"]}},
            "controller": {"type": "policy", "policy": {"pose": "p.pt", "control": "c.pt", "track": True,
                                                        "track_turn_window_s": -0.5}}}
    with pytest.raises(ScenarioError, match=r"controller\.policy\.track_turn_window_s: must be in \(0, 60\]"):
        scenario_from_dict(base)
    base["controller"]["policy"] = {"pose": "p.pt", "control": "c.pt", "track": True, "track_motion": "turnin"}
    with pytest.raises(ScenarioError, match=r"controller\.policy\.track_motion"):
        scenario_from_dict(base)


def test_both_models_keep_a_pose_either_explains_and_reject_a_phantom():
    """A target straight ahead turning left at 1 rad/s (seen exactly for 1 s), then: (a) a pose on the
    constant-heading line is kept by "both" but not by "turning" (its prediction has left that line);
    (b) a phantom far from both predictions is kept by neither, and "both" gives the turning pose."""
    def run(motion, late):
        track = PoseTrack(motion=motion, gate_m=3.0, reacquire_s=60.0)
        for k in range(11):
            t = k * DT
            track.update(t, 0.0, 0.0, 0.0, (20.0 + 5.0 * t, 0.0, 0.0), v_ref=5.0)  # world yaw 0: not turning
        return track, [track.update(1.0 + k * DT, 0.0, 0.0, 0.0, late(k), v_ref=5.0) for k in range(1, 6)]

    straight_line = lambda k: (25.0 + 5.0 * k * DT, 0.0, 0.0)
    _, outs = run("both", straight_line)
    assert all(o.measured for o in outs)
    # now the target turns (on the spot, 1 rad/s) and then drives off at 10 m/s: the turning prediction
    # curves on to the left of the constant-heading one
    def run_turn(motion, late):
        track = PoseTrack(motion=motion, gate_m=1.0, reacquire_s=60.0)
        for k in range(11):
            t = k * DT
            track.update(t, 0.0, 0.0, 0.0, (20.0, 0.0, 1.0 * t), v_ref=0.0)  # turning on the spot
        return [track.update(1.0 + k * DT, 0.0, 0.0, 0.0, late(k), v_ref=10.0) for k in range(1, 6)]

    nan = float("nan")
    # no pose for 0.4 s (the predictions drift apart by ~1.2 m), then one on the constant-heading line
    straight_on = lambda k: ((20.0 + 10.0 * k * DT * math.cos(1.0), 10.0 * k * DT * math.sin(1.0), 1.0)
                             if k == 5 else (nan, nan, nan))
    assert [o.measured for o in run_turn("both", straight_on)] == [False] * 4 + [True]
    assert [o.measured for o in run_turn("turning", straight_on)] == [False] * 5
    phantom = lambda k: (8.0, -6.0, 0.0)
    outs_both, outs_turn = run_turn("both", phantom), run_turn("turning", phantom)
    assert not any(o.measured for o in outs_both)
    assert [(o.x, o.y, o.yaw) for o in outs_both] == [(o.x, o.y, o.yaw) for o in outs_turn]
    assert outs_both[-1].yaw > 1.0 + 0.4  # the turning prediction, not the straight one


def test_visibility_needs_the_track():
    base = {"name": "x", "network": "roundabout", "sensors": {"camera": {"enabled": True, "views": ["policy"]}},
            "controller": {"type": "policy", "policy": {"pose": "p.pt", "control": "c.pt", "visibility": "v.pt"}}}
    with pytest.raises(ScenarioError, match=r"controller\.policy\.visibility: needs policy\.track: true"):
        scenario_from_dict(base)
    base["controller"]["policy"].update(track=True, track_min_visibility=1.5)
    with pytest.raises(ScenarioError, match=r"controller\.policy\.track_min_visibility: must be in \[0, 1\]"):
        scenario_from_dict(base)


def test_the_heading_from_motion_follows_an_arc_that_the_posecnn_yaw_gets_wrong():
    """The circle of the test above, but the PoseCNN's yaw is stuck at 0 while its positions are exact
    (at the crop's edge its yaw of a target turning across the view regresses to the training mean).
    From the positions' path the heading and rate are right, and the held pose follows the circle; from
    the PoseCNN's yaw the prediction stays in view on the wrong heading, and the nonsense wins after 0.5 s."""
    ego = (-4.0, 0.0, 0.0)
    rate, radius = 0.5, 10.0

    def truth(t):
        a = rate * t
        return _in_ego(ego, (radius * math.sin(a), radius - radius * math.cos(a), a))

    motion = PoseTrack(motion="both", heading="motion", turn_window_s=1.0, max_turn_deg=90.0)
    pose = PoseTrack(motion="both", heading="pose", turn_window_s=1.0, max_turn_deg=90.0)
    last_seen, errs_motion, errs_pose = None, [], []
    for k in range(80):
        t = k * DT
        x, y, yaw = truth(t)
        visible = abs(math.atan2(y, x)) <= math.radians(47.0)
        measured = (x, y, 0.0) if visible else (15.0, -3.0, 0.0)
        a, b = motion.update(t, *ego, measured, v_ref=5.0), pose.update(t, *ego, measured, v_ref=5.0)
        if visible:
            assert a.measured and (a.x, a.y, a.yaw) == (x, y, 0.0)  # the PoseCNN's own pose goes to the MLP
            if k >= 10:  # a quadratic over 1 s of a circle: the rate to a few per cent
                assert a.turn_rate_radps == pytest.approx(rate, rel=0.1)
            last_seen = t
        elif rate * (t - last_seen) <= math.pi / 2:
            assert not a.measured  # the pose-heading track takes the nonsense after 0.5 s: it predicts in view
            errs_motion.append(math.hypot(a.x - x, a.y - y))
            errs_pose.append(math.hypot(b.x - x, b.y - y))
    assert len(errs_motion) >= 10
    assert max(errs_motion) < 1.0 and max(errs_pose) > 5.0  # 1 m: the fit's rate is 6 % short after 3 s


def test_the_heading_from_motion_falls_back_to_the_posecnn_yaw_for_a_standing_target():
    track = PoseTrack(motion="both", heading="motion", reacquire_s=60.0)
    for k in range(12):  # the target stands 12 m ahead, turned 0.3 rad: no path to take a heading from
        track.update(k * DT, 0.0, 0.0, 0.0, (12.0, 0.0, 0.3), v_ref=0.0)
    out = track.update(12 * DT, 0.0, 0.0, 0.0, (0.0, 30.0, 0.0), v_ref=0.0)
    assert not out.measured and out.yaw == pytest.approx(0.3, abs=1e-12)
    with pytest.raises(FieldError, match="track_heading: must be one of pose, motion"):
        PoseTrack(heading="path")
    base = {"name": "x", "network": "roundabout", "sensors": {"camera": {"enabled": True, "views": ["policy"]}},
            "controller": {"type": "policy", "policy": {"pose": "p.pt", "control": "c.pt", "track": True,
                                                        "track_heading": "motoin"}}}
    with pytest.raises(ScenarioError, match=r"controller\.policy\.track_heading"):
        scenario_from_dict(base)


def test_the_field_of_view_turns_with_the_gaze():
    """A standing target at a bearing of 60 deg: outside the centre crop's ±47 deg, so its poses are
    not kept; with the crop turned 20 deg towards it, they are."""
    target = (5.0, 5.0 * math.sqrt(3.0), 0.0)
    kept = {}
    for view_deg in (0.0, 20.0, -20.0):
        track = PoseTrack(fov_deg=47.0)
        track.update(0.0, 0.0, 0.0, 0.0, target, v_ref=0.0)
        out = track.update(DT, 0.0, 0.0, 0.0, (5.5, 8.4, 0.1), v_ref=0.0, view_yaw_rad=math.radians(view_deg))
        kept[view_deg] = out.measured
        assert out.bearing_deg == pytest.approx(60.0)
    assert kept == {0.0: False, 20.0: True, -20.0: False}
