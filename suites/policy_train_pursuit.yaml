# The ControlMLP's training data for the shipped policy (models/policy_warp): the same episodes as
# suites/policy_train.yaml, but the MPC expert uses the paper's reference (controller.mpc.reference:
# paper, pursuit of the target's pose) instead of the trail: a pose-only MLP copying the trail expert
# turns late at 90-degree junctions, and the camera loses the target (results/policy_warp/README.md).
#   cosim collect suites/policy_train_pursuit.yaml --out data/policy_train_pursuit --workers 2 --every 2
name: policy_train_pursuit
description: ControlMLP data for the shipped policy (paper reference); 4 built-in networks x 4 seeds and sumo:A10KW x 12 seeds, 100 s each.
base: ../scenarios/roundabout.yaml
set:
  name: policy_train_pursuit
  duration_s: 100.0
  controller.type: mpc
  controller.mpc.reference: paper
episodes:
  - {network: roundabout, seed: 10}
  - {network: roundabout, seed: 11}
  - {network: roundabout, seed: 12}
  - {network: roundabout, seed: 13}
  - {network: roundabout2, seed: 10}
  - {network: roundabout2, seed: 11}
  - {network: roundabout2, seed: 12}
  - {network: roundabout2, seed: 13}
  - {network: grid, seed: 10}
  - {network: grid, seed: 11}
  - {network: grid, seed: 12}
  - {network: grid, seed: 13}
  - {network: town, seed: 10}
  - {network: town, seed: 11}
  - {network: town, seed: 12}
  - {network: town, seed: 13}
  - {network: "sumo:A10KW", seed: 10}
  - {network: "sumo:A10KW", seed: 11}
  - {network: "sumo:A10KW", seed: 12}
  - {network: "sumo:A10KW", seed: 13}
  - {network: "sumo:A10KW", seed: 14}
  - {network: "sumo:A10KW", seed: 15}
  - {network: "sumo:A10KW", seed: 16}
  - {network: "sumo:A10KW", seed: 17}
  - {network: "sumo:A10KW", seed: 18}
  - {network: "sumo:A10KW", seed: 19}
  - {network: "sumo:A10KW", seed: 20}
  - {network: "sumo:A10KW", seed: 21}
matrix: {}
timeout_s: 1800
recycle_after: 5
