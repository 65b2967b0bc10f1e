"""Hostile and careless input (issue 12): every bad scenario, `--set`, `--out`, suite and render input
is exit 2 with one line on stderr, no traceback, within 30 s, and uses bounded memory.

The corpus runs the CLI in-process (`cosim.cli.main`) where it can; a few cases run `python -m cosim`
to check the real exit status and stderr, and a real Ctrl-C."""

import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

from cosim.cli import main as cli_main

REPO = Path(__file__).resolve().parents[1]
ROUNDABOUT = str(REPO / "scenarios" / "roundabout.yaml")
SMOKE = str(REPO / "suites" / "smoke.yaml")
GOOD = "name: g\nnetwork: roundabout\nduration_s: 2\n"
BOMB = ('a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n'
        + "".join(f"{n}: &{n} [{', '.join(['*' + p] * 9)}]\n" for p, n in zip("abcdefgh", "bcdefghi")))
FLOW_BOMB = "[&a [1, 1, 1, 1, 1, 1, 1, 1, 1], " + ", ".join(
    f"&{n} [{', '.join(['*' + p] * 9)}]" for p, n in zip("abcdefgh", "bcdefghi")) + "]"


def _files(tmp: Path) -> dict:
    """The files the corpus refers to, written once."""
    corrupt_net = tmp / "corrupt.net.xml"
    corrupt_net.write_text('<net version="1.9"><edge id="a" from="x"')
    files = {
        "dir": tmp / "a_folder",
        "binary": b"\x00\xff\xfe\x00" * 100,
        "empty": "",
        "list": "- 1\n- 2\n",
        "malformed": "name: x\nnetwork: [roundabout\n",
        "dup": "name: x\nnetwork: roundabout\nseed: 1\nseed: 2\n",
        "dup_nested": "name: x\nnetwork: roundabout\ntarget: {speed_factor: 0.5, speed_factor: 0.6}\n",
        "bomb_seed": BOMB + "name: x\nnetwork: roundabout\nseed: *i\n",
        "bomb_target": BOMB + "name: x\nnetwork: roundabout\ntarget: {route: *i}\n",
        "recursive": "name: x\nnetwork: roundabout\ntarget: &t {brakes: [*t]}\n",
        "deep": "name: x\nnetwork: roundabout\nseed: " + "[" * 3000 + "]" * 3000 + "\n",
        "huge_int": "name: x\nnetwork: roundabout\nseed: " + "9" * 5000 + "\n",
        "too_big": "name: x\nnetwork: roundabout\n" + "# padding\n" * 120_000,
        "unknown_key": GOOD + "sed: 3\n",
        "wrong_type": GOOD + "seed: three\n",
        "suite_as_scenario": f"base: {ROUNDABOUT}\nmatrix: {{seed: [0, 1]}}\n",
        "slash_name": "name: a/b\nnetwork: roundabout\n",
        "long_name": f"name: {'n' * 300}\nnetwork: roundabout\n",
        "no_network": "name: x\n",
        "network_missing": "name: x\nnetwork: no_such_net.net.xml\n",
        "network_corrupt": f"name: x\nnetwork: {corrupt_net}\nduration_s: 2\n",
        "nan": GOOD + "target: {speed_factor: .nan}\n",
        "inf": GOOD + "traffic: {vehicles_per_hour: .inf}\n",
        "key_is_list": GOOD + "[1, 2]: 3\n",
        "many_brakes_late": GOOD + "target: {brakes: [{at_s: 50}]}\n",
        # suites
        "s_bomb": BOMB + f"base: {ROUNDABOUT}\nmatrix: {{seed: *i}}\n",
        "s_empty_matrix": f"base: {ROUNDABOUT}\nmatrix:\n",
        "s_empty_episodes": f"base: {ROUNDABOUT}\nepisodes:\n",
        "s_dup_key": f"base: {ROUNDABOUT}\nmatrix: {{seed: [0]}}\nmatrix: {{seed: [1]}}\n",
        "s_too_many": f"base: {ROUNDABOUT}\nmatrix:\n" + "".join(
            f"  k{i}: [{', '.join(str(v) for v in range(10))}]\n" for i in range(5)),
        "s_same_scenario": f"base: {ROUNDABOUT}\nepisodes: [{{seed: 0}}, {{}}]\n",
        "s_same_value": f"base: {ROUNDABOUT}\nmatrix: {{perturbation.level: [0, 0.0]}}\n",
        "s_corrupt_net": f"base: {ROUNDABOUT}\nmatrix: {{network: [roundabout, {corrupt_net}]}}\n",
        "s_no_base": "matrix: {seed: [0]}\n",
        "s_bad_key": f"base: {ROUNDABOUT}\nmatrx: {{seed: [0]}}\n",
        "s_bad_value": f"base: {ROUNDABOUT}\nmatrix: {{seed: [0, -5]}}\n",
        "s_timeout": f"base: {ROUNDABOUT}\ntimeout_s: -1\n",
        "s_name": f"base: {ROUNDABOUT}\nname: '../escape'\n",
        "s_base_missing": "base: nowhere.yaml\n",
        "s_matrix_scalar": f"base: {ROUNDABOUT}\nmatrix: {{seed: 4}}\n",
    }
    paths = {}
    for key, content in files.items():
        if isinstance(content, Path):
            content.mkdir()
            paths[key] = str(content)
            continue
        path = tmp / f"{key}.yaml"
        path.write_bytes(content) if isinstance(content, bytes) else path.write_text(content)
        paths[key] = str(path)
    (tmp / "a_file").write_text("x")
    paths["a_file"] = str(tmp / "a_file")
    paths["user_dir"] = str(tmp / "user_dir")
    (tmp / "user_dir").mkdir()
    (tmp / "user_dir" / "results.csv").write_text("mine")
    paths["fifo"] = str(tmp / "fifo.yaml")
    os.mkfifo(paths["fifo"])
    return paths


def _corpus(f: dict, tmp: Path) -> list[tuple[str, list[str], str]]:
    """(case, argv, a piece the one-line message must contain)."""
    out = ["--out", str(tmp / "never")]
    run = lambda key, *extra: ["run", f[key], *out, "--no-progress", *extra]  # noqa: E731
    s = lambda *sets: ["run", ROUNDABOUT, *out, "--no-progress", *[a for v in sets for a in ("--set", v)]]  # noqa: E731
    batch = lambda key, *extra: ["batch", f[key], "--out", str(tmp / "never_b"), "--no-progress", *extra]  # noqa: E731
    cases = [
        # scenario files
        ("not found", ["run", str(tmp / "nope.yaml"), *out], "scenario file not found"),
        ("a folder", ["run", f["dir"], *out], "is a folder, not a scenario file"),
        ("a fifo", ["run", f["fifo"], *out], "not a regular file"),
        ("binary", run("binary"), "not a text file"),
        ("empty", run("empty"), "expected a mapping"),
        ("a list", run("list"), "expected a mapping"),
        ("malformed", run("malformed"), "malformed YAML (line"),
        ("duplicate key", run("dup"), "key 'seed' is written twice (lines 3 and 4)"),
        ("duplicate nested key", run("dup_nested"), "key 'speed_factor' is written twice"),
        ("alias bomb as seed", run("bomb_seed"), "alias bomb"),
        ("alias bomb in target", run("bomb_target"), "alias bomb"),
        ("recursive alias", run("recursive"), "recursive alias"),
        ("deep nesting", run("deep"), "nested too deeply"),
        ("5000-digit int", run("huge_int"), "cannot be read"),
        ("1.2 MB file", run("too_big"), "may have at most"),
        ("unknown key", run("unknown_key"), "did you mean 'seed'"),
        ("wrong type", run("wrong_type"), "seed: expected an integer, got 'three'"),
        ("a suite", run("suite_as_scenario"), "this is a suite"),
        ("slash in name", run("slash_name"), "name: must be a non-empty name"),
        ("long name", run("long_name"), "at most 100 characters"),
        ("no network", run("no_network"), "network: required key is missing"),
        ("missing network", run("network_missing"), "no_such_net"),
        ("corrupt network", run("network_corrupt"), "cannot be read as a SUMO network"),
        ("nan", run("nan"), "target.speed_factor: expected a number"),
        ("inf", run("inf"), "traffic.vehicles_per_hour: expected a number"),
        ("list as key", run("key_is_list"), "malformed YAML"),
        ("brake after the end", run("many_brakes_late"), "is after duration_s"),
        # --set
        ("--set without =", s("seed"), "expected KEY=VALUE"),
        ("--set empty key", s("=3"), "expected KEY=VALUE"),
        ("--set unknown", s("targte.speed_factor=1"), "did you mean 'target'"),
        ("--set list for int", s("seed=[1, 2]"), "seed: expected an integer"),
        ("--set seed -1", s("seed=-1"), "seed: must be in [0, 2147483647]"),
        ("--set seed 2^31", s("seed=2147483648"), "seed: must be in [0, 2147483647]"),
        ("--set vehicles 1e9", s("traffic.vehicles_per_hour=1e9"), "must be in [0, 10000]"),
        ("--set horizon 1e5", s("controller.mpc.horizon_steps=100000"), "must be in [1, 100]"),
        ("--set camera 1e6 px", s("sensors.camera.width_px=1000000", "sensors.camera.height_px=1000000"),
         "sensors.camera.width_px: must be in [8, 4096]"),
        ("--set duration 1e9", s("duration_s=1e9"), "duration_s: must be in (0, 14400]"),
        ("--set too many steps", s("duration_s=14400", "step_s=0.001"), "at most 200000 per episode"),
        ("--set step 0.0333", s("step_s=0.0333"), "whole number of milliseconds"),
        ("--set step 1e-7", s("step_s=1e-7"), "step_s: must be in [0.001, 1]"),
        ("--set speed 0", s("target.speed_factor=0"), "must be in (0, 2]"),
        ("--set perturbation 9", s("perturbation.level=9"), "must be in [0, 5]"),
        ("--set gap 1e6", s("ego.initial_gap_m=1e6"), "must be in (0, 200]"),
        ("--set mass 0", s("ego.paper.mass_kg=0"), "must be in [100, 100000]"),
        ("--set fov 180", s("sensors.camera.fov_deg=180"), "must be in [1, 179)"),
        ("--set target scalar", s("target=5"), "target: expected a mapping"),
        ("--set through a scalar", s("seed.x=1"), "seed is not a mapping"),
        ("--set alias bomb", s("seed=" + FLOW_BOMB), "alias bomb"),
        ("--set duplicate key", s("target={speed_factor: 1, speed_factor: 2}"), "written twice"),
        ("--set bad model", s("ego.model=tank"), "ego.model: expected 'paper' or 'bicycle'"),
        ("--set bad controller", s("controller.type=pid"), "unknown controller 'pid'"),
        ("--set bad camera", s("sensors.camera.views=[main, mian]"), "did you mean 'main'"),
        ("--set name with slash", s("name=a/b"), "without slashes"),
        ("--set 10k-char controller", s("controller.type=" + "x" * 10_000), "must name a controller type"),
        ("--set 10k-char network", s("network=" + "x" * 10_000), "at most 1000 characters, got 10000"),
        ("--set 10k-entry list", s("sensors.camera.views=[" + ", ".join(["main"] * 10_000) + "]"), "lists a camera twice"),
        # --out
        ("run --out a file", ["run", ROUNDABOUT, "--out", f["a_file"]], "is a file, not a folder"),
        ("run --out inside a file", ["run", ROUNDABOUT, "--out", f["a_file"] + "/sub"], "which is a file"),
        ("run --out too long", ["run", ROUNDABOUT, "--out", str(tmp / ("n" * 300))], "at most 255"),
        ("run --out /proc/x", ["run", ROUNDABOUT, "--out", "/proc/cosim-x/y", *SHORT], "cannot"),
        ("run --out the user's", ["run", ROUNDABOUT, "--out", f["user_dir"]], "not written by cosim"),
        ("run --out .", ["run", ROUNDABOUT, "--out", "."], "is the current folder"),
        ("run --out /", ["run", ROUNDABOUT, "--out", "/"], "is the current folder or holds it"),
        # suites
        ("suite not found", ["batch", str(tmp / "nope.yaml")], "suite file not found"),
        ("suite a folder", ["batch", f["dir"]], "is a folder, not a suite file"),
        ("suite alias bomb", batch("s_bomb"), "alias bomb"),
        ("suite empty matrix", batch("s_empty_matrix"), "matrix: is empty; list values under it, or write `matrix: {}`"),
        ("suite empty episodes", batch("s_empty_episodes"), "episodes: is empty"),
        ("suite duplicate key", batch("s_dup_key"), "key 'matrix' is written twice (lines 2 and 3)"),
        ("suite of 100000", batch("s_too_many"), "100000 episodes (10 k0 × 10 k1 × 10 k2 × 10 k3 × 10 k4), "
                                                   "more than the limit of 10000; if that is what you mean, run it "
                                                   "with --max-episodes 100000"),
        ("suite over --max-episodes", batch("s_same_value", "--max-episodes", "1"), "more than the limit of 1"),
        ("suite same scenario twice", batch("s_same_scenario"), "are the same scenario; list it once"),
        ("suite same value twice", batch("s_same_value"), "are the same scenario"),
        ("suite corrupt network", batch("s_corrupt_net"), "cannot be read as a SUMO network"),
        ("suite no base", batch("s_no_base"), "base: required key is missing"),
        ("suite unknown key", batch("s_bad_key"), "did you mean 'matrix'"),
        ("suite bad value", batch("s_bad_value"), "seed: must be in [0, 2147483647]"),
        ("suite timeout", batch("s_timeout"), "timeout_s: must be > 0"),
        ("suite bad name", batch("s_name"), "name: must be a non-empty name"),
        ("suite base missing", batch("s_base_missing"), "scenario file not found"),
        ("suite matrix scalar", batch("s_matrix_scalar"), "expected a non-empty list"),
        ("suite given to run", run("suite_as_scenario"), "run it with: cosim batch"),
        ("batch --out a file", ["batch", SMOKE, "--out", f["a_file"]], "is a file, not a folder"),
        ("batch --out /proc/x", ["batch", SMOKE, "--out", "/proc/cosim-x"], "cannot create the output folder"),
        ("batch --out the user's", ["batch", SMOKE, "--out", f["user_dir"]], "not written by cosim"),
        ("batch --workers 0", ["batch", SMOKE, "--workers", "0", "--out", str(tmp / "w0")], "--workers"),
        ("batch unreachable ray", ["batch", SMOKE, "--backend", "ray", "--ray-address", "127.0.0.1:1",
                                   "--out", str(tmp / "ray")],
         "--ray-address 127.0.0.1:1: no Ray cluster answered within 1 s" if _has_ray() else "pip install"),
        # render
        ("render --out a file", ["render", ROUNDABOUT, "--at", "1", "--out", f["a_file"]], "is a file, not a folder"),
        ("render --out the user's", ["render", ROUNDABOUT, "--at", "1", "--out", f["user_dir"]], "not written by cosim"),
        ("render --at -1", ["render", ROUNDABOUT, "--at", "-1", "--out", str(tmp / "r1")], "--at: -1.0 is outside"),
        ("render --at late", ["render", ROUNDABOUT, "--at", "1e9", "--out", str(tmp / "r2")], "is outside"),
        ("render bad --set", ["render", ROUNDABOUT, "--at", "1", "--set", "step_s=0.0005", "--out", str(tmp / "r3")],
         "step_s: must be in [0.001, 1]"),
        ("render a folder", ["render", f["dir"], "--at", "1"], "is a folder"),
    ]
    return cases


SHORT = ["--set", "duration_s=1"]


def _has_ray() -> bool:
    import importlib.util

    return importlib.util.find_spec("ray") is not None


def test_corpus_of_bad_inputs_exits_2_with_one_line(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("COSIM_RAY_CONNECT_TIMEOUT_S", "1")
    files = _files(tmp_path)
    cases = _corpus(files, tmp_path)
    assert len(cases) >= 60
    failures = []
    for name, argv, expected in cases:
        t0 = time.monotonic()
        code = cli_main(argv)
        wall = time.monotonic() - t0
        captured = capsys.readouterr()
        err = captured.err.strip()
        problems = []
        if code != 2:
            problems.append(f"exit {code}")
        if len(err.splitlines()) != 1:
            problems.append(f"{len(err.splitlines())} lines")
        if "Traceback" in err or "internal error" in err:
            problems.append("traceback")
        if not err.startswith("cosim: error: "):
            problems.append("not a cosim error line")
        if expected not in err:
            problems.append(f"missing {expected!r}")
        if len(err) > 600:
            problems.append(f"{len(err)} characters")
        if wall > 30:
            problems.append(f"{wall:.0f} s")
        if problems:
            failures.append(f"{name}: {', '.join(problems)}: {err[:300]}")
    assert not failures, "\n".join(failures)
    for leftover in ("never", "never_b", "w0", "ray", "r1", "r2", "r3"):  # nothing was written
        assert not (tmp_path / leftover).exists(), leftover
    assert (tmp_path / "user_dir" / "results.csv").read_text() == "mine"
    assert sorted(p.name for p in (tmp_path / "user_dir").iterdir()) == ["results.csv"]


def test_unreadable_scenario_and_suite(tmp_path, capsys, monkeypatch):
    """PermissionError: chmod 000 where it bites (not as root), and the same error injected."""
    scenario = tmp_path / "s.yaml"
    scenario.write_text(GOOD)
    if os.geteuid() != 0:
        scenario.chmod(0)
        assert cli_main(["run", str(scenario)]) == 2
        assert "Permission denied" in capsys.readouterr().err
        scenario.chmod(0o644)

    def denied(self, *args, **kwargs):
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "read_bytes", denied)
    for argv, what in ((["run", str(scenario)], "scenario"), (["batch", str(scenario)], "suite")):
        assert cli_main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert err == f"cosim: error: {scenario}: cannot read the {what} file (Permission denied)"


def _cosim(*argv, **kwargs):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    return subprocess.run([sys.executable, "-m", "cosim", *argv], capture_output=True, text=True, env=env,
                          timeout=60, **kwargs)


def _limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (2_000_000_000, 2_000_000_000))


def test_real_processes_exit_2_and_stay_small(tmp_path):
    """The real exit status and stderr; the alias bombs run under a 2 GB address-space limit (they
    grew `cosim run` to 9 GB before) and the suite bomb no longer hangs."""
    files = _files(tmp_path)
    for argv in (["run", files["bomb_seed"]], ["batch", files["s_bomb"], "--out", str(tmp_path / "b")],
                 ["run", files["dir"]], ["batch", SMOKE, "--out", files["a_file"]]):
        t0 = time.monotonic()
        proc = _cosim(*argv, preexec_fn=_limit_memory)
        assert proc.returncode == 2, (argv, proc.stderr)
        assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr, proc.stderr
        assert proc.stdout == "" and time.monotonic() - t0 < 30


def test_ctrl_c_says_how_to_resume(tmp_path):
    """A real SIGINT to `cosim run` (nothing is written: the folder is all or nothing), and the hint
    that batch-like commands print (resumable: the same command continues)."""
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-m", "cosim", "run", ROUNDABOUT, "--set", "duration_s=600",
                             "--out", str(out)], stderr=subprocess.PIPE, text=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        assert "step" in proc.stderr.readline()  # the episode is running
        proc.send_signal(signal.SIGINT)
        err = proc.communicate(timeout=60)[1]
    finally:
        proc.kill()
    assert proc.returncode == 130
    last = err.strip().splitlines()[-1]
    assert last == (f"cosim: interrupted; nothing was written; to run it, use the same command: "
                    f"cosim run {ROUNDABOUT} --set duration_s=600 --out {out}")
    assert not out.exists() and not list(tmp_path.iterdir())


def test_ctrl_c_in_a_batch_prints_the_command_to_resume(monkeypatch, capsys):
    import cosim.cli

    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(cosim.cli, "_dispatch", interrupted)
    assert cli_main(["batch", SMOKE, "--workers", "2", "--out", "runs/x"]) == 130
    err = capsys.readouterr().err.strip()
    assert err == f"cosim: interrupted; to resume, run the same command: cosim batch {SMOKE} --workers 2 --out runs/x"
