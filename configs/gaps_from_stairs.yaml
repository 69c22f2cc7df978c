# Gaps, starting from the stairs policy (run_sb3.py --config configs/gaps_from_stairs.yaml --init-from models/stairs):
# configs/stairs_calm.yaml's action space, observation and rewards on the gaps course, with the
# gaps configs' fall test (a foot 12 cm down a gap) and curriculum over the gap width. Zero-shot,
# models/stairs crosses 10 cm gaps in 6 of 10 and 20 cm gaps in 0 of 10 (seeds 60000-60009);
# wip/gaps_land, trained on gaps on the fast trot: 4 and 2 of 10 (seeds 50000-50009).
# models/gaps is this config in two stages: learning rate 3e-4 for 2.32 M steps, then
# --hp learning_rate=0.0001 for 700 k (models/gaps/README.md).
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3,
              overspeed: 2.0}
    progress_clip_m_s: 0.9             # 4.7 m of course in ~6 s; faster earns nothing
    edge_margin_m: 0.04
    fall_foot_depth_m: 0.12        # a foot 12 cm down a gap ends the episode
  terrain: gaps
  terrain_options:
    num_gaps: 4
    gap_width: [0.1, 0.3]          # periodic evaluation during training (the curriculum sets training widths)
    gap_spacing: [0.3, 0.8]
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true
    landing_edges: true            # where each foot will touch down next, relative to the nosings
  action_options:
    cpg: {gait: trot, omega_swing_rad_s: 60.0, omega_stance_rad_s: 30.0, d_step_m: 0.07, h_m: 0.24,
          g_c_m: 0.08, coupling_strength: 2.0, x_offset_m: 0.02}
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    cpg_clearance_range_m: [0.04, 0.16]
    cpg_foot_z_offset_m: 0.08
    heading_assist_gain_per_rad: 1.0
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: gap_width
  low: 0.05
  high: 0.40
  num_levels: 8                    # 0.05, 0.10, ..., 0.40 m
  demote_speed_m_s: 0.4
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
    log_std_init: -1.9             # sigma 0.15 (used by --reset-log-std)
  ent_coef: 0.002
