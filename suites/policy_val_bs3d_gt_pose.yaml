# The ceiling of suites/policy_val_bs3d.yaml: the ground-truth pose -> the shipped ControlMLP on the same
# runs (sumo:bs3d seeds 30-37), to tell the PoseCNN's failures from the ControlMLP's and the car's.
#   cosim batch suites/policy_val_bs3d_gt_pose.yaml --workers 2 --out runs/val_bs3d_gt_pose
name: policy_val_bs3d_gt_pose
description: Ground-truth pose -> the shipped ControlMLP on sumo:bs3d seeds 30-37 (validation).
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_bs3d_gt_pose
  duration_s: 100.0
  network: "sumo:bs3d"
  controller.policy.pose: ""
  controller.policy.track: false  # nothing to hold: the pose is the ground truth
  sensors.camera.enabled: false
  controller.policy.gaze_max_deg: 0  # no PoseCNN: no crop to turn
matrix:
  seed: [30, 31, 32, 33, 34, 35, 36, 37]
timeout_s: 1800
recycle_after: 10
