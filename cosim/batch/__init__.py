"""Batch evaluation: suites of episodes on worker processes (local pool or Ray), resumable, with a report.

    from cosim.batch import load_suite, run_suite
    result = run_suite(load_suite("suites/smoke.yaml"), "runs/batch/smoke", workers=2)
    print(result.n_failed, result.table_csv)

Formats, backends and resume semantics: docs/batch.md.
"""

from __future__ import annotations

import json
import os
import platform
import tempfile
import time
from pathlib import Path

from .driver import BatchResult, default_out_dir, finalize, run_suite
from .suite import EpisodeSpec, Suite, episode_id, load_suite, suite_from_dict

__all__ = ["BatchResult", "EpisodeSpec", "Suite", "bench_batch", "default_out_dir", "episode_id", "finalize",
           "load_suite", "run_batch_cli", "run_suite", "suite_from_dict"]

# The fixed suite of `cosim bench batch`: 8 short MPC episodes on the roundabout, one per seed.
BENCH_SUITE = {
    "name": "bench-batch",
    "base": {"name": "bench-batch", "network": "roundabout", "duration_s": 25.0, "step_s": 0.1},
    "matrix": {"seed": list(range(8))},
    "timeout_s": 600,
    "recycle_after": 20,
}


def run_batch_cli(args) -> int:
    """`cosim batch SUITE --workers N [--backend local|ray] [--ray-address A] [--out DIR] [--no-progress]`.

    Prints one JSON line; exit 0 if every episode succeeded, 1 if any failed (bad input raises: exit 2).
    """
    suite = load_suite(args.suite, max_episodes=getattr(args, "max_episodes", None))
    result = run_suite(suite, args.out, workers=args.workers, backend=args.backend,
                       ray_address=args.ray_address, progress=not args.no_progress, announce=True)
    print(json.dumps({"suite": suite.name, "episodes": result.n_episodes, "failed": result.n_failed,
                      "run": result.n_run, "skipped": result.n_skipped, "wall_s": result.wall_s,
                      "episodes_wall_s": result.episodes_wall_s,
                      "out": str(result.out_dir), "report": str(result.report_html)}))
    return 0 if result.ok else 1


def bench_batch(episodes: int = 8, duration_s: float = 25.0, worker_counts: tuple[int, ...] = (1, 2),
                repeats: int = 2) -> dict:
    """Episodes per minute of a fixed suite with 1 and 2 workers, and the speedup.

    Throughput counts the episode phase (workers forked, episodes run; not the final table and
    report). The fork server that preloads the heavy modules starts once per batch process, before
    any timing (`server_start_s`). The worker counts alternate `repeats` times and each keeps its
    fastest run, the one least disturbed by other jobs. `cpu_s_*` is the workers' CPU time and
    `cores_used_*` = cpu / wall; `machine_parallel_speedup` is what two pure-CPU loops get at once
    (measured before and after): on a machine shared with other jobs, or with hypervisor steal, it is
    below 2, and no worker pool can beat it.
    """
    import pandas as pd

    from .local_pool import worker_context
    from .report import write_report  # noqa: F401  (the driver's own imports, outside the timings)
    from .worker import cpu_burn

    data = json.loads(json.dumps(BENCH_SUITE))
    data["matrix"]["seed"] = list(range(episodes))
    data["base"]["duration_s"] = float(duration_s)
    suite = suite_from_dict(data, source="<bench-batch>")
    out: dict = {"bench": "batch", "network": "roundabout", "episodes": episodes, "sim_s_per_episode": duration_s,
                 "repeats": repeats, "cpu_count": os.cpu_count(), "load_avg_1min": round(os.getloadavg()[0], 2),
                 "machine": platform.machine(), "python": platform.python_version()}
    t0 = time.perf_counter()
    warm = worker_context().Process(target=cpu_burn, args=(1,))  # the first fork waits for the preload
    warm.start()
    warm.join()
    out["server_start_s"] = round(time.perf_counter() - t0, 2)
    calibration = [machine_parallel_speedup(max(worker_counts))]
    best: dict[int, tuple] = {}
    tables = {}
    with tempfile.TemporaryDirectory(prefix="cosim-bench-batch-") as tmp:
        for rep in range(repeats):
            for n in worker_counts:
                result = run_suite(suite, Path(tmp) / f"w{n}-{rep}", workers=n)
                table = pd.read_parquet(result.table_parquet)
                wall, cpu = result.episodes_wall_s, float(table["cpu_s"].sum())
                out.setdefault(f"walls_s_{n}w", []).append(round(wall, 2))
                if n not in best or wall < best[n][0]:
                    best[n] = (wall, cpu, result.n_failed)
                tables.setdefault(n, _comparable(table))
    calibration.append(machine_parallel_speedup(max(worker_counts)))
    for n, (wall, cpu, failed) in best.items():
        out[f"wall_s_{n}w"] = round(wall, 2)
        out[f"episodes_per_min_{n}w"] = round(episodes / wall * 60.0, 2)
        out[f"cpu_s_{n}w"] = round(cpu, 2)
        out[f"cores_used_{n}w"] = round(cpu / wall, 2)
        out[f"failed_{n}w"] = failed
    if len(worker_counts) >= 2:
        a, b = worker_counts[0], worker_counts[1]
        out["speedup"] = round(out[f"wall_s_{a}w"] / out[f"wall_s_{b}w"], 3)
        out["identical_metrics"] = all(t == tables[a] for t in tables.values())
        out["machine_parallel_speedup"] = calibration
    return out


def machine_parallel_speedup(processes: int = 2, n: int = 15_000_000) -> float:
    """What the machine gives right now: throughput of `processes` pure-CPU loops at once vs one alone.

    About 2.0 on two idle cores; less where the cores are shared (other jobs, hypervisor steal), and
    then no worker pool can do better. Warm spawned processes, so start-up is not measured.
    """
    import multiprocessing

    from .worker import cpu_burn

    with multiprocessing.get_context("spawn").Pool(processes) as pool:
        pool.map(cpu_burn, [1000] * processes)  # start the processes
        t0 = time.perf_counter()
        pool.map(cpu_burn, [n])
        alone = time.perf_counter() - t0
        t0 = time.perf_counter()
        pool.map(cpu_burn, [n] * processes, chunksize=1)
        together = time.perf_counter() - t0
    return round(processes * alone / together, 3)


def _comparable(table) -> list:
    """The table's metric columns (everything but timings and bookkeeping), for determinism checks."""
    drop = [c for c in table.columns if c in ("wall_s", "cpu_s", "attempt") or "time" in c or c.endswith("_ms")]
    return table.drop(columns=drop).astype(str).values.tolist()
