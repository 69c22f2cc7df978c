levels:
- 5
- 7
- 6
- 6
section_levels:
- gaps: 1
  slopes: 7
  stairs: 7
- gaps: 3
  slopes: 9
  stairs: 9
- gaps: 2
  slopes: 9
  stairs: 7
- gaps: 3
  slopes: 8
  stairs: 7
steps: 1949696
