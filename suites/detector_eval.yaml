# Table III: the detector on LiDAR, SGBM-stereo and ground-truth-depth point clouds.
#   cosim eval-detector suites/detector_eval.yaml --out results/detector --figure docs/images/lidar_topdown.png
# Each episode is a ground-truth MPC pursuit; at every 5th frame the sensors are put 5-30 m behind the
# target on its own path (cosim/eval_detector.py).
name: detector_eval
description: Detector accuracy by point-cloud source (LiDAR / SGBM / GT depth), 4 built-in networks and A10KW, 100 s each.
base: ../scenarios/roundabout.yaml
set:
  name: detector_eval
  duration_s: 100.0
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW"]
  seed: [0]
timeout_s: 1800
