- start: 0
  status: finished
  steps: 2002944
  total_steps: 2002944
  wall_minutes: 59.05
  steps_per_s: 565.4
- start: 1
  status: finished
  steps: 999424
  total_steps: 3002368
  wall_minutes: 35.85
  steps_per_s: 464.7
