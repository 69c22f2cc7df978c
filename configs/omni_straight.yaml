# A seventh stage for models/omni, in training (wip/README.md; into recipes/omni.yaml when it
# ships): configs/omni_track.yaml with half of the straight commands (vy = omega = 0, their own
# mirror image) walked in the mirror world (env mirror_straight_share). Under
# mirror_right_commands alone a straight command is never mirrored, so nothing ties the straight
# walk to its mirror image, and the sixth stage's policy turns right at 0.36-0.83 rad/s walking
# straight at 0.5 m/s (models/omni/README.md); here either drift costs tracking reward in one of
# the two worlds.
extends: omni_track.yaml
env:
  mirror_straight_share: 0.5
