- config:
    algo: ppo
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
        cpg_steering: true
        cpg_steering_max_rad: 0.5
        cpg_steering_prior: true
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      critic_warmup_steps: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 22
      timesteps: 2000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: models/flat_nominal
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
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      critic_warmup_steps: 50000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 23
      timesteps: 2877760
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_wide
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
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      critic_warmup_steps: 50000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 25
      timesteps: 1175400
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_feedback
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
        cpg_steering_slow_m_s: 0.5
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      critic_warmup_steps: 50000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 26
      timesteps: 3000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_slow
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    episodes: 80
    from_steps: 1750000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
        cpg_steering_slow_m_s: 0.5
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 27
      timesteps: 1064160
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_mirror
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    episodes: 80
    from_steps: 500000
    include_start: true
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
        cpg_steering_slow_m_s: 0.5
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.1
        tracking_yaw_sigma_rad2_s2: 0.1
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      critic_warmup_steps: 50000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 29
      timesteps: 1000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_track
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    episodes: 80
    from_steps: 250000
    include_start: true
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
        cpg_steering_slow_m_s: 0.5
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      mirror_straight_share: 0.5
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.1
        tracking_yaw_sigma_rad2_s2: 0.1
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 31
      timesteps: 1095008
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_straight
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    - - 0.45
      - 0.0
      - 0.0
    - - 0.7
      - 0.0
      - 0.0
    episodes: 80
    from_steps: 750000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
        cpg_steering_slow_m_s: 0.5
        cpg_velocity_feedback_max_m: 0.08
        cpg_velocity_feedback_s: 0.1
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.1
        tracking_yaw_sigma_rad2_s2: 0.1
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 33
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 500000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_straight_symmetry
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
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.1
        tracking_yaw_sigma_rad2_s2: 0.1
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 34
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 1000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_slow_symmetry
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    - - 0.45
      - 0.0
      - 0.0
    - - 0.7
      - 0.0
      - 0.0
    episodes: 80
    from_steps: 500000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 37
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 1000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_narrow
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    - - 0.45
      - 0.0
      - 0.0
    - - 0.7
      - 0.0
      - 0.0
    - - 0.85
      - 0.0
      - 0.55
    - - 0.75
      - 0.0
      - -0.65
    episodes: 84
    from_steps: 750000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
        single_axis_share: 0.3
        tracking_sigma_m2_s2: 0.05
        tracking_yaw_sigma_rad2_s2: 0.1
        walk_turn_share: 0.4
        zero_command_share: 0.1
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 40
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 1000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_narrow_cover
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    - - 0.45
      - 0.0
      - 0.0
    - - 0.7
      - 0.0
      - 0.0
    - - 0.85
      - 0.0
      - 0.55
    - - 0.75
      - 0.0
      - -0.65
    - - -0.45
      - 0.45
      - 0.0
    - - 1.3
      - -0.4
      - 0.7
    episodes: 96
    from_steps: 500000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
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
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      mirror_right_commands: true
      motor_control_mode: CPG
      observation: default
      observation_options:
        heading_free: true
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
      terrain: flat
      terrain_options: {}
    hyperparams:
      batch_size: 1024
      clip_range: 0.2
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0002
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
        task_options:
          command_resample_s: null
    training:
      checkpoint_freq: 250000
      device: cpu
      eval_env: {}
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: return
      n_envs: 8
      seed: 41
      symmetry:
        states: straight
        weight: 0.02
      timesteps: 1000000
      torch_threads: 1
      vec: dummy
  distill: null
  name: omni_yaw
  reset_log_std: false
  resume: false
  select:
    commands:
    - - 0.0
      - -0.45
      - 0.0
    - - 0.0
      - 0.45
      - 0.0
    - - 0.0
      - 0.0
      - 0.9
    - - 0.0
      - 0.0
      - -0.9
    - - -0.45
      - 0.0
      - 0.0
    - - 1.4
      - 0.0
      - 0.0
    - - 0.4
      - -0.25
      - 0.3
    - - -0.2
      - -0.3
      - 0.4
    - - 0.6
      - 0.0
      - 0.6
    - - 0.6
      - 0.0
      - -0.6
    - - 0.45
      - 0.0
      - 0.0
    - - 0.7
      - 0.0
      - 0.0
    - - 0.85
      - 0.0
      - 0.55
    - - 0.75
      - 0.0
      - -0.65
    - - -0.45
      - 0.45
      - 0.0
    - - 1.3
      - -0.4
      - 0.7
    episodes: 96
    from_steps: 500000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options: {}
    terrain_options: {}
  shipped: models/omni
  start: previous
