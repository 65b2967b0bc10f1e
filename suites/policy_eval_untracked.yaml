# The shipped policy as the paper runs it, without controller.policy.track (the PoseCNN's pose every
# step), on the same runs as suites/policy_eval.yaml: what the track changes.
#   cosim batch suites/policy_eval_untracked.yaml --workers 2
name: policy_eval_untracked
description: The shipped policy without the pose track, end to end (PoseCNN + ControlMLP from the camera).
base: ../scenarios/policy_town.yaml
set:
  name: policy_eval_untracked
  duration_s: 100.0
  controller.policy.track: false
  controller.policy.gaze_max_deg: 0  # the paper's policy: the fixed centre crop, no track
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW", "sumo:DRT"]
  seed: [0, 1, 2]
timeout_s: 1800
recycle_after: 10
