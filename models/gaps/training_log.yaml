- start: 0
  status: interrupted
  steps: 1547088
  total_steps: 1547088
  wall_minutes: 45.72
  steps_per_s: 563.9
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 3
  - 4
  - 1
  - 0
