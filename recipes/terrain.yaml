# models/terrain: one policy for gaps, stairs, slopes and the mixed course. A slopes teacher in
# models/stairs' action space, then DAgger from the three specialists into one student, then PPO
# on the mixed course with the difficulty curriculum, with the terrain-aware swing and with one
# level per kind of section; then a stairs and a gaps teacher pushed past it on their own courses
# and DAgger from them into it; then that push once more from the distilled student.
name: terrain
description: One policy for every terrain, distilled from the specialists and fine-tuned on the mixed course.
shipped: models/terrain
stages:
  - name: slopes_teacher
    config: [configs/cpg/trot_stride.yaml, configs/task/traverse.yaml, configs/observation/feet_lines.yaml,
             configs/terrain/ramps.yaml]
    overrides:
      env:
        task_options: {weights: {overspeed: 2.0}}             # models/stairs' brake
        action_options: {heading_assist_gain_per_rad: 1.0}   # and its heading assist
    hp: {ent_coef: 0.002, policy_kwargs: {log_std_init: -1.9}}   # and its exploration
    seed: 82
    steps: 800000
    start: models/stairs
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 500000, terrain_options: {slope_deg: 25.0}}
    shipped: wip/slopes_teacher      # its selected 600 k checkpoint, so --from-stage distill can start without it
  - name: distill
    config: [configs/cpg/trot_stride.yaml, configs/task/traverse.yaml, configs/observation/feet_lines.yaml,
             configs/terrain/mixed.yaml]
    overrides:
      env:
        task_options: {weights: {overspeed: 2.0}}             # models/stairs' brake
        action_options: {heading_assist_gain_per_rad: 1.0}   # and its heading assist
    hp: {ent_coef: 0.002, policy_kwargs: {log_std_init: -1.9}}   # and its exploration
    seed: 91
    steps: 1000000                 # the cap on distillation samples
    start: models/stairs           # the student's first weights and statistics
    distill:
      teachers: {gaps: models/gaps, stairs: models/stairs, slopes: "stage:slopes_teacher"}
      courses:
        - {terrain: mixed}         # the config's training course (difficulty ranges as its terrain_options)
        - {terrain: gaps, terrain_options: !replace {num_gaps: 4, gap_width: [0.1, 0.3], gap_spacing: [0.3, 0.8]},
           max_episode_steps: 1000}
        - {terrain: stairs, terrain_options: !replace {num_stairs: 4, stair_height: [0.04, 0.14],
                                                      stair_depth: [0.22, 0.35]}, max_episode_steps: 1000}
        - {terrain: slopes, terrain_options: !replace {ramp_length_m: 2.0, slope_deg: [10.0, 30.0]},
           max_episode_steps: 1000}
      rounds: 12
      teacher_rounds: 1
      episodes_per_course: 8
      epochs: 8
  - name: finetune
    # the actor held for 250 k steps
    overrides: {training: {checkpoint_freq: 250000, critic_warmup_steps: 250000}}
    hp: {learning_rate: 1.0e-4}
    seed: 94
    steps: 1500000
    start: previous
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 750000, include_start: true}
  - name: swing
    overrides:
      curriculum: {promote_fraction: 1.0}
      env:
        action_options: {swing_terrain_lift_max_m: 0.12}
      training: {checkpoint_freq: 100000, critic_warmup_steps: 50000}
    hp: {learning_rate: 5.0e-5}
    seed: 107
    steps: 858424
    start: previous
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 300000}
  - name: sections
    overrides:
      curriculum:
        num_levels: 13
        per_section: true
        ranges:
          gap_width: [0.05, 0.35]
          slope_deg: [5.0, 35.0]
          stair_height: [0.02, 0.18]
      training: {critic_warmup_steps: 50000}
    seed: 109
    steps: 1200000
    start: previous
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 900000}
  - name: stairs_push
    overrides:
      curriculum: !replace {demote_speed_m_s: 0.4, high: 0.18, low: 0.08, num_levels: 11, parameter: stair_height,
        promote_fraction: 1.0}
      env:
        max_episode_steps: 1000
        terrain: stairs
        terrain_options: !replace {num_stairs: 4, stair_depth: [0.22, 0.35], stair_height: [0.1, 0.15]}
      replay:
        env:
          terrain_options: !replace {num_stairs: 4, stair_depth: 0.3, stair_height: 0.15}
      training:
        eval_env:
          terrain_options: !replace {num_stairs: 4, stair_depth: 0.3, stair_height: 0.15}
        critic_warmup_steps: 50000
    seed: 116
    steps: 800000
    start: previous
  - name: gaps_push
    overrides:
      curriculum: !replace {demote_speed_m_s: 0.4, high: 0.35, low: 0.15, num_levels: 11, parameter: gap_width,
        promote_fraction: 1.0}
      env:
        max_episode_steps: 1000
        task_options:
          overspeed_free_terrains: [gaps]
        terrain: gaps
        terrain_options: !replace {gap_spacing: [0.3, 0.8], gap_width: [0.2, 0.3], num_gaps: 4}
      replay:
        env:
          terrain_options: !replace {gap_spacing: 0.6, gap_width: 0.3, num_gaps: 4}
      training:
        eval_env:
          terrain_options: !replace {gap_spacing: 0.6, gap_width: 0.3, num_gaps: 4}
        critic_warmup_steps: 50000
    seed: 122
    steps: 800000
    start: stage:sections
    select: {seed: 46000, episodes: 20, metric: success, from_steps: 300000}
  - name: distill_push
    overrides: {training: {critic_warmup_steps: 50000}}
    seed: 120
    steps: 500000                  # the cap on distillation samples
    start: stage:sections          # the student's first weights and statistics
    distill:
      teachers: {stairs: "stage:stairs_push", gaps: "stage:gaps_push", default: "stage:sections"}
      teacher_lag_m: 0.3           # a section keeps its teacher until the hind feet are past it
      courses: &push_courses       # at and past the targets' difficulty
        - {terrain: mixed, terrain_options: {stair_height: [0.08, 0.16], gap_width: [0.15, 0.3], slope_deg: [15.0, 30.0]}}
        - {terrain: stairs, terrain_options: !replace {num_stairs: 4, stair_height: [0.10, 0.17], stair_depth: [0.22, 0.35]},
           max_episode_steps: 1000}
        - {terrain: gaps, terrain_options: !replace {num_gaps: 4, gap_width: [0.18, 0.32], gap_spacing: [0.3, 0.8]},
           max_episode_steps: 1000}
        - {terrain: slopes, terrain_options: !replace {ramp_length_m: 2.0, slope_deg: [15.0, 30.0]},
           max_episode_steps: 1000}
      rounds: 8
      teacher_rounds: 1
      episodes_per_course: 8
      epochs: 8
  - name: stairs_push2
    config: stage:stairs_push
    overrides: {training: {critic_warmup_steps: 50000}}
    seed: 126
    steps: 800000
    start: stage:distill_push
    select: {seed: 46020, episodes: 40, metric: success, from_steps: 400000}
  - name: gaps_push2
    config: stage:gaps_push
    overrides: {training: {critic_warmup_steps: 50000}}
    seed: 125
    steps: 800000
    start: stage:distill_push
    select: {seed: 46020, episodes: 40, metric: success, from_steps: 400000}
  - name: distill_push2
    overrides: {training: {critic_warmup_steps: 50000}}
    seed: 127
    steps: 500000
    start: stage:distill_push
    distill:
      teachers: {stairs: "stage:stairs_push2", gaps: "stage:gaps_push2", default: "stage:distill_push"}
      teacher_lag_m: 0.3
      courses: *push_courses
      rounds: 8
      teacher_rounds: 1
      episodes_per_course: 8
      epochs: 8
