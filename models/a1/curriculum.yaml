levels:
- 5
- 5
- 5
- 5
section_levels:
- gaps: 2
  slopes: 8
  stairs: 7
- gaps: 2
  slopes: 8
  stairs: 5
- gaps: 2
  slopes: 7
  stairs: 7
- gaps: 0
  slopes: 9
  stairs: 6
steps: 3001152
