# models/omni's eleventh stage (recipes/omni.yaml): configs/omni_narrow.yaml with commands drawn
# where uniform draws over the box miss:
# - two in five of the mixed commands have no sideways part (walk_turn_share 0.4): walking while
#   turning, a remote's usual drive, is a plane uniform draws never land on;
# - one in five has every axis in the outer quarter of its range (edge_share 0.2): the box's
#   corners, where the axes' speeds add up (backing up diagonally at 0.7 m/s), which about 1 % of
#   uniform draws come near. An earlier branch fell there in 4 of 6 episodes (docs/steering.md).
extends: omni_narrow.yaml
env:
  task_options:
    walk_turn_share: 0.4
    edge_share: 0.2
