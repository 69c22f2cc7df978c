# models/a1 (in progress): one CPG-mode policy driven by planar commands across the terrain grid,
# with what a robot could have in its observation (proprioception, the command, the CPG state, a
# noisy 11 x 7 heightmap in its yaw frame) and no helper reading the true geometry in the control
# path. The first stage puts models/omni's planar-command policy on the grid; the second trains it
# under the randomisation the A1 must survive (friction, payload, motor strength, pushes, motor
# latency) in 20 s episodes, all at once; the third brings that randomisation in by a ramp. Still
# to come: the courses' gaps and stairs and the grid's hardest rows (models/terrain acts in another
# action space, stride scales on a fixed trot, so it cannot label this policy's actions directly).
name: a1
description: Planar commands across the terrain grid, from models/omni (in progress; not shipped yet).
stages:
  - name: a1_grid
    config: configs/a1_grid.yaml
    seed: 301
    steps: 1541016
    start: models/omni
    note: >-
      1,541,016 steps in 70.0 min in three starts (301, 489 and 437 env steps/s beside other jobs);
      the run is wip/a1_grid
  - name: a1_grid_robust
    config: configs/a1_grid_robust.yaml
    seed: 302
    steps: 4216784
    start: previous
    note: >-
      stopped at 4,216,784 of a planned 6,000,000 steps (249.1 min in two starts, 276 and 290 env
      steps/s beside other jobs): its training rows sat at 0-6 of 10 with 39 % of the episodes ended
      early, no better than its start on the hardest tiles (wip/a1_grid_robust/README.md); the run is
      wip/a1_grid_robust
  - name: a1_grid_ramp
    seed: 303
    steps: 5000000
    start: previous
    overrides:
      training:
        randomization_ramp_steps: 2500000
    note: >-
      the same config, its randomisation brought in from nominal over the first 2.5 M steps, so the
      grid's rows are climbed before pushes, low friction and latency come back in full
