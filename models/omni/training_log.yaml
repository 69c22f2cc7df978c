- start: 0
  status: finished
  steps: 1003520
  total_steps: 1003520
  wall_minutes: 32.85
  steps_per_s: 509.2
