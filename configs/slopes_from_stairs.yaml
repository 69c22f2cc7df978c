# Slopes in models/stairs' action space (--init-from models/stairs): the slopes teacher of the
# mixed-terrain policy (recipes/terrain.yaml). The trot base with models/stairs' last settings;
# ramps up, a 1 m top, down; a curriculum over the ramp angle; the fall test measures pitch
# against the ramp.
extends: terrain_trot.yaml
env:
  task_options:
    weights: {overspeed: 2.0}      # models/stairs' brake
  action_options: {heading_assist_gain_per_rad: 1.0}
  terrain: slopes
  terrain_options:
    ramp_length_m: 2.0             # run of each ramp (m)
    slope_deg: [10.0, 30.0]        # periodic evaluation during training (the curriculum sets training slopes)
curriculum:
  parameter: slope_deg
  values: [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0]
  demote_speed_m_s: 0.4
replay:
  env:
    terrain_options: {slope_deg: 20.0}
hyperparams:
  ent_coef: 0.002
  policy_kwargs: {log_std_init: -1.9}
