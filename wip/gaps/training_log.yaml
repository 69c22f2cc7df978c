- start: 0
  status: interrupted
  steps: 1987248
  total_steps: 1987248
  wall_minutes: 61.99
  steps_per_s: 534.3
  curriculum_levels:
  - 2
  - 4
  - 1
  - 1
  - 0
  - 0
  - 0
  - 0
