levels:
- 5
- 5
section_levels:
- gaps: 2
  slopes: 8
  stairs: 5
- gaps: 4
  slopes: 6
  stairs: 7
steps: 2581816
