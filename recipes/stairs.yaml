# models/stairs: 4 steps up, a landing, 4 down, on the 4.8 Hz trot.
name: stairs
description: 10 cm stairs up and down, eight stages from scratch (13.4 M steps).
shipped: models/stairs
stages:
  - name: stairs_trot
    config: [configs/cpg/trot_stride.yaml, configs/task/traverse.yaml, configs/observation/feet_lines.yaml,
             configs/terrain/stairs.yaml]
    overrides:
      env: {observation_options: {landing_edges: false}}   # landing_edges came in the next stage
    seed: 31
    steps: 1298568
    start: scratch
  - name: stairs_land
    overrides: {env: {observation_options: {landing_edges: true}}}
    seed: 32
    steps: 3146640
    start: previous
  - name: stairs_explore
    hp: {ent_coef: 0.002, policy_kwargs: {log_std_init: -1.9}}
    reset_log_std: true
    seed: 42
    steps: 5071400
    start: previous
  - name: stairs_brake
    overrides: {env: {task_options: {weights: {overspeed: 0.5}}}}
    seed: 61
    steps: 1100000
    start: previous
  - name: stairs_steer_fast
    overrides: {env: {action_options: {heading_assist_gain_per_rad: 1.0}}}
    seed: 63
    steps: 500000
    start: previous
  - name: stairs_steer
    hp: {learning_rate: 1.0e-4}
    seed: 64
    steps: 1007872
    start: previous
  - name: stairs_slow
    hp: {learning_rate: 5.0e-5}
    seed: 65
    steps: 100000
    start: previous
  - name: stairs_calm
    overrides: {env: {task_options: {weights: {overspeed: 2.0}}}}
    hp: {learning_rate: 1.0e-4}
    seed: 66
    steps: 1500000
    start: previous
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 700000,
             terrain_options: {stair_height: 0.10, stair_depth: 0.30}}
