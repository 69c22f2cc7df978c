levels:
- 8
- 8
- 5
- 7
- 9
- 5
- 8
- 8
steps: 802816
