# Evaluation of the shipped policy (models/policy_warp) on held-out seeds 0-2 of its five training
# networks and on sumo:DRT, which it never saw; CNN+MLP from the camera, and ground-truth pose -> MLP.
#   cosim batch suites/policy_eval.yaml --workers 2
name: policy_eval
description: The shipped warp-augmented policy, end to end (PoseCNN + ControlMLP) and GT pose -> ControlMLP.
base: ../scenarios/policy_town.yaml
set:
  name: policy_eval
  duration_s: 100.0
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW", "sumo:DRT"]
  seed: [0, 1, 2]
  controller.policy.pose: ["../models/policy_warp/pose.pt", ""]
timeout_s: 1800
recycle_after: 10
