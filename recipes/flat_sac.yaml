# models/flat_sac: SAC on flat ground, from scratch (the off-policy counterpart of models/flat_nominal).
name: flat_sac
description: Velocity tracking on flat ground with SAC, coupled CPG, from scratch.
shipped: models/flat_sac
stages:
  - name: flat_sac
    config: configs/flat_sac.yaml
    seed: 11
    steps: 1000000
    start: scratch
    select: {seed: 6000, episodes: 80, metric: tracking, from_steps: 300000}
    note: >-
      first planned at 600,000 steps and stopped with Ctrl-C at the 500,000-step checkpoint (77.3 min at
      108 env steps/s beside two or three other jobs); then raised to 1,000,000 and continued by the same
      command from that model (86.1 min at 97 env steps/s beside two other trainings)
