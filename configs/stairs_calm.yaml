# Stairs, last stage of models/stairs: the overspeed weight 0.5 -> 2.0. The stairs_steer policy
# still trotted at 1.3-1.7 m/s into the first riser and most of its falls began with the bounce
# off that riser. The gaps, slopes and mixed-terrain configs start from here.
extends: stairs_steer.yaml
env:
  task_options:
    weights: {overspeed: 2.0}
