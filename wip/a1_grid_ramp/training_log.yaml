- start: 0
  status: interrupted
  steps: 2684288
  total_steps: 2684288
  wall_minutes: 104.65
  steps_per_s: 427.5
