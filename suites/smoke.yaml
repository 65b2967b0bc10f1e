# Tiny suite used by the tests (tests/test_batch.py): 4 short MPC episodes on the roundabout.
name: smoke
description: Smoke test, 2 seeds x 2 perturbation levels, 3 s each on the roundabout.
base: ../scenarios/roundabout.yaml
set:
  name: smoke
  duration_s: 3.0
  perturbation.start_frame: 5     # impulses at frames 5-7, 45-47, ... so 3 s episodes feel them
matrix:
  seed: [0, 1]
  perturbation.level: [0.0, 0.3]
timeout_s: 120
recycle_after: 3       # small on purpose: the tests exercise worker recycling
