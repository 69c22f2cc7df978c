- start: 0
  status: interrupted
  steps: 500008
  total_steps: 500008
  wall_minutes: 30.59
  steps_per_s: 272.4
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 2
  - 2
  - 4
  - 0
  - 0
- start: 1
  status: interrupted
  steps: 358416
  total_steps: 858424
  wall_minutes: 24.82
  steps_per_s: 240.7
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 3
  - 3
  - 2
  - 0
  - 0
