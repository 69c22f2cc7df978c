# A seventh-stage variant for models/omni, in training beside configs/omni_straight.yaml: the same
# mirrored straight commands with single_axis_share 0.5 (0.3 before), so a side-step, a straight
# walk and a turn on the spot are each 15 % of the commands instead of 9 %. models/omni
# side-steps at 0.5 m/s 0.16 m/s slow with 0.24-0.26 rad/s of yaw (its README); the prior's own
# constant-action side-step yaws 0.20-0.23 rad/s (benchmarks/steering_probe.py), so the policy
# has to learn the correction from the side-step episodes it gets.
extends: omni_straight.yaml
env:
  task_options:
    single_axis_share: 0.5
