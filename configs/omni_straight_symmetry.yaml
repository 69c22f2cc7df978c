# An eighth stage for models/omni, in training (wip/README.md): configs/omni_track.yaml with the
# mirror-symmetry term (training/auxiliary_ppo.py) on the straight-command states alone. Under
# mirror_right_commands the policy acts on the left half of the command space and the right half
# is its mirror; the straight commands (vy = omega = 0) are the seam, their own mirror images, and
# there the seventh stage's policy turns at ~0.35 rad/s to its own right at 0.3-0.7 m/s (walking
# straight in a mirrored episode is the same problem to the policy, so mirror_straight_share could
# not change that). A policy symmetric on those states has no side to turn to. The term was ~3,000-
# 4,000 on them at the start (an rms mismatch of ~0.8 per action at sigma ~0.04), so weight 0.02.
extends: omni_track.yaml
training:
  symmetry: {weight: 0.02, states: straight}
