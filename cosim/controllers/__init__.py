"""Controllers: `act(observation) -> Control`, `reset()`, `info()` (cosim.interfaces.Controller).

Built from the registry by `controller.type` (or `expert.type`); each gets only its own section.
"""

from __future__ import annotations

from ..interfaces import BuildContext, Controller

__all__ = ["Controller", "make_controller"]


def make_controller(config, context: BuildContext) -> Controller:
    """The controller a `ControllerConfig` (or `ExpertConfig`) names, built with its own section."""
    from ..registry import get

    entry = get("controller", config.type, field="controller.type")
    return entry.create(config.params, context)
