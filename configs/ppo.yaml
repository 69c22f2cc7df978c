# PPO defaults for QuadrupedA1-v0 (run_sb3.py --algo ppo). Every key can be overridden with
# --config FILE or, for hyperparameters, --hp KEY=VALUE.
algo: ppo
env:
  motor_control_mode: CPG        # PD | CARTESIAN_PD | CPG
  task: velocity                 # forward | velocity | traverse
  task_options:
    command_m_s: [0.3, 2.3]      # commanded forward speed, sampled per episode (m/s); a
                                 # little wider than the 0.5-2.0 m/s a policy should track
    command_ramp_s: 1.0          # the command rises from 0.5 m/s to it over the first 1 s
  action_options:
    cpg: {coupling_strength: 4.0}  # CPG mode: oscillators coupled to the trot table (1/s);
                                   # 0 = uncoupled as in CPG-RL (needs ~2x the steps here)
    initial_phase_noise_rad: 0.3   # CPG start phases: trot table +- this (rad)
  initial_joint_noise_rad: 0.05  # start pose: nominal joints + N(0, this) (rad)
  terrain: flat
  terrain_options: {}
  observation: default
  max_episode_steps: 1000        # 10 s at 100 Hz
replay:                          # load_sb3.py replays in these env settings (--as-trained: the ones above)
  env:
    initial_joint_noise_rad: 0.02  # the env's standard start states; training widens them as randomisation
    action_options: {initial_phase_noise_rad: 0.1}
training:
  timesteps: 1000000
  n_envs: 8                      # envs stepped in one process (fastest on 2 cores)
  vec: dummy                     # dummy | subproc
  torch_threads: 1
  device: cpu
  checkpoint_freq: 100000        # env steps between checkpoints (model + VecNormalize)
  eval_freq: 50000               # env steps between evaluations on a separate env
  eval_episodes: 4
  eval_metric: return            # best/ keeps the best evaluation by: return | success
  eval_env: {}                   # env settings the evaluation overrides, e.g. {task_options: {command_m_s: 1.0}}
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
hyperparams:
  policy: MlpPolicy
  n_steps: 512                   # per env: 8 x 512 = 4096 steps per update
  batch_size: 1024
  n_epochs: 10
  learning_rate: 3.0e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs:
    net_arch: {pi: [256, 256], vf: [256, 256]}
    log_std_init: -1.0
