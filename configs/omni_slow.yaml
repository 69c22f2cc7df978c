# models/omni's fourth gait: configs/omni_feedback.yaml with the steering prior saying how fast
# below 0.5 m/s (env/actions.py cpg_steering_slow_m_s): every stride is scaled by the command's
# speed at the feet over max(its mean, 0.5 m/s), so with the amplitude and rate of a 0.5 m/s walk
# a turn on the spot at 1 rad/s (feet ~0.25 m/s) takes half-length strides and a zero command
# steps in place. Without it the stride ratios average 1 and the turn rate is the gait's, not the
# command's: constant actions turned on the spot at 1.8-2.3 rad/s for a command of 1 or 0.5, the
# third stage's policy at 1.9-2.0; with it the same actions turn at 1.15 and 0.59 (docs/steering.md).
extends: omni_feedback.yaml
env:
  action_options:
    cpg_steering_slow_m_s: 0.5
