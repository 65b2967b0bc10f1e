"""Holding the target's pose while the policy camera cannot see it (`controller.policy.track`).

Not in the paper, and off by default. The policy crop spans about ±47° (600 of the 1200 px of a 130°
camera). A target that turns sharply or makes a U-turn leaves it, and the PoseCNN, which has never
been taught to say "not visible", then returns a confident but wrong pose: the ControlMLP steers
straight on and loses the target. `PoseTrack` keeps the PoseCNN's pose only where it can be trusted:

- the last kept pose is moved on each step: the target drives along its heading at its known speed
  (v_ref, the paper's V2V assumption; the MPC's constant-velocity prediction) and the ego's own
  motion comes from its odometry (obs.ego), so the prediction lives in world coordinates;
- a PoseCNN pose is kept when the predicted target is inside the field of view and the pose lies
  within `gate_m` of the prediction; otherwise the prediction is given instead;
- the track gives way to the PoseCNN after `reacquire_s` of disagreement inside the field of view
  (the track was wrong), and after `max_coast_s` of coasting outside it (the prediction is stale).

With every PoseCNN pose kept, the output is the PoseCNN's own pose: no smoothing and no lag.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

from cosim.errors import FieldError

from .dataset import pose_in_world, target_pose_in_ego


@dataclass(frozen=True)
class TrackedPose:
    """One step's pose for the ControlMLP (ego frame) and where it came from."""

    x: float
    y: float
    yaw: float
    measured: bool  # the PoseCNN's pose; False: the track's prediction
    coast_s: float  # time since the last kept PoseCNN pose
    bearing_deg: float  # of the predicted target, before this step's pose was weighed (nan: no track yet)


class PoseTrack:
    def __init__(self, fov_deg: float = 47.0, gate_m: float = 3.0, reacquire_s: float = 0.5,
                 max_coast_s: float = 5.0):
        if not 0.0 < fov_deg <= 180.0:
            raise FieldError("track_fov_deg", f"must be in (0, 180], got {fov_deg}")
        if not gate_m > 0.0:
            raise FieldError("track_gate_m", f"must be > 0, got {gate_m}")
        if reacquire_s < 0.0:
            raise FieldError("track_reacquire_s", f"must be >= 0, got {reacquire_s}")
        if not max_coast_s > 0.0:
            raise FieldError("track_max_coast_s", f"must be > 0, got {max_coast_s}")
        self.fov_rad = math.radians(fov_deg)
        self.gate_m = float(gate_m)
        self.reacquire_s = float(reacquire_s)
        self.max_coast_s = float(max_coast_s)
        self.reset()

    def reset(self) -> None:
        self._world: Optional[tuple[float, float, float]] = None  # target x, y, yaw (world)
        self._time_s: Optional[float] = None
        self._coast_s = 0.0
        self._disagree_s = 0.0

    def update(self, time_s: float, ego_x: float, ego_y: float, ego_yaw: float,
               measured: tuple[float, float, float], v_ref: float) -> TrackedPose:
        """The pose to use at `time_s`, given the PoseCNN's ego-frame pose and the target's speed."""
        mx, my, myaw = (float(v) for v in measured)
        if self._world is None or self._time_s is None or time_s < self._time_s:  # start, or a new episode
            return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, float("nan"))
        dt = time_s - self._time_s
        x, y, yaw = self._world
        step = max(float(v_ref), 0.0) * dt
        px, py = x + step * math.cos(yaw), y + step * math.sin(yaw)
        ex, ey, eyaw = target_pose_in_ego(ego_x, ego_y, ego_yaw, px, py, yaw)
        bearing = math.atan2(ey, ex)
        if all(math.isfinite(v) for v in (mx, my, myaw)):
            if abs(bearing) <= self.fov_rad:
                if math.hypot(mx - ex, my - ey) <= self.gate_m or self._disagree_s + dt >= self.reacquire_s:
                    return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, math.degrees(bearing))
                self._disagree_s += dt
            elif self._coast_s + dt > self.max_coast_s:
                return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, math.degrees(bearing))
        self._world, self._time_s = (px, py, yaw), time_s
        self._coast_s += dt
        return TrackedPose(ex, ey, eyaw, False, self._coast_s, math.degrees(bearing))

    def _keep(self, time_s, ego_x, ego_y, ego_yaw, x, y, yaw, bearing_deg) -> TrackedPose:
        finite = all(math.isfinite(v) for v in (x, y, yaw))
        self._world = pose_in_world(ego_x, ego_y, ego_yaw, x, y, yaw) if finite else self._world
        self._time_s = time_s if self._world is not None else None
        self._coast_s = self._disagree_s = 0.0
        return TrackedPose(x, y, yaw, True, 0.0, bearing_deg)
