# models/omni's second stage (recipes/omni.yaml): configs/omni.yaml with the feet 6 cm wider apart
# and each leg 70 % of its cycle on the ground. With omni.yaml's even split (the CPG-RL modulate
# action drives swing and stance at one speed) and feet under the hips, constant actions rolled
# the trunk over in every side-step and backwards case tried; here most of those same constant
# actions walk (docs/steering.md: 9/9 backwards, 6/9 and 4/9 sideways, 7/9 turning on the spot,
# 9/9 forward), so the policy starts its side-steps from a gait that stands.
extends: omni.yaml
env:
  action_options:
    cpg: {coupling_strength: 4.0, y_offset_m: 0.06}   # feet 6 cm further out than the hips' line
    cpg_duty_factor: 0.7                              # stance 70 % of the cycle (the hand-tuned trot: 0.69)
training:
  timesteps: 1750000
