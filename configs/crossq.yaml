# CrossQ defaults (run_sb3.py --algo crossq; sb3-contrib): SAC without target networks, batch
# normalisation in actor and critic, a wider critic and an actor update every 3rd critic update
# (Bhatt et al., ICLR 2024).
extends: sac.yaml
algo: crossq
hyperparams: !replace
  policy: MlpPolicy
  learning_rate: 1.0e-3
  buffer_size: 1000000
  learning_starts: 10000
  batch_size: 256
  gamma: 0.99
  train_freq: 4
  gradient_steps: 4
  policy_delay: 3
  policy_kwargs:
    net_arch: {pi: [256, 256], qf: [1024, 1024]}
