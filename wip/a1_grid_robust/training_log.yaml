- start: 0
  status: interrupted
  steps: 2299920
  total_steps: 2299920
  wall_minutes: 138.93
  steps_per_s: 275.9
- start: 1
  status: interrupted
  steps: 1916864
  total_steps: 4216784
  wall_minutes: 110.21
  steps_per_s: 289.9
