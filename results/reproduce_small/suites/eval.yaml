name: reproduce_eval
description: 'cosim reproduce --preset small: evaluation'
base:
  name: reproduce_eval
  network: roundabout
  duration_s: 30.0
  step_s: 0.1
  controller:
    type: mpc
  sensors:
    camera:
      enabled: true
      views:
      - policy
      policy_from_main: true
  output:
    video: false
episodes:
- name: baseline
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: baseline
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_baseline/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: three_camera
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_three_camera/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: ours_sgbm
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_sgbm
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_sgbm/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: ours_gt_depth
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_ours_gt_depth/best.pt
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: oracle
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: oracle
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_oracle/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: rerender
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_rerender/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: dagger
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: dagger
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/dagger_pose_2/best.pt
  controller.policy.control: /work/repro/small/models/dagger_control_2/best.pt
- name: sgbm_gt_labels
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: sgbm_gt_labels
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: /work/repro/small/models/pose_sgbm_gt_labels/best.pt
  controller.policy.control: /work/repro/small/models/control_gt/best.pt
- name: gt_pose_mlp
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: gt_pose_mlp
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: policy
  controller.policy.pose: ''
  controller.policy.control: /work/repro/small/models/control_lidar/best.pt
- name: cnn_mpc
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: cnn_mpc
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  perception.type: pose_cnn
  perception.pose_cnn.checkpoint: /work/repro/small/models/pose_ours_sgbm/best.pt
- name: mpc
  network: roundabout
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: roundabout
  seed: 0
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: roundabout
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: roundabout
  seed: 1
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: town
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: town
  seed: 0
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: town
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: town
  seed: 1
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:A10KW
  seed: 0
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:A10KW
  seed: 1
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:DRT
  seed: 0
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:DRT
  seed: 1
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:bs3d
  seed: 0
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.0
  controller.type: mpc
  sensors.camera.enabled: false
- name: mpc
  network: sumo:bs3d
  seed: 1
  perturbation.level: 0.5
  controller.type: mpc
  sensors.camera.enabled: false
timeout_s: 3600
recycle_after: 10
