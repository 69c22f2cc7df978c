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
- start: 1
  status: interrupted
  steps: 974856
  total_steps: 5046288
  wall_minutes: 19.1
  steps_per_s: 850.7
  grid_kind_row_means:
    discrete_obstacles: 5.62
    flat: 5.75
    gap: 0.88
    pyramid_slopes: 6.75
    pyramid_slopes_pit: 2.38
    pyramid_stairs: 4.75
    pyramid_stairs_pit: 1.5
    rough: 5.0
    stepping_stones: 0.25
    wave: 6.88
- start: 2
  status: finished
  steps: 954368
  total_steps: 6000656
  wall_minutes: 19.42
  steps_per_s: 819.2
  grid_kind_row_means:
    discrete_obstacles: 5.62
    flat: 6.75
    gap: 0.38
    pyramid_slopes: 4.62
    pyramid_slopes_pit: 3.12
    pyramid_stairs: 4.5
    pyramid_stairs_pit: 1.25
    rough: 6.5
    stepping_stones: 0.75
    wave: 5.38
