# Training data of the shipped policy (models/policy_warp): MPC pursuit on the four built-in networks and
# sumo:A10KW, seeds 10-13 (the evaluation uses seeds 0-2 and sumo:DRT, never seen here), 100 s each.
#   cosim collect suites/policy_train.yaml --out data/policy_train --workers 2 --every 2
name: policy_train
description: Collection for the shipped warp-augmented policy; 5 training networks x 4 seeds x 100 s.
base: ../scenarios/roundabout.yaml
set:
  name: policy_train
  duration_s: 100.0
  controller.type: mpc
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW"]
  seed: [10, 11, 12, 13]
timeout_s: 1800
recycle_after: 5
