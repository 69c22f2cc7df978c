# models/flat_nominal: CPG-mode PPO tracking 0.5-2.0 m/s on flat ground (configs/ppo.yaml).
name: flat_nominal
description: Velocity tracking on flat ground, coupled CPG, from scratch.
shipped: models/flat_nominal
stages:
  - name: flat
    config: configs/ppo.yaml
    overrides:
      env: {task_options: {command_ramp_s: 0.0}}   # the first start had no command ramp
    seed: 1
    steps: 2924544
    start: scratch
  - name: flat_ramp
    overrides: {env: {task_options: {command_ramp_s: 1.0}}}
    seed: 1
    steps: 1101824
    start: previous
    resume: true
    select: {seed: 6000, episodes: 80, metric: success, from_steps: 3200000}
