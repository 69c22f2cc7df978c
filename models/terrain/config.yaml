algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    command_m_s:
    - 0.3
    - 2.3
    command_ramp_s: 1.0
    weights:
      progress_clipped: 1.0
      alive: 0.05
      energy: 0.004
      orientation: 0.5
      yaw_rate: 0.05
      lateral_velocity: 0.5
      heading: 1.0
      foot_edge: 0.3
      overspeed: 2.0
    progress_clip_m_s: 0.9
    edge_margin_m: 0.04
    fall_foot_depth_m: 0.12
  action_options:
    cpg:
      coupling_strength: 2.0
      gait: trot
      omega_swing_rad_s: 60.0
      omega_stance_rad_s: 30.0
      d_step_m: 0.07
      h_m: 0.24
      g_c_m: 0.08
      x_offset_m: 0.02
    initial_phase_noise_rad: 0.3
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    cpg_clearance_range_m:
    - 0.04
    - 0.16
    cpg_foot_z_offset_m: 0.08
    heading_assist_gain_per_rad: 1.0
    swing_terrain_lift_max_m: 0.12
  initial_joint_noise_rad: 0.05
  terrain: mixed
  terrain_options:
    sections:
    - gaps
    - stairs
    - slopes
    section_order: random
    num_gaps: 4
    gap_width:
    - 0.1
    - 0.25
    gap_spacing:
    - 0.3
    - 0.8
    num_stairs: 4
    stair_depth:
    - 0.22
    - 0.35
    stair_height:
    - 0.04
    - 0.12
    ramp_length_m: 2.0
    slope_deg:
    - 10.0
    - 25.0
    join_length_m:
    - 0.6
    - 1.2
  observation: heightmap
  max_episode_steps: 2300
  observation_options:
    grid_x_m:
    - -0.3
    - -0.2
    - -0.1
    - 0.0
    - 0.1
    - 0.2
    - 0.3
    - 0.4
    - 0.5
    - 0.6
    - 0.7
    - 0.8
    - 0.9
    grid_y_m:
    - -0.13
    - 0.0
    - 0.13
    foot_edges: true
    landing_edges: true
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options:
      initial_phase_noise_rad: 0.1
    terrain_options:
      sections:
      - gaps
      - stairs
      - slopes
      section_order: random
      num_gaps: 4
      gap_width: 0.2
      gap_spacing: 0.6
      num_stairs: 4
      stair_depth: 0.3
      stair_height: 0.1
      ramp_length_m: 2.0
      slope_deg: 20.0
      join_length_m: 1.0
training:
  timesteps: 500000
  n_envs: 8
  vec: dummy
  torch_threads: 1
  device: cpu
  checkpoint_freq: 100000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
  eval_env:
    terrain_options:
      gap_width: 0.2
      gap_spacing: 0.6
      stair_height: 0.1
      stair_depth: 0.3
      slope_deg: 20.0
      join_length_m: 1.0
  critic_warmup_steps: 50000
  seed: 127
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
hyperparams:
  policy: MlpPolicy
  n_steps: 512
  batch_size: 1024
  n_epochs: 10
  learning_rate: 5.0e-05
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.002
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs:
    net_arch:
      pi:
      - 256
      - 256
      vf:
      - 256
      - 256
    log_std_init: -1.9
curriculum:
  parameter: difficulty
  num_levels: 13
  demote_speed_m_s: 0.4
  promote_fraction: 1.0
  per_section: true
  ranges:
    gap_width:
    - 0.05
    - 0.35
    stair_height:
    - 0.02
    - 0.18
    slope_deg:
    - 5.0
    - 35.0
