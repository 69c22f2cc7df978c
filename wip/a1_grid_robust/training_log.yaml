- start: 0
  status: interrupted
  steps: 2299920
  total_steps: 2299920
  wall_minutes: 138.93
  steps_per_s: 275.9
