"""`cosim bench …`: benchmarks that print one JSON line. Medians, since these machines are noisy."""

from __future__ import annotations

import platform
import tempfile
from pathlib import Path

import numpy as np


def _bench_scenario(network: str, steps: int, seed: int = 0):
    from .scenario import scenario_from_dict

    return scenario_from_dict({"name": f"bench-{network.replace(':', '_')}", "network": network, "seed": seed,
                               "duration_s": steps * 0.1, "step_s": 0.1})


def bench_mpc(steps: int = 300, network: str = "roundabout", slsqp_steps: int = 200, **_) -> dict:
    """Median ms per MPC step (whole solve() incl. cvxpy) and median Clarabel time over a real episode,
    beside the released SLSQP formulation solved on the same states."""
    from .loop import run_episode
    from .networks import resolve_network

    from .controllers.slsqp import SLSQPController
    from .ego import EgoState

    if steps < 200:
        steps = 200
    scenario = _bench_scenario(network, steps)
    resolve_network(network)
    # The released SLSQP formulation, timed on the very same states (its controls are not applied).
    reference = SLSQPController(scenario.ego.paper, scenario.controller.mpc, scenario.step_s)
    slsqp_ms = []

    def time_reference(world, _images):
        if world.target is not None and len(slsqp_ms) < slsqp_steps:
            ego = EgoState(world.ego.x, world.ego.y, world.ego.yaw, world.ego.v)
            slsqp_ms.append(reference.solve(ego, world.target).solve_time_s * 1e3)

    with tempfile.TemporaryDirectory() as tmp:
        result = run_episode(scenario, Path(tmp), progress=False, collect_solve_times=True,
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
    from render.bench import bench_render as _bench

    return _bench(n_frames=steps) if not network or network == "roundabout" else _bench(networks=(network,), n_frames=steps)


def bench_batch(steps: int = 0, network: str = "", **_) -> dict:
    from .batch import bench_batch as _bench

    return _bench()
