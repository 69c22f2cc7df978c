levels:
- 8
- 6
- 7
- 8
- 6
- 7
- 8
- 8
steps: 499712
