levels:
- 9
- 8
- 8
- 9
- 8
- 8
- 8
- 8
section_levels:
- gaps: 8
  slopes: 11
  stairs: 8
- gaps: 6
  slopes: 12
  stairs: 7
- gaps: 7
  slopes: 11
  stairs: 8
- gaps: 7
  slopes: 11
  stairs: 9
- gaps: 7
  slopes: 11
  stairs: 8
- gaps: 7
  slopes: 11
  stairs: 8
- gaps: 6
  slopes: 11
  stairs: 8
- gaps: 7
  slopes: 11
  stairs: 6
steps: 1503232
