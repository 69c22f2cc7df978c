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
  - name: a1_grid_robust
    config: configs/a1_grid_robust.yaml
    seed: 302
    steps: 4216784
    start: previous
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
