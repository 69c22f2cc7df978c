- start: 0
  status: interrupted
  steps: 4071432
  total_steps: 4071432
  wall_minutes: 67.98
  steps_per_s: 998.2
  grid_kind_row_means:
    discrete_obstacles: 5.25
    flat: 6.0
    gap: 0.25
    pyramid_slopes: 5.5
    pyramid_slopes_pit: 1.88
    pyramid_stairs: 4.88
    pyramid_stairs_pit: 1.88
    rough: 7.62
    stepping_stones: 0.75
    wave: 6.62
