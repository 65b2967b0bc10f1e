"""The steppable episode, the plug-in registry, driver + expert, sensors by name, install names."""

import gc
import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

import cosim
from cosim import registry
from cosim.ego import Control
from cosim.episode import Episode
from cosim.errors import ScenarioError
from cosim.interfaces import Controller
from cosim.loop import run_episode
from cosim.scenario import scenario_from_dict

REPO = Path(__file__).resolve().parents[1]


def test_every_shipped_scenario_matches_its_stored_reference_log():
    """Refactors change no numbers: byte-identical log.npz and identical summary.json. The last bits
    depend on the CPU's SIMD paths, so the stored digests hold on the machine type that made them; on
    another, every scenario runs twice and the two runs must be byte-identical (same seed, same log)."""
    sys.path.insert(0, str(REPO / "tests"))
    from make_reference_logs import digests, machine

    reference = json.loads((REPO / "tests" / "data" / "reference_logs.json").read_text())
    files = sorted((REPO / "scenarios").glob("*.yaml"))
    assert {f.name for f in files} <= set(reference), "a new scenario needs its reference: make_reference_logs.py"
    same_machine = reference.get("_machine") == machine()
    for f in files:
        expected = reference[f.name] if same_machine else digests(f)
        assert digests(f) == expected, f.name


def test_episode_steps_like_run_episode(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=6.0, seed=4))
    reference = run_episode(s, tmp_path / "a")
    with Episode(s, tmp_path / "b") as ep:
        from cosim.controllers import make_controller

        mpc = make_controller(s.controller, ep.context)
        obs = ep.reset()
        assert obs.frame == 0 and obs.target_estimate is not None
        steps = 0
        while True:
            r = ep.step(mpc.act(obs), diagnostics=mpc.info())
            steps += 1
            if r.done:
                break
            assert r.observation.frame == steps and r.world.frame == steps
            obs = r.observation
        assert r.status == "completed" and steps == s.n_steps and r.observation is None
        for key in reference.log:
            assert np.array_equal(ep.log[key], reference.log[key]), key
        assert ep.summary(mpc) == reference.summary
        with pytest.raises(ScenarioError, match="has ended"):
            ep.step(Control(0.0, 0.0))
        obs = ep.reset()  # a second episode in the same object, SUMO restarted
        assert obs.frame == 0 and ep.steps_logged == 0


def test_episode_closes_sumo_on_exit_and_on_garbage_collection(scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=2.0))
    with Episode(s) as ep:
        ep.reset()
        ep.step(Control(0.5, 0.0))
    ep2 = Episode(s)  # would fail if the first still held libsumo
    ep2.reset()
    del ep2
    gc.collect()
    ep3 = Episode(s)
    ep3.reset()
    with pytest.raises(ScenarioError, match="before step"):
        Episode(s).step(Control(0, 0))
    ep3.close()
    ep3.close()  # idempotent


class _Constant(Controller):
    resets = 0

    def __init__(self, config, context):
        self.config, self.context = config, context

    def reset(self):
        type(self).resets += 1

    def act(self, obs):
        return Control(self.config.throttle, self.config.steer)

    def info(self):
        return {"const_calls": 1, "const_ms": 0.5}


@dataclass(frozen=True)
class _ConstantConfig:
    throttle: float = 0.3
    steer: float = 0.0


@pytest.fixture
def constant_controller():
    registry.register("controller", "test_constant", _Constant, section="test_constant", config=_ConstantConfig,
                      replace=True)
    yield
    registry._TABLES["controller"].pop("test_constant", None)


def test_a_registered_controller_plugs_in_without_editing_the_scenario_module(tmp_path, scenario_dict,
                                                                             constant_controller):
    s = scenario_from_dict(scenario_dict(duration_s=3.0, controller={"type": "test_constant",
                                                                     "test_constant": {"throttle": 0.7}}))
    assert s.controller.params == _ConstantConfig(0.7, 0.0)
    before = _Constant.resets
    r = run_episode(s, tmp_path)
    assert _Constant.resets == before + 1  # reset() at the start of every episode
    assert np.all(r.log["throttle"] == 0.7)
    assert "const_calls" in r.log and "const_ms" not in r.log  # *_ms are timings, not log columns
    assert r.timings["const_ms_median"] == 0.5
    with pytest.raises(ScenarioError, match=r"controller\.test_constan: unknown key; did you mean 'controller\.test_constant'"):
        scenario_from_dict(scenario_dict(controller={"type": "test_constant", "test_constan": {}}))


def test_expert_labels_are_logged_and_never_applied(tmp_path, scenario_dict, constant_controller):
    s = scenario_from_dict(scenario_dict(duration_s=4.0, controller={"type": "test_constant"},
                                         expert={"type": "mpc"}))
    r = run_episode(s, tmp_path)
    assert np.all(r.log["throttle"] == 0.3) and np.all(r.log["steer"] == 0.0)  # the driver drove
    assert not np.allclose(r.log["label_throttle"], 0.3)  # the MPC labelled
    assert r.log["label_steer"].std() > 0 and "expert_mpc_ok" in r.log
    without = run_episode(scenario_from_dict(scenario_dict(duration_s=4.0)), tmp_path / "b")
    assert np.array_equal(without.log["label_throttle"], without.log["throttle"])


def test_unknown_component_types_name_the_field(scenario_dict):
    with pytest.raises(ScenarioError, match=r"expert\.type: unknown controller 'mcp'; did you mean 'mpc'"):
        scenario_from_dict(scenario_dict(expert={"type": "mcp"}))
    with pytest.raises(ScenarioError, match=r"perception\.type: unknown perception 'radar'"):
        scenario_from_dict(scenario_dict(perception={"type": "radar"}))
    with pytest.raises(ScenarioError, match=r"controller\.policy\.control: controller.type 'policy' needs"):
        scenario_from_dict(scenario_dict(controller={"type": "policy"}))
    with pytest.raises(ScenarioError, match=r"sensors\.camera\.views\[1\]: unknown camera 'polcy'; did you mean 'policy'"):
        scenario_from_dict(scenario_dict(sensors={"camera": {"views": ["main", "polcy"]}}))


def test_policy_checkpoint_paths_resolve_against_the_yaml(tmp_path):
    (tmp_path / "s.yaml").write_text("name: x\nnetwork: roundabout\ncontroller: {type: policy, policy: "
                                     "{pose: ck/pose, control: ck/control}}\nexpert: {type: mpc}\n"
                                     "sensors: {camera: {enabled: true, views: [policy]}}\n")
    s = cosim.load_scenario(tmp_path / "s.yaml")
    assert s.controller.policy.pose == str(tmp_path / "ck" / "pose")
    assert s.controller.policy.control == str(tmp_path / "ck" / "control")


@pytest.mark.gl
def test_only_the_listed_cameras_are_rendered(scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=1.0, sensors={"camera": {"enabled": True,
                                                                              "views": ["policy", "stereo_right"]}}))
    with Episode(s) as ep:
        obs = ep.reset()
        assert set(obs.images) == {"policy", "policy_depth", "stereo_right", "stereo_right_depth"}
        assert obs.images["policy"].shape == (128, 128, 3) and obs.images["policy"].dtype == np.uint8
        assert obs.images["stereo_right"].shape == (352, 1200, 3)
        assert ep.step(Control(0.5, 0.0)).observation.images["policy"].std() > 5


def test_only_cosim_is_installed_at_the_top_level(tmp_path):
    code = ("import importlib.util as u, sys\n"
            "assert u.find_spec('cosim.render') is not None and u.find_spec('cosim.learning') is not None\n"
            "import cosim.render.camera, cosim.learning\n"
            "for name in ('render', 'learning'):\n"
            "    try:\n        __import__(name)\n    except ImportError:\n        continue\n"
            "    sys.exit(name + ' is importable outside the repository')\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_a_camera_policy_needs_the_policy_camera(scenario_dict):
    with pytest.raises(ScenarioError, match=r"sensors\.camera\.views: controller\.type 'policy' reads the 'policy' camera"):
        scenario_from_dict(scenario_dict(controller={"type": "policy", "policy": {"pose": "p", "control": "c"}}))
    with pytest.raises(ScenarioError, match=r"perception\.type 'pose_cnn' reads the 'policy' camera"):
        scenario_from_dict(scenario_dict(perception={"type": "pose_cnn", "pose_cnn": {"checkpoint": "p"}}))
    # ground-truth pose -> ControlMLP needs no camera
    s = scenario_from_dict(scenario_dict(controller={"type": "policy", "policy": {"control": "c"}}))
    assert s.controller.policy.pose == "" and not s.sensors.camera.enabled


@pytest.mark.gl
def test_policy_view_from_main_is_the_papers_crop_of_the_main_image(scenario_dict):
    from cosim.render.camera import crop_resize

    cam = {"enabled": True, "views": ["main", "policy"], "policy_from_main": True}
    s = scenario_from_dict(scenario_dict(duration_s=1.0, sensors={"camera": cam}))
    with Episode(s) as ep:
        obs = ep.reset()
        assert np.array_equal(obs.images["policy"], crop_resize(obs.images["main"]))
    only = scenario_from_dict(scenario_dict(duration_s=1.0, sensors={"camera": {**cam, "views": ["policy"]}}))
    with Episode(only) as ep:
        assert set(ep.reset().images) == {"policy", "policy_depth"}
