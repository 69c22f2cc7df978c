# A candidate lineage for models/terrain (not shipped): recipes/terrain.yaml with the DAgger
# teachers handed over 0.3 m behind the trunk and the PPO fine-tuning kickstarted
# (configs/terrain_kickstart.yaml: PPO plus an anchor to the teachers' actions, weight 0.1).
# Continue it: wip/README.md.
name: terrain_kickstart
description: One policy for every terrain, distilled from the specialists and fine-tuned with kickstarted PPO (candidate).
shipped: wip/terrain_kickstart/run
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
      teacher_lag_m: 0.3
    shipped: wip/terrain_student_lag
  - name: finetune
    config: configs/terrain_kickstart.yaml
    hp: {learning_rate: 1.0e-4}
    overrides: {training: {checkpoint_freq: 250000, critic_warmup_steps: 250000}}   # the actor held for 250 k steps
    seed: 95
    steps: 1500000
    start: previous
    select: {seed: 45000, episodes: 80, metric: success, from_steps: 750000, include_start: true}
    note: >-
      planned at 1,500,000 steps and stopped with Ctrl-C at 1,268,296 (85.9 min at 246 env steps/s beside
      one or two other jobs); 66/80 at 750 k, 63/80 at 1 M, 57/80 at 1.25 M on the selection seeds
