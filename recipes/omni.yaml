# models/omni: planar velocity commands (vx, vy, yaw rate) through the CPG's step directions,
# fine-tuned from models/flat_nominal: its forward-speed tracking carries over, the steering prior
# (configs/omni.yaml) turns the strides the way the command asks and the policy learns the rest.
name: omni
description: Omnidirectional velocity tracking (vx, vy, yaw rate) on flat ground, from models/flat_nominal.
shipped: models/omni
stages:
  - name: omni
    config: configs/omni.yaml
    seed: 22
    steps: 3000000
    start: models/flat_nominal
    hp: {learning_rate: 2.0e-4}
    overrides: {training: {critic_warmup_steps: 100000}}   # the critic fits the new rewards first
    select: {seed: 6000, episodes: 80, metric: tracking, from_steps: 2000000, include_start: false}
