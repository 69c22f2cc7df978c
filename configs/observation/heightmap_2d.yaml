# The ground as a robot could sense it: an 11 x 7 heightmap every 0.15 m, from 0.6 m behind the
# trunk to 0.9 m ahead and 0.45 m to each side in its yaw frame, with noise (noise_std, in units
# of each input's own scale) and heights clipped at 1 m.
env:
  observation: heightmap
  observation_options:
    noise_std: 0.5
    grid_x_m: [-0.6, -0.45, -0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9]
    grid_y_m: [-0.45, -0.3, -0.15, -0.0, 0.15, 0.3, 0.45]
    heightmap_clip_m: 1.0
