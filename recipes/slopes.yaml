# models/slopes: ramps up and down, CPG mu/omega + per-leg foot x-offset (configs/slopes.yaml).
name: slopes
description: 20 degree ramps up and down, from scratch.
shipped: models/slopes
stages:
  - name: slopes_unclipped
    config: configs/slopes.yaml
    overrides:
      env: {task_options: {weights: {forward_progress: 1.0, progress_clipped: 0.0}}}
    seed: 1
    steps: 1537240
    start: scratch
  - name: slopes_clipped
    overrides: {env: {task_options: {weights: {forward_progress: 0.0, progress_clipped: 1.0}}}}
    seed: 1
    steps: 568760
    start: previous
    resume: true
