# The ceiling of suites/policy_eval_drt_more.yaml: the ground-truth pose -> the shipped ControlMLP on
# sumo:DRT seeds 3-12 (reported, never used for a choice).
#   cosim batch suites/policy_eval_drt_more_gt_pose.yaml --workers 2 --out runs/eval_drt_more_gt_pose
name: policy_eval_drt_more_gt_pose
description: Ground-truth pose -> the shipped ControlMLP on sumo:DRT seeds 3-12.
base: ../scenarios/policy_town.yaml
set:
  name: policy_eval_drt_more_gt_pose
  duration_s: 100.0
  network: "sumo:DRT"
  controller.policy.pose: ""
  controller.policy.track: false  # nothing to hold: the pose is the ground truth
  sensors.camera.enabled: false
  controller.policy.gaze_max_deg: 0  # no PoseCNN: no crop to turn
matrix:
  seed: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
timeout_s: 1800
recycle_after: 10
