- start: 0
  status: finished
  steps: 163094
  total_steps: 1666326
  wall_minutes: 8.43
  steps_per_s: 322.5
  distillation_samples: 163094
