# DAgger round for the shipped policy: the round-1 policy drives on sumo:A10KW (its hardest training
# network; seeds 10-17, training seeds, never an evaluation or validation seed) while the MPC expert
# labels what it sees. The expert uses the paper's reference, as the ControlMLP's training data does
# (suites/policy_train_pursuit.yaml).
#   cosim collect suites/policy_dagger.yaml --out data/policy_dagger --workers 2 --every 2 --driver models/policy_warp
name: policy_dagger
description: DAgger data for the shipped policy, the learned policy driving and the MPC labelling.
base: ../scenarios/roundabout.yaml
set:
  name: policy_dagger
  duration_s: 100.0
  network: "sumo:A10KW"
  controller.mpc.reference: paper
matrix:
  seed: [10, 11, 12, 13, 14, 15, 16, 17]
timeout_s: 1800
recycle_after: 5
