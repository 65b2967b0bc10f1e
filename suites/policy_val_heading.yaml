# Validation of the track's heading from motion (results/policy_warp/heading_rule.txt): the shipped policy
# with the PoseCNN's yaw (pose) and with the kept positions' path (motion), on runs new to both.
#   cosim batch suites/policy_val_heading.yaml --workers 2
name: policy_val_heading
description: Validation of controller.policy.track_heading (pose against motion) on bs3d, fkk_in, A10KW and the built-in maps (validation seeds).
base: ../scenarios/policy_town.yaml
set:
  name: policy_val_heading
  duration_s: 100.0
  controller.policy.gaze_max_deg: 0  # as run: the gaze came after this round (gaze_rule.txt)
episodes:
  - {network: "sumo:bs3d", seed: 62}
  - {network: "sumo:bs3d", seed: 63}
  - {network: "sumo:bs3d", seed: 64}
  - {network: "sumo:bs3d", seed: 65}
  - {network: "sumo:bs3d", seed: 66}
  - {network: "sumo:bs3d", seed: 67}
  - {network: "sumo:bs3d", seed: 68}
  - {network: "sumo:bs3d", seed: 69}
  - {network: "sumo:bs3d", seed: 70}
  - {network: "sumo:bs3d", seed: 71}
  - {network: "sumo:bs3d", seed: 72}
  - {network: "sumo:bs3d", seed: 73}
  - {network: "sumo:bs3d", seed: 74}
  - {network: "sumo:bs3d", seed: 75}
  - {network: "sumo:bs3d", seed: 76}
  - {network: "sumo:bs3d", seed: 77}
  - {network: "sumo:fkk_in", seed: 46}
  - {network: "sumo:fkk_in", seed: 47}
  - {network: "sumo:fkk_in", seed: 48}
  - {network: "sumo:fkk_in", seed: 49}
  - {network: "sumo:fkk_in", seed: 50}
  - {network: "sumo:fkk_in", seed: 51}
  - {network: "sumo:fkk_in", seed: 52}
  - {network: "sumo:fkk_in", seed: 53}
  - {network: "sumo:A10KW", seed: 78}
  - {network: "sumo:A10KW", seed: 79}
  - {network: "sumo:A10KW", seed: 80}
  - {network: "sumo:A10KW", seed: 81}
  - {network: "sumo:A10KW", seed: 82}
  - {network: "sumo:A10KW", seed: 83}
  - {network: "sumo:A10KW", seed: 84}
  - {network: "sumo:A10KW", seed: 85}
  - {network: roundabout, seed: 34}
  - {network: roundabout2, seed: 34}
  - {network: grid, seed: 34}
  - {network: town, seed: 34}
matrix:
  controller.policy.track_heading: [pose, motion]
timeout_s: 1800
recycle_after: 10
