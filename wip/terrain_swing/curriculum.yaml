levels:
- 6
- 6
- 8
- 7
- 6
- 7
- 7
- 8
steps: 856360
