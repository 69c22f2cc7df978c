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
