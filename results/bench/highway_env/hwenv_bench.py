"""Steps/s benchmark of highway-env roundabout-v0 (no learning, fixed action sequence).

Run with: SDL_VIDEODRIVER=offscreen /tmp/hwenv/bin/python /tmp/hwenv_bench.py

NOTE: do NOT use SDL_VIDEODRIVER=dummy with highway-env 1.12.x: EnvViewer sets
enabled=False when it sees "dummy", display() then returns early and the
GrayscaleObservation is an all-zero image (rendering cost silently skipped).
SDL's "offscreen" driver (pygame-ce's automatic fallback on a headless box) renders.
"""
import copy
import json
import os
import platform
import statistics
import sys
import time
import warnings
from importlib.metadata import version

if os.environ.get("SDL_VIDEODRIVER") in (None, "", "dummy"):
    os.environ["SDL_VIDEODRIVER"] = "offscreen"
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
warnings.filterwarnings("ignore")

import gymnasium as gym  # noqa: E402
import highway_env  # noqa: E402,F401  (registers the envs)
import numpy as np  # noqa: E402
import pygame  # noqa: E402

ENV_ID = "roundabout-v0"
WARMUP_S = 3.0
MEASURE_S = 20.0
REPEATS = 3
SEED_BASE = 12345

# Fixed action sequence: DiscreteMetaAction indices
# 0 LANE_LEFT, 1 IDLE, 2 LANE_RIGHT, 3 FASTER, 4 SLOWER.
# Generated once from a fixed seed, then cycled over (never depends on observations).
ACTIONS = np.random.default_rng(0).choice(5, size=997, p=[0.1, 0.4, 0.1, 0.25, 0.15]).tolist()

GRAY_OBS = {
    "type": "GrayscaleObservation",
    "observation_shape": (128, 128),
    "stack_size": 1,
    "weights": [0.2989, 0.5870, 0.1140],
    "scaling": 1.75,
}

CASES = {
    "a_kinematics_sim10_pol10": {
        "simulation_frequency": 10,
        "policy_frequency": 10,
        "offscreen_rendering": True,
    },
    "a_context_kinematics_default_sim15_pol1": {},
    "b_grayscale128_sim10_pol10": {
        "simulation_frequency": 10,
        "policy_frequency": 10,
        "offscreen_rendering": True,
        "observation": GRAY_OBS,
    },
}


def run_for(env, seconds, state):
    """Step env for `seconds` of wall time; resets (counted in) when an episode ends."""
    steps = resets = crashes = 0
    c0 = time.process_time()
    la0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    deadline = t0 + seconds
    while True:
        a = ACTIONS[state["i"] % len(ACTIONS)]
        state["i"] += 1
        obs, rew, term, trunc, info = env.step(a)
        steps += 1
        if term or trunc:
            crashes += int(bool(info.get("crashed", False)))
            state["ep"] += 1
            env.reset(seed=SEED_BASE + state["ep"])
            resets += 1
        if (steps & 15) == 0 and time.perf_counter() >= deadline:
            break
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    return {
        "steps": steps,
        "wall_s": round(wall, 4),
        "steps_per_s": round(steps / wall, 2),
        "episodes_ended": resets,
        "crashes": crashes,
        "mean_steps_per_episode": round(steps / resets, 1) if resets else None,
        "process_cpu_s_over_wall_s": round(cpu / wall, 3),
        "steps_per_cpu_s": round(steps / cpu, 2),
        "loadavg1_before_after": [la0, os.getloadavg()[0]],
    }


def bench(name, overrides):
    env = gym.make(ENV_ID, config=copy.deepcopy(overrides))
    cfg = env.unwrapped.config
    env.reset(seed=SEED_BASE)
    obs_space = env.observation_space
    state = {"i": 0, "ep": 0}
    # sanity: observation content
    obs, *_ = env.step(1)
    obs_info = {
        "shape": list(np.asarray(obs).shape),
        "dtype": str(np.asarray(obs).dtype),
        "min": float(np.min(obs)),
        "max": float(np.max(obs)),
        "mean": round(float(np.mean(obs)), 3),
    }
    ot = env.unwrapped.observation_type
    if hasattr(ot, "viewer"):
        obs_info["viewer_enabled"] = bool(ot.viewer.enabled)
        obs_info["n_unique_values"] = int(len(np.unique(obs)))
        assert ot.viewer.enabled and np.max(obs) > 0, "image observation is blank"
    warm = run_for(env, WARMUP_S, state)
    reps = [run_for(env, MEASURE_S, state) for _ in range(REPEATS)]
    sps = [r["steps_per_s"] for r in reps]
    sim_f, pol_f = cfg["simulation_frequency"], cfg["policy_frequency"]
    med = statistics.median(sps)
    res = {
        "env_id": ENV_ID,
        "config_overrides": overrides,
        "effective_config": json.loads(json.dumps(cfg, default=str)),
        "action_space": str(env.action_space),
        "observation_space": str(obs_space),
        "first_obs": obs_info,
        "physics_steps_per_env_step": int(sim_f // pol_f),
        "sim_seconds_per_env_step": 1.0 / pol_f,
        "warmup": warm,
        "repeats": reps,
        "median_steps_per_s": med,
        "median_steps_per_cpu_s": statistics.median(r["steps_per_cpu_s"] for r in reps),
        "min_process_cpu_over_wall": min(r["process_cpu_s_over_wall_s"] for r in reps),
        "median_physics_steps_per_s": round(med * int(sim_f // pol_f), 2),
        "median_sim_seconds_per_wall_second": round(med / pol_f, 2),
    }
    env.close()
    print(f"{name}: steps/s per repeat {sps} -> median {med}", flush=True)
    return res


def main():
    out = {
        "versions": {
            "highway-env": version("highway-env"),
            "gymnasium": version("gymnasium"),
            "pygame": pygame.version.ver,
            "pygame_distribution": "pygame-ce " + version("pygame-ce"),
            "numpy": np.__version__,
            "python": sys.version.split()[0],
        },
        "machine": {
            "platform": platform.platform(),
            "processor": platform.processor(),
            "cpu_count": os.cpu_count(),
            "gpu": None,
        },
        "method": {
            "action_type": "DiscreteMetaAction (default; ContinuousAction raises ValueError in "
            "roundabout _rewards: `action in [0, 2]` on an ndarray)",
            "action_sequence": "fixed: np.random.default_rng(0).choice(5, size=997, "
            "p=[0.1,0.4,0.1,0.25,0.15]) cycled; independent of observations",
            "reset": f"env.reset(seed={SEED_BASE}+episode_index) on terminated or truncated; "
            "reset time counted in the timed loop",
            "warmup_s": WARMUP_S,
            "measure_s_per_repeat": MEASURE_S,
            "repeats": REPEATS,
            "statistic": "median of the per-repeat steps/s",
            "SDL_VIDEODRIVER": os.environ.get("SDL_VIDEODRIVER"),
            "SDL_VIDEODRIVER_note": "dummy disables highway-env rendering (blank image obs); offscreen used",
            "pygame_display_driver": None,
            "setup": "single process, single env, no vectorisation",
        },
        "loadavg_at_start": os.getloadavg(),
        "results": {},
    }
    for name, ov in CASES.items():
        out["results"][name] = bench(name, ov)
        if pygame.display.get_init():
            out["method"]["pygame_display_driver"] = pygame.display.get_driver()
    out["loadavg_at_end"] = os.getloadavg()
    with open("/tmp/hwenv_bench.json", "w") as f:
        json.dump(out, f, indent=2)
    print("wrote /tmp/hwenv_bench.json")


if __name__ == "__main__":
    main()
