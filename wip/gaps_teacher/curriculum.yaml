levels:
- 8
- 9
- 7
- 8
- 5
- 6
- 6
- 6
steps: 802816
