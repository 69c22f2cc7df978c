- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_duty_factor: 0.7
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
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
        heading_free: true
        heightmap_clip_m: 1.0
        noise_std: 0.5
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        curriculum: true
        rows: 10
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 301
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 1541016
      torch_threads: 1
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: models/omni
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_duty_factor: 0.7
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        curriculum: true
        rows: 10
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 302
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 4216784
      torch_threads: 1
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_robust
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_duty_factor: 0.7
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        curriculum: true
        rows: 10
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      randomization_ramp_steps: 2500000
      seed: 303
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3384296
      torch_threads: 1
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_ramp
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_clearance_range_m:
        - 0.0
        - 0.14
        cpg_duty_factor: 0.7
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        curriculum: true
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 304
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 2177824
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_swing
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_clearance_range_m:
        - 0.0
        - 0.14
        cpg_duty_factor: 0.7
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        curriculum: true
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 305
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 2036712
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_feet
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_clearance_range_m:
        - 0.0
        - 0.14
        cpg_duty_factor: 0.7
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 306
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 6000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_hard
  reset_log_std:
    clearance: -0.7
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_clearance_range_m:
        - 0.0
        - 0.14
        cpg_duty_factor: 0.7
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 307
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_climb
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 308
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_reach
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_edge: 0.3
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 309
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_place
  reset_log_std:
    foot_x_offset: -0.7
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_edge: 0.3
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
        kind_options:
          pyramid_slopes:
            ranges:
              slope_deg:
              - 5.0
              - 32.0
          pyramid_slopes_pit:
            ranges:
              slope_deg:
              - 5.0
              - 32.0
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 128
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      carry_grid_rows: true
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 32
      seed: 310
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_steep
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        landing_heights: true
        landing_heights_rings_m:
        - 0.06
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_edge: 0.3
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      carry_grid_rows: true
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 311
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_land
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: stage:a1_grid_place
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_edge: 0.3
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      carry_grid_rows: true
      checkpoint_freq: 100000
      device: cpu
      env_groups:
      - curriculum:
          num_levels: 13
          parameter: difficulty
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
        env:
          task_options:
            command_heading_rad: 0.0
            command_vx_m_s:
            - 0.5
            - 1.2
            command_vy_m_s: 0.0
            command_yaw_rad_s:
            - -1.0
            - 1.0
            edge_share: 0.0
            single_axis_share: 0.0
            walk_turn_share: 0.0
            zero_command_share: 0.0
          terrain: mixed
          terrain_options:
            gap_spacing:
            - 0.3
            - 0.8
            join_length_m:
            - 0.6
            - 1.2
            num_gaps: 4
            num_stairs: 4
            ramp_length_m: 2.0
            section_order: random
            sections:
            - gaps
            - stairs
            - slopes
            stair_depth:
            - 0.22
            - 0.35
        envs: 2
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 312
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_course
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: stage:a1_grid_place
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_edge: 0.3
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      carry_grid_rows: true
      checkpoint_freq: 100000
      device: cpu
      env_groups:
      - curriculum:
          num_levels: 13
          parameter: difficulty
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
        env:
          task_options:
            command_heading_rad: 0.0
            command_vx_m_s:
            - 0.5
            - 1.2
            command_vy_m_s: 0.0
            command_yaw_rad_s:
            - -1.0
            - 1.0
            edge_share: 0.0
            single_axis_share: 0.0
            walk_turn_share: 0.0
            zero_command_share: 0.0
          terrain: mixed
          terrain_options:
            gap_spacing:
            - 0.3
            - 0.8
            join_length_m:
            - 0.6
            - 1.2
            num_gaps: 4
            num_stairs: 4
            ramp_length_m: 2.0
            section_order: random
            sections:
            - gaps
            - stairs
            - slopes
            stair_depth:
            - 0.22
            - 0.35
        envs: 4
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 313
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_course_half
  reset_log_std: false
  resume: false
  select: null
  shipped: models/a1
  start: previous
- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
          y_offset_m: 0.06
        cpg_attitude_compensation: 0.5
        cpg_clearance_range_m:
        - 0.0
        - 0.2
        cpg_duty_factor: 0.7
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        cpg_steering_slow_m_s: 0.8
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      action_repeat: 5
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_heights_ring_points: 8
        foot_heights_rings_m:
        - 0.06
        - 0.12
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
        heading_free: true
        heightmap_clip_m: 1.0
        heightmap_source: world
        noise_std: 0.5
      randomization:
        added_mass_kg_range:
        - 0.0
        - 5.0
        enabled: true
        friction_range:
        - 0.3
        - 1.25
        latency_s_range:
        - 0.0
        - 0.01
        motor_strength_range:
        - 0.9
        - 1.1
        payload_offset_m_range:
        - -0.05
        - 0.05
        push_interval_s: 5.0
        push_velocity_m_s:
        - 0.0
        - 1.0
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        command_resample_s: 5.0
        command_vx_m_s:
        - -0.6
        - 1.6
        command_vy_m_s:
        - -0.6
        - 0.6
        command_yaw_rad_s:
        - -1.2
        - 1.2
        edge_share: 0.2
        extra_weights:
          foot_clearance: 2.0
          foot_edge: 0.3
          foot_stumble: 0.1
          orientation: 0.0
          terrain_orientation: 0.5
          yaw_tracking: 1.0
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: grid
      terrain_options:
        border_m: 8.0
        columns: 13
        curriculum: true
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
        rows: 10
        rows_per_kind: true
        tile_size_m: 8.0
      time_step: 0.002
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.6
        net_arch:
          pi:
          - 256
          - 256
          vf:
          - 256
          - 256
      vf_coef: 0.5
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: true
    replay:
      env:
        action_options:
          initial_phase_noise_rad: 0.1
        initial_joint_noise_rad: 0.02
        randomization:
          enabled: false
    training:
      carry_grid_rows: true
      checkpoint_freq: 100000
      device: cpu
      env_groups:
      - curriculum:
          num_levels: 13
          parameter: difficulty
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
        env:
          task_options:
            command_heading_rad: 0.0
            command_vx_m_s:
            - 0.5
            - 1.2
            command_vy_m_s: 0.0
            command_yaw_rad_s:
            - -1.0
            - 1.0
            edge_share: 0.0
            fall_foot_depth_m: 0.12
            single_axis_share: 0.0
            walk_turn_share: 0.0
            zero_command_share: 0.0
          terrain: mixed
          terrain_options:
            gap_spacing:
            - 0.3
            - 0.8
            join_length_m:
            - 0.6
            - 1.2
            num_gaps: 4
            num_stairs: 4
            ramp_length_m: 2.0
            section_order: random
            sections:
            - gaps
            - stairs
            - slopes
            stair_depth:
            - 0.22
            - 0.35
        envs: 2
      - env:
          task_options:
            command_heading_rad: 0.0
            command_vx_m_s:
            - 0.5
            - 1.2
            command_vy_m_s: 0.0
            command_yaw_rad_s:
            - -1.0
            - 1.0
            edge_share: 0.0
            fall_foot_depth_m: 0.12
            single_axis_share: 0.0
            walk_turn_share: 0.0
            zero_command_share: 0.0
          terrain: mixed
          terrain_options:
            gap_spacing:
            - 0.3
            - 0.8
            gap_width:
            - 0.05
            - 0.3
            join_length_m:
            - 0.6
            - 1.2
            num_gaps: 6
            sections:
            - gaps
        envs: 2
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      eval_workers: 2
      n_envs: 8
      seed: 314
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 3000000
      torch_threads: 1
      update_threads: 2
      vec: subproc
      workers: 2
  distill: null
  name: a1_grid_gaps
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
