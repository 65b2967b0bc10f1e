# Run once after the choice in heading_rule.txt (reported only): DRT seeds 3-12 with track_heading: motion.
#   cosim batch results/policy_warp/heading/policy_eval_drt_more_heading.yaml --workers 2
name: policy_eval_drt_more
description: The shipped policy on sumo:DRT, seeds 3-12 (reported, never used for a choice).
base: ../../../scenarios/policy_town.yaml
set:
  name: policy_eval_drt_more
  duration_s: 100.0
  controller.policy.track_heading: motion
  network: "sumo:DRT"
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
matrix:
  seed: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
timeout_s: 1800
recycle_after: 10
