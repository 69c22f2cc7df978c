# models/gaps: 20 cm gaps, models/stairs fine-tuned on gaps in two stages.
name: gaps
description: 20 cm gaps with 0.6 m platforms, after the stairs recipe (16.4 M steps in all).
after: recipes/stairs.yaml
shipped: models/gaps
stages:
  - name: gaps_stairs
    config: [configs/cpg/trot_stride.yaml, configs/task/traverse.yaml, configs/observation/feet_lines.yaml,
             configs/terrain/gaps.yaml]
    overrides:
      env:
        task_options: {weights: {overspeed: 2.0}}             # models/stairs' brake
        action_options: {heading_assist_gain_per_rad: 1.0}   # and its heading assist
    hp: {ent_coef: 0.002, policy_kwargs: {log_std_init: -1.9}}   # and its exploration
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
