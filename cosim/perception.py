"""Perception: the target pose the controller is given. Plug-ins are registered in cosim.components."""

from __future__ import annotations

from typing import Mapping, Optional

import numpy as np

from .ego import EgoState
from .errors import UserError
from .interfaces import BuildContext, Perception
from .world import Observation, WorldSnapshot


class GroundTruthPerception(Perception):
    """Passes SUMO's target state through unchanged (the released collection script does the same)."""

    name = "ground_truth"

    def observe(self, world: WorldSnapshot, ego: EgoState,
                sensor_data: Optional[Mapping[str, np.ndarray]] = None) -> Observation:
        return Observation(frame=world.frame, time_s=world.time_s, ego=ego,
                           target_estimate=world.target, images=sensor_data or {})


def make_ground_truth(_config, _context: BuildContext) -> GroundTruthPerception:
    return GroundTruthPerception()


def make_pose_cnn(config, _context: BuildContext) -> Perception:
    """The learned PoseCNN on the policy camera (learning/, torch)."""
    try:
        from cosim.learning.policy import PoseCNNPerception
    except ImportError as exc:
        raise UserError(f"perception.type 'pose_cnn' needs torch, which cannot be imported ({exc}); reinstall with: pip install -e .") from None
    return _LearnedPerception(PoseCNNPerception(config.checkpoint))


class _LearnedPerception(Perception):
    def __init__(self, inner):
        self.inner = inner

    def observe(self, world, ego, sensor_data):
        return self.inner.observe(world, ego, sensor_data)

    def reset(self) -> None:
        getattr(self.inner, "reset", lambda: None)()

    def info(self):
        return dict(getattr(self.inner, "info", dict)())


def make_perception(config, context: BuildContext) -> Perception:
    """The perception a `PerceptionConfig` names, built with its own section."""
    from .registry import get

    return get("perception", config.type, field="perception.type").create(config.params, context)
