"""Atomic output directories and byte-deterministic logs."""

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from cosim.errors import OutputError
from cosim.record import EpisodeLog, atomic_directory, write_npz_deterministic

REPO = Path(__file__).resolve().parents[1]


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
    assert sorted(p.name for p in final.iterdir()) == ["cosim-output.json", "summary.json", "y.txt"]  # + the marker
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_atomic_directory_never_replaces_what_is_not_a_result(tmp_path, monkeypatch):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "code.py").write_text("precious")
    with pytest.raises(OutputError, match="not written by cosim"):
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


# ---------------------------------------------------------------------- SUMO replay and FCD
@pytest.fixture(scope="module")
def replay_run(tmp_path_factory):
    """A real 8 s episode with background traffic, written by cosim.run."""
    import cosim

    out = tmp_path_factory.mktemp("replay") / "run"
    s = cosim.load_scenario(REPO / "scenarios" / "roundabout.yaml",
                            ["duration_s=8", "traffic.vehicles_per_hour=1200", "seed=2"])
    result = cosim.run(s, out)
    return out, result


def _fcd(path):
    import sumolib

    tracks: dict[str, list] = {}
    for step in sumolib.xml.parse(str(path), "timestep"):
        for v in step.vehicle or []:
            tracks.setdefault(v.id, []).append((float(step.time), float(v.x), float(v.y), float(v.angle), float(v.speed)))
    return {k: np.array(v) for k, v in tracks.items()}


def test_sumocfg_replays_the_target_and_the_traffic(replay_run, tmp_path):
    """`sumo -c run.sumocfg` (headless, the eclipse-sumo binary) inserts the target where the episode
    started it and the background cars, and the target drives where it drove."""
    from cosim.traffic import sumo_binary

    out, result = replay_run
    cfg = (out / "run.sumocfg").read_text()
    assert 'route-files value="routes.rou.xml"' in cfg and (out / "routes.rou.xml").is_file()
    replay = tmp_path / "replay_fcd.xml"
    proc = subprocess.run([sumo_binary(), "-c", str(out / "run.sumocfg"), "--end", "6", "--fcd-output", str(replay),
                           "--no-step-log", "true"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert "Error" not in proc.stderr, proc.stderr
    tracks = _fcd(replay)
    assert "target" in tracks and "ego" not in tracks  # the ego is ours, not SUMO's: it is in fcd.xml
    background = [v for v in tracks if v.startswith("bg")]
    assert len(background) >= 3
    # The replayed target follows the logged one (front bumper, SUMO's FCD convention).
    logged = _fcd(out / "fcd.xml")["target"]
    for t in (1.0, 3.0, 5.0):
        a = logged[np.argmin(abs(logged[:, 0] - t))]
        b = tracks["target"][np.argmin(abs(tracks["target"][:, 0] - t))]
        assert np.hypot(a[1] - b[1], a[2] - b[2]) < 2.0, (t, a, b)


def test_fcd_xml_holds_both_cars_as_logged(replay_run):
    from cosim.geometry import yaw_to_sumo_angle

    out, result = replay_run
    s, log, track = result.scenario, result.log, result.target_track
    tracks = _fcd(out / "fcd.xml")
    assert set(tracks) == {"ego", "target"}
    ego = tracks["ego"]
    assert len(ego) == len(log["frame"]) and len(tracks["target"]) == len(track["frame"])
    np.testing.assert_allclose(ego[:, 0], log["frame"] * s.step_s, atol=1e-6)
    half = s.ego.length_m / 2
    np.testing.assert_allclose(ego[:, 1], log["ego_x"] + half * np.cos(log["ego_yaw"]), atol=0.006)
    np.testing.assert_allclose(ego[:, 2], log["ego_y"] + half * np.sin(log["ego_yaw"]), atol=0.006)
    np.testing.assert_allclose(ego[:, 4], log["ego_v"], atol=0.006)
    angles = np.array([yaw_to_sumo_angle(y) for y in track["yaw"]])
    diff = (tracks["target"][:, 3] - angles + 180.0) % 360.0 - 180.0
    assert np.abs(diff).max() < 0.006
