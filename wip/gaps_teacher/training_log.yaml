- start: 0
  status: finished
  steps: 802816
  total_steps: 802816
  wall_minutes: 30.76
  steps_per_s: 435.0
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 1
  - 3
  - 1
  - 2
  - 1
  - 0
