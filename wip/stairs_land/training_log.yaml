- start: 0
  status: interrupted
  steps: 2454016
  total_steps: 2454016
  wall_minutes: 79.44
  steps_per_s: 514.8
  curriculum_levels:
  - 0
  - 0
  - 3
  - 3
  - 2
  - 0
  - 0
  - 0
  - 0
  - 0
