"""Scenario loading: types, units, dotted-path errors, overrides, path resolution."""

import dataclasses
from pathlib import Path

import pytest

from cosim.errors import ScenarioError
from cosim.scenario import Scenario, apply_overrides, load_scenario, parse_override, scenario_from_dict

REPO = Path(__file__).resolve().parents[1]


def write(tmp_path, text, name="s.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_every_shipped_scenario_loads():
    files = sorted((REPO / "scenarios").glob("*.yaml"))
    assert len(files) >= 6
    for f in files:
        s = load_scenario(f)
        assert isinstance(s, Scenario)
        assert s.n_steps == round(s.duration_s / s.step_s)


def test_defaults_match_released_code():
    s = scenario_from_dict({"name": "x", "network": "roundabout"})
    assert s.duration_s == 100.0 and s.step_s == 0.1 and s.n_steps == 1000
    assert s.ego.paper.length_m == pytest.approx(3.705369)
    assert s.ego.paper.accel_per_throttle_mps2 == 7.1 and s.ego.paper.steer_gain_rad == 3.0
    assert s.ego.paper.drag_per_s * s.step_s == pytest.approx(1 / 19.8)
    assert s.controller.mpc.horizon_steps == 10 and s.controller.mpc.dt_s == 0.1
    assert s.perturbation.period_frames == 40 and s.perturbation.duration_frames == 3
    assert s.target.speed_factor == 0.6
    assert s.metrics.lost_distance_m == 30.0 and s.metrics.max_lost_frames == 3


def test_config_is_frozen():
    s = scenario_from_dict({"name": "x", "network": "roundabout"})
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.seed = 3  # type: ignore[misc]


@pytest.mark.parametrize("text, expected", [
    ("name: x\nnetwork: roundabout\ntarget: {sped_factor: 0.5}\n", "target.sped_factor: unknown key; did you mean 'target.speed_factor'?"),
    ("name: x\nnetwork: roundabout\negoo: {}\n", "egoo: unknown key; did you mean 'ego'?"),
    ("name: x\nnetwork: roundabout\nduration_s: fast\n", "duration_s: expected a number, got 'fast'"),
    ("name: x\nnetwork: roundabout\nseed: 1.5\n", "seed: expected an integer"),
    ("name: x\nnetwork: roundabout\nduration_s: -3\n", "duration_s: must be in (0, 14400], got -3.0"),
    ("name: x\nnetwork: roundabout\nduration_s: 0\n", "duration_s: must be in (0, 14400]"),
    ("name: x\nnetwork: roundabout\nstep_s: 0\n", "step_s: must be in [0.001, 1]"),
    ("name: x\nnetwork: roundabout\nego: {paper: {length_m: -1}}\n", "ego.paper.length_m: must be in [0.5, 20]"),
    ("name: x\nnetwork: roundabout\nego: {model: tank}\n", "ego.model: expected 'paper' or 'bicycle'"),
    ("name: x\nnetwork: roundabout\ncontroller: {type: pid}\n", "controller.type: unknown controller 'pid' (registered: 'mpc', 'mpc_slsqp', 'policy')"),
    ("name: x\nnetwork: roundabout\ntarget: {route: []}\n", "target.route: must be 'random' or a non-empty list"),
    ("name: x\nnetwork: roundabout\ntarget: {brakes: [{at_s: 500}]}\n", "target.brakes[0].at_s: 500.0 is after duration_s"),
    ("name: x\nnetwork: roundabout\nperturbation: {level: -0.1}\n", "perturbation.level: must be in [0, 5]"),
    ("network: roundabout\n", "name: required key is missing"),
    ("name: x\nnetwork: roundabout\ntarget: [1, 2]\n", "target: expected a mapping"),
])
def test_bad_values_name_the_field(tmp_path, text, expected):
    with pytest.raises(ScenarioError) as err:
        load_scenario(write(tmp_path, text))
    assert expected in str(err.value)
    assert str(err.value).startswith(str(tmp_path / "s.yaml"))
    assert "\n" not in str(err.value)


def test_malformed_yaml_reports_line(tmp_path):
    with pytest.raises(ScenarioError, match=r"malformed YAML \(line 3"):
        load_scenario(write(tmp_path, "name: x\nnetwork: roundabout\ntarget: : :\n"))


def test_missing_file_and_non_mapping(tmp_path):
    with pytest.raises(ScenarioError, match="scenario file not found"):
        load_scenario(tmp_path / "nope.yaml")
    with pytest.raises(ScenarioError, match="expected a mapping"):
        load_scenario(write(tmp_path, "- a\n- b\n"))


def test_overrides_apply_and_are_validated(tmp_path):
    p = write(tmp_path, "name: x\nnetwork: roundabout\n")
    s = load_scenario(p, ["seed=7", "target.speed_factor=0.5", "target.route=[e1, e2]", "ego.model=bicycle"])
    assert s.seed == 7 and s.target.speed_factor == 0.5 and s.target.route == ("e1", "e2")
    assert s.ego.model == "bicycle" and s.ego.length_m == s.ego.bicycle.length_m
    with pytest.raises(ScenarioError, match="target.sped: unknown key"):
        load_scenario(p, ["target.sped=1"])
    with pytest.raises(ScenarioError, match="expected KEY=VALUE"):
        parse_override("seed")
    with pytest.raises(ScenarioError, match="seed is not a mapping"):
        apply_overrides({"seed": 1}, ["seed.x=2"])


def test_paths_resolve_relative_to_the_yaml(tmp_path):
    sub = tmp_path / "deep"
    sub.mkdir()
    p = write(sub, "name: x\nnetwork: ../nets/a.net.xml\noutput: {dir: out}\n")
    s = load_scenario(p)
    assert s.network == str((tmp_path / "nets" / "a.net.xml").resolve())
    assert s.output.dir == str((sub / "out").resolve())
    assert load_scenario(p, ["network=sumo:A10KW"]).network == "sumo:A10KW"
    assert load_scenario(p, ["network=town"]).network == "town"


def test_perturbation_schedule_matches_release():
    s = scenario_from_dict({"name": "x", "network": "r", "perturbation": {"level": 0.3}})
    active = [f for f in range(120) if s.perturbation.active(f)]
    assert active == [30, 31, 32, 70, 71, 72, 110, 111, 112]
    assert not scenario_from_dict({"name": "x", "network": "r"}).perturbation.active(30)


def test_documented_defaults_are_the_real_defaults():
    import yaml

    text = (REPO / "docs" / "scenarios.md").read_text()
    block = text.split("```yaml\n", 1)[1].split("```", 1)[0]
    documented = yaml.safe_load(block)
    assert scenario_from_dict(documented) == scenario_from_dict({"name": "example", "network": "roundabout"})
    assert documented == scenario_from_dict({"name": "example", "network": "roundabout"}).to_dict()


def test_exponent_numbers_are_numbers(tmp_path):
    s = load_scenario(write(tmp_path, "name: x\nnetwork: roundabout\nduration_s: 1e2\nstep_s: 5e-2\n"))
    assert s.duration_s == 100.0 and s.step_s == 0.05
    with pytest.raises(ScenarioError, match="duration_s: expected a number, got '1e'"):
        load_scenario(write(tmp_path, "name: x\nnetwork: roundabout\nduration_s: 1e\n"))


def test_path_overrides_are_relative_to_the_current_folder(tmp_path, monkeypatch):
    sub = tmp_path / "scen"
    sub.mkdir()
    p = write(sub, "name: x\nnetwork: roundabout\n")
    monkeypatch.chdir(tmp_path)
    s = load_scenario(p, ["network=nets/a.net.xml", "output.dir=out/run1"])
    assert s.network == str(tmp_path / "nets" / "a.net.xml")
    assert s.output.dir == str(tmp_path / "out" / "run1")
    assert load_scenario(p, {"network": "sumo:DRT"}).network == "sumo:DRT"


# ------------------------------------------------------------------ ranges (issue 12 item 4)

def config_fields():
    """(dotted key, config class, field name, type) of every scalar-or-list field a scenario has,
    registry sections included (controller.*, perception.*, sensors.*, ego.paper/bicycle)."""
    import dataclasses
    import typing

    from cosim import registry
    from cosim.scenario import Scenario

    out = []

    def walk(cls, prefix):
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            if not f.init or f.name in ("source", "label", "sections"):
                continue
            tp = hints[f.name]
            if dataclasses.is_dataclass(tp):
                walk(tp, f"{prefix}{f.name}.")
            elif typing.get_origin(tp) is tuple and dataclasses.is_dataclass(typing.get_args(tp)[0]):
                walk(typing.get_args(tp)[0], f"{prefix}{f.name}[].")
            else:
                out.append((f"{prefix}{f.name}", cls, f.name, tp, f.default))

    walk(Scenario, "")
    for kind, prefix in (("controller", "controller."), ("perception", "perception."), ("sensor", "sensors.")):
        for name, cls in registry.sections(kind).items():
            walk(cls, f"{prefix}{name}.")
    return out


def _is_numeric(tp) -> bool:
    import typing

    if typing.get_origin(tp) is tuple:
        tp = typing.get_args(tp)[0]
    return tp in (int, float)


def test_every_numeric_field_has_a_documented_range_that_holds_its_default():
    from cosim.scenario import field_range

    text = (REPO / "docs" / "scenarios.md").read_text()
    table = text.split("## Ranges", 1)[1]
    numeric = [row for row in config_fields() if _is_numeric(row[3])]
    assert len(numeric) > 100
    problems = []
    for dotted, cls, name, tp, default in numeric:
        rng = field_range(cls, name)
        if rng is None:
            problems.append(f"{dotted}: no range (add it to cosim.scenario.FIELD_RANGES)")
            continue
        for value in (default if isinstance(default, tuple) else (default,)):
            if isinstance(value, (int, float)) and value not in rng:
                problems.append(f"{dotted}: default {value} outside {rng}")
        if f"| `{dotted}` | `{rng}` |" not in table:
            problems.append(f"docs/scenarios.md: no row | `{dotted}` | `{rng}` |")
    assert not problems, "\n".join(problems)


def _outside(rng, integer: bool):
    values = []
    for bound, is_open, step in ((rng.lo, rng.lo_open, -1), (rng.hi, rng.hi_open, 1)):
        if integer:
            values.append(int(bound) + step if not is_open else int(bound))
        else:
            values.append(bound if is_open else bound + step * max(1e-6, abs(bound) * 1e-6))
    return values


def test_values_just_outside_every_range_are_rejected_naming_the_field():
    import typing

    from cosim.scenario import apply_overrides, field_range

    checked = 0
    for dotted, cls, name, tp, _default in config_fields():
        if not _is_numeric(tp):
            continue
        rng = field_range(cls, name)
        is_list = typing.get_origin(tp) is tuple
        integer = (typing.get_args(tp)[0] if is_list else tp) is int
        for value in _outside(rng, integer):
            shown = [value, value] if is_list else value
            if "[]." in dotted:  # a field of a list entry: target.brakes[].at_s
                head, field = dotted.split("[].")
                data = apply_overrides({"name": "x", "network": "roundabout"}, {head: [{"at_s": 1.0, field: shown}]})
                where = f"{head}[0].{field}"
            else:
                data = apply_overrides({"name": "x", "network": "roundabout"}, {dotted: shown})
                where = dotted
            with pytest.raises(ScenarioError) as info:
                scenario_from_dict(data)
            assert f"{where}: must be in {rng}" in str(info.value), (dotted, value, str(info.value))
            checked += 1
    assert checked > 200


@pytest.mark.parametrize("step, ok", [(0.1, True), (0.05, True), (0.001, True), (0.033, True),
                                      (0.0333, False), (0.0125, False), (1 / 30, False)])
def test_step_must_be_whole_milliseconds(step, ok):
    """SUMO's clock counts milliseconds: 0.0333 s would run SUMO at 0.033 s while cosim counted 0.0333."""
    data = {"name": "x", "network": "roundabout", "step_s": step}
    if ok:
        assert scenario_from_dict(data).step_s == step
    else:
        with pytest.raises(ScenarioError, match="step_s: must be a whole number of milliseconds"):
            scenario_from_dict(data)


def test_duplicated_keys_name_both_lines_and_bombs_are_bounded(tmp_path):
    path = write(tmp_path, "name: x\nnetwork: roundabout\nseed: 1\nduration_s: 5\nseed: 2\n")
    with pytest.raises(ScenarioError, match=r"s.yaml \(line 5\): key 'seed' is written twice \(lines 3 and 5\); keep one"):
        load_scenario(path)
    bomb = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + "".join(
        f"{n}: &{n} [{', '.join(['*' + p] * 10)}]\n" for p, n in zip("abcdefg", "bcdefgh"))
    path = write(tmp_path, bomb + "name: x\nnetwork: roundabout\nseed: *h\n")  # 10^8 values in 300 bytes
    with pytest.raises(ScenarioError, match="alias bomb") as info:
        load_scenario(path)
    assert len(str(info.value)) < 300
    # Aliases within the bound still work, and the value is never formatted whole into a message.
    path = write(tmp_path, "name: x\nnetwork: roundabout\nseed: [&x [1, 2, 3], *x, *x, *x]\n")
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    assert "seed: expected an integer, got [[1, 2, 3], [1, 2, 3], [1, 2, 3], [1, 2, 3]]" in str(info.value)
    long = write(tmp_path, "name: x\nnetwork: roundabout\nseed: [" + ", ".join(["12345"] * 5000) + "]\n")
    with pytest.raises(ScenarioError) as info:
        load_scenario(long)
    assert len(str(info.value)) < 300 and "..." in str(info.value)


def test_a_network_override_names_what_ran():
    s = load_scenario(REPO / "scenarios" / "roundabout.yaml", ["network=sumo:grid6"])
    assert s.name == "roundabout" and s.title == "roundabout-grid6" and "label" not in s.to_dict()
