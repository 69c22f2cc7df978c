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
- start: 1
  status: interrupted
  steps: 767024
  total_steps: 3421352
  wall_minutes: 30.38
  steps_per_s: 420.8
  curriculum_levels:
  - 1
  - 0
  - 1
  - 2
  - 3
  - 1
  - 0
  - 0
- start: 2
  status: interrupted
  steps: 2200000
  total_steps: 5621352
  wall_minutes: 55.54
  steps_per_s: 660.2
  curriculum_levels:
  - 1
  - 0
  - 0
  - 3
  - 4
  - 0
  - 0
  - 0
