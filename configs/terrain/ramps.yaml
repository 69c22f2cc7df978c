# Ramps: 2 m up, a 1 m top, 2 m down; the fall test measures pitch against the ramp; a curriculum
# over the ramp angle (5-35 degrees); replayed at 20 degrees.
env:
  terrain: slopes
  terrain_options:
    ramp_length_m: 2.0
    slope_deg: [10.0, 30.0]        # periodic evaluation during training (the curriculum sets training slopes)
curriculum:
  parameter: slope_deg
  values: [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0]
  demote_speed_m_s: 0.4
replay:
  env:
    terrain_options: {slope_deg: 20.0}
