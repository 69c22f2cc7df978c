# Stairs: 4 steps up, a landing, 4 down, treads drawn per episode; a curriculum over the step
# height (2-20 cm, 10 levels); replayed on 10 cm steps with 0.30 m treads.
env:
  terrain: stairs
  terrain_options:
    num_stairs: 4
    stair_depth: [0.22, 0.35]      # tread (m), sampled per episode
    stair_height: [0.04, 0.12]     # periodic evaluation during training (the curriculum sets training heights)
curriculum:
  parameter: stair_height
  low: 0.02
  high: 0.20
  num_levels: 10                   # 0.02, 0.04, ..., 0.20 m
  demote_speed_m_s: 0.4
replay:
  env:
    terrain_options: {stair_height: 0.10, stair_depth: 0.30}
