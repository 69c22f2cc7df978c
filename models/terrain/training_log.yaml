- start: 0
  status: finished
  steps: 252652
  total_steps: 1952652
  wall_minutes: 12.68
  steps_per_s: 332.1
  distillation_samples: 252652
