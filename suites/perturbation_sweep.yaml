# The paper's robustness experiment: impulses of ±2·L·m_ego at frames with frame % 40 in {30, 31, 32},
# for perturbation levels L = 0 ... 0.5 (Sec. IV, "Performance on Different Levels of Perturbation").
# The report plots route completion against L (figures/rc_vs_perturbation.png).
#   cosim batch suites/perturbation_sweep.yaml --workers 2
name: perturbation_sweep
description: MPC under the paper's perturbation levels 0-0.5 on the town network, 3 seeds, 100 s.
base: ../scenarios/town.yaml
set:
  name: perturbation_sweep
  duration_s: 100.0
  perturbation.period_frames: 40
  perturbation.duration_frames: 3
  perturbation.start_frame: 30
matrix:
  perturbation.level: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
  seed: [0, 1, 2]
timeout_s: 1200
recycle_after: 10
