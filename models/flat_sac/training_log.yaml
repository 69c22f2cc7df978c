- start: 0
  status: interrupted
  steps: 500000
  total_steps: 500000
  wall_minutes: 77.27
  steps_per_s: 107.8
