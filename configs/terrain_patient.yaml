# models/terrain fine-tuned with a longer horizon: gamma 0.995 (200 control steps, 2 s) instead of
# 0.99, so a fall costs twice the discounted future it did and rushing over the gaps (its falls
# there come at 0.9-1.4 m/s, docs/history.md, twelfth sitting) pays less. The critic relearns its
# values with the actor held for the first 200 k steps. Learning rate 5e-5.
extends: terrain_mixed.yaml
hyperparams:
  learning_rate: 5.0e-5
  gamma: 0.995
training:
  checkpoint_freq: 250000
  critic_warmup_steps: 200000
