name: all_networks_mpc
description: Ground-truth MPC pursuit on every network (4 built-in, 2 real OSM-derived
  from eclipse-sumo), 3 seeds, 100 s.
base: ../scenarios/roundabout.yaml
set:
  name: all_networks_mpc
  duration_s: 100.0
  controller.type: mpc
matrix:
  network:
  - roundabout
  - roundabout2
  - grid
  - town
  - sumo:A10KW
  - sumo:DRT
  seed:
  - 0
  - 1
  - 2
timeout_s: 1200
recycle_after: 10
