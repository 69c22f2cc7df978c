# A gaps teacher past models/terrain (issue 25's 30 cm gaps): models/terrain's env on the gaps
# course only, the trot at 0.8 of its cadence over the gaps and no overspeed cost there, with a
# curriculum over the gap width from 15 to 35 cm. At the 6.4 Hz trot a 0.34 m step (a 30 cm gap)
# is a 2.7 m/s stance sweep, at 0.8 of it 2.2 m/s. At 0.6 of it (1.6 m/s) the policy lost its gap
# crossing and stayed at 19-20 cm gaps for 268 k steps (seed 117), so this asks for less of a
# new gait. Cadence and overspeed act over the gaps only, so a student that distils this teacher
# with models/terrain shares one env with both.
extends: terrain_swing.yaml
env:
  terrain: gaps
  terrain_options: !replace
    num_gaps: 4
    gap_width: [0.2, 0.3]          # periodic evaluation during training (the curriculum sets training widths)
    gap_spacing: [0.3, 0.8]
  max_episode_steps: 1000
  action_options:
    cpg_terrain_cadence: {gaps: 0.8}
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
