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
import sys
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
    suite = load_suite(args.suite)
    result = run_suite(suite, args.out, workers=args.workers, backend=args.backend,
                       ray_address=args.ray_address, progress=not args.no_progress and sys.stderr.isatty())
    print(json.dumps({"suite": suite.name, "episodes": result.n_episodes, "failed": result.n_failed,
                      "run": result.n_run, "skipped": result.n_skipped, "wall_s": result.wall_s,
                      "out": str(result.out_dir), "report": str(result.report_html)}))
    return 0 if result.ok else 1


def bench_batch(episodes: int = 8, duration_s: float = 25.0, worker_counts: tuple[int, ...] = (1, 2)) -> dict:
    """Episodes per minute of the fixed suite with 1 and 2 workers (wall clock, worker start-up included)."""
    data = json.loads(json.dumps(BENCH_SUITE))
    data["matrix"]["seed"] = list(range(episodes))
    data["base"]["duration_s"] = float(duration_s)
    suite = suite_from_dict(data, source="<bench-batch>")
    out: dict = {"bench": "batch", "network": "roundabout", "episodes": episodes, "sim_s_per_episode": duration_s,
                 "cpu_count": os.cpu_count(), "machine": platform.machine(), "python": platform.python_version()}
    tables = {}
    with tempfile.TemporaryDirectory(prefix="cosim-bench-batch-") as tmp:
        for n in worker_counts:
            t0 = time.perf_counter()
            result = run_suite(suite, Path(tmp) / f"w{n}", workers=n)
            wall = time.perf_counter() - t0
            out[f"wall_s_{n}w"] = round(wall, 2)
            out[f"episodes_per_min_{n}w"] = round(episodes / wall * 60.0, 2)
            out[f"failed_{n}w"] = result.n_failed
            tables[n] = _comparable(result)
    if len(worker_counts) >= 2:
        a, b = worker_counts[0], worker_counts[1]
        out["speedup"] = round(out[f"wall_s_{a}w"] / out[f"wall_s_{b}w"], 3)
        out["identical_metrics"] = tables[a] == tables[b]
    return out


def _comparable(result: BatchResult) -> list:
    """The table's metric columns (everything but timings and bookkeeping), for determinism checks."""
    import pandas as pd

    table = pd.read_parquet(result.table_parquet)
    drop = [c for c in table.columns if c in ("wall_s", "attempt") or "time" in c or c.endswith("_ms")]
    return table.drop(columns=drop).astype(str).values.tolist()
