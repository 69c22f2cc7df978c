- start: 0
  status: interrupted
  steps: 1283048
  total_steps: 1283048
  wall_minutes: 49.82
  steps_per_s: 429.2
  grid_kind_row_means:
    discrete_obstacles: 4.62
    flat: 6.62
    gap: 0.12
    pyramid_slopes: 6.0
    pyramid_stairs: 3.88
    rough: 6.12
    stepping_stones: 0.38
    wave: 3.5
- start: 1
  status: finished
  steps: 753664
  total_steps: 2036712
  wall_minutes: 12.01
  steps_per_s: 1046.0
  grid_kind_row_means:
    discrete_obstacles: 5.62
    flat: 6.25
    gap: 0.62
    pyramid_slopes: 6.0
    pyramid_stairs: 4.0
    rough: 6.0
    stepping_stones: 0.38
    wave: 5.5
