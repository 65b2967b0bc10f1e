# More evaluation runs on sumo:DRT, the network the policy never saw in training or validation: seeds
# 3-12, beside the acceptance's seeds 0-2 (suites/policy_eval.yaml). Run once per shipped candidate and
# reported; no choice is made on them. It runs models/policy_warp with the shipped scenario (tracked):
#   cosim batch suites/policy_eval_drt_more.yaml --workers 2 --out runs/eval_drt_more
name: policy_eval_drt_more
description: The shipped policy on sumo:DRT, seeds 3-12 (reported, never used for a choice).
base: ../scenarios/policy_town.yaml
set:
  name: policy_eval_drt_more
  duration_s: 100.0
  network: "sumo:DRT"
matrix:
  seed: [3, 4, 5, 6, 7, 8, 9, 10, 11, 12]
timeout_s: 1800
recycle_after: 10
