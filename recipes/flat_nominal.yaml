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
    note: stopped by hand at 2,924,544 steps (75.9 min); then resumed with the command ramp
  - name: flat_ramp
    overrides: {env: {task_options: {command_ramp_s: 1.0}}}
    seed: 1
    steps: 1101824
    start: previous
    resume: true
    select: {seed: 6000, episodes: 80, metric: success, from_steps: 3200000}
    note: >-
      --resume with --task-option command_ramp_s=1.0 (22.5 min). The shipped weights are its
      3,224,544-step checkpoint (300,000 steps into this stage), chosen by hand by falls over 75
      episodes at 7 commands in the training start states; this selection scores success (no
      fall) on 80 episodes at commands drawn from the training range instead
