- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: false
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.5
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 31
      timesteps: 1298568
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_trot
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: scratch
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.5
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 32
      timesteps: 3146640
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_land
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 42
      timesteps: 5071400
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_explore
  reset_log_std: true
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 61
      timesteps: 1100000
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_brake
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        heading_assist_gain_per_rad: 1.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 63
      timesteps: 500000
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_steer_fast
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        heading_assist_gain_per_rad: 1.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 64
      timesteps: 1007872
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_steer
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        heading_assist_gain_per_rad: 1.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 0.5
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 5.0e-05
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 65
      timesteps: 100000
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_slow
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.2
      low: 0.02
      num_levels: 10
      parameter: stair_height
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        heading_assist_gain_per_rad: 1.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 2.0
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.12
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 66
      timesteps: 1500000
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_calm
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 700000
    include_start: false
    metric: success
    seed: 45000
    task_options: {}
    terrain_options:
      stair_depth: 0.3
      stair_height: 0.1
  shipped: models/stairs
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.4
      low: 0.05
      num_levels: 8
      parameter: gap_width
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        heading_assist_gain_per_rad: 1.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        fall_foot_depth_m: 0.12
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 2.0
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: gaps
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.3
        num_gaps: 4
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 71
      timesteps: 2317968
      torch_threads: 1
      vec: dummy
  distill: null
  name: gaps_stairs
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.4
      low: 0.05
      num_levels: 8
      parameter: gap_width
    env:
      action_options:
        cpg:
          coupling_strength: 2.0
          d_step_m: 0.07
          g_c_m: 0.08
          gait: trot
          h_m: 0.24
          omega_stance_rad_s: 30.0
          omega_swing_rad_s: 60.0
          x_offset_m: 0.02
        cpg_action: stride_scale
        cpg_clearance_range_m:
        - 0.04
        - 0.16
        cpg_foot_x_offset_m: 0.07
        cpg_foot_z_offset_m: 0.08
        heading_assist_gain_per_rad: 1.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
      observation_options:
        foot_edges: true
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
        landing_edges: true
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        edge_margin_m: 0.04
        fall_foot_depth_m: 0.12
        progress_clip_m_s: 0.9
        weights:
          alive: 0.05
          energy: 0.004
          foot_edge: 0.3
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          overspeed: 2.0
          progress_clipped: 1.0
          yaw_rate: 0.05
      terrain: gaps
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.3
        num_gaps: 4
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.002
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0001
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.9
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
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 75
      timesteps: 800000
      torch_threads: 1
      vec: dummy
  distill: null
  name: gaps_polish
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 500000
    include_start: false
    metric: success
    seed: 45000
    task_options: {}
    terrain_options:
      gap_spacing: 0.6
      gap_width: 0.2
  shipped: models/gaps
  start: previous
