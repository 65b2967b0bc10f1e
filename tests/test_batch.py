"""Batch evaluation: suite expansion and validation, worker processes, failure isolation, kill -9 and
resume, the table and report, determinism across worker counts and backends."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from cosim.batch import episode_id, load_suite, run_suite, suite_from_dict
from cosim.batch.worker import FAULT_ENV
from cosim.cli import main as cli_main
from cosim.errors import DependencyMissing, NetworkError, RouteError, ScenarioError

REPO = Path(__file__).resolve().parents[1]
SMOKE = REPO / "suites" / "smoke.yaml"
ROUNDABOUT = str(REPO / "scenarios" / "roundabout.yaml")
# Columns that legitimately differ between runs of the same episode: wall-clock timings and bookkeeping.
NON_DETERMINISTIC = ("wall_s", "cpu_s", "wall_time_s", "attempt")


def comparable(table: pd.DataFrame) -> pd.DataFrame:
    return (table.drop(columns=[c for c in NON_DETERMINISTIC if c in table])
            .sort_values("episode_id").reset_index(drop=True))


def descendants_of(pid: int) -> set[int]:
    """Children, grandchildren, ... (workers are forked from the batch's fork server, a child)."""
    parent_of = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            parent_of[int(stat.parent.name)] = int(stat.read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parent_of.items() if parent in frontier} - found
        found |= frontier
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


# ------------------------------------------------------------------------------------ suite files

def test_shipped_suites_expand_as_documented():
    networks = load_suite(REPO / "suites" / "all_networks_mpc.yaml")
    assert len(networks.episodes) == 18
    assert sorted({e.scenario.network for e in networks.episodes}) == sorted(
        ["roundabout", "roundabout2", "grid", "town", "sumo:A10KW", "sumo:DRT"])
    assert {e.scenario.duration_s for e in networks.episodes} == {100.0}
    sweep = load_suite(REPO / "suites" / "perturbation_sweep.yaml")
    assert sorted({e.scenario.perturbation.level for e in sweep.episodes}) == [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
    density = load_suite(REPO / "suites" / "traffic_density.yaml")
    assert sorted({e.scenario.traffic.vehicles_per_hour for e in density.episodes}) == [0, 200, 400, 800]
    smoke = load_suite(SMOKE)
    assert len(smoke.episodes) == 4 and all(e.scenario.duration_s <= 10 for e in smoke.episodes)


def test_matrix_is_a_product_crossed_with_explicit_episodes_and_ids_are_stable(tmp_path):
    suite = suite_from_dict({
        "name": "t", "base": ROUNDABOUT, "set": {"duration_s": 5},
        "episodes": [{"network": "roundabout"}, {"network": "grid", "target": {"speed_factor": 0.5}}],
        "matrix": {"seed": [0, 1, 2], "perturbation.level": [0, 0.2]},
    }, source="t")
    assert len(suite.episodes) == 2 * 3 * 2
    ids = [e.episode_id for e in suite.episodes]
    assert len(set(ids)) == len(ids)
    first = suite.episodes[0]
    assert first.overrides == {"network": "roundabout", "seed": 0, "perturbation.level": 0}
    # The id is a pure function of the override values: same values, same id, on any machine.
    assert first.episode_id == episode_id({"seed": 0, "network": "roundabout", "perturbation.level": 0})
    assert first.episode_id.startswith("roundabout_level0_seed0-") and len(first.episode_id.split("-")[-1]) == 8
    grid = [e for e in suite.episodes if e.scenario.network == "grid"]
    assert len(grid) == 6 and all(e.scenario.target.speed_factor == 0.5 for e in grid)
    assert all(e.scenario.duration_s == 5 for e in suite.episodes)
    assert suite.varying_keys == ("network", "target.speed_factor", "seed", "perturbation.level")
    # A reloaded suite gives the same ids and configuration hashes (what resume relies on).
    again = suite_from_dict({
        "name": "t", "base": ROUNDABOUT, "set": {"duration_s": 5},
        "episodes": [{"network": "roundabout"}, {"network": "grid", "target": {"speed_factor": 0.5}}],
        "matrix": {"seed": [0, 1, 2], "perturbation.level": [0, 0.2]},
    }, source="t")
    assert [(e.episode_id, e.config_hash) for e in again.episodes] == [(e.episode_id, e.config_hash)
                                                                         for e in suite.episodes]


def test_mapping_values_merge_into_the_base_instead_of_replacing_it():
    suite = suite_from_dict({"base": ROUNDABOUT, "matrix": {"controller": [{"mpc": {"horizon_steps": 5}},
                                                                          {"mpc": {"horizon_steps": 12}}]}})
    horizons = [e.scenario.controller.mpc.horizon_steps for e in suite.episodes]
    assert horizons == [5, 12]
    assert all(e.scenario.controller.type == "mpc" and e.scenario.controller.mpc.dt_s == 0.1 for e in suite.episodes)
    assert suite.episodes[0].overrides == {"controller.mpc.horizon_steps": 5}


def test_inline_base_and_paths_relative_to_the_suite_file(tmp_path):
    (tmp_path / "nets").mkdir()
    net = REPO / "networks" / "roundabout" / "roundabout.net.xml"
    (tmp_path / "nets" / "copy.net.xml").write_bytes(net.read_bytes())
    (tmp_path / "s.yaml").write_text("base: {name: x, network: nets/copy.net.xml, duration_s: 2}\n"
                                     "matrix: {seed: [4]}\n")
    suite = load_suite(tmp_path / "s.yaml")
    assert suite.name == "s"  # the file's stem
    assert suite.episodes[0].scenario.network == str((tmp_path / "nets" / "copy.net.xml").resolve())
    assert suite.episodes[0].scenario.seed == 4


@pytest.mark.parametrize("data, message", [
    ({"base": ROUNDABOUT, "matrx": {"seed": [0]}}, "matrx: unknown suite key; did you mean 'matrix'?"),
    ({"base": ROUNDABOUT, "matrix": {"sed": [0]}}, "sed: unknown key; did you mean 'seed'?"),
    ({"base": ROUNDABOUT, "matrix": {"seed": 3}}, "matrix.seed: expected a non-empty list"),
    ({"base": ROUNDABOUT, "matrix": {"seed": [1, 1]}}, "matrix.seed: value 1 is listed twice"),
    ({"base": ROUNDABOUT, "timeout_s": 0}, "timeout_s: must be > 0"),
    ({"base": ROUNDABOUT, "recycle_after": 0}, "recycle_after: must be an integer >= 1"),
    ({"matrix": {"seed": [0]}}, "base: required key is missing"),
    ({"base": ROUNDABOUT, "episodes": [{"seed": 1}], "matrix": {"seed": [2]}}, "set it in one place only"),
    ({"base": ROUNDABOUT, "episodes": [{"seed": 1}, {"seed": 1}]}, "appears twice"),
])
def test_bad_suites_are_rejected_with_the_key(data, message):
    with pytest.raises(ScenarioError) as info:
        suite_from_dict(data, source="bad.yaml")
    assert message in str(info.value)
    assert str(info.value).startswith("bad.yaml: ")


def test_every_episode_is_validated_up_front_and_errors_name_the_episode():
    with pytest.raises(ScenarioError) as info:
        suite_from_dict({"base": ROUNDABOUT, "matrix": {"seed": [0, 1], "perturbation.level": [0.1, 9.0]}},
                        source="bad.yaml")
    text = str(info.value)
    assert "2 of 4 episodes are invalid" in text and "\n" not in text
    assert f"episode {episode_id({'seed': 0, 'perturbation.level': 9.0})}" in text
    assert "perturbation.level: must be in [0, 5], got 9.0" in text
    with pytest.raises(NetworkError, match="did you mean 'roundabout'"):
        suite_from_dict({"base": ROUNDABOUT, "matrix": {"network": ["roundabout", "roundabot"]}})
    with pytest.raises(RouteError, match=r"target.route\[1\]: edge 'no_such_edge' is not in network roundabout"):
        suite_from_dict({"base": ROUNDABOUT, "episodes": [{"target.route": ["cNE_oE", "no_such_edge"]}]})


def test_cli_bad_input_exits_2_before_anything_runs(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"base: {ROUNDABOUT}\nmatrix: {{sed: [0]}}\n")
    assert cli_main(["batch", str(bad), "--out", str(tmp_path / "out"), "--no-progress"]) == 2
    assert "did you mean 'seed'" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
    assert cli_main(["batch", str(SMOKE), "--workers", "0", "--out", str(tmp_path / "o2")]) == 2


def test_missing_ray_raises_dependency_missing_with_install_hint(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # what `import ray` sees without the extra installed
    with pytest.raises(DependencyMissing, match=r"pip install 'cosim\[ray\]'"):
        run_suite(load_suite(SMOKE), tmp_path / "out", backend="ray")
    assert not (tmp_path / "out").exists()


# ------------------------------------------------------------------------------------ running

@pytest.fixture(scope="module")
def smoke_one_worker(tmp_path_factory):
    out = tmp_path_factory.mktemp("smoke_w1")
    result = run_suite(load_suite(SMOKE), out, workers=1)
    return result, pd.read_parquet(result.table_parquet)


def test_suite_runs_in_worker_processes_and_writes_table_and_report(smoke_one_worker):
    result, table = smoke_one_worker
    suite = load_suite(SMOKE)
    assert result.ok and result.n_run == 4 and result.n_skipped == 0
    assert list(table["episode_id"]) == [e.episode_id for e in suite.episodes]
    assert set(table["batch_status"]) == {"ok"}
    for column in ("network", "seed", "controller", "perturbation_level", "route_completion", "mte", "cd",
                   "driving_score", "infraction_score", "collisions", "lane_invasions", "mpc_failures"):
        assert column in table, column
    assert sorted(table["perturbation_level"]) == [0.0, 0.0, 0.3, 0.3]
    csv = pd.read_csv(result.table_csv)
    assert list(csv["episode_id"]) == list(table["episode_id"])
    assert csv["route_completion"].tolist() == pytest.approx(table["route_completion"].tolist())
    # Each episode ran in a spawned worker, not in this process; recycle_after=3 gave a second worker.
    records = [json.loads((result.out_dir / "results" / f"{i}.json").read_text()) for i in table["episode_id"]]
    pids = [r["worker_pid"] for r in records]
    assert os.getpid() not in pids and len(set(pids)) == 2 and pids[:3] == [pids[0]] * 3
    for r in records:  # one line each, and the episode folder beside it
        assert (result.out_dir / "results" / f"{r['episode_id']}.json").read_text().count("\n") == 1
        assert (result.out_dir / "episodes" / r["episode_id"] / "summary.json").is_file()
    md = result.report_md.read_text()
    html = result.report_html.read_text()
    assert "## By network" in md and "## By controller" in md and "## By perturbation_level" in md
    assert "| roundabout | 4 / 4 |" in md and "| mpc | 4 / 4 |" in md
    for name in ("rc_vs_perturbation.png", "speed_difference_by_range.png"):
        png = result.out_dir / "figures" / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"figures/{name}" in md and f'src="figures/{name}"' in html
    first = table["episode_id"][0]
    assert f"episodes/{first}/trajectory.png" in md and f'href="episodes/{first}/trajectory.png"' in html


def test_failures_are_isolated_recorded_and_the_batch_goes_on(tmp_path, monkeypatch, capsys):
    """A segfaulting worker (for real, via the test hook), an episode that raises (a real start-up
    error: its first route edge is too short for the gap), one that exceeds timeout_s (a real 600 s episode) and
    one that succeeds after them on a replaced worker."""
    suite_file = tmp_path / "faults.yaml"
    suite_file.write_text(f"""
name: faults
base: {ROUNDABOUT}
set: {{duration_s: 2.0, output.plot: false}}
episodes:
  - {{name: segv}}
  - {{name: slow, duration_s: 600.0}}
  - {{name: broken, ego.initial_gap_m: 200.0, target.route: [rE_rN]}}
  - {{name: fine}}
timeout_s: 8
""")
    monkeypatch.setenv(FAULT_ENV, json.dumps({"segv": "segv"}))
    out = tmp_path / "out"
    code = cli_main(["batch", str(suite_file), "--workers", "2", "--out", str(out), "--no-progress"])
    assert code == 1
    line = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert line["episodes"] == 4 and line["failed"] == 3
    table = pd.read_parquet(out / "results.parquet").set_index("name")
    assert table.loc["segv", "batch_status"] == "crashed"
    assert "SIGSEGV" in table.loc["segv", "error"]
    assert table.loc["slow", "batch_status"] == "timeout" and "timeout_s=8" in table.loc["slow", "error"]
    assert table.loc["broken", "batch_status"] == "error"
    assert "RouteError" in table.loc["broken", "error"] and "need 214.4 m" in table.loc["broken", "error"]
    assert table.loc["fine", "batch_status"] == "ok" and table.loc["fine", "status"] == "completed"
    # No half-written episode folders of the killed workers are left behind.
    assert sorted(p.name for p in (out / "episodes").iterdir()) == [table.loc["fine", "episode_id"]]
    report = (out / "report.md").read_text()
    assert "## Failures" in report and "SIGSEGV" in report and "timeout" in report
    assert "| roundabout | 1 / 4 |" in report  # failures count in the aggregates, metrics over the ok one


def test_kill_9_then_resume_loses_nothing_and_runs_each_episode_once(tmp_path, smoke_one_worker):
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-m", "cosim", "batch", str(SMOKE), "--workers", "2", "--out", str(out),
                             "--no-progress"], cwd=REPO, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    workers: set[int] = set()
    deadline = time.monotonic() + 120
    try:
        while not list((out / "results").glob("*.json")):
            assert proc.poll() is None, proc.stderr.read().decode()
            assert time.monotonic() < deadline, "no episode finished in 120 s"
            workers.update(descendants_of(proc.pid))
            time.sleep(0.05)
        workers.update(descendants_of(proc.pid))
        os.kill(proc.pid, signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    assert len(workers) >= 3, f"expected a fork server and two workers, saw {workers}"
    t0 = time.monotonic()
    while any(alive(pid) for pid in workers) and time.monotonic() - t0 < 5:
        time.sleep(0.1)
    assert not any(alive(pid) for pid in workers), "workers outlived the killed batch"

    suite = load_suite(SMOKE)
    done = {p.stem for p in (out / "results").glob("*.json")}
    assert 1 <= len(done) < 4
    for name in done:  # every record on disk is complete
        assert json.loads((out / "results" / f"{name}.json").read_text())["batch_status"] == "ok"
        assert (out / "episodes" / name / "summary.json").is_file()

    result = run_suite(suite, out, workers=2)
    assert result.ok and result.n_skipped == len(done) and result.n_run == 4 - len(done)
    table = pd.read_parquet(result.table_parquet)
    assert sorted(table["episode_id"]) == sorted(e.episode_id for e in suite.episodes)
    assert table["episode_id"].is_unique and set(table["batch_status"]) == {"ok"}
    assert all(json.loads((out / "results" / f"{i}.json").read_text())["attempt"] == 1 for i in table["episode_id"])
    assert not [p for d in ("episodes", "results") for p in (out / d).iterdir() if p.name.startswith(".")]
    assert sorted(p.name for p in (out / "episodes").iterdir()) == sorted(table["episode_id"])
    # Determinism: killed + resumed on 2 workers gives the same metrics as one uninterrupted worker.
    pd.testing.assert_frame_equal(comparable(table), comparable(smoke_one_worker[1]), check_exact=True)

    again = run_suite(suite, out, workers=2)  # nothing left to do
    assert again.n_run == 0 and again.n_skipped == 4


@pytest.mark.ray
def test_ray_backend_gives_the_same_metrics_as_local(tmp_path, smoke_one_worker):
    ray = pytest.importorskip("ray")
    if ray.is_initialized():
        ray.shutdown()
    suite = load_suite(SMOKE)
    result = run_suite(suite, tmp_path / "ray", workers=2, backend="ray")
    assert result.ok and result.n_run == 4
    assert not ray.is_initialized()  # the local Ray it started is shut down again
    table = pd.read_parquet(result.table_parquet)
    records = [json.loads((result.out_dir / "results" / f"{i}.json").read_text()) for i in table["episode_id"]]
    assert {r["backend"] for r in records} == {"ray"}
    pd.testing.assert_frame_equal(comparable(table), comparable(smoke_one_worker[1]), check_exact=True)


def test_a_second_batch_on_the_same_folder_is_refused(tmp_path):
    import fcntl

    from cosim.errors import UserError

    out = tmp_path / "out"
    out.mkdir()
    with open(out / ".lock", "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(UserError, match="another cosim batch is running"):
            run_suite(load_suite(SMOKE), out, workers=1)
    assert not list((out / "results").glob("*.json")) and not (out / "suite.yaml").exists()


# ------------------------------------------------------------------ hostile suites (issue 12)

def test_a_huge_matrix_is_refused_before_any_episode_is_built():
    """10^7 episodes used to validate silently for minutes: the count comes first."""
    data = {"base": ROUNDABOUT, "matrix": {f"k{i}": list(range(10)) for i in range(7)}}
    t0 = time.monotonic()
    with pytest.raises(ScenarioError, match="10000000 episodes .* more than the limit of 10000; .* --max-episodes 10000000"):
        suite_from_dict(data, source="big.yaml")
    assert time.monotonic() - t0 < 2.0
    small = {"base": ROUNDABOUT, "matrix": {"seed": [0, 1, 2]}}
    with pytest.raises(ScenarioError, match="3 episodes .* more than the limit of 2"):
        suite_from_dict(small, max_episodes=2)
    assert len(suite_from_dict(small, max_episodes=3).episodes) == 3


def test_empty_matrix_only_on_purpose_and_one_scenario_listed_once():
    with pytest.raises(ScenarioError, match=r"matrix: is empty; list values under it, or write `matrix: \{\}`"):
        suite_from_dict({"base": ROUNDABOUT, "matrix": None}, source="s.yaml")
    assert len(suite_from_dict({"base": ROUNDABOUT, "matrix": {}}).episodes) == 1  # written {} on purpose
    with pytest.raises(ScenarioError) as info:  # seed 0 is the base's own seed
        suite_from_dict({"base": ROUNDABOUT, "episodes": [{"seed": 0}, {"name": "roundabout"}]}, source="s.yaml")
    first, second = episode_id({"seed": 0}), episode_id({"name": "roundabout"})
    assert f"episodes {first} (seed=0) and {second} (name=roundabout) are the same scenario; list it once" in str(info.value)
    with pytest.raises(ScenarioError, match="are the same scenario"):
        suite_from_dict({"base": ROUNDABOUT, "matrix": {"perturbation.level": [0, 0.0]}})


def test_a_corrupt_network_fails_validation_before_the_batch(tmp_path):
    bad = tmp_path / "bad.net.xml"
    bad.write_text('<net version="1.9"><edge id="a"')
    with pytest.raises(NetworkError, match=f"s.yaml: episode .*: {bad}: cannot be read as a SUMO network"):
        suite_from_dict({"base": ROUNDABOUT, "matrix": {"network": ["roundabout", str(bad)]}}, source="s.yaml")


def test_batch_announces_its_size_marks_its_folder_and_resumes(tmp_path, capsys):
    suite = tmp_path / "one.yaml"
    suite.write_text(f"name: one\nbase: {ROUNDABOUT}\nset: {{duration_s: 1.0, output.plot: false}}\n")
    out = tmp_path / "out"
    assert cli_main(["batch", str(suite), "--out", str(out), "--no-progress"]) == 0
    err = capsys.readouterr().err
    assert f"cosim batch: one: 1 episodes, 0 done already, 1 to run on 1 local worker; {out}" in err
    from cosim.outputs import read_marker

    assert read_marker(out)["kind"] == "batch"
    assert read_marker(next((out / "episodes").iterdir()))["kind"] == "run"
    (out / "my_notes.txt").write_text("mine")  # a resumable folder keeps what the user adds
    assert cli_main(["batch", str(suite), "--out", str(out), "--no-progress"]) == 0
    assert "1 episodes, 1 done already, 0 to run" in capsys.readouterr().err
    assert (out / "my_notes.txt").read_text() == "mine"
