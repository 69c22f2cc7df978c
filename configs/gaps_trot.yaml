# Gap crossing on top of the hand-tuned fast trot (run_sb3.py --config configs/gaps_trot.yaml):
# merged over configs/ppo.yaml. The CPG runs the trot-fast preset's parameters and the policy
# sets, per leg, a stride scale 1 + a (cpg_action: stride_scale) and a stride-centre shift of
# +-7 cm; action 0 is the open-loop trot-fast, which crosses 5 cm gaps and some 10 cm ones by
# itself. Observation, task and curriculum as configs/gaps.yaml, plus the feet's predicted
# touchdown points relative to the rims (landing_edges).
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3}
    progress_clip_m_s: 1.2             # the trot runs ~1.45 m/s
    edge_margin_m: 0.04
    fall_foot_depth_m: 0.12            # a foot 12 cm down a gap ends the episode (wedged; 5 cm also ends dips a robot recovers from)
  terrain: gaps
  terrain_options:
    num_gaps: 4
    gap_width: [0.1, 0.3]
    gap_spacing: [0.3, 0.8]
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true
    landing_edges: true            # where each foot will touch down next, relative to the rims
  action_options:
    cpg: {gait: trot, omega_swing_rad_s: 79.07, omega_stance_rad_s: 40.50, d_step_m: 0.089, h_m: 0.226,
          g_c_m: 0.087, coupling_strength: 2.0, x_offset_m: 0.02}   # cpg/presets.py trot-fast
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: gap_width
  low: 0.05
  high: 0.40
  num_levels: 8
  demote_speed_m_s: 0.5
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options: {initial_phase_noise_rad: 0.1}
    terrain_options: {gap_width: 0.2, gap_spacing: 0.6}
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
hyperparams:
  policy_kwargs:
    net_arch: {pi: [256, 256], vf: [256, 256]}
    log_std_init: -1.5             # explore around the trot (stride scale 1 +- 0.22)
