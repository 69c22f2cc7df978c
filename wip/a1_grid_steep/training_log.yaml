- start: 0
  status: interrupted
  steps: 1581472
  total_steps: 1581472
  wall_minutes: 57.81
  steps_per_s: 456.0
  grid_kind_row_means:
    discrete_obstacles: 6.09
    flat: 6.28
    gap: 0.41
    pyramid_slopes: 5.84
    pyramid_slopes_pit: 3.31
    pyramid_stairs: 3.97
    pyramid_stairs_pit: 3.12
    rough: 7.03
    stepping_stones: 0.22
    wave: 7.12
- start: 1
  status: interrupted
  steps: 380480
  total_steps: 1961952
  wall_minutes: 11.28
  steps_per_s: 562.3
  grid_kind_row_means:
    discrete_obstacles: 5.84
    flat: 6.44
    gap: 0.47
    pyramid_slopes: 5.84
    pyramid_slopes_pit: 3.19
    pyramid_stairs: 4.0
    pyramid_stairs_pit: 3.19
    rough: 6.69
    stepping_stones: 0.34
    wave: 7.09
