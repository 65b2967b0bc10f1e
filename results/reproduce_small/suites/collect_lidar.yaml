name: collect_lidar
description: 'cosim reproduce --preset small: collect_lidar'
base:
  name: collect_lidar
  network: roundabout
  duration_s: 60.0
  step_s: 0.1
  controller:
    type: mpc
  output:
    video: false
matrix:
  network:
  - roundabout
  - town
  - sumo:A10KW
  seed:
  - 10
  - 11
timeout_s: 3600
recycle_after: 5
