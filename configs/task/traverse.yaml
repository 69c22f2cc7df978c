# Crossing a course (the traverse task): forward progress clipped at 0.9 m/s (4.7 m of course in
# ~6 s; faster earns nothing), the heading held along the course, a foot centre within 4 cm of an
# edge penalised as half on nothing; evaluated by success (the finish reached without a fall).
env:
  task: traverse
  task_options:
    weights: {progress_clipped: 1.0, alive: 0.05, energy: 0.004, orientation: 0.5, yaw_rate: 0.05,
              lateral_velocity: 0.5, heading: 1.0, foot_edge: 0.3}
    progress_clip_m_s: 0.9
    edge_margin_m: 0.04
training:
  timesteps: 6000000
  eval_freq: 100000
  eval_episodes: 8
  eval_metric: success
