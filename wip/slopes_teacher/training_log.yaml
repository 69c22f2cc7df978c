- start: 0
  status: interrupted
  steps: 810520
  total_steps: 810520
  wall_minutes: 36.17
  steps_per_s: 373.5
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 1
  - 4
  - 3
