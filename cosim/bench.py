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


def bench_mpc(steps: int = 300, network: str = "roundabout", **_) -> dict:
    """Median ms per MPC step (whole solve() incl. cvxpy) and median Clarabel time over a real episode."""
    from .loop import run_episode
    from .networks import resolve_network

    if steps < 200:
        steps = 200
    scenario = _bench_scenario(network, steps)
    resolve_network(network)
    with tempfile.TemporaryDirectory() as tmp:
        result = run_episode(scenario, Path(tmp), progress=False, collect_solve_times=True)
    solve = np.asarray(result.timings["mpc_step_ms_all"])
    solver = np.asarray(result.timings["solver_ms_all"])
    return {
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
