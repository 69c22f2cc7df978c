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
- start: 1
  status: interrupted
  steps: 1921024
  total_steps: 3460320
  wall_minutes: 51.48
  steps_per_s: 621.9
  curriculum_levels:
  - 0
  - 3
  - 3
  - 2
  - 0
  - 0
  - 0
  - 0
