# Wider validation on sumo:A10KW, the hardest training network: seeds 33-48 (neither training seeds
# 10-21, nor evaluation seeds 0-2), with and without controller.policy.track. suites/policy_val.yaml's
# seeds 30-32 all score 1.0; these show the U-turns the track was made for.
#   cosim batch suites/policy_val_a10kw.yaml --workers 2 --out runs/val_a10kw
name: policy_val_a10kw
description: Validation of the shipped policy on sumo:A10KW seeds 33-48, with and without the pose track.
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_a10kw
  duration_s: 100.0
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
matrix:
  network: ["sumo:A10KW"]
  seed: [33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48]
  controller.policy.track: [false, true]
timeout_s: 1800
recycle_after: 10
