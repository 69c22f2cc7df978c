# models/omni's sixth stage (recipes/omni.yaml): configs/omni_mirror.yaml with tracking kernels
# 2.5 times narrower. With legged_gym's sigma of 0.25 (m/s)^2 and (rad/s)^2 the fifth stage side-
# steps at 0.45 m/s about 0.26 m/s too slowly, which still earns exp(-0.26^2/0.25) = 0.76 of the
# tracking reward; constant actions of its gait side-step at 0.58-0.68 m/s
# (benchmarks/steering_probe.py), so the speed is there and the reward does not ask for it. With
# sigma = 0.1 that error earns 0.51 and a 0.15 m/s one 0.80.
extends: omni_mirror.yaml
env:
  task_options:
    tracking_sigma_m2_s2: 0.1
    tracking_yaw_sigma_rad2_s2: 0.1
