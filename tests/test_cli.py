"""The `cosim` command: exit codes, one-line errors, outputs. Runs the real installed entry point."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]


def cosim(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "cosim", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def assert_user_error(proc, *needles):
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


def scenario_file(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BASE = "name: t\nnetwork: roundabout\nduration_s: 3\n"


@pytest.mark.parametrize("text, needles", [
    ("name: t\nnetwork: [roundabout\n", ["s.yaml", "malformed YAML"]),
    (BASE + "targte: {}\n", ["targte: unknown key", "did you mean 'target'"]),
    (BASE + "seed: many\n", ["seed: expected an integer", "'many'"]),
    (BASE.replace("duration_s: 3", "duration_s: -5"), ["duration_s: must be in (0, 14400]"]),
    (BASE + "step_s: 0\n", ["step_s: must be in [0.001, 1]"]),
    ("name: t\nnetwork: no_such_net\n", ["no_such_net"]),
    ("name: t\nnetwork: sumo:NoSuchFolder\n", ["sumo:NoSuchFolder"]),
    ("name: t\nnetwork: missing.net.xml\n", ["missing.net.xml"]),
    (BASE + "target: {route: [oE_rE, not_an_edge]}\n", ["target.route[1]", "not_an_edge"]),
])
def test_bad_input_exits_2_with_one_line(tmp_path, text, needles):
    assert_user_error(cosim("run", scenario_file(tmp_path, text), "--out", tmp_path / "out"), *needles)
    assert not (tmp_path / "out").exists()


def test_missing_scenario_and_non_network_file(tmp_path):
    assert_user_error(cosim("run", tmp_path / "none.yaml"), "none.yaml", "not found")
    fake = tmp_path / "fake.net.xml"
    fake.write_text("<routes><vehicle id='x'/></routes>")
    assert_user_error(cosim("run", scenario_file(tmp_path, f"name: t\nnetwork: {fake.name}\n")), "fake.net.xml")
    garbage = tmp_path / "garbage.net.xml"
    garbage.write_bytes(b"\x00\x01not xml at all")
    assert_user_error(cosim("run", scenario_file(tmp_path, f"name: t\nnetwork: {garbage.name}\n")), "garbage.net.xml")


def test_impossible_route(tmp_path, two_islands_net):
    p = scenario_file(tmp_path, f"name: t\nnetwork: {two_islands_net}\nduration_s: 3\ntarget: {{route: [A, B]}}\n")
    assert_user_error(cosim("run", p, "--out", tmp_path / "o"), "target.route[1]", "cannot be reached")


def test_bad_override(tmp_path):
    p = scenario_file(tmp_path, BASE)
    assert_user_error(cosim("run", p, "--set", "ego.modle=bicycle"), "ego.modle: unknown key", "ego.model")
    assert_user_error(cosim("run", p, "--set", "seed"), "expected KEY=VALUE")


def test_networks_table():
    proc = cosim("networks")
    assert proc.returncode == 0, proc.stderr
    out = proc.stdout
    for name in ("roundabout", "roundabout2", "grid", "town", "sumo:A10KW", "sumo:DRT"):
        assert name in out
    header = out.splitlines()[0].lower()
    for col in ("junctions", "roundabouts", "traffic lights", "km"):
        assert col in header


def test_run_writes_a_complete_output_dir(tmp_path):
    out = tmp_path / "run"
    proc = cosim("run", REPO / "scenarios" / "roundabout.yaml", "--set", "duration_s=8", "--set", "seed=4",
                 "--out", out)
    assert proc.returncode == 0, proc.stderr
    printed = json.loads(proc.stdout.strip().splitlines()[-1])
    summary = json.loads((out / "summary.json").read_text())
    assert printed["seed"] == summary["seed"] == 4
    for key in ("status", "route_completion", "route_completion_distance", "infraction_score", "driving_score",
                "mte", "cd", "collisions", "lane_invasions", "mpc_failures", "seed"):
        assert key in summary
    for key in ("route_completion", "route_completion_distance", "infraction_score", "driving_score"):
        assert 0.0 <= summary[key] <= 1.0
    for name in ("log.npz", "trajectory.png", "run.sumocfg", "scenario.yaml", "sumo.log"):
        assert (out / name).is_file(), name
    log = np.load(out / "log.npz")
    assert len(log["frame"]) == 80
    for col in ("ego_x", "ego_y", "ego_yaw", "ego_v", "target_x", "target_v", "throttle", "steer",
                "label_throttle", "label_steer"):
        assert col in log.files
    assert "roundabout.net.xml" in (out / "run.sumocfg").read_text()
    assert "Warning" not in proc.stderr  # SUMO's chatter stays in sumo.log
    assert [p.name for p in tmp_path.iterdir()] == ["run"]  # no temp dirs left behind


def test_internal_errors_exit_1_with_one_line(monkeypatch, capsys):
    """A bug (not bad input) must not look like a user error, and must not dump a traceback."""
    from cosim import cli, runner

    def broken(*_args, **_kwargs):
        raise RuntimeError("solver state corrupted")

    monkeypatch.setattr(runner, "run", broken)
    code = cli.main(["run", str(REPO / "scenarios" / "roundabout.yaml"), "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1
    assert err == ["cosim: internal error: RuntimeError: solver state corrupted (set COSIM_DEBUG=1 for a traceback)"]


def test_run_refuses_to_replace_a_folder_that_is_not_a_result(tmp_path):
    (tmp_path / "mycode.py").write_text("precious")
    proc = cosim("run", REPO / "scenarios" / "roundabout.yaml", "--set", "duration_s=2", "--out", ".", cwd=tmp_path)
    assert_user_error(proc, "current folder")
    proc = cosim("run", REPO / "scenarios" / "roundabout.yaml", "--set", "duration_s=2", "--out", tmp_path)
    assert_user_error(proc, "not written by cosim")
    assert (tmp_path / "mycode.py").read_text() == "precious"


# ---------------------------------------------------------------------- help and argument errors
def _subparsers(parser, path=("cosim",)):
    """(command path, parser) for the top level and every subcommand, nested ones too."""
    import argparse

    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _subparsers(sub, path + (name,))


def test_every_option_of_every_subcommand_has_help_naming_its_default():
    import argparse

    from cosim.cli import _parser

    missing = []
    for path, parser in _subparsers(_parser()):
        formatter = parser._get_formatter()
        for action in parser._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            name = "/".join(action.option_strings) or action.dest
            text = formatter._get_help_string(action) if action.help else ""
            if not text:
                missing.append(f"{' '.join(path)} {name}: no help")
            elif action.option_strings and not action.required and "default" not in text.lower():
                missing.append(f"{' '.join(path)} {name}: help does not say its default")
            elif "(default: )" in text:
                missing.append(f"{' '.join(path)} {name}: empty default")
    assert not missing, "\n".join(missing)
    # and the formatter really prints them
    assert "(default: 1)" in subprocess.run([sys.executable, "-m", "cosim", "batch", "-h"], capture_output=True,
                                            text=True).stdout


def test_cosim_alone_prints_the_help(capsys):
    from cosim.cli import main

    assert main([]) == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: cosim") and "run" in err and "batch" in err and "bench" in err


@pytest.mark.parametrize("argv, shown", [
    (["bench", "foo"], "argument BENCH: invalid choice: 'foo'"),
    (["train", "nosuch", "--data", "d", "--out", "o"], "argument MODEL: invalid choice"),
    (["data", "sizes", "x"], "argument ACTION: invalid choice"),
    (["nosuch"], "argument COMMAND: invalid choice"),
])
def test_argument_errors_name_what_the_help_shows(argv, shown, capsys):
    from cosim.cli import main

    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert shown in err
    assert "argument what" not in err and "argument kind" not in err and "argument command" not in err


def test_bench_takes_set_like_run(capsys):
    from cosim.cli import main

    assert main(["bench", "mpc", "--set", "network=sumo:nosuch"]) == 2  # reaches the scenario: a network error
    assert "sumo:nosuch" in capsys.readouterr().err
    assert main(["bench", "render", "--set", "seed=3"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["cosim: error: --set seed: bench render takes only --set network=..."]


def test_a_suite_given_to_run_says_to_use_batch(tmp_path):
    proc = cosim("run", REPO / "suites" / "smoke.yaml")
    assert_user_error(proc, "smoke.yaml: this is a suite", "cosim batch")
