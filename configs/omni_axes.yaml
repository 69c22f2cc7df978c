# models/omni's third stage (recipes/omni.yaml): configs/omni_wide.yaml with 40 % of the commands
# (of those not standing still) on one axis alone. The held-out commands the first two stages fell
# on (straight back, a pure side-step, turning on the spot) are corners of the command box that
# independent uniform draws reach in under 1 % of episodes; here each is 13 % of them.
extends: omni_wide.yaml
env:
  task_options:
    single_axis_share: 0.4
