- start: 0
  status: interrupted
  steps: 476912
  total_steps: 476912
  wall_minutes: 46.68
  steps_per_s: 170.3
  grid_kind_row_means:
    discrete_obstacles: 2.12
    flat: 2.75
    gap: 0.5
    pyramid_slopes: 4.75
    pyramid_slopes_pit: 2.12
    pyramid_stairs: 3.62
    pyramid_stairs_pit: 2.62
    rough: 3.12
    stepping_stones: 0.5
    wave: 2.88
