# The MPC's two references on every built-in network and sumo:A10KW, 3 seeds, 100 s, ground truth:
# trail (default: d_safe behind the target along its own path), paper (the point behind the
# target's centre, with the default clearance), and the paper's formulation as it was the default
# before (paper reference, clearance assuming the target stops as the ego does). docs/mpc.md.
#   cosim batch suites/trail_reference.yaml --workers 1
name: trail_reference
description: MPC references (trail, paper, paper formulation) on roundabout, roundabout2, grid, town and sumo:A10KW, 3 seeds, 100 s.
base: ../scenarios/roundabout.yaml
set:
  name: trail_reference
  duration_s: 100.0
  controller.type: mpc
matrix:
  network: [roundabout, roundabout2, grid, town, "sumo:A10KW"]
  controller:
    - {mpc: {reference: trail}}
    - {mpc: {reference: paper}}
    - {mpc: {reference: paper, target_brake_mps2: 0.0}}
  seed: [0, 1, 2]
timeout_s: 1200
recycle_after: 10
