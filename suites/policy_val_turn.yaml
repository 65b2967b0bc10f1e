# Validation of the turning pose track (results/policy_warp/turn_rule.txt): sumo:bs3d seeds 30-45 and
# sumo:fkk_in seeds 30-37 (neither trained on nor evaluated): the shipped constant-heading track beside the
# turning prediction (candidate 1) and both side by side (candidate 2).
#   cosim batch suites/policy_val_turn.yaml --workers 2
name: policy_val_turn
description: Validation of the pose track's motion models (straight = shipped, turning, both) on sumo:bs3d and sumo:fkk_in.
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_turn
  duration_s: 100.0
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
episodes:
  - {network: "sumo:bs3d", seed: 30}
  - {network: "sumo:bs3d", seed: 31}
  - {network: "sumo:bs3d", seed: 32}
  - {network: "sumo:bs3d", seed: 33}
  - {network: "sumo:bs3d", seed: 34}
  - {network: "sumo:bs3d", seed: 35}
  - {network: "sumo:bs3d", seed: 36}
  - {network: "sumo:bs3d", seed: 37}
  - {network: "sumo:bs3d", seed: 38}
  - {network: "sumo:bs3d", seed: 39}
  - {network: "sumo:bs3d", seed: 40}
  - {network: "sumo:bs3d", seed: 41}
  - {network: "sumo:bs3d", seed: 42}
  - {network: "sumo:bs3d", seed: 43}
  - {network: "sumo:bs3d", seed: 44}
  - {network: "sumo:bs3d", seed: 45}
  - {network: "sumo:fkk_in", seed: 30}
  - {network: "sumo:fkk_in", seed: 31}
  - {network: "sumo:fkk_in", seed: 32}
  - {network: "sumo:fkk_in", seed: 33}
  - {network: "sumo:fkk_in", seed: 34}
  - {network: "sumo:fkk_in", seed: 35}
  - {network: "sumo:fkk_in", seed: 36}
  - {network: "sumo:fkk_in", seed: 37}
matrix:
  controller.policy.track_motion: [straight, turning, both]
timeout_s: 1800
recycle_after: 10
