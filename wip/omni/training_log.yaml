- start: 0
  status: interrupted
  steps: 598632
  total_steps: 598632
  wall_minutes: 33.35
  steps_per_s: 299.2
- start: 1
  status: finished
  steps: 1404928
  total_steps: 2003560
  wall_minutes: 68.28
  steps_per_s: 342.9
