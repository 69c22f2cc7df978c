kind_rows:
- discrete_obstacles: 9
  flat: 7
  gap: 1
  pyramid_slopes: 3
  pyramid_slopes_pit: 4
  pyramid_stairs: 4
  pyramid_stairs_pit: 0
  rough: 5
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 7
  flat: 3
  gap: 0
  pyramid_slopes: 7
  pyramid_slopes_pit: 5
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 8
  stepping_stones: 0
  wave: 8
- discrete_obstacles: 7
  flat: 7
  gap: 2
  pyramid_slopes: 5
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 1
  rough: 5
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 4
  flat: 9
  gap: 1
  pyramid_slopes: 7
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 5
  rough: 4
  stepping_stones: 0
  wave: 7
steps: 921600
