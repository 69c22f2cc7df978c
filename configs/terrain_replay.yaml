# models/terrain's fine-tuning with failed-course replay (prioritised level replay): each
# training env keeps the mixed courses it failed (seed and level) and starts 30 % of its
# episodes on one of them (up to 3 tries each), so the rare courses the policy falls on are
# trained on again instead of once. Promotion only on a finished course, as in
# terrain_rhythm_frontier.yaml, and a smaller step (learning rate 5e-5) than the first fine-tuning.
extends: terrain_mixed.yaml
curriculum:
  promote_fraction: 1.0
  replay_fraction: 0.3
  replay_buffer_size: 32
  replay_max_tries: 3
hyperparams:
  learning_rate: 5.0e-5
training:
  checkpoint_freq: 100000
  critic_warmup_steps: 50000
