# Gaps in models/stairs' action space, observation and rewards (recipes/gaps.yaml, after the
# stairs recipe): the trot base with models/stairs' last settings; 4 gaps, a foot 12 cm down a gap
# ends the episode, a curriculum over the gap width.
extends: terrain_trot.yaml
env:
  task_options:
    weights: {overspeed: 2.0}      # models/stairs' brake
    fall_foot_depth_m: 0.12        # a foot 12 cm down a gap ends the episode
  action_options: {heading_assist_gain_per_rad: 1.0}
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
hyperparams:
  ent_coef: 0.002
  policy_kwargs: {log_std_init: -1.9}
