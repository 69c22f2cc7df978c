- start: 0
  status: interrupted
  steps: 500000
  total_steps: 500000
  wall_minutes: 77.27
  steps_per_s: 107.8
- start: 1
  status: finished
  steps: 500000
  total_steps: 1000000
  wall_minutes: 86.11
  steps_per_s: 96.8
