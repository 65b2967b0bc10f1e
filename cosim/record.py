"""Episode log, summary.json and the atomic output directory.

The per-step log is written as an .npz whose bytes depend only on its contents (fixed zip
timestamps, sorted keys), so that the same seed gives a byte-identical file.
"""

from __future__ import annotations

import io
import json
import os
import shutil
import zipfile
from xml.sax.saxutils import quoteattr
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import numpy as np

from .errors import OutputError

_ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)



class EpisodeLog:
    """Columns of per-frame values; append one row (a dict) per frame."""

    def __init__(self):
        self._columns: dict[str, list] = {}
        self._dtypes: dict[str, type] = {}
        self.n = 0

    def append(self, **row) -> None:
        if self.n and row.keys() != self._columns.keys():
            missing = set(self._columns) ^ set(row)
            raise ValueError(f"log row has different columns: {sorted(missing)}")
        for key, value in row.items():
            self._columns.setdefault(key, []).append(value)
        self.n += 1

    def arrays(self) -> dict[str, np.ndarray]:
        out = {}
        for key, values in self._columns.items():
            arr = np.asarray(values)
            if arr.dtype.kind == "U":
                arr = arr.astype("U")
            elif arr.dtype.kind == "f":
                arr = arr.astype(np.float64)
            out[key] = arr
        return out

    def __getitem__(self, key: str) -> np.ndarray:
        return np.asarray(self._columns[key])


def write_npz_deterministic(path: Path, arrays: dict[str, np.ndarray]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for key in sorted(arrays):
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.ascontiguousarray(arrays[key]), allow_pickle=False)
            info = zipfile.ZipInfo(f"{key}.npy", date_time=_ZIP_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, buf.getvalue())
    os.replace(tmp, path)


def write_json(path: Path, data) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True, default=json_default) + "\n")
    os.replace(tmp, path)


def json_default(value):
    """JSON for numpy scalars and arrays and paths (json.dumps(..., default=json_default))."""
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


@contextmanager
def atomic_directory(final: Path) -> Iterator[Path]:
    """Yield a temporary sibling directory; on success it replaces `final` in one rename.

    On an exception (or a kill) `final` is untouched and the temporary directory is removed
    (or, after a kill, left with a `.tmp-` name that the next run cleans up).
    """
    final = Path(final).resolve()
    _check_replaceable(final)
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{final}: cannot create the output folder ({exc.strerror})") from None
    for stale in final.parent.glob(f".{final.name}.tmp-*"):
        pid = stale.name.rsplit("-", 1)[-1]
        if not pid.isdigit() or not pid_alive(int(pid)):
            shutil.rmtree(stale, ignore_errors=True)
    tmp = final.parent / f".{final.name}.tmp-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    try:
        tmp.mkdir()
    except OSError as exc:
        raise OutputError(f"{final}: cannot write the output folder ({exc.strerror})") from None
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if final.exists():
        old = final.parent / f".{final.name}.old-{os.getpid()}"
        shutil.rmtree(old, ignore_errors=True)
        os.replace(final, old)
    os.replace(tmp, final)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


RUN_MARKER = "summary.json"  # a folder holding one is a cosim result that a rerun may replace


def _check_replaceable(final: Path) -> None:
    """Never replace what is not a previous result: a file, the working folder, or a user's folder."""
    if not final.exists():
        return
    if not final.is_dir():
        raise OutputError(f"{final}: output path exists and is not a folder")
    cwd = Path.cwd().resolve()
    if final == cwd or final in cwd.parents:
        raise OutputError(f"{final}: output folder is the current folder or contains it; choose a new folder")
    if any(final.iterdir()) and not (final / RUN_MARKER).is_file():
        raise OutputError(f"{final}: output folder exists and is not a cosim result (no {RUN_MARKER}); "
                          "choose a new or empty folder")


def pid_alive(pid: int) -> bool:
    """Whether a process with this id exists (used to tell stale temporary files from live ones)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def write_sumocfg(path: Path, net_path: Path, step_s: float, seed: int, duration_s: float) -> None:
    """A config that opens the same network in sumo-gui (sumo-gui -c run.sumocfg)."""
    text = f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value={quoteattr(str(net_path))}/>
    </input>
    <time>
        <begin value="0"/>
        <end value="{duration_s:g}"/>
        <step-length value="{step_s:g}"/>
    </time>
    <random_number>
        <seed value="{seed}"/>
    </random_number>
</configuration>
"""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
