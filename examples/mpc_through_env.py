"""Drive one episode of the Gymnasium env with cosim's own MPC, from the outside, and print the
paper's metrics. Nothing is trained: this shows the loop an agent sees.

    python examples/mpc_through_env.py [--scenario scenarios/roundabout.yaml] [--seed 0] [--duration 100]
"""

import argparse
from pathlib import Path

import gymnasium
import numpy as np

import cosim.env  # noqa: F401  (registers cosim/Pursuit-v0)
from cosim.controllers.config import MPCConfig
from cosim.controllers.mpc import MPCController
from cosim.ego import EgoState, make_model
from cosim.world import VehicleState

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(REPO / "scenarios" / "roundabout.yaml"))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--duration", type=float, default=100.0, help="episode length in s (default 100)")
    args = p.parse_args()

    env = gymnasium.make("cosim/Pursuit-v0", scenario=args.scenario, observation="state", duration_s=args.duration)
    scenario = env.unwrapped.scenario
    mpc = MPCController(make_model(scenario.ego.model, scenario.ego.params), MPCConfig(), scenario.step_s)
    obs, info = env.reset(seed=args.seed)
    total, steps = 0.0, 0
    while True:
        # The state observation is the target in the ego frame: put the ego at the origin.
        x, y, yaw, v_target, v_ego = (float(o) for o in obs)
        ego = EgoState(0.0, 0.0, 0.0, v_ego)
        target = VehicleState("target", x, y, yaw, v_target, length_m=scenario.target.length_m,
                              width_m=scenario.target.width_m, role="target")
        u = mpc.solve(ego, target).control
        obs, reward, terminated, truncated, info = env.step(np.array([u.throttle, u.steer], np.float32))
        total += reward
        steps += 1
        if terminated or truncated:
            break
    env.close()
    print(f"{steps} steps, return {total:.1f}, status {info['status']}")
    for key, value in info["episode_metrics"].items():
        print(f"  {key}: {value}")


if __name__ == "__main__":
    main()
