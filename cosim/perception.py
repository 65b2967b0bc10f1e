"""Perception: the target pose the controller is given. Ground truth now; detectors plug in here."""

from __future__ import annotations

from typing import Mapping, Optional

import numpy as np

from .ego import EgoState
from .world import Observation, WorldSnapshot


class GroundTruthPerception:
    """Passes SUMO's target state through unchanged (the released collection script does the same)."""

    name = "ground_truth"

    def observe(self, snapshot: WorldSnapshot, ego: EgoState,
                images: Optional[Mapping[str, np.ndarray]] = None) -> Observation:
        return Observation(frame=snapshot.frame, time_s=snapshot.time_s, ego=ego,
                           target_estimate=snapshot.target, images=images or {})


def make_perception(kind: str):
    if kind == "ground_truth":
        return GroundTruthPerception()
    raise ValueError(f"unknown perception {kind!r}")
