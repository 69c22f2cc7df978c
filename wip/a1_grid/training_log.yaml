- start: 0
  status: interrupted
  steps: 805744
  total_steps: 805744
  wall_minutes: 44.56
  steps_per_s: 301.4
- start: 1
  status: interrupted
  steps: 632464
  total_steps: 1438208
  wall_minutes: 21.54
  steps_per_s: 489.4
- start: 2
  status: interrupted
  steps: 102808
  total_steps: 1541016
  wall_minutes: 3.92
  steps_per_s: 436.6
