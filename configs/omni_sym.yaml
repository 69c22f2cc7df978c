# models/omni's fifth stage (recipes/omni.yaml): configs/omni_slow.yaml's gait and task with the
# mirror-symmetry term in PPO's loss (utils/auxiliary_ppo.py, env/symmetry.py): the actor's mean
# action on the mirrored state must be the mirror of its mean action on the state. The A1, its
# trot, the steering prior and the rewards are left-right symmetric, but the fourth stage's policy
# is not: it turns left while walking within 0.03 rad/s of the command and over-turns right by
# 0.83, and 5 of its 6 held-out falls are side-steps to one side (docs/steering.md). On its own
# rollouts the term is ~4,000 (the actions' rms mirror mismatch 0.6-0.9 at a noise of sigma ~0.03),
# so a weight of 0.05 gives it a gradient about PPO's own to start with.
extends: omni_slow.yaml
training:
  symmetry:
    weight: 0.05
