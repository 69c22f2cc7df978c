# The CPG flat-ground config (configs/ppo.yaml) with its periodic evaluation at one fixed
# 1.0 m/s command, so a seed study's final evaluation speed answers "how fast at 1 m/s":
#   python tune_sb3.py --config configs/flat_seed_study.yaml --seeds 0 1 2 --study flat-seeds --timesteps 200000
training:
  eval_freq: 50000
  eval_episodes: 4
  eval_env:
    task_options: {command_m_s: 1.0}
