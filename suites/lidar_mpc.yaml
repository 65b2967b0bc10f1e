# MPC pursuit on the LiDAR detector's target (no ground-truth pose in the loop): every built-in
# network and sumo:A10KW, 3 seeds, 100 s (issue 10's acceptance run).
#   cosim batch suites/lidar_mpc.yaml --workers 1 --out results/lidar_mpc
name: lidar_mpc
description: MPC with perception.type lidar (64 x 2048 LiDAR, classical detector + track) on 4 built-in networks and A10KW, 3 seeds, 100 s.
base: ../scenarios/roundabout.yaml
set:
  name: lidar_mpc
  duration_s: 100.0
  controller.type: mpc
  perception.type: lidar
  sensors.lidar.enabled: true
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW"]
  seed: [0, 1, 2]
timeout_s: 1800
recycle_after: 5
