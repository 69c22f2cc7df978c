algo: ppo
env:
  motor_control_mode: CPG
  task: velocity
  task_options:
    command_m_s:
    - 0.3
    - 2.3
    command_ramp_s: 1.0
  action_options:
    cpg:
      coupling_strength: 4.0
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
  terrain: flat
  terrain_options: {}
  observation: default
  max_episode_steps: 1000
  randomization:
    enabled: true
    friction_range:
    - 0.25
    - 1.25
    added_mass_kg_range:
    - 0.0
    - 14.0
    payload_offset_m_range:
    - -0.05
    - 0.05
    motor_strength_range:
    - 0.75
    - 1.15
    push_interval_s: 2.0
    push_velocity_m_s:
    - 0.0
    - 0.7
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options:
      initial_phase_noise_rad: 0.1
    randomization:
      enabled: false
training:
  timesteps: 2000000
  n_envs: 8
  vec: dummy
  torch_threads: 1
  device: cpu
  checkpoint_freq: 100000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: return
  eval_env: {}
  seed: 2
  init_from:
    run: models/flat_nominal
    total_steps: 4026368
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
hyperparams:
  policy: MlpPolicy
  n_steps: 512
  batch_size: 1024
  n_epochs: 10
  learning_rate: 0.0003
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
    log_std_init: -1.0
