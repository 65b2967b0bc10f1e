# Validation of the shipped policy on a network it never saw in training and that the evaluation does
# not use: sumo:bs3d (a part of Braunschweig from SUMO's tools/game), seeds 30-37, with the pose track
# (the shipped scenario). Choices for the policy are made on this and the training networks'
# validation seeds, never on the evaluation (seeds 0-2, sumo:DRT). It runs models/policy_warp (copy a
# candidate there first):
#   cosim batch suites/policy_val_bs3d.yaml --workers 2 --out runs/val_bs3d
name: policy_val_bs3d
description: Validation of candidate policies on sumo:bs3d (unseen in training, not an evaluation network), seeds 30-37.
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_bs3d
  duration_s: 100.0
  network: "sumo:bs3d"
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
matrix:
  seed: [30, 31, 32, 33, 34, 35, 36, 37]
timeout_s: 1800
recycle_after: 10
