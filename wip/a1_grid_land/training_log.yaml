- start: 0
  status: interrupted
  steps: 2225344
  total_steps: 2225344
  wall_minutes: 94.46
  steps_per_s: 392.6
  grid_kind_row_means:
    discrete_obstacles: 7.0
    flat: 5.25
    gap: 0.5
    pyramid_slopes: 6.62
    pyramid_slopes_pit: 3.75
    pyramid_stairs: 3.75
    pyramid_stairs_pit: 3.38
    rough: 4.88
    stepping_stones: 0.12
    wave: 6.38
