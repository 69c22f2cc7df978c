- start: 0
  status: interrupted
  steps: 1537240
  total_steps: 1537240
  wall_minutes: 96.71
  steps_per_s: 264.9
  curriculum_levels:
  - 0
  - 0
  - 0
  - 2
  - 5
  - 1
  - 0
- start: 1
  status: interrupted
  steps: 568760
  total_steps: 2106000
  wall_minutes: 25.26
  steps_per_s: 375.3
  curriculum_levels:
  - 0
  - 0
  - 0
  - 1
  - 5
  - 2
  - 0
