# Frames for the PoseCNN's offline validation errors (results/policy_warp/pose_error_by_bearing.py):
# the MPC expert drives the five training networks and sumo:bs3d (never trained on) on validation
# seeds 30-31; neither training seeds nor evaluation seeds 0-2, never sumo:DRT.
#   cosim collect suites/policy_val_pose.yaml --out data/policy_val_pose --workers 2 --every 4
name: policy_val_pose
description: MPC-driven validation episodes for the PoseCNN's offline errors, by the target's bearing.
base: ../scenarios/roundabout.yaml
set:
  name: policy_val_pose
  duration_s: 100.0
  controller.type: mpc
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW", "sumo:bs3d"]
  seed: [30, 31]
timeout_s: 1800
recycle_after: 5
