# models/omni's tenth stage (recipes/omni.yaml): configs/omni_slow_symmetry.yaml with the
# planar-velocity kernel twice as narrow (0.1 -> 0.05 (m/s)^2). The ninth stage walks 0.7-1.0 m/s
# 10-17 % too fast (0.93 m/s at 0.8 while turning), which at sigma 0.1 still earns
# exp(-0.13^2/0.1) = 0.84 of the tracking reward; at 0.05 it earns 0.71. Its yaw overshoot on the
# walking turns peaks in the same band (0.27 rad/s at (0.8, 0, 0.6), 0.09 at 0.6 and 1.2 m/s;
# seeds 6400-6401), where the speed is too high. The yaw kernel stays: at that error its slope
# is already near its steepest (e = sqrt(sigma/2) = 0.22 rad/s).
extends: omni_slow_symmetry.yaml
env:
  task_options:
    tracking_sigma_m2_s2: 0.05
