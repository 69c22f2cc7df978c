# SAC defaults for QuadrupedA1-v0 (run_sb3.py --algo sac).
algo: sac
env:
  motor_control_mode: CPG
  task: velocity
  task_options:
    command_m_s: [0.3, 2.3]        # as configs/ppo.yaml: a little wider than the 0.5-2.0 m/s to track
    command_ramp_s: 1.0            # the command rises from 0.5 m/s to it over the first 1 s
  action_options:
    cpg: {coupling_strength: 4.0}  # CPG mode: oscillators coupled to the trot table (see ppo.yaml)
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
  terrain: flat
  terrain_options: {}
  observation: default
  max_episode_steps: 1000
replay:                          # load_sb3.py replays in these env settings (--as-trained: the ones above)
  env:
    initial_joint_noise_rad: 0.02  # the env's standard start states; training widens them as randomisation
    action_options: {initial_phase_noise_rad: 0.1}
training:
  timesteps: 300000
  n_envs: 4
  vec: dummy
  torch_threads: 1
  device: cpu
  checkpoint_freq: 50000
  eval_freq: 25000
  eval_episodes: 4
  eval_metric: return            # best/ keeps the best evaluation by: return | success
normalize:
  norm_obs: true
  norm_reward: false
  clip_obs: 10.0
hyperparams:
  policy: MlpPolicy
  learning_rate: 3.0e-4
  buffer_size: 1000000
  learning_starts: 10000
  batch_size: 256
  tau: 0.005
  gamma: 0.99
  train_freq: 4
  gradient_steps: 4
  policy_kwargs:
    net_arch: [256, 256]
