"""Progress off a terminal: a line every few seconds with done/total and the time left."""

import io
from pathlib import Path

import pytest

from cosim import progress
from cosim.progress import Progress, format_duration

REPO = Path(__file__).resolve().parents[1]


def test_lines_every_interval_with_done_total_and_time_left():
    now = [0.0]
    out = io.StringIO()
    bar = Progress(100, "ep", "step", stream=out, every_s=5.0, clock=lambda: now[0])
    for _ in range(100):
        now[0] += 0.2  # 5 steps per second: 20 s in all
        bar.update(1)
    bar.close()
    lines = out.getvalue().splitlines()
    assert len(lines) == 4  # at 5, 10, 15 s and the final line
    assert lines[0].startswith("ep: 25/100 step, 5 s elapsed, about 15 s left")
    assert lines[-1] == "ep: 100/100 step, 20 s elapsed"


def test_resumed_work_is_not_counted_in_the_rate_and_postfix_shows():
    now = [0.0]
    out = io.StringIO()
    bar = Progress(10, "suite", "episodes", initial=6, stream=out, every_s=1.0, clock=lambda: now[0])
    now[0] = 30.0
    bar.set_postfix(failed=1)
    bar.update(1)  # one new episode in 30 s, three left
    assert out.getvalue().strip() == "suite: 7/10 episodes, 30 s elapsed, about 1 min 30 s left (failed 1)"
    bar.close()
    assert format_duration(3725) == "1 h 02 min"


def test_disabled_prints_nothing():
    out = io.StringIO()
    bar = Progress(3, "x", stream=out, enabled=False, every_s=0.0)
    bar.update(3)
    bar.close()
    assert out.getvalue() == ""


def test_cosim_run_off_a_terminal_prints_progress_lines(tmp_path, monkeypatch, capsys):
    from cosim.cli import main

    monkeypatch.setattr(progress, "LINE_EVERY_S", 0.0)  # a line per step instead of every 5 s
    assert main(["run", str(REPO / "scenarios" / "roundabout.yaml"), "--set", "duration_s=1",
                 "--out", str(tmp_path / "run")]) == 0
    lines = [ln for ln in capsys.readouterr().err.splitlines() if " step, " in ln]
    assert lines and lines[0].startswith("roundabout: 1/10 step, ")
    assert "left" in lines[0] and lines[-1].startswith("roundabout: 10/10 step")
    assert main(["run", str(REPO / "scenarios" / "roundabout.yaml"), "--set", "duration_s=1", "--no-progress",
                 "--out", str(tmp_path / "quiet")]) == 0
    assert " step, " not in capsys.readouterr().err
