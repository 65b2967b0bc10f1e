# sumo:fkk_in: the target turns round at the ends of a short road (its centre almost still while it
# turns). Ground-truth MPC, seeds 1-5, 100 s: the default MPC beside the paper's formulation
# (reference point behind the target's centre, clearance assuming the target stops as the ego does).
#   cosim batch suites/fkk_in_uturn.yaml --workers 1
name: fkk_in_uturn
description: Ground-truth MPC on sumo:fkk_in (the target's U-turns), seeds 1-5, 100 s, default MPC and the paper's formulation.
base: ../scenarios/roundabout.yaml
set:
  name: fkk_in_uturn
  network: "sumo:fkk_in"
  duration_s: 100.0
  controller.type: mpc
matrix:
  controller:
    - {mpc: {reference: trail}}
    - {mpc: {reference: paper, target_brake_mps2: 0.0}}
  seed: [1, 2, 3, 4, 5]
timeout_s: 1200
recycle_after: 10
