# A stairs teacher past models/terrain (issue 25's 15 cm steps): models/terrain's env (its action
# space, observation, rewards and terrain-aware swing) on the stairs course only, with a curriculum
# over the step height from 8 to 18 cm, so every sample trains the stairs, where the mixed course's
# per-section levels gave them a third of the samples and stopped at 12-13 cm. Its states label
# the stairs sections of a later distillation into models/terrain's student.
extends: terrain_swing.yaml
env:
  terrain: stairs
  terrain_options: !replace
    num_stairs: 4                  # 4 up, a landing, 4 down
    stair_depth: [0.22, 0.35]
    stair_height: [0.10, 0.15]     # periodic evaluation during training (the curriculum sets training heights)
  max_episode_steps: 1000          # 10 s, as the single courses are measured
curriculum: !replace
  parameter: stair_height
  low: 0.08
  high: 0.18
  num_levels: 11                   # 0.08, 0.09, ..., 0.18 m
  demote_speed_m_s: 0.4
  promote_fraction: 1.0
replay:
  env:
    terrain_options: !replace {num_stairs: 4, stair_height: 0.15, stair_depth: 0.30}
training:
  eval_env:
    terrain_options: !replace {num_stairs: 4, stair_height: 0.15, stair_depth: 0.30}
