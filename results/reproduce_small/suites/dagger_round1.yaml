name: dagger_round1
description: 'cosim reproduce --preset small: dagger_round1'
base:
  name: dagger_round1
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
  - 20
timeout_s: 3600
recycle_after: 5
