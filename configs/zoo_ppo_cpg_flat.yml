# rl-baselines3-zoo hyperparameters for the CPG flat-ground velocity task (the same settings as
# configs/ppo.yaml), the other route to train this env:
#   python -m rl_zoo3.train --algo ppo --env QuadrupedA1-v0 --gym-packages env -conf configs/zoo_ppo_cpg_flat.yml
#   python -m rl_zoo3.enjoy --algo ppo --env QuadrupedA1-v0 --gym-packages env -f logs/ --no-render
QuadrupedA1-v0:
  n_envs: 8
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True, 'clip_obs': 10.0, 'gamma': 0.99}"
  n_steps: 512
  batch_size: 1024
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], vf=[256, 256]), log_std_init=-1.0)"
  env_kwargs:
    motor_control_mode: CPG
    task: velocity
    task_options: {command_m_s: [0.3, 2.3], command_ramp_s: 1.0}
    action_options: {cpg: {coupling_strength: 4.0}, initial_phase_noise_rad: 0.3}
    initial_joint_noise_rad: 0.05
