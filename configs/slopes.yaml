# Ramps up and down (run_sb3.py --config configs/slopes.yaml): merged over configs/ppo.yaml.
# CPG actions with a per-leg foot-placement channel, a heightmap along the feet's lines (the
# slope under the robot), the traverse task, the fall test measured against the ramp's
# slope, and a legged_gym-style curriculum over the ramp angle.
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0}   # the traverse terms, heading held along the course
    progress_clip_m_s: 1.2             # unclipped, the policy ran down the ramps at 1.8 m/s and fell at the foot
  terrain: slopes
  terrain_options:
    ramp_length_m: 2.0             # run of each ramp (m): up, a 1 m top, down
    slope_deg: [10.0, 30.0]        # periodic evaluation during training (the curriculum sets training slopes)
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
  action_options:
    cpg: {coupling_strength: 4.0}
    initial_phase_noise_rad: 0.3
    cpg_foot_x_offset_m: 0.07      # per-leg stride-centre shift +-7 cm
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: slope_deg
  values: [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0]
  demote_speed_m_s: 0.5
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options: {initial_phase_noise_rad: 0.1}
    terrain_options: {slope_deg: 20.0}
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
