levels:
- 3
- 4
- 3
- 3
steps: 514608
