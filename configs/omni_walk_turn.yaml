# An eleventh stage for models/omni, in training (wip/README.md): configs/omni_slow_mid.yaml with
# two in five of the mixed commands drawn with no sideways part (walk_turn_share 0.4). Walking
# while turning is what a remote's stick sends, yet uniform draws over the command box always add
# some vy, and the tenth stage overshoots exactly there: at (0.7, 0, 0.6) and (0.8, 0, 0.6) it
# turns 0.24-0.27 rad/s too fast and walks 0.11-0.15 m/s too fast (seeds 6400-6401), while
# random commands of the whole box are within the targets 29 times in 30 (seeds 6500-6529).
extends: omni_slow_mid.yaml
env:
  task_options:
    walk_turn_share: 0.4
