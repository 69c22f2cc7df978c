- start: 0
  status: interrupted
  steps: 1268296
  total_steps: 1268296
  wall_minutes: 85.85
  steps_per_s: 246.2
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 1
  - 0
  - 5
  - 2
  - 0
