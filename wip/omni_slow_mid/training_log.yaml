- start: 0
  status: interrupted
  steps: 888840
  total_steps: 888840
  wall_minutes: 27.13
  steps_per_s: 545.9
