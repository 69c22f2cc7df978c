# models/omni's twelfth stage (recipes/omni.yaml): configs/omni_narrow_cover.yaml with the yaw
# tracking term at weight 1.0 instead of 0.5. The eleventh stage's misses are yaw, on commands
# that move sideways and turn at once: (0.7, 0.45, 0.6) 0.29 rad/s, (-0.45, 0.35, 0.6) 0.31 and
# (0.55, 0.45, 0.5) 0.24 rad/s off (seeds 6700-6701), while its speeds are within 0.15 m/s away from
# the box's far corners.
extends: omni_narrow_cover.yaml
env:
  task_options:
    extra_weights: {yaw_tracking: 1.0}
