# models/terrain's fine-tuning with the stride-cadence coupling (cpg_cadence_stride_exponent 0.5):
# at the fixed 6.4 Hz trot a 20 cm gap takes a 1.3-1.6 m/s run (the step is the stride, the speed
# stride times cadence), the speed of most of its gap falls; with the coupling a 1.4x stride runs at
# 0.85x the cadence, so the same step comes at 1.2 m/s, with a 15 % longer swing. Replayed without
# training it scores as models/terrain does (31/40 on the probe seeds 46000-46039); gamma 1 (the
# unit stride's speed for every stride) drops it to 17/40. Promotion only on a finished course and
# learning rate 5e-5, as in terrain_rhythm_frontier.yaml.
extends: terrain_mixed.yaml
env:
  action_options:
    cpg_cadence_stride_exponent: 0.5
curriculum:
  promote_fraction: 1.0
hyperparams:
  learning_rate: 5.0e-5
training:
  checkpoint_freq: 100000
  critic_warmup_steps: 50000
