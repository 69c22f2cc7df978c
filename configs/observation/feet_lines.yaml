# A course policy's view of the ground: a 13 x 3 heightmap from 0.3 m behind to 0.9 m ahead on the
# feet's lines, the x-distance from each foot to the course's edges (foot_edges) and the same for
# each foot's predicted touchdown (landing_edges).
env:
  observation: heightmap
  observation_options:
    grid_x_m: [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    grid_y_m: [-0.13, 0.0, 0.13]
    foot_edges: true
    landing_edges: true
