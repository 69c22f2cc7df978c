- start: 0
  status: interrupted
  steps: 1048088
  total_steps: 1048088
  wall_minutes: 48.97
  steps_per_s: 356.7
  curriculum_levels:
  - 0
  - 0
  - 6
  - 1
  - 1
  - 0
  - 0
  - 0
  - 0
  - 0
- start: 1
  status: interrupted
  steps: 1139064
  total_steps: 2187152
  wall_minutes: 42.61
  steps_per_s: 445.5
  curriculum_levels:
  - 0
  - 1
  - 2
  - 2
  - 3
  - 0
  - 0
  - 0
  - 0
  - 0
- start: 2
  status: interrupted
  steps: 502976
  total_steps: 2690128
  wall_minutes: 20.95
  steps_per_s: 400.2
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 6
  - 2
  - 0
  - 0
  - 0
  - 0
- start: 3
  status: interrupted
  steps: 640504
  total_steps: 3330632
  wall_minutes: 20.3
  steps_per_s: 526.0
  curriculum_levels:
  - 0
  - 0
  - 0
  - 2
  - 3
  - 3
  - 0
  - 0
  - 0
  - 0
