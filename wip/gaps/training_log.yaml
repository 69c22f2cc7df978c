- start: 0
  status: interrupted
  steps: 1107400
  total_steps: 1107400
  wall_minutes: 49.02
  steps_per_s: 376.5
  curriculum_levels:
  - 0
  - 0
  - 1
  - 5
  - 2
  - 0
  - 0
  - 0
- start: 1
  status: interrupted
  steps: 57344
  total_steps: 1164744
  wall_minutes: 1.89
  steps_per_s: 505.2
  curriculum_levels:
  - 5
  - 2
  - 0
  - 1
  - 0
  - 0
  - 0
  - 0
- start: 2
  status: interrupted
  steps: 1105712
  total_steps: 2270456
  wall_minutes: 40.44
  steps_per_s: 455.8
  curriculum_levels:
  - 1
  - 2
  - 1
  - 4
  - 0
  - 0
  - 0
  - 0
- start: 3
  status: interrupted
  steps: 538256
  total_steps: 2808712
  wall_minutes: 20.96
  steps_per_s: 427.9
  curriculum_levels:
  - 0
  - 6
  - 2
  - 0
  - 0
  - 0
  - 0
  - 0
- start: 4
  status: interrupted
  steps: 692224
  total_steps: 3500936
  wall_minutes: 20.3
  steps_per_s: 568.4
  curriculum_levels:
  - 2
  - 2
  - 3
  - 1
  - 0
  - 0
  - 0
  - 0
