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
- start: 1
  status: finished
  steps: 778240
  total_steps: 3003584
  wall_minutes: 39.19
  steps_per_s: 331.0
  grid_kind_row_means:
    discrete_obstacles: 5.38
    flat: 7.25
    gap: 0.75
    pyramid_slopes: 6.75
    pyramid_slopes_pit: 4.0
    pyramid_stairs: 4.0
    pyramid_stairs_pit: 2.88
    rough: 4.38
    stepping_stones: 0.12
    wave: 6.62
