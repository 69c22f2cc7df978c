- start: 0
  status: interrupted
  steps: 2924544
  total_steps: 2924544
  wall_minutes: 75.85
  steps_per_s: 642.6
- start: 1
  status: finished
  steps: 1101824
  total_steps: 4026368
  wall_minutes: 22.54
  steps_per_s: 814.7
