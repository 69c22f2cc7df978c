# Stairs, fine-tuning stage that slows the approach (run_sb3.py --config configs/stairs_calm.yaml --init-from RUN):
# configs/stairs_steer.yaml with the overspeed weight 0.5 -> 2.0. The stairs_steer policy still
# trots at 1.3-1.7 m/s into the first riser (progress is paid only up to 0.9 m/s) and most of
# its falls start with the bounce off that riser. configs/stairs_steer.yaml:
# Stairs, fine-tuning stage with the heading assist (run_sb3.py --config configs/stairs_steer.yaml --init-from RUN):
# configs/stairs_brake.yaml plus heading_assist_gain_per_rad 1.0 (the env steers the trot back
# to the course line by left/right stride scales; the policy yawed 0.5-0.9 rad on the way down
# and rolled, or walked off the side). configs/stairs_brake.yaml:
# configs/stairs_trot.yaml plus the overspeed penalty (speed above the 0.9 m/s clip costs
# (v - 0.9)^2 at weight 0.5: the trot ran down the flight at 1.3-1.9 m/s and rolled over at
# its foot) and a small entropy bonus (0.002) with the action noise of a --reset-log-std
# at sigma 0.15, so the fine-tuned policy keeps exploring.
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3,
              overspeed: 2.0}
    progress_clip_m_s: 0.9             # 4.7 m of course in ~6 s; faster earns nothing
    edge_margin_m: 0.04
  terrain: stairs
  terrain_options:
    num_stairs: 4                  # 4 up, a landing, 4 down
    stair_depth: [0.22, 0.35]      # tread (m), sampled per episode
    stair_height: [0.04, 0.12]     # periodic evaluation during training (the curriculum sets training heights)
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true
    landing_edges: true            # where each foot will touch down next, relative to the nosings
  action_options:
    cpg: {gait: trot, omega_swing_rad_s: 60.0, omega_stance_rad_s: 30.0, d_step_m: 0.07, h_m: 0.24,
          g_c_m: 0.08, coupling_strength: 2.0, x_offset_m: 0.02}
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    cpg_clearance_range_m: [0.04, 0.16]
    cpg_foot_z_offset_m: 0.08
    heading_assist_gain_per_rad: 1.0
    initial_phase_noise_rad: 0.3
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: stair_height
  low: 0.02
  high: 0.20
  num_levels: 10                   # 0.02, 0.04, ..., 0.20 m
  demote_speed_m_s: 0.4
replay:
  env:
    initial_joint_noise_rad: 0.02
    action_options: {initial_phase_noise_rad: 0.1}
    terrain_options: {stair_height: 0.10, stair_depth: 0.30}
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
hyperparams:
  policy_kwargs:
    net_arch: {pi: [256, 256], vf: [256, 256]}
    log_std_init: -1.9             # sigma 0.15 (used by --reset-log-std)
  ent_coef: 0.002
