# models/terrain fine-tuned with the curriculum promoting only a finished course (promote_fraction
# 1): at the default 0.5, half the mixed course earned the next level, so the training envs sat at
# difficulty 0.7-0.9 where they finished 10-30 % of their episodes. Learning rate 5e-5.
extends: terrain_mixed.yaml
curriculum:
  promote_fraction: 1.0
hyperparams:
  learning_rate: 5.0e-5
training:
  checkpoint_freq: 250000
