# Run once after the choice in heading_rule.txt (reported only): the shipped suite with track_heading: motion.
#   cosim batch results/policy_warp/heading/policy_eval_heading.yaml --workers 2
name: policy_eval
description: The shipped warp-augmented policy, end to end (PoseCNN + ControlMLP from the camera).
base: ../../../scenarios/policy_town.yaml
set:
  name: policy_eval
  duration_s: 100.0
  controller.policy.track_heading: motion
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW", "sumo:DRT"]
  seed: [0, 1, 2]
timeout_s: 1800
recycle_after: 10
