name: traffic_density
description: MPC pursuit on the town network with 0-800 background vehicles per hour,
  3 seeds, 100 s.
base: ../scenarios/town.yaml
set:
  name: traffic_density
  duration_s: 100.0
matrix:
  traffic.vehicles_per_hour:
  - 0
  - 200
  - 400
  - 800
  seed:
  - 0
  - 1
  - 2
timeout_s: 1200
recycle_after: 10
