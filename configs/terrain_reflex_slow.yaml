# configs/terrain_reflex.yaml at a smaller step: learning rate 2e-5 (at 5e-5 PPO's updates moved
# models/terrain by an approximate KL of 0.07 and the policy, 34/40 on the probe seeds after 250 k
# steps, slid to 28/40 by 500 k), the critic relearning the values of the reflex's dynamics with
# the actor held for the first 50 k steps, and a checkpoint every 100 k steps to choose from.
extends: terrain_reflex.yaml
hyperparams:
  learning_rate: 2.0e-5
training:
  checkpoint_freq: 100000
  critic_warmup_steps: 50000
