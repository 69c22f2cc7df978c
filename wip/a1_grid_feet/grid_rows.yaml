kind_rows:
- discrete_obstacles: 4
  flat: 6
  gap: 0
  pyramid_slopes: 7
  pyramid_stairs: 4
  rough: 8
  stepping_stones: 0
  wave: 3
- discrete_obstacles: 4
  flat: 9
  gap: 0
  pyramid_slopes: 5
  pyramid_stairs: 5
  rough: 5
  stepping_stones: 0
  wave: 5
- discrete_obstacles: 4
  flat: 9
  gap: 0
  pyramid_slopes: 7
  pyramid_stairs: 5
  rough: 8
  stepping_stones: 1
  wave: 3
- discrete_obstacles: 9
  flat: 6
  gap: 1
  pyramid_slopes: 5
  pyramid_stairs: 2
  rough: 5
  stepping_stones: 1
  wave: 2
- discrete_obstacles: 2
  flat: 4
  gap: 0
  pyramid_slopes: 5
  pyramid_stairs: 5
  rough: 6
  stepping_stones: 0
  wave: 3
- discrete_obstacles: 7
  flat: 6
  gap: 0
  pyramid_slopes: 6
  pyramid_stairs: 4
  rough: 7
  stepping_stones: 1
  wave: 5
- discrete_obstacles: 2
  flat: 5
  gap: 0
  pyramid_slopes: 6
  pyramid_stairs: 2
  rough: 3
  stepping_stones: 0
  wave: 2
- discrete_obstacles: 5
  flat: 8
  gap: 0
  pyramid_slopes: 7
  pyramid_stairs: 4
  rough: 7
  stepping_stones: 0
  wave: 5
steps: 1282048
