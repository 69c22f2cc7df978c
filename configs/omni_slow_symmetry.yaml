# A variant of the eighth omni stage (configs/omni_straight_symmetry.yaml), in training beside it:
# the steering prior shortens the strides of every command slower than 0.8 m/s at the feet in
# proportion (cpg_steering_slow_m_s 0.5 -> 0.8). With the mirror term on the straight commands the
# policy walks straight, but 0.25-0.3 m/s too fast at 0.5-0.7 m/s: the policy before it had braked
# by shortening the strides of one side, which also turned it. Replayed with 0.8 and no training,
# the same policy walks 0.5 m/s straight at 0.45-0.47 (seeds 6300-6301); turning on the spot, backing up and
# walking slower than 0.5 m/s get slower too, which the training has to make up.
extends: omni_straight_symmetry.yaml
env:
  action_options:
    cpg_steering_slow_m_s: 0.8
