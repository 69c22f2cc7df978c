# A gaps teacher past models/terrain (issue 25's 30 cm gaps): models/terrain's env on the gaps
# course only, with no overspeed cost over the gaps and a curriculum over the gap width from 15 to
# 35 cm, so every sample trains the gaps, where the mixed course's per-section levels gave them a
# third of the samples and stopped at 23-24 cm. The trot keeps its own cadence: at 0.6 of it over
# the gaps the policy lost its gap crossing (19-20 cm after 268 k steps, seed 117), at 0.8 it
# reached 25-27 cm in 700 k steps (seed 118) and crossed 30 cm gaps no better than its start;
# at its own cadence 27 cm in 170 k steps (seed 122; docs/history.md). Its states label the
# gaps sections of a distillation into models/terrain's student, which shares its env.
extends: terrain_swing.yaml
env:
  terrain: gaps
  terrain_options: !replace
    num_gaps: 4
    gap_width: [0.2, 0.3]          # periodic evaluation during training (the curriculum sets training widths)
    gap_spacing: [0.3, 0.8]
  max_episode_steps: 1000
  task_options:
    overspeed_free_terrains: [gaps]
curriculum: !replace
  parameter: gap_width
  low: 0.15
  high: 0.35
  num_levels: 11                   # 0.15, 0.17, ..., 0.35 m
  demote_speed_m_s: 0.4
  promote_fraction: 1.0
replay:
  env:
    terrain_options: !replace {num_gaps: 4, gap_width: 0.3, gap_spacing: 0.6}
training:
  eval_env:
    terrain_options: !replace {num_gaps: 4, gap_width: 0.3, gap_spacing: 0.6}
