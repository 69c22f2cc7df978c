# Five 2 ms physics steps per 10 ms control step (docs/performance.md: every CPG preset and
# models/flat within 2 % of the 1 ms x 10 reference), the joint PD law applied at each.
env:
  time_step: 0.002
  action_repeat: 5
