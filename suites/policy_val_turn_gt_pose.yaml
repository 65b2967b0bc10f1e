# Ground-truth pose -> the shipped ControlMLP on suites/policy_val_turn.yaml's episodes: its ceiling.
#   cosim batch suites/policy_val_turn_gt_pose.yaml --workers 2
name: policy_val_turn_gt_pose
description: "Ground-truth pose -> the shipped ControlMLP on sumo:bs3d seeds 38-45 (30-37: policy_val_bs3d_gt_pose.yaml) and sumo:fkk_in seeds 30-37 (validation)."
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_turn_gt_pose
  duration_s: 100.0
  controller.policy.pose: ""
  controller.policy.track: false  # nothing to hold: the pose is the ground truth
  sensors.camera.enabled: false
  controller.policy.gaze_max_deg: 0  # no PoseCNN: no crop to turn
episodes:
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
matrix: {}
timeout_s: 1800
recycle_after: 10
