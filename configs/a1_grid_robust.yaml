# models/a1, second stage: the first stage's policy driven across the grid under the randomisation
# the A1 must survive: ground friction 0.3-1.25, 0-5 kg payload, motor strength +-10 %, a push of
# up to 1.0 m/s every 5 s, 0-10 ms of motor latency; 20 s episodes (the held-out tile test's
# length); the heightmap read from the world description (docs/performance.md: the same heights as
# the rays, 3.5x cheaper).
# python run_sb3.py --config configs/a1_grid_robust.yaml --init-from runs/a1_grid --out runs/a1_grid_robust
extends: a1_grid.yaml
env:
  max_episode_steps: 2000
  observation_options:
    heightmap_source: world
  randomization:
    enabled: true
    friction_range: [0.3, 1.25]
    added_mass_kg_range: [0.0, 5.0]
    payload_offset_m_range: [-0.05, 0.05]
    motor_strength_range: [0.9, 1.1]
    push_interval_s: 5.0
    push_velocity_m_s: [0.0, 1.0]
    latency_s_range: [0.0, 0.01]
training:
  timesteps: 6000000
  seed: 302
replay:
  env:
    randomization: {enabled: false}
