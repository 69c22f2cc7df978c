levels:
- 4
- 5
section_levels:
- gaps: 2
  slopes: 5
  stairs: 7
- gaps: 3
  slopes: 8
  stairs: 4
steps: 3001656
