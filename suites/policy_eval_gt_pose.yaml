# The shipped ControlMLP (models/policy_warp/control.pt) fed the ground-truth pose (the paper's
# "GT pose -> ControlMLP"), on the same runs as suites/policy_eval.yaml.
#   cosim batch suites/policy_eval_gt_pose.yaml --workers 2
name: policy_eval_gt_pose
description: Ground-truth pose -> the shipped ControlMLP; held-out seeds 0-2 of the training networks and sumo:DRT.
base: ../scenarios/policy_town.yaml
set:
  name: policy_eval_gt_pose
  duration_s: 100.0
  controller.policy.pose: ""
  controller.policy.track: false  # nothing to hold: the pose is the ground truth
  sensors.camera.enabled: false
  controller.policy.gaze_max_deg: 0  # no PoseCNN: no crop to turn
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW", "sumo:DRT"]
  seed: [0, 1, 2]
timeout_s: 1800
recycle_after: 10
