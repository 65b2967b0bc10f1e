"""run_suite: decide what is left to run, run it on a backend, record each outcome, write table and report.

Output folder:
    suite.yaml                the suite as read (for the record)
    episodes/<id>/            one folder per episode (cosim.runner.run: complete or absent)
    results/<id>.json         one-line record per episode (temp+rename), the source of truth for resume
    results.csv, results.parquet, report.md, report.html, figures/*.png   rebuilt from the records
"""

from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import yaml

from ..errors import UserError
from .results import OK, build_table, is_finished, make_record, read_records, write_record, write_table
from .suite import Suite
from .worker import EpisodeTask

BACKENDS = ("local", "ray")


@dataclass(frozen=True)
class BatchResult:
    out_dir: Path
    n_episodes: int
    n_skipped: int  # finished in an earlier run with the same configuration
    n_run: int
    n_failed: int  # of all episodes, after this run
    wall_s: float  # the whole call, table and report included
    episodes_wall_s: float  # from starting the workers to the last outcome
    table_csv: Path
    table_parquet: Path
    report_md: Path
    report_html: Path

    @property
    def ok(self) -> bool:
        return self.n_failed == 0


def default_out_dir(suite: Suite) -> Path:
    return Path("runs") / "batch" / suite.name


def run_suite(suite: Suite, out_dir: Optional[str | Path] = None, workers: int = 1, backend: str = "local",
              ray_address: Optional[str] = None, progress: bool = False, kind: str = "batch",
              announce: bool = False) -> BatchResult:
    """Run every episode not already finished (failed ones run again); see docs/batch.md.

    The output folder follows cosim.outputs: new, empty, or an earlier `kind` output of cosim's
    (`kind` is 'batch', or 'collect' for a dataset folder); anything else is refused."""
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise UserError(f"--workers must be an integer >= 1, got {workers!r}")
    if backend not in BACKENDS:
        raise UserError(f"--backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if backend == "ray":
        from .ray_backend import connect_timeout_s, import_ray, wait_for_address

        import_ray()  # fail with the install hint before anything is written
        if ray_address:
            wait_for_address(ray_address, connect_timeout_s())
    from ..outputs import open_folder

    out = open_folder(Path(out_dir) if out_dir is not None else default_out_dir(suite), kind)
    episodes_dir, results_dir = out / "episodes", out / "results"
    try:
        episodes_dir.mkdir(exist_ok=True)
        results_dir.mkdir(exist_ok=True)
    except OSError as exc:
        raise UserError(f"{out}: cannot write the batch folder ({exc.strerror})") from None
    lock = _lock(out)
    try:
        return _run_locked(suite, out, workers, backend, ray_address, progress, announce)
    finally:
        lock.close()


def _run_locked(suite: Suite, out: Path, workers: int, backend: str, ray_address: Optional[str],
                progress: bool, announce: bool = False) -> BatchResult:
    episodes_dir, results_dir = out / "episodes", out / "results"
    _remove_leftovers(out)
    _write_text(out / "suite.yaml", yaml.safe_dump(suite.raw, sort_keys=False))
    records = read_records(results_dir)
    todo = [spec for spec in suite.episodes if not is_finished(records.get(spec.episode_id), spec, episodes_dir)]
    by_id = {spec.episode_id: spec for spec in todo}
    tasks = [EpisodeTask(spec.episode_id, spec.scenario, str(episodes_dir / spec.episode_id)) for spec in todo]
    n_skipped = len(suite.episodes) - len(todo)
    if announce:  # before anything starts: how much there is (suite.DEFAULT_MAX_EPISODES bounds it)
        print(f"cosim batch: {suite.name}: {len(suite.episodes)} episodes, {n_skipped} done already, "
              f"{len(todo)} to run on {workers} {backend} worker{'s' if workers > 1 else ''}; {out}",
              file=sys.stderr, flush=True)

    bar = _progress(len(suite.episodes), n_skipped, suite.name, progress)
    failed_now = 0
    start = time.monotonic()

    def on_outcome(task: EpisodeTask, outcome: dict) -> None:
        nonlocal failed_now
        spec = by_id[task.episode_id]
        previous = records.get(spec.episode_id)
        attempt = (previous or {}).get("attempt", 0) + 1
        record = make_record(spec, outcome, backend, attempt)
        write_record(results_dir, record)
        records[spec.episode_id] = record
        if record["batch_status"] != OK:
            failed_now += 1
            bar.write(f"cosim batch: {spec.episode_id}: {record['batch_status']}: {record['error']}", file=sys.stderr)
        bar.set_postfix(failed=failed_now, refresh=False)
        bar.update(1)

    episodes_wall_s = 0.0
    try:
        if backend == "local":
            from .local_pool import run_local

            run_local(tasks, on_outcome, workers, suite.recycle_after, suite.timeout_s)
        else:
            from .ray_backend import run_ray

            run_ray(tasks, on_outcome, workers, suite.recycle_after, suite.timeout_s, ray_address)
        episodes_wall_s = time.monotonic() - start
    finally:
        bar.close()
        wall_s = time.monotonic() - start
        # Also after Ctrl-C: the table and report show what is done so far.
        paths = finalize(suite, out, run_info={"backend": backend, "workers": workers,
                                                "episodes run now": len(tasks), "skipped (already done)": n_skipped,
                                                "wall time of this run": f"{wall_s:.1f} s"})
    csv_path, parquet_path, md_path, html_path = paths
    records = read_records(results_dir)
    n_failed = sum(1 for spec in suite.episodes if (records.get(spec.episode_id) or {}).get("batch_status") != OK)
    return BatchResult(out, len(suite.episodes), n_skipped, len(tasks), n_failed,
                       round(time.monotonic() - start, 3), round(episodes_wall_s, 3),
                       csv_path, parquet_path, md_path, html_path)


def finalize(suite: Suite, out_dir: Path, run_info: Optional[dict] = None):
    """Rebuild results.csv/.parquet and report.md/.html from the records on disk."""
    from .report import write_report

    records = read_records(out_dir / "results")
    table = build_table(suite, records)
    csv_path, parquet_path = write_table(table, out_dir)
    report = write_report(suite, table, records, out_dir, run_info)
    return csv_path, parquet_path, report.markdown, report.html


def _remove_leftovers(out: Path) -> None:
    """Temporary files and folders of an earlier, killed run (we hold the lock: no one else writes here)."""
    import shutil

    for folder in (out / "episodes", out / "results", out):
        for stale in folder.glob(".*.tmp-*"):
            if stale.is_dir():
                shutil.rmtree(stale, ignore_errors=True)
            else:
                stale.unlink(missing_ok=True)
        for stale in folder.glob(".*.old-*"):  # the atomic directory's replaced version
            shutil.rmtree(stale, ignore_errors=True)


def _lock(out: Path):
    """One batch per output folder at a time; the kernel drops the lock if the batch dies (kill -9)."""
    import fcntl

    handle = open(out / ".lock", "w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.close()
        raise UserError(f"{out}: another cosim batch is running on this output folder") from None
    return handle


def _progress(total: int, initial: int, name: str, enabled: bool):
    from ..progress import Progress  # a bar on a terminal, a line every few seconds otherwise

    return Progress(total, name, "episodes", enabled=enabled, initial=initial, stream=sys.stderr)


def _write_text(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(text)
    os.replace(tmp, path)
