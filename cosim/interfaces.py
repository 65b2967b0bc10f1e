"""The plug-in contracts, in one place. The episode loop talks to components only through these.

    scenario → traffic → ego (DynamicsModel) → sensors (Sensor) → perception (Perception)
             → controller (Controller; an expert beside it) → metrics

Components are created from `cosim.registry` by their config's `type`; each factory receives its
own config section and a `BuildContext`, never the whole scenario.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Optional

if TYPE_CHECKING:  # annotations only: cosim.ego subclasses DynamicsModel, so no runtime import of it here
    import numpy as np

    from .ego import Control, EgoState
    from .world import Observation, WorldSnapshot


@dataclass(frozen=True)
class BuildContext:
    """What a component may know about the episode besides its own config section."""

    model: "DynamicsModel"  # the ego's dynamics (bounds, length, linearisation)
    step_s: float  # control period
    seed: int
    net_path: Optional[Path] = None
    work_dir: Optional[Path] = None  # where a component may write (SUMO log, video)
    ego_length_m: float = 4.7
    ego_width_m: float = 1.9
    video: bool = False  # the camera sensor also writes video.mp4 into work_dir
    camera: Optional[Any] = None  # sensors.camera (CameraConfig) when enabled: the geometry of its images


class Sensor(ABC):
    """Looks at the world once per control step.

    Contract: `capture(world)` returns a mapping from a data name to an array, the same names every
    step (`names`). Cameras give `<view>` (uint8 H×W×3 RGB) and `<view>_depth` (float32 H×W metric
    z-depth, inf where nothing was hit) for each view they render; a LiDAR gives `lidar` (N×4).
    `close()` frees GL or other resources and may be called twice.
    """

    names: tuple[str, ...] = ()

    @abstractmethod
    def capture(self, world: WorldSnapshot) -> Mapping[str, np.ndarray]: ...

    def close(self) -> None:
        pass


class Perception(ABC):
    """Turns what the sensors captured into the controller's observation.

    Contract: `observe` returns an Observation whose `target_estimate` is the target's state in world
    coordinates (or None when the target is not perceived) and whose `images` are the sensor data.
    It must not read the world snapshot's target unless it is the ground-truth perception.
    """

    @abstractmethod
    def observe(self, world: WorldSnapshot, ego: EgoState, sensor_data: Mapping[str, np.ndarray]) -> Observation: ...

    def reset(self) -> None:
        pass

    def info(self) -> Mapping[str, Any]:
        return {}


class Controller(ABC):
    """Maps an observation to a control for one step.

    Contract: `act(obs)` returns a Control within the dynamics model's bounds; `reset()` forgets
    per-episode state (called at the start of every episode); `info()` returns this step's
    diagnostics as a flat mapping of numbers or booleans, the same keys every step. The loop logs
    them without knowing what they mean: keys ending in `_ms` are wall-clock timings and go to
    timings.json (medians), every other key becomes a column of the deterministic per-step log.
    """

    @abstractmethod
    def act(self, obs: Observation) -> Control: ...

    def reset(self) -> None:
        pass

    def info(self) -> Mapping[str, Any]:
        return {}

    def episode_stats(self) -> Mapping[str, Any]:
        """Counts over the episode that go into summary.json (e.g. mpc_failures)."""
        return {}

    def follow_distance_m(self, target_speed_mps: float) -> Optional[float]:
        """The centre gap this controller keeps behind a target at that speed (None: not defined).

        The distance-based route completion does not expect the ego closer than this to the end of
        the target's path."""
        return None


class DynamicsModel(ABC):
    """The ego's own dynamics.

    Contract: `step(state, u, dt)` advances one step with u clipped to `throttle_bounds` and
    `steer_bounds`; `linearize(x, u, dt)` returns (A, B, c) with x' ≈ A x + B u + c for x = [x, y,
    yaw, v], u = [throttle, steer]; `inverse` recovers the controls that explain a trajectory.
    """

    name: str = ""
    throttle_bounds: tuple[float, float] = (0.0, 1.0)
    steer_bounds: tuple[float, float] = (-1.0, 1.0)

    @property
    @abstractmethod
    def length_m(self) -> float: ...

    @abstractmethod
    def step(self, state: EgoState, u: Control, dt: float) -> EgoState: ...

    @abstractmethod
    def linearize(self, x: np.ndarray, u: np.ndarray, dt: float): ...

    @abstractmethod
    def inverse(self, xs, ys, yaws, vs, dt) -> np.ndarray: ...
