- start: 0
  status: finished
  steps: 1003520
  total_steps: 1003520
  wall_minutes: 36.34
  steps_per_s: 460.3
