- start: 0
  status: interrupted
  steps: 1298568
  total_steps: 1298568
  wall_minutes: 36.51
  steps_per_s: 592.9
  curriculum_levels:
  - 0
  - 2
  - 5
  - 1
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
