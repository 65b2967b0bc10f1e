# Second DAgger round for the shipped policy: the shipped policy, with its pose track
# (controller.policy.track), drives sumo:A10KW on training seeds 50-65 (never a validation seed 30-48
# or an evaluation seed 0-2) while the MPC expert on the paper's reference labels what it sees.
#   cosim collect suites/policy_dagger2.yaml --out data/policy_dagger2 --workers 2 --every 2 \
#       --driver models/policy_warp --driver-track
name: policy_dagger2
description: DAgger round 2 for the shipped policy, the tracked learned policy driving and the MPC labelling.
base: ../scenarios/roundabout.yaml
set:
  name: policy_dagger2
  duration_s: 100.0
  network: "sumo:A10KW"
  controller.mpc.reference: paper
matrix:
  seed: [50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65]
timeout_s: 1800
recycle_after: 5
