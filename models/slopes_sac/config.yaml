algo: sac
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    command_m_s:
    - 0.3
    - 2.3
    command_ramp_s: 1.0
    weights:
      progress_clipped: 1.0
      alive: 0.05
      energy: 0.004
      orientation: 0.5
      yaw_rate: 0.05
      lateral_velocity: 0.5
      heading: 1.0
      overspeed: 2.0
    progress_clip_m_s: 1.2
  action_options:
    cpg:
      coupling_strength: 4.0
    initial_phase_noise_rad: 0.3
    cpg_foot_x_offset_m: 0.07
  initial_joint_noise_rad: 0.05
  terrain: slopes
  terrain_options:
    ramp_length_m: 2.0
    slope_deg:
    - 10.0
    - 30.0
  observation: heightmap
  max_episode_steps: 1000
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
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options:
      initial_phase_noise_rad: 0.1
    terrain_options:
      slope_deg: 20.0
training:
  timesteps: 1485384
  n_envs: 4
  vec: dummy
  torch_threads: 1
  device: cpu
  checkpoint_freq: 100000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
  seed: 12
normalize:
  norm_obs: true
  norm_reward: false
  clip_obs: 10.0
hyperparams:
  policy: MlpPolicy
  learning_rate: 0.0003
  buffer_size: 1000000
  learning_starts: 10000
  batch_size: 256
  tau: 0.005
  gamma: 0.99
  train_freq: 4
  gradient_steps: 4
  policy_kwargs:
    net_arch:
    - 256
    - 256
curriculum:
  parameter: slope_deg
  values:
  - 5.0
  - 10.0
  - 15.0
  - 20.0
  - 25.0
  - 30.0
  - 35.0
  demote_speed_m_s: 0.5
