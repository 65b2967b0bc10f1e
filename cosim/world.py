"""What flows between the stages each step: vehicle states, the world snapshot, the observation."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Optional

import numpy as np

from .ego import EgoState
from .geometry import OrientedBox


@dataclass(frozen=True)
class VehicleState:
    """A car in network coordinates: (x, y) is the centre of its footprint, yaw CCW from east."""

    id: str
    x: float
    y: float
    yaw: float
    v: float
    length_m: float
    width_m: float
    height_m: float = 1.5
    role: str = "traffic"  # "ego" | "target" | "traffic"
    accel_mps2: float = 0.0
    lane_id: str = ""
    color: tuple[int, int, int] = (160, 160, 160)
    braking: bool = False

    def box(self) -> OrientedBox:
        return OrientedBox(self.x, self.y, self.yaw, self.length_m, self.width_m)


@dataclass(frozen=True)
class WorldSnapshot:
    """Everything a sensor may look at, at one frame."""

    frame: int
    time_s: float
    ego: VehicleState
    target: Optional[VehicleState]
    others: tuple[VehicleState, ...] = ()
    tls_states: Mapping[str, str] = field(default_factory=dict)  # SUMO tls id -> signal string


@dataclass(frozen=True)
class Observation:
    """What a controller is given. Perception fills target_estimate; sensors fill images."""

    frame: int
    time_s: float
    ego: EgoState
    target_estimate: Optional[VehicleState]
    images: Mapping[str, np.ndarray] = field(default_factory=dict)
    extras: Mapping[str, Any] = field(default_factory=dict)
