"""The released SLSQP formulation, kept as a baseline."""

import numpy as np
import pytest

from cosim.controllers.slsqp import SLSQPController
from cosim.ego import EgoState, PaperModel, PaperModelParams
from cosim.errors import ScenarioError
from cosim.loop import run_episode
from cosim.scenario import scenario_from_dict
from cosim.world import VehicleState


def test_optimum_beats_the_warm_start_and_respects_bounds():
    ctrl = SLSQPController(PaperModelParams())
    ego = EgoState(0.0, 0.0, 0.0, 5.0)
    target = VehicleState("t", 20.0, 1.0, 0.1, 7.0, 4.7, 1.9)
    result = ctrl.solve(ego, target)
    assert result.cost < ctrl._cost(np.zeros(20), ego, target)
    assert np.all(result.controls[:, 0] >= 0) and np.all(result.controls[:, 0] <= 1)
    assert np.all(np.abs(result.controls[:, 1]) <= 1)
    assert result.control.throttle > 0.3  # the target is far ahead and faster: speed up
    assert result.control.steer > 0  # and to the left of the ego


def test_closed_loop_on_a_straight_target_reaches_the_released_gap():
    ctrl, model = SLSQPController(PaperModelParams()), PaperModel()
    ego = EgoState(0.0, 0.0, 0.0, 0.0)
    tx, v_ref = 15.0, 6.0
    for _ in range(150):
        target = VehicleState("t", tx, 0.0, 0.0, v_ref, 4.7, 1.9)
        ego = model.step(ego, ctrl.solve(ego, target).control, 0.1)
        tx += v_ref * 0.1
    d_safe = PaperModelParams().length_m * (1 + 0.2 * v_ref)
    assert tx - ego.x == pytest.approx(d_safe, abs=1.5)
    assert ego.v == pytest.approx(v_ref, abs=0.5) and abs(ego.y) < 0.3


def test_as_a_scenario_controller(tmp_path, scenario_dict):
    s = scenario_from_dict(scenario_dict(duration_s=5.0, controller={"type": "mpc_slsqp"}))
    r = run_episode(s, tmp_path)
    assert r.status == "completed" and r.summary["route_completion"] == 1.0
    with pytest.raises(ScenarioError, match="needs ego.model 'paper'"):
        run_episode(scenario_from_dict(scenario_dict(controller={"type": "mpc_slsqp"}, ego={"model": "bicycle"})), tmp_path)
