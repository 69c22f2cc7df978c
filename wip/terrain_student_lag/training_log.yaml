- start: 0
  status: finished
  steps: 267732
  total_steps: 1967732
  wall_minutes: 17.79
  steps_per_s: 250.8
  distillation_samples: 267732
