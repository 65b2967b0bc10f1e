"""`cosim bench …`: benchmarks that print one JSON line. Medians, since these machines are noisy."""

from __future__ import annotations

import platform
import tempfile
from pathlib import Path

import numpy as np


def _bench_scenario(network: str, steps: int, seed: int = 0, overrides=None):
    from .scenario import apply_overrides, scenario_from_dict

    data = {"name": f"bench-{str(network).replace(':', '_')}", "network": network, "seed": seed,
            "duration_s": steps * 0.1, "step_s": 0.1}
    return scenario_from_dict(apply_overrides(data, dict(overrides or {})), source="--set")


def bench_mpc(steps: int = 300, network: str = "roundabout", slsqp_steps: int = 200, overrides=None,
              progress: bool = False, **_) -> dict:
    """Median ms per MPC step (whole solve() incl. cvxpy) and median Clarabel time over a real episode,
    beside the released SLSQP formulation solved on the same states."""
    from .loop import run_episode
    from .networks import resolve_network

    from .controllers.slsqp import SLSQPController
    from .ego import EgoState

    if steps < 200:
        steps = 200
    scenario = _bench_scenario(network, steps, overrides=overrides)
    resolve_network(scenario.network)
    # The released SLSQP formulation, timed on the very same states (its controls are not applied).
    reference = SLSQPController(scenario.ego.paper, scenario.controller.mpc, scenario.step_s)
    slsqp_ms = []

    def time_reference(world, _images):
        if world.target is not None and len(slsqp_ms) < slsqp_steps:
            ego = EgoState(world.ego.x, world.ego.y, world.ego.yaw, world.ego.v)
            slsqp_ms.append(reference.solve(ego, world.target).solve_time_s * 1e3)

    with tempfile.TemporaryDirectory() as tmp:
        result = run_episode(scenario, Path(tmp), progress=progress, collect_solve_times=True,
                             frame_hook=time_reference if slsqp_steps else None)
    solve = np.asarray(result.timings["mpc_step_ms_all"])
    solver = np.asarray(result.timings["solver_ms_all"])
    return {
        "slsqp_released_ms_median": round(float(np.median(slsqp_ms)), 3) if slsqp_ms else None,
        "slsqp_steps": len(slsqp_ms),
        "bench": "mpc", "network": network, "steps": int(len(solve)),
        "mpc_step_ms_median": round(float(np.median(solve)), 3),
        "mpc_step_ms_p90": round(float(np.percentile(solve, 90)), 3),
        "solver_ms_median": round(float(np.median(solver)), 3),
        "episode_status": result.status, "mpc_failures": result.summary.get("mpc_failures"),
        "machine": platform.machine(), "python": platform.python_version(),
    }


def bench_render(steps: int = 60, network: str = "", **_) -> dict:
    from cosim.render.bench import bench_render as _bench

    return _bench(n_frames=steps) if not network or network == "roundabout" else _bench(networks=(network,), n_frames=steps)


def bench_batch(steps: int = 0, network: str = "", **_) -> dict:
    from .batch import bench_batch as _bench

    return _bench()


def bench_env(steps: int = 1000, network: str = "roundabout", repeats: int = 3, overrides=None,
              progress: bool = False, **_) -> dict:
    """Gymnasium env steps per second for `state` and `image` observations, replaying a fixed action
    sequence (the MPC's controls of the same seed, recorded first, untimed) so the episode runs its
    full length; resets are counted in. Also the share of step time by stage."""
    import time

    import gymnasium

    from . import env as _env  # noqa: F401  (registers cosim/Pursuit-v0)
    from .loop import run_episode

    scenario = _bench_scenario(network, steps, overrides=overrides)
    with tempfile.TemporaryDirectory() as tmp:
        log = run_episode(scenario, Path(tmp), progress=progress).log
    actions = np.stack([log["throttle"], log["steer"]], axis=1).astype(np.float32)
    out = {"bench": "env", "network": network, "steps_per_episode": int(len(actions)), "repeats": repeats,
           "machine": platform.machine(), "python": platform.python_version()}
    for kind in ("state", "image"):
        env = gymnasium.make("cosim/Pursuit-v0", scenario=scenario, observation=kind, disable_env_checker=True)
        rates, shares = [], []
        try:
            for _ in range(repeats):
                t0 = time.perf_counter()
                env.reset(seed=scenario.seed)
                n = 0
                for a in actions:
                    _, _, terminated, truncated, _ = env.step(a)
                    n += 1
                    if terminated or truncated:
                        break
                wall = time.perf_counter() - t0
                rates.append(n / wall)
                stages = dict(env.unwrapped._episode.stage_s)
                stages["other"] = max(0.0, wall - sum(stages.values()))
                shares.append({k: v / wall for k, v in stages.items()})
        finally:
            env.close()
        best = int(np.argsort(rates)[len(rates) // 2])
        out[f"{kind}_steps_per_s_median"] = round(float(np.median(rates)), 1)
        out[f"{kind}_steps_per_s_all"] = [round(r, 1) for r in rates]
        out[f"{kind}_stage_share"] = {k: round(v, 3) for k, v in shares[best].items()}
    return out


def bench_augment(steps: int = 7, network: str = "town", **_) -> dict:
    """Novel views per second: the depth warp and exact re-rendering (learning.augment)."""
    from .learning.augment import bench_augment as _bench

    return _bench(steps=steps, network=network)


def bench_policy(steps: int = 300, network: str = "", **_) -> dict:
    """CNN+MLP inference frames per second on one image (learning.policy), and the closed loop with the
    shipped policy (scenarios/policy_town.yaml): steps/s and the share of step time outside rendering
    and inference."""
    import time

    from .learning.policy import bench_policy_inference

    out = bench_policy_inference(frames=max(steps, 50))
    repo = Path(__file__).resolve().parents[1]
    scenario_path = repo / "scenarios" / "policy_town.yaml"
    from .scenario import load_scenario

    sets = [f"duration_s={max(steps, 50) * 0.1}"] + ([f"network={network}"] if network else [])
    scenario = load_scenario(scenario_path, sets)
    if not Path(scenario.controller.policy.pose).is_file():
        out["closed_loop"] = None  # the shipped model is not there
        return out
    from .episode import Episode
    from .loop import build_controllers

    with Episode(scenario) as ep:
        driver, _ = build_controllers(scenario, ep)
        driver.reset()
        obs = ep.reset()
        infer_s = 0.0
        t0 = time.perf_counter()
        while not ep.done:
            t = time.perf_counter()
            u = driver.act(obs)
            infer_s += time.perf_counter() - t
            r = ep.step(u, diagnostics=driver.info())
            obs = r.observation
        wall = time.perf_counter() - t0
        render_s = ep.stage_s["render"]
        n = ep.steps_logged
    out["closed_loop"] = {"network": scenario.network, "steps": n, "steps_per_s": round(n / wall, 1),
                          "render_share": round(render_s / wall, 3), "inference_share": round(infer_s / wall, 3),
                          "other_share": round(max(0.0, wall - render_s - infer_s) / wall, 3),
                          "policy_view": "main crop" if scenario.sensors.camera.policy_from_main else "direct"}
    return out


def bench_lidar(steps: int = 60, network: str = "town", **_) -> dict:
    """Median ms per 64 x 2048 LiDAR sweep (Embree) along real lanes, and the detector's ms (render.lidar)."""
    from .render.lidar import bench_lidar as _bench

    return _bench(network=network, n_sweeps=steps)


def bench_stereo(steps: int = 20, network: str = "town", **_) -> dict:
    """Median ms of OpenCV SGBM on one rendered 1200 x 352 stereo pair (render.stereo)."""
    from .render.stereo import bench_stereo as _bench

    return _bench(network=network, repeats=steps)
