"""cosim: vehicle-pursuit co-simulation on a CPU (SUMO target, own ego dynamics, MPC/learned control).

    import cosim
    scenario = cosim.load_scenario("scenarios/roundabout.yaml", ["seed=3"])
    result = cosim.run(scenario, out_dir="runs/demo")
    print(result.summary["route_completion"], result.summary["mte"])
"""

from .errors import CosimError, ScenarioError, UserError
from .scenario import Scenario, load_scenario

__all__ = ["CosimError", "ScenarioError", "UserError", "Scenario", "load_scenario", "run", "run_episode",
           "EpisodeResult", "Episode", "StepResult", "Control"]
__version__ = "0.1.0"


def __getattr__(name):
    # Lazy so that `import cosim` stays cheap and starts nothing.
    if name == "run":
        from .runner import run

        return run
    if name in ("run_episode", "EpisodeResult"):
        from . import loop

        return getattr(loop, name)
    if name in ("Episode", "StepResult"):
        from . import episode

        return getattr(episode, name)
    if name == "Control":
        from .ego import Control

        return Control
    raise AttributeError(f"module 'cosim' has no attribute {name!r}")
