# Validation runs for choices made while training the shipped policy (models/policy_warp): its five
# training networks on seeds 30-32 (neither training seeds 10-21 nor evaluation seeds 0-2; never
# sumo:DRT). It runs the checkpoints in models/policy_warp (copy a candidate there first):
#   cosim batch suites/policy_val.yaml --workers 2 --out runs/val_candidate
name: policy_val
description: Validation of candidate policies on the training networks, seeds 30-32 (never used for evaluation).
base: ../scenarios/policy_town.yaml
set:
  name: policy_val
  duration_s: 100.0
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW"]
  seed: [30, 31, 32]
timeout_s: 1800
recycle_after: 10
