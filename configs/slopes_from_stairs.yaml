# Slopes in models/stairs' action space (--init-from models/stairs): the slopes teacher of the
# mixed-terrain policy (recipes/terrain.yaml). Ramps up, a 1 m top, down; a curriculum over the
# ramp angle; the fall test measures pitch against the ramp.
extends: stairs_calm.yaml
env:
  terrain: slopes
  terrain_options: !replace
    ramp_length_m: 2.0             # run of each ramp (m)
    slope_deg: [10.0, 30.0]        # periodic evaluation during training (the curriculum sets training slopes)
curriculum: !replace
  parameter: slope_deg
  values: [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0]
  demote_speed_m_s: 0.4
replay:
  env:
    terrain_options: !replace {slope_deg: 20.0}
