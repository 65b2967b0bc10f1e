# Validation of the visibility head (results/policy_warp/visibility_rule.txt): the shipped policy with and
# without it, on runs new to it: sumo:bs3d 46-61, sumo:fkk_in 38-45, sumo:A10KW 70-77, the built-in maps at 33.
#   cosim batch suites/policy_val_visibility.yaml --workers 2
name: policy_val_visibility
description: Validation of the visibility head against the shipped policy, on bs3d, fkk_in, A10KW and the built-in maps (validation seeds).
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_visibility
  duration_s: 100.0
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
episodes:
  - {network: "sumo:bs3d", seed: 46}
  - {network: "sumo:bs3d", seed: 47}
  - {network: "sumo:bs3d", seed: 48}
  - {network: "sumo:bs3d", seed: 49}
  - {network: "sumo:bs3d", seed: 50}
  - {network: "sumo:bs3d", seed: 51}
  - {network: "sumo:bs3d", seed: 52}
  - {network: "sumo:bs3d", seed: 53}
  - {network: "sumo:bs3d", seed: 54}
  - {network: "sumo:bs3d", seed: 55}
  - {network: "sumo:bs3d", seed: 56}
  - {network: "sumo:bs3d", seed: 57}
  - {network: "sumo:bs3d", seed: 58}
  - {network: "sumo:bs3d", seed: 59}
  - {network: "sumo:bs3d", seed: 60}
  - {network: "sumo:bs3d", seed: 61}
  - {network: "sumo:fkk_in", seed: 38}
  - {network: "sumo:fkk_in", seed: 39}
  - {network: "sumo:fkk_in", seed: 40}
  - {network: "sumo:fkk_in", seed: 41}
  - {network: "sumo:fkk_in", seed: 42}
  - {network: "sumo:fkk_in", seed: 43}
  - {network: "sumo:fkk_in", seed: 44}
  - {network: "sumo:fkk_in", seed: 45}
  - {network: "sumo:A10KW", seed: 70}
  - {network: "sumo:A10KW", seed: 71}
  - {network: "sumo:A10KW", seed: 72}
  - {network: "sumo:A10KW", seed: 73}
  - {network: "sumo:A10KW", seed: 74}
  - {network: "sumo:A10KW", seed: 75}
  - {network: "sumo:A10KW", seed: 76}
  - {network: "sumo:A10KW", seed: 77}
  - {network: roundabout, seed: 33}
  - {network: roundabout2, seed: 33}
  - {network: grid, seed: 33}
  - {network: town, seed: 33}
matrix:
  controller.policy.visibility: ["", ../models/policy_warp/visibility.pt]
timeout_s: 1800
recycle_after: 10
