- start: 0
  status: finished
  steps: 802816
  total_steps: 802816
  wall_minutes: 32.92
  steps_per_s: 406.5
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 2
  - 0
  - 1
  - 4
  - 1
  - 0
