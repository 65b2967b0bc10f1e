"""Output folders: the one policy every command that writes a folder follows.

Every folder cosim writes holds MARKER (`cosim-output.json`: cosim's version, the kind of output, the
command, the files it wrote). cosim replaces or adds to a folder only when that folder is new, empty,
or marked by cosim as the same kind of output; a run folder is replaced only if it holds nothing but
what cosim wrote. Anything else (a file, the current folder, a folder of the user's, a marked folder
with the user's own files added) is refused with an OutputError (exit 2) that says what to do.

    with replacing(out, "run") as tmp:        # all or nothing: tmp becomes `out` in one rename
        ...write into tmp...
    folder = open_folder(out, "batch")        # resumable outputs: files are added and rewritten in place
    out = fresh_default(Path("runs") / label) # a default folder never replaces: runs/x, runs/x-2, ...
"""

from __future__ import annotations

import json
import os
import shlex
import shutil
import sys
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Iterable, Iterator, Optional

from .errors import OutputError

MARKER = "cosim-output.json"
KINDS = ("run", "render", "batch", "collect", "augment", "train", "reproduce", "eval", "merge", "visibility",
         "visibility-train")
# What `cosim run` wrote before folders were marked; recognised only inside a marked batch folder's
# episodes/ (committed results), never elsewhere: a user's own summary.json proves nothing.
_LEGACY_RUN_FILES = frozenset({"summary.json", "timings.json", "events.json", "log.npz", "frames.npz",
                               "scenario.yaml", "run.sumocfg", "trajectory.png", "video.mp4", "sumo.log",
                               "dataset.npz", "routes.rou.xml", "fcd.xml", "sumo.stderr.log"})

_command: Optional[str] = None


_COMMAND_ENV = "COSIM_COMMAND"  # so that a batch's worker processes record the batch's command


def set_command(argv: Iterable[str]) -> None:
    """The command line the CLI is running (recorded in markers and in the resume hint)."""
    global _command
    _command = shlex.join(["cosim", *[str(a) for a in argv]])
    os.environ[_COMMAND_ENV] = _command


def current_command() -> str:
    if _command is not None:
        return _command
    if os.environ.get(_COMMAND_ENV):
        return os.environ[_COMMAND_ENV]
    return shlex.join([Path(sys.argv[0]).name if sys.argv else "python", *sys.argv[1:]])


def read_marker(folder: Path) -> Optional[dict]:
    """The folder's marker, or None if it has none (or one that is not cosim's)."""
    path = Path(folder) / MARKER
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(data, dict) or data.get("cosim_output") != 1 or data.get("kind") not in KINDS:
        return None
    return data


def write_marker(folder: Path, kind: str, files: Optional[list[str]] = None, **extra) -> Path:
    from . import __version__

    if kind not in KINDS:
        raise ValueError(f"unknown output kind {kind!r}")
    data = {"cosim_output": 1, "kind": kind, "cosim_version": __version__, "command": current_command(),
            "written_at": time.strftime("%Y-%m-%dT%H:%M:%S%z"), **extra}
    if files is not None:
        data["files"] = sorted(files)
    path = Path(folder) / MARKER
    tmp = path.with_name(f".{MARKER}.tmp-{os.getpid()}")
    tmp.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, path)
    return path


# ------------------------------------------------------------------------------------------ checks

def check_path(path: Path, flag: str = "--out") -> Path:
    """The absolute path, if it can name an output folder: no file in the way, names not too long,
    not the current folder or one holding it."""
    path = Path(path)
    try:
        path = path.resolve()
    except (OSError, RuntimeError) as exc:
        raise OutputError(f"{flag} {_short(path)}: cannot use this path ({_why(exc)})") from None
    if len(os.fsencode(str(path))) > 4000:
        raise OutputError(f"{flag} {_short(path)}: the path has {len(os.fsencode(str(path)))} bytes; "
                          "file systems allow about 4096, choose a shorter one")
    for part in path.parts:
        if len(os.fsencode(part)) > 255:
            raise OutputError(f"{flag} {_short(path)}: a folder name has {len(os.fsencode(part))} bytes; "
                              "file systems allow at most 255, choose a shorter name")
    for parent in [path, *path.parents]:
        if parent.exists() or parent.is_symlink():
            if not parent.is_dir():
                what = "is a file, not a folder" if parent == path else f"is inside {parent}, which is a file"
                raise OutputError(f"{flag} {path}: {what}; give a folder path")
            break
    cwd = Path.cwd().resolve()
    if path == cwd or path in cwd.parents:
        raise OutputError(f"{flag} {path}: is the current folder or holds it; choose a new folder")
    return path


def _foreign_entries(folder: Path, marker: dict) -> list[str]:
    own = set(marker.get("files", ())) | {MARKER}
    return sorted(p.name for p in folder.iterdir() if p.name not in own and not _is_temp(p.name))


def _is_temp(name: str) -> bool:
    """cosim's own transient entries: temporaries of a killed write and a batch's lock file."""
    return name == ".lock" or (name.startswith(".") and (".tmp-" in name or ".old-" in name))


def _refuse_unmarked(folder: Path, kind: str) -> None:
    raise OutputError(f"{folder}: folder exists and was not written by cosim (no {MARKER}); "
                      f"choose a new or empty folder for the {kind} output, or move this one away")


def _inside_marked_batch(folder: Path) -> bool:
    parent = folder.parent
    marker = read_marker(parent.parent) if parent.name == "episodes" else None
    return marker is not None and marker["kind"] in ("batch", "collect", "eval")


def _replaceable(final: Path, kind: str) -> None:
    """Raise unless `final` may be replaced whole by a new `kind` output."""
    if not final.exists():
        return
    entries = [p for p in final.iterdir() if not _is_temp(p.name)]
    if not entries:
        return
    marker = read_marker(final)
    if marker is None:
        names = {p.name for p in entries}
        if _inside_marked_batch(final) and "summary.json" in names and names <= _LEGACY_RUN_FILES:
            return  # an episode folder of a batch folder written before markers existed
        _refuse_unmarked(final, kind)
    if marker["kind"] != kind:
        raise OutputError(f"{final}: holds a cosim {marker['kind']} output, not a {kind}; choose another folder")
    foreign = _foreign_entries(final, marker)
    if foreign:
        more = f" and {len(foreign) - 1} more" if len(foreign) > 1 else ""
        raise OutputError(f"{final}: holds {foreign[0]!r}{more}, which cosim did not write; move it out of the "
                          "folder (or choose another folder) and run again")


# ---------------------------------------------------------------------------------------- folders

@contextmanager
def replacing(final: Path, kind: str = "run", flag: str = "--out", **marker_extra) -> Iterator[Path]:
    """Yield a temporary sibling folder; on success it replaces `final` in one rename, marked.

    On an exception (or a kill) `final` is untouched and the temporary folder is removed (after a
    kill it keeps a `.tmp-` name that the next run cleans up). `final` must be new, empty, or an
    earlier `kind` output of cosim's that holds only what cosim wrote.
    """
    from .record import pid_alive

    final = check_path(final, flag)
    _replaceable(final, kind)
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{final}: cannot create the output folder ({_why(exc)})") from None
    for stale in final.parent.glob(f".{final.name}.tmp-*"):
        pid = stale.name.rsplit("-", 1)[-1]
        if not pid.isdigit() or not pid_alive(int(pid)):
            shutil.rmtree(stale, ignore_errors=True)
    tmp = final.parent / f".{final.name}.tmp-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    try:
        tmp.mkdir()
    except OSError as exc:
        raise OutputError(f"{final}: cannot write the output folder ({_why(exc)})") from None
    try:
        yield tmp
        write_marker(tmp, kind, files=[p.name for p in tmp.iterdir()], **marker_extra)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    _replaceable(final, kind)  # again: the user may have added a file while the episode ran
    old = None
    if final.exists():
        old = final.parent / f".{final.name}.old-{os.getpid()}"
        shutil.rmtree(old, ignore_errors=True)
        os.replace(final, old)
    os.replace(tmp, final)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def _legacy_kind(folder: Path) -> Optional[str]:
    """The kind of a resumable folder cosim wrote before folders were marked, by files no user
    writes by chance: a batch's lock, records and suite; a dataset's manifest; a training checkpoint."""
    if (folder / ".lock").is_file() and (folder / "results").is_dir() and (folder / "suite.yaml").is_file():
        return "collect" if (folder / "manifest.json").is_file() else "batch"
    try:
        manifest = json.loads((folder / "manifest.json").read_text())
    except (OSError, ValueError):
        manifest = None
    if isinstance(manifest, dict) and manifest.get("kind") in ("cosim-collected", "cosim-augmented"):
        return "collect" if manifest["kind"] == "cosim-collected" else "augment"
    if (folder / "checkpoint.pt").is_file() and ((folder / "best.pt").is_file() or (folder / "metrics.json").is_file()):
        return "train"
    return None


def check_folder(folder: Path, kind: str, accept: tuple[str, ...] = (), flag: str = "--out") -> str:
    """What open_folder would do ('new', 'marked', 'legacy'), or its OutputError; creates nothing, so
    a command can check its output folder before long work."""
    folder = check_path(folder, flag)
    if not folder.exists():
        return "new"
    entries = [p for p in folder.iterdir() if not _is_temp(p.name)]
    marker = read_marker(folder)
    if marker is None and entries and _legacy_kind(folder) in (kind, *accept):
        return "legacy"
    if marker is not None:
        if marker["kind"] != kind and marker["kind"] not in accept:
            raise OutputError(f"{folder}: holds a cosim {marker['kind']} output, not a {kind}; choose another folder")
        return "marked"
    if entries:
        _refuse_unmarked(folder, kind)
    return "new"


def open_folder(folder: Path, kind: str, accept: tuple[str, ...] = (), flag: str = "--out") -> Path:
    """A folder that a resumable command (batch, collect, augment, train, render) writes into.

    New or empty: created and marked. Marked as `kind` (or one of `accept`): used as it is, the
    user's own files in it are left alone. Anything else: OutputError."""
    state = check_folder(folder, kind, accept, flag)
    folder = check_path(folder, flag)
    if state == "legacy":
        write_marker(folder, kind, adopted=True)  # an earlier version's output: mark it now
        return folder
    if state == "marked":
        return folder
    try:
        folder.mkdir(parents=True, exist_ok=True)
        write_marker(folder, kind)
    except OSError as exc:
        raise OutputError(f"{flag} {folder}: cannot create the output folder ({_why(exc)})") from None
    return folder


def fresh_default(base: Path) -> Path:
    """`base` if it is new or empty, else the first free numbered sibling (base-2, base-3, ...)."""
    base = Path(base)
    for n in range(1, 10_000):
        candidate = base if n == 1 else base.with_name(f"{base.name}-{n}")
        if not candidate.exists() or (candidate.is_dir() and not any(candidate.iterdir())):
            return candidate
    raise OutputError(f"{base}: 10,000 numbered folders exist already; give --out")


def _why(exc: OSError) -> str:
    return exc.strerror or type(exc).__name__ if isinstance(exc, OSError) else str(exc)


def _short(path: Path, limit: int = 80) -> str:
    text = str(path)
    return text if len(text) <= limit else text[:limit - 3] + "..."
