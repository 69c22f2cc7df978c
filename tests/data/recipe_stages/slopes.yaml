- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.5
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
          coupling_strength: 4.0
        cpg_foot_x_offset_m: 0.07
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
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
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        progress_clip_m_s: 1.2
        weights:
          alive: 0.05
          energy: 0.004
          forward_progress: 1.0
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
          progress_clipped: 0.0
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
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.0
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
      seed: 1
      timesteps: 1537240
      torch_threads: 1
      vec: dummy
  distill: null
  name: slopes_unclipped
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: scratch
- config:
    algo: ppo
    curriculum:
      demote_speed_m_s: 0.5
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
          coupling_strength: 4.0
        cpg_foot_x_offset_m: 0.07
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: heightmap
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
      task: traverse
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
        progress_clip_m_s: 1.2
        weights:
          alive: 0.05
          energy: 0.004
          forward_progress: 0.0
          heading: 1.0
          lateral_velocity: 0.5
          orientation: 0.5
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
      ent_coef: 0.0
      gae_lambda: 0.95
      gamma: 0.99
      learning_rate: 0.0003
      max_grad_norm: 0.5
      n_epochs: 10
      n_steps: 512
      policy: MlpPolicy
      policy_kwargs:
        log_std_init: -1.0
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
      seed: 1
      timesteps: 568760
      torch_threads: 1
      vec: dummy
  distill: null
  name: slopes_clipped
  reset_log_std: false
  resume: true
  select: null
  shipped: models/slopes
  start: previous
