# Stairs fine-tuning with the heading assist: the env steers the trot back to the course line by
# left/right stride scales (the policy yawed 0.5-0.9 rad on the way down and rolled, or walked
# off the side).
extends: stairs_brake.yaml
env:
  action_options:
    heading_assist_gain_per_rad: 1.0
