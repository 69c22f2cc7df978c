# models/omni: planar velocity commands (vx, vy, yaw rate) through the CPG's step directions,
# fine-tuned from models/flat_nominal: its forward-speed tracking carries over, the steering prior
# (configs/omni.yaml) turns the strides the way the command asks and the policy learns the rest.
# The first stage steers while walking forwards but rolls over stepping sideways or backwards; the
# second widens the stance and lengthens the stance phase (configs/omni_wide.yaml) and trains on;
# the third adds Raibert's foot placement to the gait (configs/omni_feedback.yaml), which makes
# side-steps and turns on the spot stand with constant actions; the fourth lets the steering prior
# shorten the strides of slow commands (configs/omni_slow.yaml), so turning on the spot at 1 rad/s
# is not the gait's 2 rad/s; the fifth acts in the mirror world whenever the command turns right
# (configs/omni_mirror.yaml), so its right turns are its left turns mirrored.
name: omni
description: Omnidirectional velocity tracking (vx, vy, yaw rate) on flat ground, from models/flat_nominal.
shipped: models/omni
stages:
  - name: omni
    config: configs/omni.yaml
    seed: 22
    steps: 2000000
    start: models/flat_nominal
    hp: {learning_rate: 2.0e-4}
    overrides: {training: {critic_warmup_steps: 100000}}   # the critic fits the new rewards first
    note: >-
      planned at 1.5 M steps, raised to 2 M after its first start; 2,003,560 steps in 101.6 min in two
      starts (299 and 343 env steps/s beside another job)
  - name: omni_wide
    config: configs/omni_wide.yaml
    seed: 23
    steps: 2877760
    start: previous
    hp: {learning_rate: 2.0e-4}
    overrides: {training: {critic_warmup_steps: 50000}}    # the critic meets the wider, slower gait first
    note: >-
      planned at 1.75 M steps, raised to 3 M and stopped with Ctrl-C at 2,877,760 steps (119.2 min in two
      starts, 390 and 423 env steps/s beside other jobs); not at its targets (13 of 24 held-out falls)
  - name: omni_feedback
    config: configs/omni_feedback.yaml
    seed: 25
    steps: 1175400
    start: previous
    hp: {learning_rate: 2.0e-4}
    overrides: {training: {critic_warmup_steps: 50000}}    # the critic meets the feedback gait first
    note: >-
      planned at 2.5 M steps and stopped with Ctrl-C at 1,175,400 (45.1 min in three starts, 304, 436 and
      473 env steps/s beside other jobs): 0 falls in 24 diagnostic episodes, but it turned on the spot at
      ~2 rad/s for commands of 0.5 and 1 alike, which its gait could not do otherwise (the next stage)
  - name: omni_slow
    config: configs/omni_slow.yaml
    seed: 26
    steps: 3000000
    start: previous
    hp: {learning_rate: 2.0e-4}
    overrides: {training: {critic_warmup_steps: 50000}}    # the critic meets the slower strides first
    # Selected on the corners of the command box, where drawn commands rarely go and where the policy
    # falls if it falls (side-steps, turns on the spot, back-ups); none of them is a held-out command.
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 1750000
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4]]
    note: >-
      planned at 2 M steps (2,002,944 in 59.0 min, 565 env steps/s beside another job), then raised to 3 M
      (999,424 more in 35.9 min, 465 steps/s); the selection chose 2,752,944 steps. Not shipped: 6 of 120
      held-out episodes fall (side-steps) and it over-turns walking right (docs/steering.md); its selected
      checkpoint was kept in wip/omni_slow until models/omni shipped
  - name: omni_mirror
    config: configs/omni_mirror.yaml
    seed: 27
    steps: 1064160
    start: previous
    hp: {learning_rate: 2.0e-4}
    # The fourth stage's corner grid plus a turn each way while walking, where it was lopsided.
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 500000
      include_start: true
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6]]
    note: >-
      planned at 1.5 M steps and stopped with Ctrl-C at 1,064,160 (40.5 min, 438 env steps/s beside one or
      two other jobs): its side-steps were ~0.26 m/s slow, which its reward barely asked to fix (the next stage)
  - name: omni_track
    config: configs/omni_track.yaml
    seed: 29
    steps: 1000000
    start: previous
    hp: {learning_rate: 2.0e-4}
    overrides: {training: {critic_warmup_steps: 50000}}    # the critic meets the narrower kernels first
    select:
      seed: 6000
      episodes: 80
      metric: tracking_max
      from_steps: 250000
      include_start: true
      commands: [[0, -0.45, 0], [0, 0.45, 0], [0, 0, 0.9], [0, 0, -0.9], [-0.45, 0, 0], [1.4, 0, 0],
                 [0.4, -0.25, 0.3], [-0.2, -0.3, 0.4], [0.6, 0, 0.6], [0.6, 0, -0.6]]
