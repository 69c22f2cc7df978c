# Robust flat-ground walking (run_sb3.py --config configs/flat_robust.yaml --init-from models/flat_nominal):
# the CPG velocity task of configs/ppo.yaml with domain randomisation and pushes at every
# reset, wider than the conditions the policy must survive (benchmarks/robustness.py).
env:
  randomization:
    enabled: true
    friction_range: [0.25, 1.25]         # ground friction coefficient
    added_mass_kg_range: [0.0, 14.0]     # payload on the trunk (kg); the A1 trunk+legs weigh 12.5 kg
    payload_offset_m_range: [-0.05, 0.05]
    motor_strength_range: [0.75, 1.15]   # scale on every motor torque and its limit
    push_interval_s: 2.0                 # a random horizontal trunk velocity change every 2 s
    push_velocity_m_s: [0.0, 0.7]
training:
  timesteps: 3000000
  eval_freq: 100000
  eval_episodes: 8
replay:
  env:
    randomization: {enabled: false}      # load_sb3.py replays at nominal conditions (--randomization sets them)
