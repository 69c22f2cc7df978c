levels:
- 5
- 6
- 5
- 4
- 6
- 6
- 5
- 5
steps: 806912
