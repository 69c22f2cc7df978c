- start: 0
  status: interrupted
  steps: 3471400
  total_steps: 3471400
  wall_minutes: 96.87
  steps_per_s: 597.2
  curriculum_levels:
  - 0
  - 0
  - 1
  - 3
  - 3
  - 1
  - 0
  - 0
  - 0
  - 0
- start: 1
  status: interrupted
  steps: 1930264
  total_steps: 5401664
  wall_minutes: 54.36
  steps_per_s: 591.9
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 5
  - 2
  - 1
  - 0
  - 0
  - 0
