- config:
    algo: ppo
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
        command_ramp_s: 0.0
      terrain: flat
      terrain_options: {}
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
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 4
      eval_freq: 50000
      eval_metric: return
      n_envs: 8
      seed: 1
      timesteps: 2924544
      torch_threads: 1
      vec: dummy
  distill: null
  name: flat
  reset_log_std: false
  resume: false
  select: null
  shipped: null
  start: scratch
- config:
    algo: ppo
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
    training:
      checkpoint_freq: 100000
      device: cpu
      eval_env: {}
      eval_episodes: 4
      eval_freq: 50000
      eval_metric: return
      n_envs: 8
      seed: 1
      timesteps: 1101824
      torch_threads: 1
      vec: dummy
  distill: null
  name: flat_ramp
  reset_log_std: false
  resume: true
  select:
    commands: []
    episodes: 80
    from_steps: 3200000
    include_start: false
    metric: success
    seed: 6000
    task_options: {}
    terrain_options: {}
  shipped: models/flat_nominal
  start: previous
