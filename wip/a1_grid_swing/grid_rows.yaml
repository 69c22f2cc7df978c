kind_rows:
- discrete_obstacles: 7
  flat: 2
  gap: 2
  pyramid_slopes: 6
  pyramid_stairs: 4
  rough: 7
  stepping_stones: 1
  wave: 6
- discrete_obstacles: 7
  flat: 4
  gap: 2
  pyramid_slopes: 8
  pyramid_stairs: 4
  rough: 9
  stepping_stones: 3
  wave: 5
- discrete_obstacles: 4
  flat: 7
  gap: 1
  pyramid_slopes: 7
  pyramid_stairs: 6
  rough: 7
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 4
  flat: 5
  gap: 2
  pyramid_slopes: 4
  pyramid_stairs: 4
  rough: 4
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 7
  flat: 9
  gap: 0
  pyramid_slopes: 5
  pyramid_stairs: 4
  rough: 9
  stepping_stones: 1
  wave: 5
- discrete_obstacles: 4
  flat: 9
  gap: 0
  pyramid_slopes: 5
  pyramid_stairs: 5
  rough: 9
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 4
  flat: 6
  gap: 1
  pyramid_slopes: 4
  pyramid_stairs: 4
  rough: 8
  stepping_stones: 1
  wave: 5
- discrete_obstacles: 5
  flat: 7
  gap: 0
  pyramid_slopes: 4
  pyramid_stairs: 4
  rough: 2
  stepping_stones: 0
  wave: 5
steps: 2176536
