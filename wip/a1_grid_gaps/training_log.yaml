- start: 0
  status: interrupted
  steps: 924408
  total_steps: 924408
  wall_minutes: 82.98
  steps_per_s: 185.7
  curriculum_levels:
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
  curriculum_section_levels:
    gaps:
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
    - 0
    - 0
    - 0
    - 1
    - 0
    stairs:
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
  grid_kind_row_means:
    discrete_obstacles: 6.75
    flat: 6.5
    gap: 1.0
    pyramid_slopes: 5.5
    pyramid_slopes_pit: 4.25
    pyramid_stairs: 4.25
    pyramid_stairs_pit: 2.25
    rough: 5.5
    stepping_stones: 0.0
    wave: 7.0
