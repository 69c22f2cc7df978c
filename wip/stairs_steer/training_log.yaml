- start: 0
  status: interrupted
  steps: 1007872
  total_steps: 1007872
  wall_minutes: 32.91
  steps_per_s: 510.4
  curriculum_levels:
  - 0
  - 0
  - 0
  - 1
  - 0
  - 6
  - 1
  - 0
  - 0
  - 0
