"""Controllers share one protocol: `act(observation) -> Control`, plus `reset()`."""

from __future__ import annotations

from typing import Protocol

from ..ego import Control
from ..errors import ScenarioError
from ..world import Observation


class Controller(Protocol):
    def act(self, obs: Observation) -> Control: ...

    def reset(self) -> None: ...


def make_controller(scenario, model) -> Controller:
    kind = scenario.controller.type
    if kind == "mpc":
        from .mpc import MPCController

        return MPCController(model, scenario.controller.mpc, scenario.step_s)
    if kind == "mpc_slsqp":
        from .slsqp import SLSQPController

        if scenario.ego.model != "paper":
            raise ScenarioError("controller.type: 'mpc_slsqp' (the released formulation) needs ego.model 'paper'")
        return SLSQPController(scenario.ego.paper, scenario.controller.mpc, scenario.step_s)
    if kind == "policy":
        try:
            from learning.policy import PolicyController  # type: ignore[import-not-found]
        except ImportError:
            raise ScenarioError("controller.type: 'policy' needs the learning package (not available in this version)") from None
        return PolicyController.from_checkpoint(scenario.controller.policy.checkpoint, model)
    raise ScenarioError(f"controller.type: unknown controller {kind!r}")
