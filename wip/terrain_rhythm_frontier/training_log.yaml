- start: 0
  status: interrupted
  steps: 1022704
  total_steps: 1022704
  wall_minutes: 73.54
  steps_per_s: 231.8
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 4
  - 3
  - 0
  - 1
  - 0
- start: 1
  status: interrupted
  steps: 512968
  total_steps: 1535672
  wall_minutes: 20.6
  steps_per_s: 415.1
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 2
  - 3
  - 1
  - 2
  - 0
  - 0
