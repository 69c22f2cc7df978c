levels:
- 5
- 4
section_levels:
- gaps: 2
  slopes: 6
  stairs: 7
- gaps: 1
  slopes: 5
  stairs: 7
steps: 2150400
