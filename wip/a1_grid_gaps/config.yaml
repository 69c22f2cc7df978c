algo: ppo
env:
  motor_control_mode: CPG
  task: velocity
  task_options:
    command_m_s:
    - 0.3
    - 2.3
    command_ramp_s: 1.0
    command_vx_m_s:
    - -0.6
    - 1.6
    command_vy_m_s:
    - -0.6
    - 0.6
    command_yaw_rad_s:
    - -1.2
    - 1.2
    zero_command_share: 0.1
    command_resample_s: 5.0
    single_axis_share: 0.3
    tracking_sigma_m2_s2: 0.05
    tracking_yaw_sigma_rad2_s2: 0.1
    edge_share: 0.2
    walk_turn_share: 0.4
    extra_weights:
      yaw_tracking: 1.0
      orientation: 0.0
      terrain_orientation: 0.5
      foot_stumble: 0.1
      foot_clearance: 2.0
      foot_edge: 0.3
  action_options:
    cpg:
      coupling_strength: 4.0
      y_offset_m: 0.06
    initial_phase_noise_rad: 0.3
    cpg_steering: true
    cpg_steering_prior: true
    cpg_steering_max_rad: 0.5
    cpg_duty_factor: 0.7
    cpg_velocity_feedback_max_m: 0.08
    cpg_velocity_feedback_s: 0.1
    cpg_steering_slow_m_s: 0.8
    cpg_clearance_range_m:
    - 0.0
    - 0.2
    cpg_foot_z_offset_m: 0.08
    cpg_attitude_compensation: 0.5
    cpg_foot_x_offset_m: 0.07
  initial_joint_noise_rad: 0.05
  terrain: grid
  terrain_options:
    rows: 10
    tile_size_m: 8.0
    border_m: 8.0
    curriculum: true
    rows_per_kind: true
    kinds:
    - flat
    - rough
    - pyramid_slopes
    - pyramid_slopes_pit
    - pyramid_stairs
    - pyramid_stairs_pit
    - discrete_obstacles
    - stepping_stones
    - gap
    - wave
    proportions:
    - 1
    - 1
    - 1
    - 1
    - 1
    - 2
    - 1
    - 2
    - 2
    - 1
    columns: 13
  observation: heightmap
  max_episode_steps: 2000
  observation_options:
    heading_free: true
    noise_std: 0.5
    grid_x_m:
    - -0.6
    - -0.45
    - -0.3
    - -0.15
    - 0.0
    - 0.15
    - 0.3
    - 0.45
    - 0.6
    - 0.75
    - 0.9
    grid_y_m:
    - -0.45
    - -0.3
    - -0.15
    - -0.0
    - 0.15
    - 0.3
    - 0.45
    heightmap_clip_m: 1.0
    heightmap_source: world
    foot_heights_rings_m:
    - 0.06
    - 0.12
    foot_heights_ring_points: 8
  mirror_right_commands: true
  time_step: 0.002
  action_repeat: 5
  randomization:
    enabled: true
    friction_range:
    - 0.3
    - 1.25
    added_mass_kg_range:
    - 0.0
    - 5.0
    payload_offset_m_range:
    - -0.05
    - 0.05
    motor_strength_range:
    - 0.9
    - 1.1
    push_interval_s: 5.0
    push_velocity_m_s:
    - 0.0
    - 1.0
    latency_s_range:
    - 0.0
    - 0.01
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options:
      initial_phase_noise_rad: 0.1
    randomization:
      enabled: false
training:
  timesteps: 3000000
  n_envs: 8
  vec: subproc
  torch_threads: 1
  device: cpu
  checkpoint_freq: 100000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: return
  eval_env: {}
  seed: 314
  symmetry:
    states: straight
    weight: 0.02
  workers: 2
  update_threads: 2
  eval_workers: 2
  carry_grid_rows: true
  env_groups:
  - envs: 2
    env:
      terrain: mixed
      terrain_options:
        sections:
        - gaps
        - stairs
        - slopes
        section_order: random
        num_gaps: 4
        gap_spacing:
        - 0.3
        - 0.8
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        ramp_length_m: 2.0
        join_length_m:
        - 0.6
        - 1.2
      task_options:
        command_vx_m_s:
        - 0.5
        - 1.2
        command_vy_m_s: 0.0
        command_heading_rad: 0.0
        command_yaw_rad_s:
        - -1.0
        - 1.0
        zero_command_share: 0.0
        edge_share: 0.0
        walk_turn_share: 0.0
        single_axis_share: 0.0
        fall_foot_depth_m: 0.12
    curriculum:
      parameter: difficulty
      num_levels: 13
      per_section: true
      ranges:
        gap_width:
        - 0.05
        - 0.35
        slope_deg:
        - 5.0
        - 35.0
        stair_height:
        - 0.02
        - 0.18
  - envs: 2
    env:
      terrain: mixed
      terrain_options:
        sections:
        - gaps
        num_gaps: 6
        gap_width:
        - 0.05
        - 0.3
        gap_spacing:
        - 0.3
        - 0.8
        join_length_m:
        - 0.6
        - 1.2
      task_options:
        command_vx_m_s:
        - 0.5
        - 1.2
        command_vy_m_s: 0.0
        command_heading_rad: 0.0
        command_yaw_rad_s:
        - -1.0
        - 1.0
        zero_command_share: 0.0
        edge_share: 0.0
        walk_turn_share: 0.0
        single_axis_share: 0.0
        fall_foot_depth_m: 0.12
  init_from:
    run: models/a1
    total_steps: 3001152
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
hyperparams:
  policy: MlpPolicy
  n_steps: 512
  batch_size: 1024
  n_epochs: 10
  learning_rate: 0.0001
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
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
    log_std_init: -1.6
