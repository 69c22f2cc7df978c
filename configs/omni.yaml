# models/omni: planar velocity commands (vx, vy, yaw rate) on flat ground (run_sb3.py --config
# configs/omni.yaml): configs/ppo.yaml's coupled CPG with the per-leg step-direction channel,
# and the velocity task's planar command in legged_gym's form. Starts from models/flat_nominal
# (recipes/omni.yaml): its forward-speed input becomes the command's vx entry, the new inputs
# and the step-direction outputs start at zero weight.
env:
  task_options:
    command_vx_m_s: [-0.6, 1.6]        # a little wider than the [-0.5, 1.5] m/s to track
    command_vy_m_s: [-0.6, 0.6]
    command_yaw_rad_s: [-1.2, 1.2]
    zero_command_share: 0.1            # standing still is a command too
    command_resample_s: 5.0            # a new command halfway through each 10 s episode
  observation_options:
    heading_free: true                 # the trunk's yaw reads 0: a turning policy has no use for its heading
  action_options:
    cpg_steering: true                 # per-leg step direction ...
    cpg_steering_prior: true           # ... as a correction on the one the command asks for
    cpg_steering_max_rad: 0.5          # (+-0.5 rad)
replay:
  env:
    task_options: {command_resample_s: null}   # one command an episode, as the tracking table measures
training:
  timesteps: 3000000
  checkpoint_freq: 250000
  eval_freq: 100000
  eval_episodes: 8
hyperparams:
  policy_kwargs:
    log_std_init: -1.6                 # the noise of the new step-direction actions (a: 0.2, psi: 0.1 rad)
