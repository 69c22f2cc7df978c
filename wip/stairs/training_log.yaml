- start: 0
  status: interrupted
  steps: 1139432
  total_steps: 1139432
  wall_minutes: 46.26
  steps_per_s: 410.5
  curriculum_levels:
  - 0
  - 0
  - 0
  - 5
  - 3
  - 0
  - 0
  - 0
  - 0
  - 0
- start: 1
  status: interrupted
  steps: 1399576
  total_steps: 2539008
  wall_minutes: 39.74
  steps_per_s: 587.0
  curriculum_levels:
  - 0
  - 0
  - 2
  - 3
  - 2
  - 1
  - 0
  - 0
  - 0
  - 0
