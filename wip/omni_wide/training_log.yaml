- start: 0
  status: finished
  steps: 1753088
  total_steps: 1753088
  wall_minutes: 74.95
  steps_per_s: 389.8
- start: 1
  status: interrupted
  steps: 1124672
  total_steps: 2877760
  wall_minutes: 44.29
  steps_per_s: 423.2
