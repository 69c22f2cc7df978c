- start: 0
  status: interrupted
  steps: 2454016
  total_steps: 2454016
  wall_minutes: 79.44
  steps_per_s: 514.8
  curriculum_levels:
  - 0
  - 0
  - 3
  - 3
  - 2
  - 0
  - 0
  - 0
  - 0
  - 0
- start: 1
  status: interrupted
  steps: 692624
  total_steps: 3146640
  wall_minutes: 30.74
  steps_per_s: 375.6
  curriculum_levels:
  - 0
  - 0
  - 3
  - 5
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
