# Second stage of the robust flat policy (run_sb3.py --config configs/flat_robust_tracking.yaml
# --init-from <a configs/flat_robust.yaml run>): after the wide randomisation the policy
# overshot low commands at nominal conditions (0.63 m/s at a 0.5 command); this stage narrows
# the payload and push ranges to what it must survive and sharpens the tracking kernel.
env:
  task_options:
    tracking_sigma_m2_s2: 0.15           # exp(-err^2 / 0.15): 0.13 m/s of error costs 11 %, was 7 %
  randomization:
    enabled: true
    friction_range: [0.25, 1.25]
    added_mass_kg_range: [0.0, 8.0]
    payload_offset_m_range: [-0.05, 0.05]
    motor_strength_range: [0.8, 1.15]
    push_interval_s: 2.0
    push_velocity_m_s: [0.0, 0.6]
replay:
  env:
    randomization: {enabled: false}      # load_sb3.py replays at nominal conditions (--randomization sets them)
training:
  timesteps: 600000
  eval_freq: 100000
  eval_episodes: 8
