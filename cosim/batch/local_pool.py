"""The local backend: N worker processes, one episode at a time each.

Workers are forked from a fork server (multiprocessing 'forkserver': a fresh process that has imported
libsumo, cvxpy and the rest once, but never run a simulation), so a new or recycled worker starts in
milliseconds with pristine module state; never forked from the driver, which may have run libsumo.
Where there is no fork server, 'spawn'.

Not concurrent.futures: when one of its workers dies the whole pool breaks and the other in-flight
episodes fail with it. Here each worker has its own pipe, so a crash or a timeout is charged to exactly
one episode, that worker is replaced, and the others carry on.
"""

from __future__ import annotations

import multiprocessing
import os
import shutil
import signal
import time
from collections import deque
from contextlib import contextmanager
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from pathlib import Path
from typing import Callable, Iterable, Optional

from .worker import THREAD_ENV, EpisodeTask, worker_loop

OnOutcome = Callable[[EpisodeTask, dict], None]
_POLL_S = 0.5
_STOP_GRACE_S = 10.0
STARTUP_GRACE_S = 120.0  # a fresh worker's imports (libsumo, cvxpy) before its first episode starts


@dataclass
class _Slot:
    process: Optional[multiprocessing.Process] = None
    conn: object = None
    task: Optional[EpisodeTask] = None
    sent: float = 0.0  # when the task was sent
    started: Optional[float] = None  # when the worker said it began (after its start-up imports)
    done: int = field(default=0)

    def deadline(self, timeout_s: float) -> float:
        if self.started is not None:
            return self.started + timeout_s
        return self.sent + timeout_s + STARTUP_GRACE_S


def run_local(tasks: Iterable[EpisodeTask], on_outcome: OnOutcome, workers: int, recycle_after: int,
              timeout_s: float) -> None:
    """Run every task in a worker process; call on_outcome(task, outcome) in the driver as each ends."""
    queue = deque(tasks)
    if not queue:
        return
    ctx = worker_context()
    slots = [_Slot() for _ in range(min(workers, len(queue)))]
    try:
        for slot in slots:  # start all at once: their imports overlap
            _start(ctx, slot)
        while queue or any(s.task for s in slots):
            for slot in slots:
                if slot.task is None and queue:
                    _assign(ctx, slot, queue.popleft())
            busy = [s for s in slots if s.task is not None]
            now = time.monotonic()
            wait_s = min([_POLL_S] + [max(0.0, s.deadline(timeout_s) - now) for s in busy])
            ready = set(wait([s.conn for s in busy] + [s.process.sentinel for s in busy], timeout=wait_s))
            for slot in busy:
                outcome = None
                if slot.conn in ready or slot.process.sentinel in ready:
                    outcome = _receive(slot)
                if outcome is None and time.monotonic() > slot.deadline(timeout_s):
                    outcome = _time_out(slot, timeout_s)
                if outcome is None:
                    continue
                task, slot.task = slot.task, None
                if outcome["batch_status"] in ("ok", "error"):
                    slot.done += 1
                    if slot.done >= recycle_after:
                        _stop(slot)
                on_outcome(task, outcome)
    except BaseException:  # Ctrl-C or a failing callback: no grace for episodes still running
        for slot in slots:
            if slot.task is not None:
                pid = slot.process.pid if slot.process is not None else None
                _kill(slot)
                if pid is not None:
                    _remove_partial(slot.task, pid)
        raise
    finally:
        for slot in slots:
            _stop(slot)


def _assign(ctx, slot: _Slot, task: EpisodeTask) -> None:
    if slot.process is not None and not slot.process.is_alive():
        _discard(slot)  # died while idle: not this task's fault
    if slot.process is None:
        _start(ctx, slot)
    slot.task, slot.sent, slot.started = task, time.monotonic(), None
    try:
        slot.conn.send(task)
    except (BrokenPipeError, OSError):
        pass  # it died just now; its sentinel reports it


def _receive(slot: _Slot) -> Optional[dict]:
    """The outcome if the worker sent it (or died); None if it only said it started."""
    try:
        while slot.conn.poll():
            kind, payload = slot.conn.recv()
            if kind == "started":
                slot.started = time.monotonic()
            elif kind == "done":
                return payload
    except (EOFError, OSError):
        pass
    if slot.process.is_alive():
        return None
    return _crashed(slot)


def _time_out(slot: _Slot, timeout_s: float) -> dict:
    task, pid = slot.task, slot.process.pid
    began = slot.started if slot.started is not None else slot.sent
    _kill(slot)
    _remove_partial(task, pid)
    what = f"exceeded timeout_s={timeout_s:g} s" if slot.started is not None else \
        f"worker did not start the episode within {timeout_s + STARTUP_GRACE_S:g} s"
    return {"episode_id": task.episode_id, "batch_status": "timeout", "worker_pid": pid, "summary": None,
            "error": f"{what}; worker killed", "wall_s": round(time.monotonic() - began, 3)}


def worker_context():
    """The multiprocessing context for workers; starts the fork server (once per driver process)."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["cosim.batch.preload"])
    from multiprocessing import forkserver

    with patched_environ(THREAD_ENV):  # the server, and so every worker forked from it, has the thread caps
        forkserver.ensure_running()
    return ctx


@contextmanager
def patched_environ(env: dict):
    """Children inherit os.environ when they start: set `env` only around that moment."""
    saved = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def _start(ctx, slot: _Slot) -> None:
    parent_conn, child_conn = ctx.Pipe(duplex=True)
    environ = {**os.environ, **THREAD_ENV}
    process = ctx.Process(target=worker_loop, args=(child_conn, environ, os.getpid()), name="cosim-batch-worker",
                          daemon=True)
    with patched_environ(THREAD_ENV):
        process.start()
    child_conn.close()
    slot.process, slot.conn, slot.done = process, parent_conn, 0


def _crashed(slot: _Slot) -> dict:
    task, pid = slot.task, slot.process.pid
    began = slot.started if slot.started is not None else slot.sent
    slot.process.join(timeout=5)
    code = slot.process.exitcode
    _discard(slot)
    _remove_partial(task, pid)
    if code is not None and code < 0:
        try:
            why = f"died from signal {signal.Signals(-code).name}"
        except ValueError:
            why = f"died from signal {-code}"
    else:
        why = f"exited with code {code}"
    return {"episode_id": task.episode_id, "batch_status": "crashed", "worker_pid": pid, "summary": None,
            "error": f"worker process {why} while running the episode",
            "wall_s": round(time.monotonic() - began, 3)}


def _stop(slot: _Slot) -> None:
    if slot.process is None:
        return
    try:
        slot.conn.send(None)
    except (BrokenPipeError, OSError):
        pass
    slot.process.join(timeout=_STOP_GRACE_S)
    if slot.process.is_alive():
        slot.process.kill()
        slot.process.join()
    _discard(slot)


def _kill(slot: _Slot) -> None:
    if slot.process is not None and slot.process.is_alive():
        slot.process.kill()
        slot.process.join()
    _discard(slot)


def _discard(slot: _Slot) -> None:
    if slot.conn is not None:
        slot.conn.close()
    if slot.process is not None:
        slot.process.close() if slot.process.exitcode is not None else None
    slot.process, slot.conn = None, None


def _remove_partial(task: EpisodeTask, pid: int) -> None:
    """The killed worker's half-written episode folder (the atomic dir's temporary sibling)."""
    out = Path(task.out_dir)
    for stale in out.parent.glob(f".{out.name}.tmp-{pid}"):
        shutil.rmtree(stale, ignore_errors=True)
