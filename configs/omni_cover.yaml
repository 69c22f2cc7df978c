# An eleventh stage for models/omni, in training (wip/README.md): configs/omni_slow_mid.yaml with
# commands that cover the parts of the box uniform draws miss. The tenth stage is within the
# targets on 29 of 30 random commands of the box (seeds 6500-6529), but:
# - two in five of the mixed commands have no sideways part (walk_turn_share 0.4): walking while
#   turning, a remote's usual drive, is a plane uniform draws never land on, and there it turns
#   0.24-0.27 rad/s too fast at (0.7, 0, 0.6) and (0.8, 0, 0.6) (seeds 6400-6401);
# - one in five has every axis in the outer quarter of its range (edge_share 0.2): backing up
#   diagonally at (-0.5, +-0.5, 0) it fell in 4 of 6 episodes (seeds 6620-6622), a corner that
#   about 1 % of uniform draws come near.
extends: omni_slow_mid.yaml
env:
  task_options:
    walk_turn_share: 0.4
    edge_share: 0.2
