# Gap crossing on the fast trot with foothold adaptation (run_sb3.py --config configs/gaps_footholds.yaml):
# configs/gaps_trot.yaml (trot-fast preset, per-leg stride scale 1 + a and +-7 cm stride shift,
# 13 x 3 heightmap + foot_edges + landing_edges, gap curriculum 5-40 cm) plus foothold adaptation:
# a swinging foot predicted to touch down in a gap or within 5 cm of a rim is moved to the nearer
# safe border by up to 15 cm (env/footholds.py). The policy learns on top of that correction.
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3}
    progress_clip_m_s: 1.2             # the trot runs ~1.45 m/s
    edge_margin_m: 0.04
    fall_foot_depth_m: 0.12            # a foot 12 cm down a gap ends the episode (wedged; 5 cm also ends dips a robot recovers from)
  terrain: gaps
  terrain_options:
    num_gaps: 4
    gap_width: [0.1, 0.3]
    gap_spacing: [0.3, 0.8]
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true
    landing_edges: true            # where each foot will touch down next, relative to the rims
  action_options:
    cpg: {gait: trot, omega_swing_rad_s: 79.07, omega_stance_rad_s: 40.50, d_step_m: 0.089, h_m: 0.226,
          g_c_m: 0.087, coupling_strength: 2.0, x_offset_m: 0.02}   # cpg/presets.py trot-fast
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    foothold_margin_m: 0.05        # a swinging foot predicted within 5 cm of a rim or in a gap moves to the nearer safe side
    foothold_max_shift_m: 0.15     # by at most 15 cm (env/footholds.py)
    foothold_min_step_m: 0.08      # a foot less than 8 cm before the keep-out goes across, not short
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: gap_width
  low: 0.05
  high: 0.40
  num_levels: 8
  demote_speed_m_s: 0.5
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options: {initial_phase_noise_rad: 0.1}
    terrain_options: {gap_width: 0.2, gap_spacing: 0.6}
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
hyperparams:
  policy_kwargs:
    net_arch: {pi: [256, 256], vf: [256, 256]}
    log_std_init: -1.5             # explore around the trot (stride scale 1 +- 0.22)
