# models/slopes_sac: SAC on 20 degree ramps from scratch, the off-policy counterpart of models/slopes.
name: slopes_sac
description: Ramps up and down with SAC, CPG actions with foot placement, heightmap, from scratch.
shipped: models/slopes_sac
stages:
  - name: slopes_sac
    config: configs/slopes_sac.yaml
    seed: 12
    steps: 1041024
    start: scratch
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 800000, terrain_options: {slope_deg: 20.0}}
    note: >-
      planned at 2,000,000 steps and stopped with Ctrl-C at 1,041,024 (238.4 min in three starts: 100,000
      steps in 18.1 min, killed by a code change under it; 414,616 in 106.8 min from the 100 k checkpoint
      without its replay buffer; 526,408 in 113.6 min with the overspeed penalty added at 514,616) when its
      checkpoints passed 19 of 20 held-out 20-degree episodes
