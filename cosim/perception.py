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


class LidarPerception(Perception):
    """The target from the LiDAR sweep (`sensors.lidar`): classical detector + track (cosim.detection).

    Reads only `lidar` (x, y, z; the label column is ground truth and is ignored) and the ego's own
    pose; the target's speed and heading come from the track. A step without a new sweep (the sensor
    spins slower than the control rate) only predicts."""

    name = "lidar"

    def __init__(self, config, step_s: float):
        from .detection import TargetTracker

        self.config = config
        self.step_s = float(step_s)
        self.tracker = TargetTracker(config, step_s)
        self._info: dict = {}
        self.reset()

    def reset(self) -> None:
        self.tracker.reset()
        self._last_sweep_s: Optional[float] = None
        self._info = self._row(None, 0, 0.0)

    def observe(self, world: WorldSnapshot, ego: EgoState, sensor_data: Mapping[str, np.ndarray]) -> Observation:
        import time

        from .detection import detect_vehicles, select_target
        from .world import VehicleState

        if "lidar" not in sensor_data:
            raise UserError("perception.type 'lidar' needs the LiDAR: set sensors.lidar.enabled: true")
        t0 = time.perf_counter()
        info = sensor_data.get("lidar_info")
        sweep_s = float(info[3]) if info is not None else world.time_s
        sensor_xy = (float(info[0]), float(info[1])) if info is not None else (0.0, 0.0)
        tracker, boxes = self.tracker, []
        if self._last_sweep_s is not None and sweep_s < self._last_sweep_s:
            tracker.reset()  # time went back: a new episode without reset()
        if tracker.active:
            tracker.predict()
        if self._last_sweep_s is None or sweep_s != self._last_sweep_s:  # a new sweep: measure
            self._last_sweep_s = sweep_s
            predicted = tracker.predicted_in_ego(ego.x, ego.y, ego.yaw)
            ceiling = (float(info[2]), float(info[5])) if info is not None and len(info) > 5 else None
            boxes = detect_vehicles(sensor_data["lidar"], self.config, sensor_xy=sensor_xy,
                                    yaw_priors=[predicted] if predicted else None, ceiling=ceiling)
            box = select_target(boxes, self.config, predicted[:2] if predicted else None)
            tracker.update(box, ego.x, ego.y, ego.yaw)
        estimate = None
        if tracker.active:
            x, y = tracker.state[:2]
            estimate = VehicleState("target", float(x), float(y), tracker.yaw, tracker.speed, tracker.length_m,
                                    tracker.width_m, role="target", accel_mps2=tracker.accel)
        self._info = self._row(estimate, len(boxes), (time.perf_counter() - t0) * 1e3)
        return Observation(frame=world.frame, time_s=world.time_s, ego=ego, target_estimate=estimate,
                           images=sensor_data)

    def _row(self, estimate, n_boxes: int, ms: float) -> dict:
        nan = float("nan")
        e = estimate
        return {"lidar_detected": bool(e is not None and self.tracker.misses == 0),
                "lidar_boxes": int(n_boxes), "lidar_misses": int(self.tracker.misses),
                "lidar_est_x": e.x if e else nan, "lidar_est_y": e.y if e else nan,
                "lidar_est_yaw": e.yaw if e else nan, "lidar_est_v": e.v if e else nan,
                "lidar_detect_ms": ms}

    def info(self):
        return dict(self._info)


def make_lidar_perception(config, context: BuildContext) -> LidarPerception:
    return LidarPerception(config, context.step_s)
