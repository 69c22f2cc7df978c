- start: 0
  status: interrupted
  steps: 805744
  total_steps: 805744
  wall_minutes: 44.56
  steps_per_s: 301.4
