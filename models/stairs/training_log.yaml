- start: 0
  status: interrupted
  steps: 1700000
  total_steps: 1700000
  wall_minutes: 60.83
  steps_per_s: 465.8
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 5
  - 3
  - 0
  - 0
  - 0
