levels:
- 8
- 5
- 7
- 6
- 7
- 6
- 6
- 7
steps: 389120
