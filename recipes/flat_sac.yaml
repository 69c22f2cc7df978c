# models/flat_sac: SAC on flat ground, from scratch (the off-policy counterpart of models/flat_nominal).
name: flat_sac
description: Velocity tracking on flat ground with SAC, coupled CPG, from scratch.
shipped: models/flat_sac
stages:
  - name: flat_sac
    config: configs/flat_sac.yaml
    seed: 13
    steps: 600000
    start: scratch
    select: {seed: 6000, episodes: 80, metric: tracking_max, from_steps: 300000,
             task_options: {command_m_s: [0.5, 2.0]}}   # the target's commands, ranked by the worst episode
