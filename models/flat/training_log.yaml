- start: 0
  status: interrupted
  steps: 1744304
  total_steps: 1744304
  wall_minutes: 98.7
  steps_per_s: 294.5
- start: 1
  status: interrupted
  steps: 421280
  total_steps: 2165584
  wall_minutes: 18.5
  steps_per_s: 379.6
