levels:
- 5
- 5
- 6
- 7
- 6
- 6
- 6
- 7
steps: 802816
