- start: 0
  status: interrupted
  steps: 607524
  total_steps: 607524
  wall_minutes: 96.87
  steps_per_s: 104.5
