# Evaluation of the shipped policy (models/policy_warp), CNN+MLP end to end from the 128x128 camera,
# on held-out seeds 0-2 of its five training networks and on sumo:DRT, which it never saw.
#   cosim batch suites/policy_eval.yaml --workers 2
name: policy_eval
description: The shipped warp-augmented policy, end to end (PoseCNN + ControlMLP from the camera).
base: ../scenarios/policy_town.yaml
set:
  name: policy_eval
  duration_s: 100.0
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW", "sumo:DRT"]
  seed: [0, 1, 2]
timeout_s: 1800
recycle_after: 10
