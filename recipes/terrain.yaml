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
    config: configs/slopes_from_stairs.yaml
    seed: 82
    steps: 800000
    start: models/stairs
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 500000, terrain_options: {slope_deg: 25.0}}
    shipped: wip/slopes_teacher      # its selected 600 k checkpoint, so --from-stage distill can start without it
  - name: distill
    config: configs/terrain_mixed.yaml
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
    note: >-
      planned at 2,000,000 steps and stopped with Ctrl-C after the 1,500,000-step checkpoint (1,507,816
      steps, 86.9 min at 289 env steps/s beside two or three other jobs) to leave time for the selection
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
    note: >-
      trained in two parts: 500,008 steps in 30.6 min (272 env steps/s beside two other jobs), then
      resumed with --resume for 358,416 steps in 24.8 min; scored on the selection seeds: 300 k 67/80,
      400 k 69, 500 k 65, 600 k 70, 700 k 70, 800 k 69, 858 k (the final model) 72 (kept); for
      reference, the start (the finetune stage's model replayed with the swing on, not a candidate: its
      config is the finetune stage's) 68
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
    note: >-
      run to 1,503,232 steps (97.4 min at 257 env steps/s beside one to three other jobs); scored on the
      selection seeds: 500 k 62/80, 900 k 72, 1.0 M 75 (kept), 1.1 M 73, 1.2 M 73; the 1.3-1.5 M
      checkpoints were not scored (the end of the sitting), so the stage is the run's first 1.2 M steps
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
    note: >-
      a stairs teacher past the sections stage: 802,816 steps in 33.2 min (403 env steps/s beside one
      other job); its final model is the teacher, scored on 15 cm steps (seeds 46020-46059) against its
      checkpoints: 500 k 17/40, 600 k 13, 700 k 15, 802 k 21 (kept; 46060-46099 16/40; the sections
      stage 13/40 on 46020-46059)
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
    note: >-
      a gaps teacher past the sections stage: 802,816 steps in 30.8 min (435 env steps/s beside one
      other job); selected on 30 cm gaps: 300 k 6/20, 400 k 8 (kept; 46020-46059 14/40, the sections
      stage 6/40), 500 k 3, 600 k 5, 700 k 4, 800 k 4, 802 k 6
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
    note: >-
      163,094 samples in 8.4 min, the same to the sample in two runs on two machines; the final student
      (no selection): mixed course 77/80 on the selection seeds 45000-45079 (the sections stage 75/80),
      15 cm steps 18/40 and 30 cm gaps 11/40 on seeds 46020-46059; held out (seeds 50000-50099) mixed
      96/100, 30 cm gaps 38/100, 15 cm steps 42/100. 14 rounds instead of 8 (seed 123, 283,076 samples,
      16.1 min): 13/40 and 13/40 on the same probes, not kept
  - name: stairs_push2
    config: stage:stairs_push
    overrides: {training: {critic_warmup_steps: 50000}}
    seed: 126
    steps: 800000
    start: stage:distill_push
    select: {seed: 46020, episodes: 40, metric: success, from_steps: 400000}
    note: >-
      the stairs teacher again, from the distilled student: 802,816 steps in 35.1 min (381 env steps/s
      beside one other job); the level settled at 14-14.5 cm (13.5 cm the first time); 15 cm steps:
      300 k 12/40, 400 k 18, 500 k 22, 600 k 23, 700 k 28 (kept), 800 k 26, final 22
  - name: gaps_push2
    config: stage:gaps_push
    overrides: {training: {critic_warmup_steps: 50000}}
    seed: 125
    steps: 800000
    start: stage:distill_push
    select: {seed: 46020, episodes: 40, metric: success, from_steps: 400000}
    note: >-
      the gaps teacher again, from the distilled student: 802,816 steps in 32.9 min (406 env steps/s
      beside one other job); the level settled at 28-29 cm (27-28 the first time); 30 cm gaps: 300 k
      18/40, 400 k 21, 500 k 23, 600 k 29 (kept), 700 k 26, 800 k 29, final 29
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
    note: >-
      163,276 samples in 7.1 min; the final student (no selection): 15 cm steps 22/40, 30 cm gaps 25/40
      (seeds 46020-46059), mixed course 74/80 (45000-45079); held out (seeds 50000-50099) mixed 93/100,
      20 cm gaps 91, 10 cm stairs 99, 20 degree ramps 100, 30 cm gaps 58, 15 cm steps 57, 30 degree ramps
      100. The same stage with seed 128 (167,794 samples, 7.6 min): 23/40, 27/40, 74/80, not kept
