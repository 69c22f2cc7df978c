kind_rows:
- discrete_obstacles: 4
  flat: 2
  gap: 0
  pyramid_slopes: 6
  pyramid_stairs: 4
  rough: 9
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 5
  flat: 8
  gap: 0
  pyramid_slopes: 5
  pyramid_stairs: 4
  rough: 9
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 8
  flat: 3
  gap: 1
  pyramid_slopes: 6
  pyramid_stairs: 5
  rough: 3
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 6
  flat: 3
  gap: 1
  pyramid_slopes: 6
  pyramid_stairs: 4
  rough: 7
  stepping_stones: 1
  wave: 5
- discrete_obstacles: 6
  flat: 9
  gap: 0
  pyramid_slopes: 7
  pyramid_stairs: 3
  rough: 2
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 4
  flat: 9
  gap: 3
  pyramid_slopes: 6
  pyramid_stairs: 4
  rough: 9
  stepping_stones: 1
  wave: 4
- discrete_obstacles: 8
  flat: 7
  gap: 0
  pyramid_slopes: 4
  pyramid_stairs: 5
  rough: 3
  stepping_stones: 1
  wave: 4
- discrete_obstacles: 4
  flat: 9
  gap: 0
  pyramid_slopes: 8
  pyramid_stairs: 3
  rough: 6
  stepping_stones: 0
  wave: 7
steps: 2036712
