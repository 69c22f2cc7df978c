# models/terrain with a say in its rhythm: the per-leg frequency channel (k = 1 +- 0.4 on the
# trot's 60 / 30 rad/s swing and stance speeds, 3.9-9.1 Hz around its 6.5 Hz). At a fixed 6.5 Hz a
# foot lands every 0.17 m at 1.1 m/s, short of a 20 cm gap with its rims, so the policy ran
# 1.0-1.5 m/s into the gaps where it fell; a slower trot takes longer steps at the same speed.
# Warm-started from models/terrain (--init-from): the new channel's weights start at zero (k = 1).
extends: terrain_mixed.yaml
env:
  action_options:
    cpg_frequency_scale_max: 0.4
hyperparams:
  learning_rate: 1.0e-4             # as the recipe's fine-tuning (the default 3e-4 moved the policy by a KL of 0.7-1.9 per update)
  policy_kwargs:
    log_std_init: -1.6             # the new channel's noise: sigma 0.2 (k +- 0.08); the others keep their learnt noise
training:
  checkpoint_freq: 250000
