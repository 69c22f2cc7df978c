- config:
    algo: sac
    env:
      action_options:
        cpg:
          coupling_strength: 4.0
        initial_phase_noise_rad: 0.3
      initial_joint_noise_rad: 0.05
      max_episode_steps: 1000
      motor_control_mode: CPG
      observation: default
      task: velocity
      task_options:
        command_m_s:
        - 0.3
        - 2.3
        command_ramp_s: 1.0
      terrain: flat
      terrain_options: {}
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
    training:
      checkpoint_freq: 50000
      device: cpu
      eval_episodes: 4
      eval_freq: 25000
      eval_metric: return
      n_envs: 4
      seed: 13
      timesteps: 600000
      torch_threads: 1
      vec: dummy
  distill: null
  name: flat_sac
  reset_log_std: false
  resume: false
  select:
    commands: []
    episodes: 80
    from_steps: 300000
    include_start: false
    metric: tracking_max
    seed: 6000
    task_options:
      command_m_s:
      - 0.5
      - 2.0
    terrain_options: {}
  shipped: models/flat_sac
  start: scratch
