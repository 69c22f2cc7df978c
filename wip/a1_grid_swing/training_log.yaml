- start: 0
  status: interrupted
  steps: 1377816
  total_steps: 1377816
  wall_minutes: 52.31
  steps_per_s: 439.0
- start: 1
  status: interrupted
  steps: 800008
  total_steps: 2177824
  wall_minutes: 27.39
  steps_per_s: 486.8
  grid_kind_row_means:
    discrete_obstacles: 5.25
    flat: 6.12
    gap: 1.0
    pyramid_slopes: 5.38
    pyramid_stairs: 4.38
    rough: 6.88
    stepping_stones: 0.75
    wave: 5.0
