- start: 0
  status: interrupted
  steps: 1952576
  total_steps: 1952576
  wall_minutes: 83.08
  steps_per_s: 391.7
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 1
  - 2
  - 1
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
    - 2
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
    - 0
    - 1
    - 1
    - 2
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
    - 3
    - 0
    - 1
    - 0
    - 0
    - 0
  grid_kind_row_means:
    discrete_obstacles: 6.75
    flat: 4.25
    gap: 0.25
    pyramid_slopes: 7.75
    pyramid_slopes_pit: 4.75
    pyramid_stairs: 3.75
    pyramid_stairs_pit: 3.25
    rough: 7.0
    stepping_stones: 0.0
    wave: 8.25
- start: 1
  status: finished
  steps: 1048576
  total_steps: 3001152
  wall_minutes: 43.11
  steps_per_s: 405.4
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 4
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  curriculum_section_levels:
    gaps:
    - 1
    - 0
    - 3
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
    - 0
    - 0
    - 1
    - 2
    - 1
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
    - 1
    - 2
    - 0
    - 0
    - 0
    - 0
    - 0
  grid_kind_row_means:
    discrete_obstacles: 6.75
    flat: 5.0
    gap: 1.25
    pyramid_slopes: 5.5
    pyramid_slopes_pit: 4.75
    pyramid_stairs: 3.75
    pyramid_stairs_pit: 3.25
    rough: 5.75
    stepping_stones: 0.5
    wave: 7.5
