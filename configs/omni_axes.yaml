# models/omni's third stage (recipes/omni.yaml): configs/omni_wide.yaml with 40 % of the commands
# (of those not standing still) on one axis alone. The held-out commands the first two stages fell
# on (straight back, a pure side-step, turning on the spot) are corners of the command box that
# independent uniform draws reach in under 1 % of episodes; here each is 13 % of them. And a fall
# costs 20 (the termination term; the tracking terms pay at most 1.5 a step), where it cost only the
# second or so of reward that gamma 0.99 at 100 Hz still sees.
extends: omni_wide.yaml
env:
  task_options:
    single_axis_share: 0.4
    extra_weights: {termination: 20.0}
