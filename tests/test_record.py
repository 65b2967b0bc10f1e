"""Atomic output directories and byte-deterministic logs."""

import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from cosim.errors import OutputError
from cosim.record import EpisodeLog, atomic_directory, write_npz_deterministic


def test_npz_is_byte_identical_and_round_trips(tmp_path):
    arrays = {"b": np.arange(5.0), "a": np.array([True, False]), "s": np.array(["x", "yy"])}
    write_npz_deterministic(tmp_path / "one.npz", arrays)
    write_npz_deterministic(tmp_path / "two.npz", dict(reversed(list(arrays.items()))))
    assert (tmp_path / "one.npz").read_bytes() == (tmp_path / "two.npz").read_bytes()
    loaded = np.load(tmp_path / "one.npz")
    for k, v in arrays.items():
        assert np.array_equal(loaded[k], v)


def test_episode_log_rejects_ragged_rows():
    log = EpisodeLog()
    log.append(a=1.0, b=2)
    with pytest.raises(ValueError):
        log.append(a=1.0)
    assert log.arrays()["a"].dtype == np.float64


def test_atomic_directory_all_or_nothing(tmp_path):
    final = tmp_path / "out"
    with atomic_directory(final) as tmp:
        (tmp / "summary.json").write_text("1")
        assert not final.exists()
    assert (final / "summary.json").read_text() == "1"
    with pytest.raises(RuntimeError):
        with atomic_directory(final) as tmp:
            (tmp / "summary.json").write_text("2")
            raise RuntimeError("boom")
    assert (final / "summary.json").read_text() == "1"  # the old complete result survives
    with atomic_directory(final) as tmp:  # a rerun replaces a previous result whole
        (tmp / "summary.json").write_text("3")
        (tmp / "y.txt").write_text("3")
    assert sorted(p.name for p in final.iterdir()) == ["summary.json", "y.txt"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_atomic_directory_never_replaces_what_is_not_a_result(tmp_path, monkeypatch):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "code.py").write_text("precious")
    with pytest.raises(OutputError, match="not a cosim result"):
        with atomic_directory(mine):
            pass
    assert (mine / "code.py").read_text() == "precious"
    a_file = tmp_path / "notes.txt"
    a_file.write_text("precious")
    with pytest.raises(OutputError, match="not a folder"):
        with atomic_directory(a_file):
            pass
    monkeypatch.chdir(mine)
    with pytest.raises(OutputError, match="current folder"):
        with atomic_directory(tmp_path):
            pass
    assert a_file.read_text() == "precious" and (mine / "code.py").exists()
    empty = tmp_path / "empty"
    empty.mkdir()
    with atomic_directory(empty) as tmp:  # an empty folder is fine to fill
        (tmp / "summary.json").write_text("{}")
    assert (empty / "summary.json").exists()


def test_kill_leaves_no_half_written_directory(tmp_path):
    code = textwrap.dedent(f"""
        import time, pathlib
        from cosim.record import atomic_directory
        with atomic_directory(pathlib.Path({str(tmp_path / 'out')!r})) as tmp:
            (tmp / 'part.txt').write_text('half')
            print('ready', flush=True)
            time.sleep(30)
    """)
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "ready"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (tmp_path / "out").exists()
    with atomic_directory(tmp_path / "out") as tmp:  # the next run cleans the stale temp dir
        (tmp / "ok").write_text("")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
