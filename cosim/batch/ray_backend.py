"""The Ray backend: the same episode function as the local pool, as Ray tasks (optional extra cosim[ray]).

At most `workers` tasks are in flight, so an episode's timeout counts from about when it starts. Ray
worker processes run `recycle_after` tasks (max_calls) and are then replaced, like the local pool's.
"""

from __future__ import annotations

import os
import time
from collections import deque
from pathlib import Path
from typing import Iterable, Optional

from ..errors import DependencyMissing, UserError
from .local_pool import OnOutcome, patched_environ
from .worker import FAULT_ENV, THREAD_ENV, EpisodeTask, run_task

_POLL_S = 0.5
# How long `--ray-address` may take to answer before the batch gives up (exit 2, naming the address);
# the environment variable COSIM_RAY_CONNECT_TIMEOUT_S overrides it. docs/batch.md.
RAY_CONNECT_TIMEOUT_S = 30.0


def import_ray():
    try:
        import ray
    except ImportError:
        raise DependencyMissing("ray", "ray", "the ray backend") from None
    return ray


def run_ray(tasks: Iterable[EpisodeTask], on_outcome: OnOutcome, workers: int, recycle_after: int,
            timeout_s: float, address: Optional[str] = None) -> None:
    queue = deque(tasks)
    if not queue:
        return
    ray = import_ray()
    started_here = not ray.is_initialized()
    if started_here:
        _init(ray, address, workers)
    try:
        remote = ray.remote(num_cpus=1, max_calls=recycle_after, max_retries=0)(run_task)
        inflight: dict = {}  # ObjectRef -> (task, submitted at)
        while queue or inflight:
            while queue and len(inflight) < workers:
                task = queue.popleft()
                inflight[remote.remote(task)] = (task, time.monotonic())
            now = time.monotonic()
            wait_s = min([_POLL_S] + [max(0.0, t0 + timeout_s - now) for _, t0 in inflight.values()])
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=wait_s)
            for ref in ready:
                task, t0 = inflight.pop(ref)
                on_outcome(task, _get(ray, ref, task, t0))
            for ref, (task, t0) in list(inflight.items()):
                if time.monotonic() - t0 > timeout_s:
                    ray.cancel(ref, force=True)  # kills the worker process running it
                    del inflight[ref]
                    on_outcome(task, {"episode_id": task.episode_id, "batch_status": "timeout", "summary": None,
                                      "error": f"exceeded timeout_s={timeout_s:g} s; Ray task cancelled (force)",
                                      "wall_s": round(time.monotonic() - t0, 3)})
    finally:
        if started_here:
            ray.shutdown()


def _init(ray, address: Optional[str], workers: int) -> None:
    env = dict(THREAD_ENV)
    if os.environ.get(FAULT_ENV):
        env[FAULT_ENV] = os.environ[FAULT_ENV]
    # Workers must import cosim: put the folder that holds this checkout's package on their path
    # (a no-op where cosim is installed; on a remote cluster it must be installed on every node).
    package_root = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, os.environ.get("PYTHONPATH", "")) if p)
    if address:
        timeout_s = connect_timeout_s()
        wait_for_address(address, timeout_s)
        _init_with_timeout(ray, address, timeout_s, address=address, runtime_env={"env_vars": env},
                           log_to_driver=False, configure_logging=False)
        return
    # A local Ray's raylet inherits this process's environment and passes it to its workers; that is
    # seconds faster than a runtime_env, which needs Ray's runtime-env agent for every new worker.
    with patched_environ(env):
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False, configure_logging=False)


def connect_timeout_s() -> float:
    raw = os.environ.get("COSIM_RAY_CONNECT_TIMEOUT_S")
    try:
        return float(raw) if raw else RAY_CONNECT_TIMEOUT_S
    except ValueError:
        raise UserError(f"COSIM_RAY_CONNECT_TIMEOUT_S: expected seconds, got {raw!r}") from None


def wait_for_address(address: str, timeout_s: float) -> None:
    """Until `timeout_s` has passed, try to open a TCP connection to the Ray head at `address`
    (host:port or ray://host:port; 'auto' is left to Ray). Ray itself would retry for ever."""
    import socket

    target = address.removeprefix("ray://")
    host, sep, port = target.rpartition(":")
    if address == "auto" or not sep or not port.isdigit():
        return
    deadline = time.monotonic() + timeout_s
    last = "no answer"
    while True:
        left = deadline - time.monotonic()
        try:
            with socket.create_connection((host.strip("[]") or "127.0.0.1", int(port)), timeout=max(0.1, min(2.0, left))):
                return
        except OSError as exc:
            last = exc.strerror or type(exc).__name__
        if time.monotonic() + 0.5 > deadline:
            raise UserError(f"--ray-address {address}: no Ray cluster answered within {timeout_s:g} s ({last}); "
                            "check the address (the head's GCS port, default 6379) or use --backend local")
        time.sleep(0.5)


def _init_with_timeout(ray, address: str, timeout_s: float, **kwargs) -> None:
    """ray.init, given up after timeout_s (an open port that is not a Ray head makes it wait for ever)."""
    import threading

    outcome: dict = {}

    def connect() -> None:
        try:
            ray.init(**kwargs)
            outcome["ok"] = True
        except Exception as exc:  # ConnectionError and Ray's own
            outcome["error"] = exc

    thread = threading.Thread(target=connect, name="cosim-ray-init", daemon=True)
    thread.start()
    thread.join(timeout_s)
    if "error" in outcome:
        raise UserError(f"--ray-address {address}: cannot connect to Ray "
                        f"({type(outcome['error']).__name__}: {str(outcome['error']).splitlines()[0][:200]})")
    if "ok" not in outcome:
        raise UserError(f"--ray-address {address}: Ray did not connect within {timeout_s:g} s; "
                        "check the address or use --backend local")


def _get(ray, ref, task: EpisodeTask, t0: float) -> dict:
    from ray import exceptions as rex

    try:
        return ray.get(ref)
    except (rex.WorkerCrashedError, rex.NodeDiedError, rex.LocalRayletDiedError) as exc:
        status, error = "crashed", f"Ray worker died while running the episode ({type(exc).__name__})"
    except rex.TaskCancelledError:
        status, error = "timeout", "Ray task cancelled"
    except rex.RayError as exc:
        status, error = "error", f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"
    return {"episode_id": task.episode_id, "batch_status": status, "error": error, "summary": None,
            "wall_s": round(time.monotonic() - t0, 3)}
