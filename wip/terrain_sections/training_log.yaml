- start: 0
  status: finished
  steps: 1503232
  total_steps: 1503232
  wall_minutes: 97.38
  steps_per_s: 257.3
  curriculum_levels:
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 0
  - 6
  - 2
  - 0
  - 0
  - 0
  curriculum_section_levels:
    gaps:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 2
    - 5
    - 1
    - 0
    - 0
    - 0
    - 0
    stairs:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 1
    - 1
    - 5
    - 1
    - 0
    - 0
    - 0
    slopes:
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 0
    - 7
    - 1
