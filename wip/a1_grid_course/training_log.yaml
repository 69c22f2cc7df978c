- start: 0
  status: interrupted
  steps: 2151736
  total_steps: 2151736
  wall_minutes: 97.76
  steps_per_s: 366.8
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 1
  - 1
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  curriculum_section_levels:
    gaps:
    - 0
    - 1
    - 1
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    slopes:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 1
    - 1
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    stairs:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 2
    - 0
    - 0
    - 0
    - 0
    - 0
  grid_kind_row_means:
    discrete_obstacles: 4.67
    flat: 6.5
    gap: 0.67
    pyramid_slopes: 6.0
    pyramid_slopes_pit: 5.0
    pyramid_stairs: 4.67
    pyramid_stairs_pit: 3.17
    rough: 7.17
    stepping_stones: 1.0
    wave: 7.17
- start: 1
  status: interrupted
  steps: 432128
  total_steps: 2583864
  wall_minutes: 18.52
  steps_per_s: 388.8
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 2
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  curriculum_section_levels:
    gaps:
    - 0
    - 0
    - 1
    - 0
    - 1
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    slopes:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 1
    - 0
    - 1
    - 0
    - 0
    - 0
    - 0
    stairs:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 1
    - 0
    - 1
    - 0
    - 0
    - 0
    - 0
    - 0
  grid_kind_row_means:
    discrete_obstacles: 5.17
    flat: 7.83
    gap: 0.5
    pyramid_slopes: 6.33
    pyramid_slopes_pit: 4.5
    pyramid_stairs: 5.0
    pyramid_stairs_pit: 3.33
    rough: 5.0
    stepping_stones: 0.5
    wave: 6.5
