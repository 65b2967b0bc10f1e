"""External pushes on the ego, as in the paper's robustness experiment (Sec. V, Fig. 'evaluation_impulse')."""

from __future__ import annotations

from typing import Optional

import numpy as np

from .ego import EgoState, apply_impulse
from .scenario import PerturbationConfig


class Perturber:
    """At frames where frame % period ∈ [start, start + duration): an impulse of ±2·level·m_ego (N·s)
    along a world axis (x or y) drawn at random, with a random sign, as in the released code."""

    def __init__(self, config: PerturbationConfig, mass_kg: float, rng: np.random.Generator):
        self.config = config
        self.mass_kg = mass_kg
        self.rng = rng

    def impulse_ns(self, frame: int) -> Optional[tuple[float, float]]:
        if not self.config.active(frame):
            return None
        magnitude = 2.0 * self.config.level * self.mass_kg
        axis = int(self.rng.integers(2))
        sign = 1.0 if self.rng.random() < 0.5 else -1.0
        return (sign * magnitude, 0.0) if axis == 0 else (0.0, sign * magnitude)

    def apply(self, state: EgoState, frame: int) -> tuple[EgoState, Optional[tuple[float, float]]]:
        impulse = self.impulse_ns(frame)
        if impulse is None:
            return state, None
        return apply_impulse(state, impulse[0], impulse[1], self.mass_kg), impulse
