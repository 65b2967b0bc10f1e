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
