- start: 0
  status: interrupted
  steps: 2654328
  total_steps: 2654328
  wall_minutes: 76.12
  steps_per_s: 581.2
  curriculum_levels:
  - 0
  - 3
  - 2
  - 2
  - 1
  - 0
  - 0
  - 0
