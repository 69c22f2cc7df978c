# models/flat_sac: SAC tracking 0.5-2.0 m/s on flat ground in the coupled CPG action space, the
# task of models/flat_nominal (configs/ppo.yaml's env) with configs/sac.yaml's learner.
extends: sac.yaml
training:
  timesteps: 600000
  checkpoint_freq: 50000
  eval_freq: 25000
  eval_episodes: 4
