# models/flat: models/flat_nominal fine-tuned under domain randomisation (configs/flat_robust.yaml).
name: flat
description: Robust velocity tracking (friction, payload, motor strength, pushes), from models/flat_nominal.
after: recipes/flat_nominal.yaml
shipped: models/flat
stages:
  - name: flat_robust
    config: configs/flat_robust.yaml
    seed: 2
    steps: 2165584
    start: previous
    note: >-
      ran in two starts (98.7 + 18.5 min, the second a --resume), the first 1,744,304 steps on the
      earlier 3 m wide flat strip (flat ground is 80 m wide now), so it does not reproduce bit for bit
