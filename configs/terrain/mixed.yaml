# The mixed course: a gaps section, a flight of stairs up and down and a ramp up and down in a
# seeded order, joined by flat ground, with the gaps fall test and one difficulty curriculum over
# all three (5-30 cm gaps, 2-15 cm steps, 5-30 degree ramps); replayed and evaluated on the target
# course (20 cm gaps, 10 cm stairs on 0.30 m treads, 20 degree ramps).
env:
  task_options:
    fall_foot_depth_m: 0.12        # a foot 12 cm down a gap ends the episode
  terrain: mixed
  terrain_options:
    sections: [gaps, stairs, slopes]
    section_order: random
    num_gaps: 4
    gap_width: [0.1, 0.25]         # periodic evaluation during training (the curriculum sets training values)
    gap_spacing: [0.3, 0.8]
    num_stairs: 4
    stair_depth: [0.22, 0.35]
    stair_height: [0.04, 0.12]
    ramp_length_m: 2.0
    slope_deg: [10.0, 25.0]
    join_length_m: [0.6, 1.2]
  # 14.1 m to the finish line of the target course (1.5 m start, 2.6 m of gaps, 3.0 m of stairs,
  # 5.0 m of ramps, two 1 m joins) plus the 0.2 m margin: 15.9 s at 0.9 m/s, 30 % of 23 s to spare.
  max_episode_steps: 2300
curriculum:
  parameter: difficulty
  num_levels: 11                   # 0, 0.1, ..., 1.0: 5-30 cm gaps, 2-15 cm steps, 5-30 degree ramps
  demote_speed_m_s: 0.4
replay:
  env:
    terrain_options:
      sections: [gaps, stairs, slopes]
      section_order: random
      num_gaps: 4
      gap_width: 0.2
      gap_spacing: 0.6
      num_stairs: 4
      stair_depth: 0.3
      stair_height: 0.1
      ramp_length_m: 2.0
      slope_deg: 20.0
      join_length_m: 1.0
training:
  eval_env:
    terrain_options: {gap_width: 0.2, gap_spacing: 0.6, stair_height: 0.1, stair_depth: 0.3, slope_deg: 20.0,
                      join_length_m: 1.0}
