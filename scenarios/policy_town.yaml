# The shipped learned policy (PoseCNN + ControlMLP, trained from scratch with the paper's depth-warp
# augmentation; results/policy_warp/README.md) drives 100 s through the town network.
#   cosim run scenarios/policy_town.yaml --video
name: policy_town
network: town
seed: 0
duration_s: 100.0
step_s: 0.1
controller:
  type: policy
  policy:
    pose: ../models/policy_warp/pose.pt        # empty: ground-truth pose -> ControlMLP
    control: ../models/policy_warp/control.pt
    # not in the paper: hold the pose by prediction where the camera cannot see the target (U-turns,
    # sharp turns); chosen on validation seeds, results/policy_warp/README.md
    track: true
    track_motion: both   # constant-heading and turning predictions (results/policy_warp/turn_rule.txt)
    # not in the paper: turn the crop within the main camera's ±65° towards the target once it is
    # past 15° (results/policy_warp/gaze_rule.txt); 0 keeps the paper's fixed centre crop
    gaze_max_deg: 30
sensors:
  camera:
    enabled: true
    views: [policy, main]    # the 128x128 crop the PoseCNN sees, and main for the gaze's turned crops
    policy_from_main: true   # the crop of the main image, area-resized: the look it was trained on
output:
  video: false
