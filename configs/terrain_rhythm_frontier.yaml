# terrain_rhythm with the curriculum promoting only a finished course (promote_fraction 1): at the
# default 0.5, half the mixed course earned the next level, so the training envs sat at
# difficulty 0.7-0.9 where they finished 10-30 % of their episodes, and most of the training was on
# courses the policy fell on. A smaller step (learning rate 5e-5) and quieter new channel (sigma 0.1).
extends: terrain_rhythm.yaml
curriculum:
  promote_fraction: 1.0
hyperparams:
  learning_rate: 5.0e-5
  policy_kwargs:
    log_std_init: -2.3             # the frequency channel's noise: sigma 0.1 (k +- 0.04)
