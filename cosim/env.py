"""The Gymnasium environment over `cosim.Episode`: `cosim/Pursuit-v0` (registered on import).

    import gymnasium, cosim.env
    env = gymnasium.make("cosim/Pursuit-v0", scenario="scenarios/roundabout.yaml", observation="state",
                         seed=3, target__speed_factor=0.5)      # any scenario key; "__" for "."

libsumo runs one simulation per process: a second env in the same process fails at its first reset
while another one's simulation runs;
use `gymnasium.make_vec(..., vectorization_mode="async")` (one process per env). docs/env.md has
the spaces, the reward and the termination rules.
"""

from __future__ import annotations

import math
import weakref
from pathlib import Path
from typing import Any, Optional

import gymnasium
import numpy as np
from gymnasium import spaces

from .ego import Control
from .errors import UserError
from .geometry import wrap_angle
from .scenario import Scenario, load_scenario

ENV_ID = "cosim/Pursuit-v0"
OBSERVATIONS = ("state", "image", "both")
_live: Optional[weakref.ref] = None

# reward (docs/env.md)
REFERENCE_SCALE_M = 10.0  # tracking reward falls linearly to 0 at this distance from the MPC's reference point
COLLISION_PENALTY = 10.0
LANE_INVASION_PENALTY = 1.0
LOST_PENALTY = 10.0


class PursuitEnv(gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str | Path | Scenario = "scenarios/roundabout.yaml", observation: str = "state",
                 render_mode: Optional[str] = None, overrides: Optional[dict] = None, **kwargs: Any):
        if observation not in OBSERVATIONS:
            raise UserError(f"observation: expected one of {', '.join(OBSERVATIONS)}, got {observation!r}")
        if render_mode not in (None, "rgb_array"):
            raise UserError(f"render_mode: only 'rgb_array' is supported, got {render_mode!r}")
        sets = {**(overrides or {}), **{k.replace("__", "."): v for k, v in kwargs.items()}}
        if isinstance(scenario, Scenario):
            from .scenario import apply_overrides, scenario_from_dict

            base = scenario.to_dict()
            base = apply_overrides(base, sets)
            scenario = scenario_from_dict(base, source=scenario.source or "<scenario>")
        else:
            scenario = load_scenario(scenario, sets)
        self.observation_kind = observation
        self.render_mode = render_mode
        self.scenario = self._with_cameras(scenario)
        self._episode = None
        self._closed = False
        self._next_seed = self.scenario.seed
        self._last_obs = None

        from .ego import make_model

        model = make_model(self.scenario.ego.model, self.scenario.ego.params)
        lo, hi = model.throttle_bounds
        s_lo, s_hi = model.steer_bounds
        self.action_space = spaces.Box(low=np.array([lo, s_lo], np.float32), high=np.array([hi, s_hi], np.float32),
                                       dtype=np.float32)
        state = spaces.Box(low=np.array([-np.inf, -np.inf, -math.pi, 0.0, 0.0], np.float32),
                           high=np.array([np.inf, np.inf, math.pi, np.inf, np.inf], np.float32), dtype=np.float32)
        cam = self.scenario.sensors.camera
        image = spaces.Box(0, 255, (cam.policy_height_px, cam.policy_width_px, 3), np.uint8)
        speeds = spaces.Box(0.0, np.inf, (2,), np.float32)
        if observation == "state":
            self.observation_space = state
        elif observation == "image":
            self.observation_space = spaces.Dict({"image": image, "speeds": speeds})
        else:
            self.observation_space = spaces.Dict({"image": image, "speeds": speeds, "state": state})
        mpc = self.scenario.controller.mpc
        self._gap_length_m = mpc.safe_distance_length_m or model.length_m
        self._gain = mpc.safe_distance_gain_per_mps
        self._blend = mpc.heading_blend

    def _with_cameras(self, scenario: Scenario) -> Scenario:
        from dataclasses import replace

        views = []
        if self.observation_kind in ("image", "both"):
            views.append("policy")
        if self.render_mode == "rgb_array":
            views.append("main")
        camera = scenario.sensors.camera
        if not views:
            return replace(scenario, sensors=scenario.sensors.with_section("camera", replace(camera, enabled=False)),
                           output=replace(scenario.output, video=False))
        return replace(scenario, sensors=scenario.sensors.with_section(
            "camera", replace(camera, enabled=True, views=tuple(views))), output=replace(scenario.output, video=False))

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        from .episode import Episode

        if self._closed:
            raise UserError(f"{ENV_ID}: this env is closed")
        global _live
        other = _live() if _live is not None else None
        if other is not None and other is not self and other._holds_sumo():
            raise UserError(f"{ENV_ID}: libsumo runs one simulation per process and another cosim env holds it; "
                            "use gymnasium.make_vec(..., vectorization_mode='async') for several envs")
        _live = weakref.ref(self)
        if seed is not None:
            self._next_seed = int(seed)
        if self._episode is None:
            self._episode = Episode(self.scenario)
        obs = self._episode.reset(seed=self._next_seed)
        self._next_seed += 1  # a reset without a seed continues with the next one: deterministic too
        self._last_obs = self._observation(obs)
        return self._last_obs, {"seed": self._episode.scenario.seed, "status": self._episode.status}

    def step(self, action):
        ep = self._episode
        if ep is None:
            raise UserError(f"{ENV_ID}: call reset() before step()")
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(2), self.action_space.low, self.action_space.high)
        world_before = ep.world
        result = ep.step(Control(float(a[0]), float(a[1])))
        info = {k: v for k, v in result.info.items()}
        row = result.info
        reward = self._tracking_reward(world_before, row)
        collided = bool(row["collision"])
        reward -= COLLISION_PENALTY * collided + LANE_INVASION_PENALTY * bool(row["lane_invasion"])
        lost = result.status == "lost"
        if lost:
            reward -= LOST_PENALTY
        terminated = collided or lost
        truncated = result.done and not lost
        if result.observation is not None:
            self._last_obs = self._observation(result.observation)
        if terminated or truncated:
            info["episode_metrics"] = self._metrics(ep)
            info["status"] = "collision" if collided and not result.done else result.status
        return self._last_obs, float(reward), terminated, truncated, info

    def _holds_sumo(self) -> bool:
        return self._episode is not None and self._episode._traffic is not None

    def render(self):
        if self.render_mode != "rgb_array" or self._episode is None:
            return None
        data = getattr(self._episode, "sensor_data", {}) or {}
        return data.get("main")

    def close(self):
        if self._episode is not None:
            self._episode.close()
            self._episode = None
        self._closed = True

    # ------------------------------------------------------------------ helpers
    def _observation(self, obs):
        ego, target = obs.ego, obs.target_estimate
        if target is None:
            state = np.zeros(5, np.float32)
        else:
            c, s = math.cos(ego.yaw), math.sin(ego.yaw)
            dx, dy = target.x - ego.x, target.y - ego.y
            state = np.array([c * dx + s * dy, -s * dx + c * dy, wrap_angle(target.yaw - ego.yaw),
                              max(0.0, target.v), max(0.0, ego.v)], np.float32)
        if self.observation_kind == "state":
            return state
        out = {"image": np.ascontiguousarray(obs.images["policy"]), "speeds": state[3:5].copy()}
        if self.observation_kind == "both":
            out["state"] = state
        return out

    def _tracking_reward(self, world, row) -> float:
        """1 at the MPC's reference point (d_safe behind the target, along the mean heading), 0 at 10 m."""
        t = world.target
        d_safe = self._gap_length_m * (1.0 + self._gain * t.v)
        hx = self._blend * (math.cos(row["ego_yaw"]) + math.cos(t.yaw))
        hy = self._blend * (math.sin(row["ego_yaw"]) + math.sin(t.yaw))
        ref_x, ref_y = t.x - d_safe * hx, t.y - d_safe * hy
        error = math.hypot(row["ego_x"] - ref_x, row["ego_y"] - ref_y)
        return max(0.0, 1.0 - error / REFERENCE_SCALE_M)

    @staticmethod
    def _metrics(ep) -> dict:
        s = ep.summary()
        keys = ("route_completion", "route_completion_distance", "infraction_score", "mte", "cd", "collisions",
                "lane_invasions", "status", "frames")
        return {k: s[k] for k in keys if k in s}


def register() -> None:
    if ENV_ID not in gymnasium.envs.registry:
        gymnasium.register(id=ENV_ID, entry_point="cosim.env:PursuitEnv", disable_env_checker=False)


register()
