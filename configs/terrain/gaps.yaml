# Gaps: 4 gaps between platforms drawn per episode, a foot 12 cm down a gap ends the episode; a
# curriculum over the gap width (5-40 cm, 8 levels); replayed on 20 cm gaps, 0.6 m platforms.
env:
  task_options:
    fall_foot_depth_m: 0.12
  terrain: gaps
  terrain_options:
    num_gaps: 4
    gap_width: [0.1, 0.3]          # periodic evaluation during training (the curriculum sets training widths)
    gap_spacing: [0.3, 0.8]        # platform length between gaps (m), sampled per episode
curriculum:
  parameter: gap_width
  low: 0.05
  high: 0.40
  num_levels: 8                    # 0.05, 0.10, ..., 0.40 m
  demote_speed_m_s: 0.4
replay:
  env:
    terrain_options: {gap_width: 0.2, gap_spacing: 0.6}
