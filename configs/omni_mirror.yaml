# models/omni's fifth stage (recipes/omni.yaml): configs/omni_slow.yaml with the policy acting
# in the mirror world whenever the command turns right (env mirror_right_commands: ω < 0, or
# ω = 0 and vy < 0; env/symmetry.py). The A1, its trot, the steering prior, the feedback and the
# rewards are left-right symmetric, the fourth stage's policy is not: it turns left while
# walking within 0.03 rad/s of the command and over-turns right by 0.83, and 4 of its 6 held-out
# falls are side-steps to the right (docs/steering.md). Here it only ever sees commands turning
# left, so its right turns are its left turns mirrored, exactly, and every rollout trains the
# half of the command space it acts on.
extends: omni_slow.yaml
env:
  mirror_right_commands: true
