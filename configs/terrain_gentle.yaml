# A gentler PPO fine-tuning of models/terrain on the mixed course (issue 25): every earlier
# fine-tuning here (learning rates 5e-5 to 1e-4, 10 epochs of 4 minibatches per update, no KL
# limit) lost target-course successes within 250-750 k steps, even with the difficulty held at
# the target, where the training envs' own levels fell too. Here each update is limited: half the
# epochs, a learning rate of 3e-5 and SB3's early stop at an approximate KL of 1.5 x 0.01; and a
# fall costs 20 (legged_gym's termination term), so the returns PPO climbs count falls the way
# the success rate does (with gamma = 0.99 a fall otherwise costs the ~1 s of progress reward
# the discount still sees).
extends: terrain_mixed.yaml
env:
  task_options:
    weights: {termination: 20.0}
hyperparams:
  learning_rate: 3.0e-5
  n_epochs: 5
  target_kl: 0.01
training:
  checkpoint_freq: 250000
  critic_warmup_steps: 100000    # the critic meets the fall cost before the actor moves
