# Gap crossing (run_sb3.py --config configs/gaps.yaml --init-from models/slopes): merged over
# configs/ppo.yaml.
# CPG actions with a per-leg foot-placement channel, a heightmap concentrated along the
# feet's lines, each foot's distance to the rims ahead and behind, the traverse task, and a
# legged_gym-style curriculum over the gap width.
algo: ppo
env:
  motor_control_mode: CPG
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3}
    # the traverse terms with the progress clipped, the heading held along the course, and
    # footholds on a gap's rim penalised (per foot and control step in contact):
    progress_clip_m_s: 1.0             # speed beyond 1 m/s earns nothing (steady gait over gaps)
    edge_margin_m: 0.04                # a foot centre within 4 cm of a rim is half over the gap
  terrain: gaps
  terrain_options:
    num_gaps: 4
    gap_width: [0.1, 0.3]          # periodic evaluation during training (the curriculum sets training widths)
    gap_spacing: [0.3, 0.8]        # platform length between gaps (m), sampled per episode
  observation: heightmap
  observation_options:
    # models/slopes' heightmap (13 x 3, 0.3 m behind to 0.9 m ahead on the feet's lines), so a
    # run can start from that policy (--init-from models/slopes); the rims' exact distances
    # come from foot_edges, appended after it
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true               # per foot, the exact distances to the rims ahead and behind
  action_options:
    cpg: {coupling_strength: 4.0}
    initial_phase_noise_rad: 0.3
    cpg_foot_x_offset_m: 0.07      # per-leg stride-centre shift +-7 cm (DeepTransition)
  initial_joint_noise_rad: 0.05
curriculum:
  parameter: gap_width
  low: 0.05
  high: 0.40
  num_levels: 8                    # 0.05, 0.10, ..., 0.40 m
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
