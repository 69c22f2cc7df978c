- start: 0
  status: interrupted
  steps: 389632
  total_steps: 389632
  wall_minutes: 30.19
  steps_per_s: 215.1
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 1
  - 3
  - 3
  - 1
  - 0
  - 0
