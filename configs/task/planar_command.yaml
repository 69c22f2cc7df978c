# The velocity task's planar command in legged_gym's form: (vx, vy, yaw rate) drawn a little wider
# than the [-0.5, 1.5] x [-0.5, 0.5] m/s x [-1, 1] rad/s to track, standing still 10 % of the time,
# a new command halfway through each 10 s episode; the trunk's yaw reads 0 (a turning policy has no
# use for its heading); replayed with one command an episode, as the tracking table measures.
env:
  task_options:
    command_vx_m_s: [-0.6, 1.6]
    command_vy_m_s: [-0.6, 0.6]
    command_yaw_rad_s: [-1.2, 1.2]
    zero_command_share: 0.1
    command_resample_s: 5.0
  observation_options:
    heading_free: true
replay:
  env:
    task_options: {command_resample_s: null}
