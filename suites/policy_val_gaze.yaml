# Validation of the gaze (results/policy_warp/gaze_rule.txt): the shipped policy with the policy crop fixed
# (gaze_max_deg 0, shipped) and turned towards the target (30), on runs new to both.
#   cosim batch suites/policy_val_gaze.yaml --workers 2
name: policy_val_gaze
description: Validation of controller.policy.gaze_max_deg (0 against 30) on bs3d, fkk_in, A10KW and the built-in maps (validation seeds).
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_gaze
  duration_s: 100.0
  sensors.camera.views: [policy, main]
episodes:
  - {network: "sumo:bs3d", seed: 78}
  - {network: "sumo:bs3d", seed: 79}
  - {network: "sumo:bs3d", seed: 80}
  - {network: "sumo:bs3d", seed: 81}
  - {network: "sumo:bs3d", seed: 82}
  - {network: "sumo:bs3d", seed: 83}
  - {network: "sumo:bs3d", seed: 84}
  - {network: "sumo:bs3d", seed: 85}
  - {network: "sumo:bs3d", seed: 86}
  - {network: "sumo:bs3d", seed: 87}
  - {network: "sumo:bs3d", seed: 88}
  - {network: "sumo:bs3d", seed: 89}
  - {network: "sumo:bs3d", seed: 90}
  - {network: "sumo:bs3d", seed: 91}
  - {network: "sumo:bs3d", seed: 92}
  - {network: "sumo:bs3d", seed: 93}
  - {network: "sumo:fkk_in", seed: 54}
  - {network: "sumo:fkk_in", seed: 55}
  - {network: "sumo:fkk_in", seed: 56}
  - {network: "sumo:fkk_in", seed: 57}
  - {network: "sumo:fkk_in", seed: 58}
  - {network: "sumo:fkk_in", seed: 59}
  - {network: "sumo:fkk_in", seed: 60}
  - {network: "sumo:fkk_in", seed: 61}
  - {network: "sumo:fkk_in", seed: 62}
  - {network: "sumo:fkk_in", seed: 63}
  - {network: "sumo:fkk_in", seed: 64}
  - {network: "sumo:fkk_in", seed: 65}
  - {network: "sumo:A10KW", seed: 86}
  - {network: "sumo:A10KW", seed: 87}
  - {network: "sumo:A10KW", seed: 88}
  - {network: "sumo:A10KW", seed: 89}
  - {network: "sumo:A10KW", seed: 90}
  - {network: "sumo:A10KW", seed: 91}
  - {network: "sumo:A10KW", seed: 92}
  - {network: "sumo:A10KW", seed: 93}
  - {network: roundabout, seed: 35}
  - {network: roundabout2, seed: 35}
  - {network: grid, seed: 35}
  - {network: town, seed: 35}
matrix:
  controller.policy.gaze_max_deg: [0, 30]
timeout_s: 1800
recycle_after: 10
