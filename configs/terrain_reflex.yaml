# models/terrain fine-tuned with the stumble reflex on (env/reflexes.py): a swinging foot pushing on
# a riser or a gap wall has its path raised 6 cm for the rest of the swing. The stalls of
# models/terrain are its front feet pressed against the top riser of the up-flight for the rest of
# the episode (docs/history.md, twelfth sitting); the reflex has no action channel, so the policy's
# inputs and outputs are unchanged and it starts from its own behaviour. Learning rate 5e-5.
extends: terrain_mixed.yaml
env:
  action_options:
    stumble_lift_m: 0.06
hyperparams:
  learning_rate: 5.0e-5
training:
  checkpoint_freq: 250000
