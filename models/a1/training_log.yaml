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
- start: 1
  status: interrupted
  steps: 213000
  total_steps: 689912
  wall_minutes: 18.2
  steps_per_s: 195.0
  grid_kind_row_means:
    discrete_obstacles: 2.0
    flat: 3.62
    gap: 0.38
    pyramid_slopes: 4.0
    pyramid_slopes_pit: 2.38
    pyramid_stairs: 4.0
    pyramid_stairs_pit: 3.0
    rough: 3.75
    stepping_stones: 0.25
    wave: 3.5
- start: 2
  status: finished
  steps: 2310144
  total_steps: 3000056
  wall_minutes: 82.65
  steps_per_s: 465.8
  grid_kind_row_means:
    discrete_obstacles: 5.75
    flat: 5.88
    gap: 0.38
    pyramid_slopes: 6.88
    pyramid_slopes_pit: 3.88
    pyramid_stairs: 3.88
    pyramid_stairs_pit: 3.25
    rough: 7.25
    stepping_stones: 0.38
    wave: 7.12
