- start: 0
  status: interrupted
  steps: 1317968
  total_steps: 1317968
  wall_minutes: 35.13
  steps_per_s: 625.2
  curriculum_levels:
  - 0
  - 1
  - 1
  - 3
  - 3
  - 0
  - 0
  - 0
