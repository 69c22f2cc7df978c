algo: sac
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
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options:
      initial_phase_noise_rad: 0.1
training:
  timesteps: 1000000
  n_envs: 4
  vec: dummy
  torch_threads: 1
  device: cpu
  checkpoint_freq: 50000
  eval_freq: 25000
  eval_episodes: 4
  eval_metric: return
  seed: 13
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
