- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      parameter: slope_deg
      values:
      - 5.0
      - 10.0
      - 15.0
      - 20.0
      - 25.0
      - 30.0
      - 35.0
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
      terrain: slopes
      terrain_options:
        ramp_length_m: 2.0
        slope_deg:
        - 10.0
        - 30.0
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
          slope_deg: 20.0
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 82
      timesteps: 800000
      torch_threads: 1
      vec: dummy
  distill: null
  name: slopes_teacher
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
      slope_deg: 25.0
  shipped: wip/slopes_teacher
  start: models/stairs
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      num_levels: 11
      parameter: difficulty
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
      max_episode_steps: 2300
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
      terrain: mixed
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.25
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
        slope_deg:
        - 10.0
        - 25.0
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
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          num_gaps: 4
          num_stairs: 4
          ramp_length_m: 2.0
          section_order: random
          sections:
          - gaps
          - stairs
          - slopes
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 91
      timesteps: 1000000
      torch_threads: 1
      vec: dummy
  distill:
    batch_size: 256
    courses:
    - terrain: mixed
    - max_episode_steps: 1000
      terrain: gaps
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.3
        num_gaps: 4
    - max_episode_steps: 1000
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.04
        - 0.14
    - max_episode_steps: 1000
      terrain: slopes
      terrain_options:
        ramp_length_m: 2.0
        slope_deg:
        - 10.0
        - 30.0
    episodes_per_course: 8
    epochs: 8
    learning_rate: 0.001
    rounds: 12
    teacher_lag_m: 0.0
    teacher_rounds: 1
    teachers:
      gaps: models/gaps
      slopes: stage:slopes_teacher
      stairs: models/stairs
  name: distill
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: models/stairs
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      num_levels: 11
      parameter: difficulty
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
      max_episode_steps: 2300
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
      terrain: mixed
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.25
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
        slope_deg:
        - 10.0
        - 25.0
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
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          num_gaps: 4
          num_stairs: 4
          ramp_length_m: 2.0
          section_order: random
          sections:
          - gaps
          - stairs
          - slopes
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 250000
      critic_warmup_steps: 250000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 94
      timesteps: 1500000
      torch_threads: 1
      vec: dummy
  distill: null
  name: finetune
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 750000
    include_start: true
    metric: success
    seed: 45000
    task_options: {}
    terrain_options: {}
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      num_levels: 11
      parameter: difficulty
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2300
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
      terrain: mixed
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.25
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
        slope_deg:
        - 10.0
        - 25.0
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
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          num_gaps: 4
          num_stairs: 4
          ramp_length_m: 2.0
          section_order: random
          sections:
          - gaps
          - stairs
          - slopes
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 107
      timesteps: 858424
      torch_threads: 1
      vec: dummy
  distill: null
  name: swing
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 300000
    include_start: false
    metric: success
    seed: 45000
    task_options: {}
    terrain_options: {}
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      num_levels: 13
      parameter: difficulty
      per_section: true
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2300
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
      terrain: mixed
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.25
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
        slope_deg:
        - 10.0
        - 25.0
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
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          num_gaps: 4
          num_stairs: 4
          ramp_length_m: 2.0
          section_order: random
          sections:
          - gaps
          - stairs
          - slopes
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 109
      timesteps: 1200000
      torch_threads: 1
      vec: dummy
  distill: null
  name: sections
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 900000
    include_start: false
    metric: success
    seed: 45000
    task_options: {}
    terrain_options: {}
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.18
      low: 0.08
      num_levels: 11
      parameter: stair_height
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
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
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.1
        - 0.15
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
          num_stairs: 4
          stair_depth: 0.3
          stair_height: 0.15
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          num_stairs: 4
          stair_depth: 0.3
          stair_height: 0.15
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 116
      timesteps: 800000
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_push
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: previous
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.35
      low: 0.15
      num_levels: 11
      parameter: gap_width
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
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
        overspeed_free_terrains:
        - gaps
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
        - 0.2
        - 0.3
        num_gaps: 4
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
          gap_spacing: 0.6
          gap_width: 0.3
          num_gaps: 4
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.3
          num_gaps: 4
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 122
      timesteps: 800000
      torch_threads: 1
      vec: dummy
  distill: null
  name: gaps_push
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 20
    from_steps: 300000
    include_start: false
    metric: success
    seed: 46000
    task_options: {}
    terrain_options: {}
  shipped: null
  start: stage:sections
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      num_levels: 13
      parameter: difficulty
      per_section: true
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2300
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
      terrain: mixed
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.25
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
        slope_deg:
        - 10.0
        - 25.0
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
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          num_gaps: 4
          num_stairs: 4
          ramp_length_m: 2.0
          section_order: random
          sections:
          - gaps
          - stairs
          - slopes
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 120
      timesteps: 500000
      torch_threads: 1
      vec: dummy
  distill:
    batch_size: 256
    courses:
    - terrain: mixed
      terrain_options:
        gap_width:
        - 0.15
        - 0.3
        slope_deg:
        - 15.0
        - 30.0
        stair_height:
        - 0.08
        - 0.16
    - max_episode_steps: 1000
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.1
        - 0.17
    - max_episode_steps: 1000
      terrain: gaps
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.18
        - 0.32
        num_gaps: 4
    - max_episode_steps: 1000
      terrain: slopes
      terrain_options:
        ramp_length_m: 2.0
        slope_deg:
        - 15.0
        - 30.0
    episodes_per_course: 8
    epochs: 8
    learning_rate: 0.001
    rounds: 8
    teacher_lag_m: 0.3
    teacher_rounds: 1
    teachers:
      default: stage:sections
      gaps: stage:gaps_push
      stairs: stage:stairs_push
  name: distill_push
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: stage:sections
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.18
      low: 0.08
      num_levels: 11
      parameter: stair_height
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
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
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.1
        - 0.15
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
          num_stairs: 4
          stair_depth: 0.3
          stair_height: 0.15
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          num_stairs: 4
          stair_depth: 0.3
          stair_height: 0.15
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 126
      timesteps: 800000
      torch_threads: 1
      vec: dummy
  distill: null
  name: stairs_push2
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 40
    from_steps: 400000
    include_start: false
    metric: success
    seed: 46020
    task_options: {}
    terrain_options: {}
  shipped: null
  start: stage:distill_push
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      high: 0.35
      low: 0.15
      num_levels: 11
      parameter: gap_width
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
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
        overspeed_free_terrains:
        - gaps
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
        - 0.2
        - 0.3
        num_gaps: 4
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
          gap_spacing: 0.6
          gap_width: 0.3
          num_gaps: 4
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.3
          num_gaps: 4
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 125
      timesteps: 800000
      torch_threads: 1
      vec: dummy
  distill: null
  name: gaps_push2
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 40
    from_steps: 400000
    include_start: false
    metric: success
    seed: 46020
    task_options: {}
    terrain_options: {}
  shipped: null
  start: stage:distill_push
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.4
      num_levels: 13
      parameter: difficulty
      per_section: true
      promote_fraction: 1.0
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
        swing_terrain_lift_max_m: 0.12
      initial_joint_noise_rad: 0.05
      max_episode_steps: 2300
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
      terrain: mixed
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.1
        - 0.25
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
        slope_deg:
        - 10.0
        - 25.0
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
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          num_gaps: 4
          num_stairs: 4
          ramp_length_m: 2.0
          section_order: random
          sections:
          - gaps
          - stairs
          - slopes
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
    training:
      checkpoint_freq: 100000
      critic_warmup_steps: 50000
      device: cpu
      eval_env:
        terrain_options:
          gap_spacing: 0.6
          gap_width: 0.2
          join_length_m: 1.0
          slope_deg: 20.0
          stair_depth: 0.3
          stair_height: 0.1
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 8
      seed: 127
      timesteps: 500000
      torch_threads: 1
      vec: dummy
  distill:
    batch_size: 256
    courses:
    - terrain: mixed
      terrain_options:
        gap_width:
        - 0.15
        - 0.3
        slope_deg:
        - 15.0
        - 30.0
        stair_height:
        - 0.08
        - 0.16
    - max_episode_steps: 1000
      terrain: stairs
      terrain_options:
        num_stairs: 4
        stair_depth:
        - 0.22
        - 0.35
        stair_height:
        - 0.1
        - 0.17
    - max_episode_steps: 1000
      terrain: gaps
      terrain_options:
        gap_spacing:
        - 0.3
        - 0.8
        gap_width:
        - 0.18
        - 0.32
        num_gaps: 4
    - max_episode_steps: 1000
      terrain: slopes
      terrain_options:
        ramp_length_m: 2.0
        slope_deg:
        - 15.0
        - 30.0
    episodes_per_course: 8
    epochs: 8
    learning_rate: 0.001
    rounds: 8
    teacher_lag_m: 0.3
    teacher_rounds: 1
    teachers:
      default: stage:distill_push
      gaps: stage:gaps_push2
      stairs: stage:stairs_push2
  name: distill_push2
  reset_log_std: false
  resume: false
  select: null
  shipped: models/terrain
  start: stage:distill_push
