"""`controller.type: policy`: the learned PoseCNN + ControlMLP (learning/, torch), adapted to the loop."""

from __future__ import annotations

from ..errors import UserError
from ..interfaces import Controller


def make_policy(config, context):
    """Registry factory: PoseCNN on the policy camera → ControlMLP, or perceived pose → ControlMLP
    when `policy.pose` is empty. Checkpoints are checked here: a bad one is a one-line error."""
    try:
        from cosim.learning.policy import ControlOnlyController, PolicyController
    except ImportError as exc:  # torch is a core dependency; a broken install names the fix
        raise UserError(f"controller.type 'policy' needs torch, which cannot be imported ({exc}); reinstall with: pip install -e .") from None
    bounds = {"throttle_bounds": tuple(context.model.throttle_bounds), "steer_bounds": tuple(context.model.steer_bounds)}
    if config.pose:
        track = None
        if config.track:
            from cosim.learning.pose_track import PoseTrack

            track = PoseTrack(config.track_fov_deg, config.track_gate_m, config.track_reacquire_s,
                              config.track_max_coast_s, config.track_motion, config.track_turn_window_s,
                              config.track_max_turn_deg, config.track_heading)
        gaze = None
        if config.gaze_max_deg > 0:
            from cosim.learning.policy import Gaze

            gaze = Gaze(context.camera, config.gaze_max_deg, config.gaze_deadband_deg)
        return LearnedController(PolicyController(config.pose, config.control, track=track,
                                                  visibility=config.visibility or None,
                                                  min_visibility=config.track_min_visibility, gaze=gaze, **bounds))
    return LearnedController(ControlOnlyController(config.control, **bounds))


class LearnedController(Controller):
    """The torch policy behind the loop's Controller contract (act, reset, info)."""

    def __init__(self, inner):
        self.inner = inner

    def act(self, obs):
        return self.inner.act(obs)

    def reset(self) -> None:
        self.inner.reset()

    def info(self):
        return dict(self.inner.info())
