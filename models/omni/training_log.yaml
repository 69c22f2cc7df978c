- start: 0
  status: finished
  steps: 1003520
  total_steps: 1003520
  wall_minutes: 31.42
  steps_per_s: 532.4
