# Gaps in models/stairs' action space, observation and rewards (--init-from models/stairs):
# 4 gaps, a foot 12 cm down a gap ends the episode, a curriculum over the gap width.
# Zero-shot, models/stairs crosses 10 cm gaps in 6 of 10 and 20 cm gaps in 0 of 10.
extends: stairs_calm.yaml
env:
  task_options:
    fall_foot_depth_m: 0.12        # a foot 12 cm down a gap ends the episode
  terrain: gaps
  terrain_options: !replace
    num_gaps: 4
    gap_width: [0.1, 0.3]          # periodic evaluation during training (the curriculum sets training widths)
    gap_spacing: [0.3, 0.8]        # platform length between gaps (m), sampled per episode
curriculum:
  parameter: gap_width
  low: 0.05
  high: 0.40
  num_levels: 8                    # 0.05, 0.10, ..., 0.40 m
replay:
  env:
    terrain_options: !replace {gap_width: 0.2, gap_spacing: 0.6}
