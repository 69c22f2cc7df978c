- start: 1
  status: interrupted
  steps: 414616
  total_steps: 514616
  wall_minutes: 106.77
  steps_per_s: 64.7
  curriculum_levels:
  - 0
  - 0
  - 0
  - 3
  - 1
  - 0
  - 0
- start: 2
  status: interrupted
  steps: 526408
  total_steps: 1041024
  wall_minutes: 113.56
  steps_per_s: 77.3
  curriculum_levels:
  - 0
  - 0
  - 0
  - 1
  - 3
  - 0
  - 0
