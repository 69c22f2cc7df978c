- start: 0
  status: interrupted
  steps: 2244608
  total_steps: 2244608
  wall_minutes: 51.46
  steps_per_s: 727.0
- start: 1
  status: finished
  steps: 1200128
  total_steps: 3444736
  wall_minutes: 28.36
  steps_per_s: 705.3
