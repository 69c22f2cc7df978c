- start: 0
  status: finished
  steps: 802816
  total_steps: 802816
  wall_minutes: 35.12
  steps_per_s: 381.0
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 2
  - 4
  - 2
  - 0
  - 0
  - 0
