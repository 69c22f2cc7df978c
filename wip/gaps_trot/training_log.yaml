- start: 0
  status: interrupted
  steps: 1539296
  total_steps: 1539296
  wall_minutes: 37.61
  steps_per_s: 682.1
  curriculum_levels:
  - 0
  - 2
  - 0
  - 3
  - 2
  - 1
  - 0
  - 0
