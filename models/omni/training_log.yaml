- start: 0
  status: finished
  steps: 1003520
  total_steps: 1003520
  wall_minutes: 28.93
  steps_per_s: 578.1
