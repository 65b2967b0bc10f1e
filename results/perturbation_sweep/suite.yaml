name: perturbation_sweep
description: MPC under the paper's perturbation levels 0-0.5 on the town network,
  3 seeds, 100 s.
base: ../scenarios/town.yaml
set:
  name: perturbation_sweep
  duration_s: 100.0
  perturbation.period_frames: 40
  perturbation.duration_frames: 3
  perturbation.start_frame: 30
matrix:
  perturbation.level:
  - 0.0
  - 0.1
  - 0.2
  - 0.3
  - 0.4
  - 0.5
  seed:
  - 0
  - 1
  - 2
timeout_s: 1200
recycle_after: 10
