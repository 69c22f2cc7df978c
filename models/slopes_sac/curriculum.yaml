levels:
- 3
- 4
- 4
- 4
steps: 1041016
