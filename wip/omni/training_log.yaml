- start: 0
  status: interrupted
  steps: 2041424
  total_steps: 2041424
  wall_minutes: 114.98
  steps_per_s: 295.9
