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
