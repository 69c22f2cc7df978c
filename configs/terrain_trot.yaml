# Base of the terrain policies that ride a fixed 4.8 Hz trot (models/stairs, models/gaps,
# models/terrain): not trained on by itself (flat ground, no curriculum). The variants
# extend it with a terrain, its curriculum and its replay course.
#
# The policy sets, per leg, a stride scale on the trot (cpg_action stride_scale), a +-7 cm
# stride shift (DeepTransition's foot-placement channel), a 4-16 cm swing height and a +-8 cm
# foot height. It sees a 13 x 3 heightmap from 0.3 m behind to 0.9 m ahead on the feet's
# lines, the x-distance from each foot to the course's edges (foot_edges) and the same for
# each foot's predicted touchdown (landing_edges). Traverse task: progress clipped at 0.9 m/s.
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3}
    progress_clip_m_s: 0.9             # 4.7 m of course in ~6 s; faster earns nothing
    edge_margin_m: 0.04                # a foot centre within 4 cm of an edge is half on nothing
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true
    landing_edges: true            # where each foot will touch down next, relative to the edges
  action_options:
    cpg: {gait: trot, omega_swing_rad_s: 60.0, omega_stance_rad_s: 30.0, d_step_m: 0.07, h_m: 0.24,
          g_c_m: 0.08, coupling_strength: 2.0, x_offset_m: 0.02}
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    cpg_clearance_range_m: [0.04, 0.16]
    cpg_foot_z_offset_m: 0.08
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
replay:
  env:
    initial_joint_noise_rad: 0.02  # the env's standard start states
    action_options: {initial_phase_noise_rad: 0.1}
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
hyperparams:
  policy_kwargs:
    net_arch: {pi: [256, 256], vf: [256, 256]}
    log_std_init: -1.5             # explore around the trot (stride scale 1 +- 0.22)
