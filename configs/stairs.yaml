# Stair climbing (run_sb3.py --config configs/stairs.yaml): merged over configs/ppo.yaml.
# CPG actions with per-leg swing-height and foot-placement channels, a heightmap along
# the feet's lines, the traverse task, and a legged_gym-style curriculum over step height.
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_tracking: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3}
    # the traverse terms with the progress rewarded around a target speed (rushing down a
    # flight costs), the heading held along the course, and footholds on a step's nosing
    # penalised (per foot and control step in contact):
    progress_target_m_s: 0.8           # exp(-(v - 0.8)^2 / 0.25): 4.7 m of course in ~6 s
    edge_margin_m: 0.04
  terrain: stairs
  terrain_options:
    num_stairs: 4                  # 4 up, a landing, 4 down
    stair_depth: [0.22, 0.35]      # tread (m), sampled per episode
    stair_height: [0.04, 0.12]     # periodic evaluation during training (the curriculum sets training heights)
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.25, -0.2, -0.15, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4,
               0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
  action_options:
    cpg: {coupling_strength: 4.0}
    initial_phase_noise_rad: 0.3
    cpg_foot_x_offset_m: 0.07      # per-leg stride-centre shift +-7 cm
    cpg_clearance_range_m: [0.03, 0.16]  # per-leg swing height g_c (m)
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: stair_height
  low: 0.02
  high: 0.20
  num_levels: 10                   # 0.02, 0.04, ..., 0.20 m
  demote_speed_m_s: 0.4
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options: {initial_phase_noise_rad: 0.1}
    terrain_options: {stair_height: 0.10, stair_depth: 0.30}
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
