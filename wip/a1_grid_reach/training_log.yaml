- start: 0
  status: finished
  steps: 3002368
  total_steps: 3002368
  wall_minutes: 87.94
  steps_per_s: 569.0
  grid_kind_row_means:
    discrete_obstacles: 5.88
    flat: 5.25
    gap: 0.5
    pyramid_slopes: 7.88
    pyramid_slopes_pit: 3.25
    pyramid_stairs: 5.12
    pyramid_stairs_pit: 2.25
    rough: 5.62
    stepping_stones: 0.12
    wave: 6.62
