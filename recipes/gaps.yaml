# models/gaps: 20 cm gaps, models/stairs fine-tuned on gaps in two stages (configs/gaps_from_stairs.yaml).
name: gaps
description: 20 cm gaps with 0.6 m platforms, after the stairs recipe (16.4 M steps in all).
after: recipes/stairs.yaml
shipped: models/gaps
stages:
  - name: gaps_stairs
    config: configs/gaps_from_stairs.yaml
    seed: 71
    steps: 2317968
    start: previous
  - name: gaps_polish
    hp: {learning_rate: 1.0e-4}
    seed: 75
    steps: 800000
    start: previous
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 500000,
             terrain_options: {gap_width: 0.2, gap_spacing: 0.6}}
