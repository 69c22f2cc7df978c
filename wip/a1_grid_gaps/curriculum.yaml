levels:
- 5
- 6
section_levels:
- gaps: 3
  slopes: 6
  stairs: 8
- gaps: 1
  slopes: 11
  stairs: 6
steps: 921600
