- start: 0
  status: interrupted
  steps: 791904
  total_steps: 791904
  wall_minutes: 28.11
  steps_per_s: 469.5
