- start: 0
  status: finished
  steps: 3002368
  total_steps: 3002368
  wall_minutes: 103.22
  steps_per_s: 484.8
  grid_kind_row_means:
    discrete_obstacles: 4.88
    flat: 5.25
    gap: 0.38
    pyramid_slopes: 7.38
    pyramid_slopes_pit: 2.62
    pyramid_stairs: 4.12
    pyramid_stairs_pit: 1.5
    rough: 5.12
    stepping_stones: 0.25
    wave: 5.75
