- start: 0
  status: interrupted
  steps: 1507816
  total_steps: 1507816
  wall_minutes: 86.85
  steps_per_s: 289.4
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 2
  - 2
  - 0
  - 3
  - 1
