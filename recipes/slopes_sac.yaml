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
