# Training data of the shipped policy (models/policy_warp): MPC pursuit (trail reference, the default
# expert) on the four built-in networks, seeds 10-13, and on sumo:A10KW, seeds 10-21 (the hardest
# training network gets three times the episodes). The evaluation uses seeds 0-2 and sumo:DRT,
# never seen here; validation seeds for choices made while training are 30-32.
#   cosim collect suites/policy_train.yaml --out data/policy_train --workers 2 --every 2
name: policy_train
description: Collection for the shipped warp-augmented policy; 4 built-in networks x 4 seeds and sumo:A10KW x 12 seeds, 100 s each.
base: ../scenarios/roundabout.yaml
set:
  name: policy_train
  duration_s: 100.0
  controller.type: mpc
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
