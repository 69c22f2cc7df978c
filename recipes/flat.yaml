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
