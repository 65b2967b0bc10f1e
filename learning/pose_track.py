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
  (the track was wrong), and after `max_coast_s` of coasting outside it (the prediction is stale);
- `motion` picks the prediction (results/policy_warp/turn_rule.txt). "straight": the target keeps
  its heading (the default, shipped). "turning": it turns at a constant rate (CTRV, the standard
  vehicle-tracking model), the least-squares slope of the kept headings (world frame) over the last
  `turn_window_s`, by at most `max_turn_deg` since the last kept pose; a target that leaves the crop
  in a U-turn is then predicted to go on turning, out of view, instead of straight on inside it.
  "both": the two predictions side by side; a pose is kept when it lies within `gate_m` of either
  one inside the view, the turning one is given, and the reacquire and coast rules judge by it.
- `heading` (results/policy_warp/heading_rule.txt): "pose" (the default, shipped) takes the
  predictions' heading and turn rate from the PoseCNN's yaw; "motion" takes them from the path of the
  kept positions (a quadratic fit over `turn_window_s`), because at the crop's edge the PoseCNN's yaw
  of a target turning across the view regresses towards its training mean while its positions hold.

With every PoseCNN pose kept, the output is the PoseCNN's own pose: no smoothing and no lag.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Optional

import numpy as np

from cosim.errors import FieldError
from cosim.geometry import wrap_angle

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
    turn_rate_radps: float = 0.0  # of the prediction (world frame, + left); 0 without turn_window_s


MOTIONS = ("straight", "turning", "both")
HEADINGS = ("pose", "motion")


class PoseTrack:
    def __init__(self, fov_deg: float = 47.0, gate_m: float = 3.0, reacquire_s: float = 0.5,
                 max_coast_s: float = 5.0, motion: str = "straight", turn_window_s: float = 1.0,
                 max_turn_deg: float = 90.0, heading: str = "pose"):
        if not 0.0 < fov_deg <= 180.0:
            raise FieldError("track_fov_deg", f"must be in (0, 180], got {fov_deg}")
        if not gate_m > 0.0:
            raise FieldError("track_gate_m", f"must be > 0, got {gate_m}")
        if reacquire_s < 0.0:
            raise FieldError("track_reacquire_s", f"must be >= 0, got {reacquire_s}")
        if not max_coast_s > 0.0:
            raise FieldError("track_max_coast_s", f"must be > 0, got {max_coast_s}")
        if motion not in MOTIONS:
            raise FieldError("track_motion", f"must be one of {', '.join(MOTIONS)}, got {motion!r}")
        if not turn_window_s > 0.0:
            raise FieldError("track_turn_window_s", f"must be > 0, got {turn_window_s}")
        if not 0.0 < max_turn_deg <= 360.0:
            raise FieldError("track_max_turn_deg", f"must be in (0, 360], got {max_turn_deg}")
        if heading not in HEADINGS:
            raise FieldError("track_heading", f"must be one of {', '.join(HEADINGS)}, got {heading!r}")
        self.fov_rad = math.radians(fov_deg)
        self.gate_m = float(gate_m)
        self.reacquire_s = float(reacquire_s)
        self.max_coast_s = float(max_coast_s)
        self.motion = motion
        self.turn_window_s = float(turn_window_s)
        self.max_turn_rad = math.radians(max_turn_deg)
        self.heading = heading
        self.reset()

    def reset(self) -> None:
        # the predictions in world coordinates (x, y, yaw): constant heading, and turning
        self._straight: Optional[tuple[float, float, float]] = None
        self._turning: Optional[tuple[float, float, float]] = None
        self._time_s: Optional[float] = None
        self._coast_s = 0.0
        self._disagree_s = 0.0
        self._headings: deque[tuple[float, float]] = deque()  # (time_s, world yaw) of the kept poses
        self._points: deque[tuple[float, float, float]] = deque()  # (time_s, world x, y) of the kept poses
        self._rate = 0.0  # rad/s of the turning prediction
        self._turned = 0.0  # rad it has turned since the last kept pose

    def update(self, time_s: float, ego_x: float, ego_y: float, ego_yaw: float,
               measured: tuple[float, float, float], v_ref: float, view_yaw_rad: float = 0.0) -> TrackedPose:
        """The pose to use at `time_s`, given the PoseCNN's ego-frame pose and the target's speed.

        view_yaw_rad: where the policy crop looks (ego frame, + left; `controller.policy.gaze_max_deg`):
        the field of view is ±fov about it."""
        mx, my, myaw = (float(v) for v in measured)
        if self._straight is None or self._time_s is None or time_s < self._time_s:  # start, or a new episode
            self._headings.clear()
            self._points.clear()
            return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, float("nan"))
        dt = time_s - self._time_s
        step = max(float(v_ref), 0.0) * dt
        self._straight = _advance(self._straight, step, 0.0)
        if self.motion != "straight":
            self._turning = _advance(self._turning, step, self._turn(dt))
        candidates = {"straight": (self._straight,), "turning": (self._turning,),
                      "both": (self._straight, self._turning)}[self.motion]
        poses = [target_pose_in_ego(ego_x, ego_y, ego_yaw, *w) for w in candidates]
        in_view = [abs(float(wrap_angle(math.atan2(p[1], p[0]) - view_yaw_rad))) <= self.fov_rad for p in poses]
        ex, ey, eyaw = poses[-1]  # the prediction given: the turning one where there is one
        bearing = math.degrees(math.atan2(ey, ex))
        if all(math.isfinite(v) for v in (mx, my, myaw)):
            if any(v and math.hypot(mx - p[0], my - p[1]) <= self.gate_m for p, v in zip(poses, in_view)):
                return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, bearing)
            if in_view[-1]:
                if self._disagree_s + dt >= self.reacquire_s:
                    return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, bearing)
                self._disagree_s += dt
            elif self._coast_s + dt > self.max_coast_s:
                return self._keep(time_s, ego_x, ego_y, ego_yaw, mx, my, myaw, bearing)
        self._time_s = time_s
        self._coast_s += dt
        return TrackedPose(ex, ey, eyaw, False, self._coast_s, bearing, self._rate)

    def _turn(self, dt: float) -> float:
        """This step's turn of the turning prediction, within max_turn_rad of the last kept heading."""
        if self._rate == 0.0:
            return 0.0
        left = max(self.max_turn_rad - abs(self._turned), 0.0)
        turn = min(max(self._rate * dt, -left), left)
        self._turned += turn
        return turn

    def _keep(self, time_s, ego_x, ego_y, ego_yaw, x, y, yaw, bearing_deg) -> TrackedPose:
        if all(math.isfinite(v) for v in (x, y, yaw)):
            self._straight = self._turning = pose_in_world(ego_x, ego_y, ego_yaw, x, y, yaw)
            # as validated (heading_rule.txt): with a fit, the yaw slope's headings are not kept
            fit = self._motion(time_s, *self._straight[:2]) if self.heading == "motion" else None
            if fit is not None:  # heading and turn rate from the kept positions' path
                self._straight = self._turning = (self._straight[0], self._straight[1], fit[0])
                self._rate = fit[1] if self.motion != "straight" else 0.0
            elif self.motion != "straight":
                self._rate = self._turn_rate(time_s, self._straight[2])
        self._time_s = time_s if self._straight is not None else None
        self._coast_s = self._disagree_s = 0.0
        self._turned = 0.0
        return TrackedPose(x, y, yaw, True, 0.0, bearing_deg, self._rate)

    def _windowed(self, d: deque, item: tuple, min_len: int) -> bool:
        """Append `item` (time first) and drop what is older than turn_window_s; True when at least
        `min_len` remain over at least half a window."""
        d.append(item)
        while d and d[0][0] < item[0] - self.turn_window_s - 1e-9:
            d.popleft()
        return len(d) >= min_len and d[-1][0] - d[0][0] >= 0.5 * self.turn_window_s - 1e-9

    def _turn_rate(self, time_s: float, world_yaw: float) -> float:
        """Least-squares slope of the kept headings over the last turn_window_s (0 with under 3 poses
        or under half a window of them)."""
        h = self._headings
        if not self._windowed(h, (time_s, world_yaw), 3):
            return 0.0
        t = np.array([p[0] for p in h])
        yaw = np.unwrap(np.array([p[1] for p in h]))
        t -= t.mean()
        return float(np.dot(t, yaw - yaw.mean()) / np.dot(t, t))

    def _motion(self, time_s: float, wx: float, wy: float) -> Optional[tuple[float, float]]:
        """(heading, turn rate) at time_s of a quadratic least-squares fit to the kept world positions over
        the last turn_window_s; None with under 4 poses, under half a window of them, or under 1 m/s."""
        p = self._points
        if not self._windowed(p, (time_s, wx, wy), 4):
            return None
        a = np.array(p)
        tau = a[:, 0] - time_s
        (ax, vx, _), (ay, vy, _) = np.polyfit(tau, a[:, 1:], 2).T
        speed2 = vx * vx + vy * vy
        if speed2 < 1.0:
            return None
        return float(math.atan2(vy, vx)), float(2.0 * (vx * ay - vy * ax) / speed2)


def _advance(world: tuple[float, float, float], step: float, turn: float) -> tuple[float, float, float]:
    """A world pose moved `step` metres along its heading while that turns by `turn` (along the chord of
    the arc, exact for turn 0)."""
    x, y, yaw = world
    heading = yaw + 0.5 * turn
    return x + step * math.cos(heading), y + step * math.sin(heading), yaw + turn
