- start: 0
  status: interrupted
  steps: 27408
  total_steps: 27408
  wall_minutes: 1.5
  steps_per_s: 303.8
- start: 1
  status: interrupted
  steps: 1045400
  total_steps: 1072808
  wall_minutes: 39.98
  steps_per_s: 435.8
- start: 2
  status: interrupted
  steps: 102592
  total_steps: 1175400
  wall_minutes: 3.61
  steps_per_s: 473.1
