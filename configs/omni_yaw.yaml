# A twelfth omni stage, in training (wip/README.md): configs/omni_narrow_cover.yaml with the yaw
# tracking term at weight 1.0 instead of 0.5. The eleventh stage's misses are yaw: backing up
# while turning, (-0.45, 0.17, 0.84) at 0.31 rad/s and (-0.5, 0.5, 1) at 0.28 rad/s too fast
# (seeds 6500-6529, 6600-6611), while its speeds are within 0.15 m/s off the box's far corners.
extends: omni_narrow_cover.yaml
env:
  task_options:
    extra_weights: {yaw_tracking: 1.0}
