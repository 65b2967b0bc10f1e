# Default scenario: 100 s pursuit through a single-lane roundabout network (the released evaluation length).
name: roundabout
network: roundabout          # built-in; or a path to a .net.xml, or sumo:<folder>
seed: 0
duration_s: 100.0
step_s: 0.1
target:
  route: random              # or a list of edge ids (via-points)
  route_preference: roundabouts  # random routes go through the roundabout (none: as before; docs/networks.md)
  speed_factor: 0.6          # 40 % below the speed limit, as released
  obey_red_lights: false     # as released: lights turn green for the target as it approaches
  brakes: []                 # e.g. [{at_s: 40, decel_mps2: 8, hold_s: 2}]
traffic:
  vehicles_per_hour: 0
ego:
  model: paper               # paper | bicycle
  initial_gap_m: 10.0
controller:
  type: mpc
  mpc:
    reference: trail         # follow the target's own path at the follow distance; paper: Sec. III-A's point
    horizon_steps: 10
    dt_s: 0.1
perturbation:
  level: 0.0                 # 0 to 0.5 in the paper
  period_frames: 40
  duration_frames: 3
output:
  video: false
