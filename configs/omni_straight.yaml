# The seventh stage of models/omni (recipes/omni.yaml): configs/omni_track.yaml with half of the
# straight commands (vy = omega = 0, their own mirror image) walked in the mirror world (env
# mirror_straight_share), trained on from the sixth stage for 1.1 M steps. Meant to tie the straight
# walk to its mirror image; measured, it cannot: the A1, the course and the start states are their
# own mirror images, so a mirrored straight episode is the same problem to the policy as a plain one,
# and the stage's policy still turns at ~0.37 rad/s walking straight at 0.5 m/s, to its own right in
# either world (docs/steering.md). What the stage's extra steps did buy is the side-steps.
extends: omni_track.yaml
env:
  mirror_straight_share: 0.5
