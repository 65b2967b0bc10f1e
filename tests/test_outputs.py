"""The output-folder policy (cosim.outputs): cosim never deletes or overwrites what it did not write;
default folders name what ran and never replace a result; a scoring failure keeps the run."""

import json
from pathlib import Path

import numpy as np
import pytest

from cosim.cli import main as cli_main
from cosim.errors import OutputError, ScoringError
from cosim.outputs import MARKER, fresh_default, open_folder, read_marker, replacing

REPO = Path(__file__).resolve().parents[1]
ROUNDABOUT = str(REPO / "scenarios" / "roundabout.yaml")
SHORT = ["--set", "duration_s=1.5", "--set", "output.plot=false", "--no-progress"]


def run_cli(capsys, *argv):
    code = cli_main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_a_rerun_never_deletes_the_users_files(tmp_path, capsys):
    out = tmp_path / "D"
    code, _, _ = run_cli(capsys, "run", ROUNDABOUT, "--out", str(out), *SHORT)
    assert code == 0
    marker = read_marker(out)
    assert marker["kind"] == "run" and "summary.json" in marker["files"] and marker["command"].startswith("cosim run")
    (out / "my_notes.txt").write_text("precious")
    (out / "mine").mkdir()
    (out / "mine" / "data.csv").write_text("1,2")
    code, _, err = run_cli(capsys, "run", ROUNDABOUT, "--out", str(out), *SHORT)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "'mine' and 1 more, which cosim did not write" in err and "move it out" in err
    assert (out / "my_notes.txt").read_text() == "precious" and (out / "mine" / "data.csv").read_text() == "1,2"
    assert (out / "summary.json").is_file()  # the earlier result is untouched too
    (out / "my_notes.txt").unlink()
    (out / "mine" / "data.csv").unlink()
    (out / "mine").rmdir()
    before = out.stat().st_ino
    code, _, _ = run_cli(capsys, "run", ROUNDABOUT, "--out", str(out), *SHORT)  # explicit --out: replaced
    assert code == 0 and out.stat().st_ino != before  # a new folder took its place
    assert not [p for p in tmp_path.iterdir() if p.name != "D"]  # no temporaries left beside it


@pytest.mark.parametrize("own", ["summary.json", "log.npz"])
def test_a_users_folder_that_looks_like_a_result_is_not_taken(tmp_path, capsys, own):
    out = tmp_path / "mine"
    out.mkdir()
    (out / own).write_text("my own numbers")
    code, _, err = run_cli(capsys, "run", ROUNDABOUT, "--out", str(out), *SHORT)
    assert code == 2 and f"no {MARKER}" in err and "choose a new or empty folder" in err
    assert (out / own).read_text() == "my own numbers" and sorted(p.name for p in out.iterdir()) == [own]


def test_batch_refuses_a_folder_with_the_users_results(tmp_path, capsys):
    out = tmp_path / "D"
    out.mkdir()
    (out / "results.csv").write_text("mine")
    (out / "report.html").write_text("<p>mine</p>")
    code, _, err = run_cli(capsys, "batch", str(REPO / "suites" / "smoke.yaml"), "--out", str(out), "--no-progress")
    assert code == 2 and "not written by cosim" in err
    assert sorted(p.name for p in out.iterdir()) == ["report.html", "results.csv"]
    assert (out / "results.csv").read_text() == "mine"


def test_kinds_do_not_mix_and_marked_folders_resume(tmp_path):
    batch = open_folder(tmp_path / "b", "batch")
    assert read_marker(batch)["kind"] == "batch"
    (batch / "notes.txt").write_text("mine")  # a resumable folder keeps the user's files
    assert open_folder(tmp_path / "b", "batch") == batch and (batch / "notes.txt").read_text() == "mine"
    with pytest.raises(OutputError, match="holds a cosim batch output, not a train"):
        open_folder(tmp_path / "b", "train")
    with pytest.raises(OutputError, match="holds a cosim batch output, not a run"):
        with replacing(tmp_path / "b", "run"):
            pass
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="is a file"):
        open_folder(tmp_path / "file", "batch")
    with pytest.raises(OutputError, match="which is a file"):
        open_folder(tmp_path / "file" / "sub", "batch")
    with pytest.raises(OutputError, match="at most 255"):
        open_folder(tmp_path / ("x" * 300), "batch")


def test_a_batch_folder_of_an_earlier_version_is_adopted(tmp_path):
    """Committed results were written before markers: the lock, the records and the suite say cosim."""
    old = tmp_path / "old"
    (old / "results").mkdir(parents=True)
    (old / ".lock").write_text("")
    (old / "suite.yaml").write_text("name: x\n")
    assert open_folder(old, "batch") == old.resolve() and read_marker(old)["adopted"] is True
    episode = old / "episodes" / "seed0-abc"
    episode.mkdir(parents=True)
    (episode / "summary.json").write_text("{}")
    (episode / "trajectory.png").write_text("")
    with replacing(episode, "run") as tmp:  # its unmarked episode folders may be replaced
        (tmp / "summary.json").write_text("{}")
    assert read_marker(episode)["kind"] == "run"
    lookalike = tmp_path / "mine"
    (lookalike / "results").mkdir(parents=True)
    (lookalike / "suite.yaml").write_text("")
    with pytest.raises(OutputError, match="not written by cosim"):  # no lock: not cosim's
        open_folder(lookalike, "batch")


def test_default_folder_names_what_ran_and_never_replaces(tmp_path, capsys, monkeypatch):
    """Issue 11 item 8: a network override names the folder and the plot title; the second run of the
    same command gets a numbered sibling, printed."""
    import cosim.plots

    titles = []
    real = cosim.plots.plot_trajectory
    monkeypatch.setattr(cosim.plots, "plot_trajectory", lambda *a, **k: (titles.append(k["title"]), real(*a, **k)))
    monkeypatch.chdir(tmp_path)
    argv = ["run", ROUNDABOUT, "--set", "network=grid", "--set", "duration_s=1.5", "--no-progress"]
    code, _, err = run_cli(capsys, *argv)
    assert code == 0 and (tmp_path / "runs" / "roundabout-grid" / "summary.json").is_file()
    assert titles[-1].startswith("roundabout-grid · seed 0")
    code, _, err = run_cli(capsys, *argv)
    assert code == 0 and (tmp_path / "runs" / "roundabout-grid-2" / "summary.json").is_file()
    assert f"wrote {tmp_path / 'runs' / 'roundabout-grid-2'} (runs/roundabout-grid holds an earlier result)" in err
    summary = json.loads((tmp_path / "runs" / "roundabout-grid" / "summary.json").read_text())
    assert summary["network"] == "grid" and summary["scenario"] == "roundabout"
    # Without an override the folder is the scenario's name; a name given with --set wins.
    assert cosim.load_scenario(ROUNDABOUT).title == "roundabout"
    assert cosim.load_scenario(ROUNDABOUT, ["network=sumo:grid6", "name=mine"]).title == "mine"
    assert cosim.load_scenario(ROUNDABOUT, ["network=roundabout"]).title == "roundabout"  # not changed
    assert fresh_default(tmp_path / "runs" / "roundabout-grid") == tmp_path / "runs" / "roundabout-grid-3"


def test_a_scoring_failure_keeps_the_run(tmp_path, monkeypatch, capsys):
    """MTE is the last step; if it fails (here: a MemoryError as the dense matrix used to raise), the
    per-step log is written already and the folder is kept, marked, with failure.json."""
    import cosim.metrics

    def out_of_memory(*args, **kwargs):
        raise MemoryError("Unable to allocate 7.71 GiB for an array with shape (32180, 32180)")

    monkeypatch.setattr(cosim.metrics, "mean_translation_error", out_of_memory)
    out = tmp_path / "run"
    with pytest.raises(ScoringError, match="MemoryError"):
        cosim.run(cosim.load_scenario(ROUNDABOUT, ["duration_s=2"]), out)
    log = np.load(out / "log.npz")
    assert len(log["frame"]) == 20 and len(log["target_track_x"]) == 20
    assert json.loads((out / "failure.json").read_text())["status"] == "scoring_failed"
    assert read_marker(out)["kind"] == "run" and not (out / "summary.json").exists()
    code, _, err = run_cli(capsys, "run", ROUNDABOUT, "--out", str(tmp_path / "cli"), *SHORT)
    assert code == 1 and len(err.strip().splitlines()) == 1
    assert f"its per-step log is kept in {tmp_path / 'cli' / 'log.npz'}" in err


def test_sumo_errors_quote_the_log_instead_of_a_deleted_path(tmp_path, monkeypatch):
    """Item 5: the temporary run folder (and the sumo.log in it) is removed with a failed run, so the
    error may not point there."""
    import cosim.runner
    from cosim.errors import SumoError

    def failing(scenario, work_dir, **kwargs):
        (Path(work_dir) / "sumo.log").write_text("Loading net...\nError: step-length 1e-07 is too small\n")
        raise SumoError(f"x.net.xml: SUMO failed to start (boom); see {Path(work_dir) / 'sumo.log'}")

    monkeypatch.setattr(cosim.runner, "run_episode", failing)
    with pytest.raises(SumoError) as info:
        cosim.run(cosim.load_scenario(ROUNDABOUT, ["duration_s=2"]), tmp_path / "out")
    assert ".tmp-" not in str(info.value) and "SUMO said: Error: step-length 1e-07 is too small" in str(info.value)
    assert not (tmp_path / "out").exists() and not list(tmp_path.iterdir())
