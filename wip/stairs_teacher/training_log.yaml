- start: 0
  status: finished
  steps: 802816
  total_steps: 802816
  wall_minutes: 33.17
  steps_per_s: 403.4
  curriculum_levels: [0, 0, 0, 0, 2, 3, 1, 2, 0, 0, 0]
