- start: 0
  status: interrupted
  steps: 2684288
  total_steps: 2684288
  wall_minutes: 104.65
  steps_per_s: 427.5
- start: 1
  status: interrupted
  steps: 700008
  total_steps: 3384296
  wall_minutes: 22.94
  steps_per_s: 508.6
