- start: 0
  status: finished
  steps: 163276
  total_steps: 1829602
  wall_minutes: 7.12
  steps_per_s: 382.0
  distillation_samples: 163276
