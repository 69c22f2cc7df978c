# A candidate eleventh stage for models/omni, in training (wip/README.md): configs/omni_narrow.yaml
# (the planar-velocity kernel at 0.05) with the commands of configs/omni_cover.yaml: two in five
# of the mixed commands with no sideways part (walking while turning), one in five with every axis
# in the outer quarter of its range (the box's corners). The narrow kernel's 750 k checkpoint
# scores 0.127 on the tenth stage's 14-command grid (the ninth stage 0.236, the tenth 0.183), but
# the commands it was drawn on still miss the walking turns and the corners.
extends: omni_narrow.yaml
env:
  task_options:
    walk_turn_share: 0.4
    edge_share: 0.2
