- config:
    algo: sac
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
      batch_size: 256
      buffer_size: 1000000
      gamma: 0.99
      gradient_steps: 4
      learning_rate: 0.0003
      learning_starts: 10000
      policy: MlpPolicy
      policy_kwargs:
        net_arch:
        - 256
        - 256
      tau: 0.005
      train_freq: 4
    normalize:
      clip_obs: 10.0
      norm_obs: true
      norm_reward: false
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
      eval_episodes: 8
      eval_freq: 100000
      eval_metric: success
      n_envs: 4
      seed: 12
      timesteps: 1041024
      torch_threads: 1
      vec: dummy
  distill: null
  name: slopes_sac
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 800000
    include_start: false
    metric: success
    seed: 45000
    task_options: {}
    terrain_options:
      slope_deg: 20.0
  shipped: models/slopes_sac
  start: scratch
