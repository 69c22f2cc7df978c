# models/terrain's fine-tuning with the terrain-aware swing (swing_terrain_lift_max_m 0.12): each
# swing is raised at lift-off by the rise of the ground between the foot and its touchdown, so the
# front feet go over a riser instead of pressing on its face. Replayed under models/terrain without
# training: 34/40 on the probe seeds 46000-46039 (models/terrain 31/40), no time-out. Promotion
# only on a finished course and learning rate 5e-5, as in terrain_rhythm_frontier.yaml.
extends: terrain_mixed.yaml
env:
  action_options:
    swing_terrain_lift_max_m: 0.12
curriculum:
  promote_fraction: 1.0
hyperparams:
  learning_rate: 5.0e-5
training:
  checkpoint_freq: 100000
  critic_warmup_steps: 50000
