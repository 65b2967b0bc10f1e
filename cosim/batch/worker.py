"""What runs inside a worker process (local pool or Ray): one episode in, one outcome dict out.

Import-light on purpose: the heavy modules (libsumo, cvxpy, numpy's BLAS) load in `run_task`, after
the thread-count variables are set, so that two workers on two cores do not oversubscribe them.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
import traceback
from dataclasses import dataclass

THREAD_ENV = {name: "1" for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                                      "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "RAYON_NUM_THREADS")}

# Test hook (documented in docs/batch.md): JSON {"<episode-id substring>": "segv"|"abort"|"exit"|"raise"|"hang"}.
# A matching episode makes its worker fail that way before the episode starts, so tests can check that
# a worker dying for real (SIGSEGV, os._exit) is recorded and the batch goes on. Unset in normal use.
FAULT_ENV = "COSIM_BATCH_FAULTS"


@dataclass(frozen=True)
class EpisodeTask:
    episode_id: str
    scenario: object  # cosim.scenario.Scenario (kept untyped so this module imports nothing heavy)
    out_dir: str  # the episode's own folder, written atomically by cosim.runner.run


def set_thread_env() -> None:
    os.environ.update(THREAD_ENV)


def run_task(task: EpisodeTask) -> dict:
    """Run one episode; never raises for an episode's own failure (the outcome says `error`)."""
    set_thread_env()
    start, cpu_start = time.perf_counter(), time.process_time()
    outcome = {"episode_id": task.episode_id, "worker_pid": os.getpid()}
    try:
        _inject_fault(task.episode_id)
        from ..runner import run

        result = run(task.scenario, task.out_dir, progress=False)
        # Plain JSON types only, so the outcome crosses a pipe or Ray unchanged.
        summary = json.loads(json.dumps(result.summary, default=_json_default))
        outcome.update(batch_status="ok", error=None, summary=summary)
    except Exception as exc:  # the episode's failure, recorded; the worker lives on
        tb = traceback.extract_tb(exc.__traceback__)
        where = f" (at {tb[-1].filename.rsplit('/', 1)[-1]}:{tb[-1].lineno})" if tb else ""
        outcome.update(batch_status="error", error=f"{type(exc).__name__}: {exc}{where}", summary=None,
                       traceback="".join(traceback.format_exception(exc))[-4000:])
    outcome["wall_s"] = round(time.perf_counter() - start, 3)
    outcome["cpu_s"] = round(time.process_time() - cpu_start, 3)
    return outcome


def worker_loop(conn, environ: dict | None = None, driver_pid: int | None = None) -> None:
    """Local-pool worker: receive tasks on `conn` until None or EOF.

    `environ` is the driver's environment when it started this worker (a worker forked from the fork
    server would otherwise see the server's, from whenever that started). Per task it sends
    ("started", id) and then ("done", outcome), so the driver's timeout counts the episode itself, not
    this process's start-up imports.
    """
    if environ is not None:
        os.environ.clear()
        os.environ.update(environ)
    set_thread_env()
    _die_with_parent()
    if driver_pid is not None:
        _exit_when_gone(driver_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the driver's to handle
    preload()
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return
        if task is None:
            return
        conn.send(("started", task.episode_id))
        conn.send(("done", run_task(task)))


def preload() -> None:
    """Import the heavy modules once per worker, before its first episode's clock starts.

    Most of them are imported lazily where first used (cvxpy alone takes seconds), which would
    otherwise be charged to the first episode's timeout.
    """
    import importlib

    for name in ("cosim.runner", "cosim.plots", "cosim.controllers.mpc", "cvxpy", "clarabel", "libsumo",
                 "shapely", "scipy.optimize", "scipy.spatial", "PIL.Image"):
        try:
            importlib.import_module(name)
        except Exception:
            pass  # the episode itself will raise and be recorded
    try:
        import matplotlib

        matplotlib.use("Agg")  # this process is ours: no display, as cosim.plots would set anyway
        import matplotlib.pyplot  # noqa: F401
    except Exception:
        pass


def _die_with_parent() -> None:
    """Linux: the kernel kills this worker when the driver dies (e.g. kill -9), so none is orphaned."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        pr_set_pdeathsig = 1
        libc.prctl(pr_set_pdeathsig, signal.SIGKILL, 0, 0, 0)
    except OSError:
        return
    if os.getppid() == 1:  # the driver died before prctl took effect
        os._exit(1)


def _exit_when_gone(driver_pid: int) -> None:
    """Exit as soon as the driver dies (e.g. kill -9), even mid-episode.

    The worker's parent is the fork server, not the driver, and the fork server only exits once every
    worker has; without this a worker would finish its episode (minutes) for nobody.
    """
    import threading

    try:
        pidfd = os.pidfd_open(driver_pid)  # Linux >= 5.3: readable once that process has exited
    except (AttributeError, OSError):
        pidfd = None

    def watch() -> None:
        import select

        while True:
            if pidfd is not None:
                select.select([pidfd], [], [])
                os._exit(1)
            try:
                os.kill(driver_pid, 0)
            except ProcessLookupError:
                os._exit(1)
            except PermissionError:
                pass
            time.sleep(1.0)

    threading.Thread(target=watch, name="cosim-driver-watch", daemon=True).start()


def _inject_fault(episode_id: str) -> None:
    spec = os.environ.get(FAULT_ENV)
    if not spec:
        return
    for pattern, kind in json.loads(spec).items():
        if pattern in episode_id:
            if kind == "segv":
                os.kill(os.getpid(), signal.SIGSEGV)
            elif kind == "abort":
                os.abort()
            elif kind == "exit":
                os._exit(3)
            elif kind == "hang":
                time.sleep(1e6)
            elif kind == "raise":
                raise RuntimeError(f"injected fault for {episode_id}")


def _json_default(value):
    if hasattr(value, "item"):  # numpy scalars
        return value.item()
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def cpu_burn(n: int) -> float:
    """Pure-Python busy loop (no I/O, no libraries) for the bench's machine calibration; returns n's sum."""
    total = 0
    for i in range(n):
        total += i & 7
    return float(total)
