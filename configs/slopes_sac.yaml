# SAC on ramps up and down (models/slopes_sac): configs/slopes.yaml's env, task, heightmap
# and ramp-angle curriculum with configs/sac.yaml's learner (4 envs, UTD 0.25, [256, 256]).
extends: slopes.yaml
algo: sac
env:
  task_options:
    weights: {overspeed: 2.0}        # added at 514,616 steps: without it the policy ran the ramps at 1.4-2.1 m/s and fell at their feet
training:
  timesteps: 2000000
  n_envs: 4
  checkpoint_freq: 100000
  eval_freq: 100000
  eval_episodes: 8
