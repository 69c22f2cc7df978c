kind_rows:
- discrete_obstacles: 2
  flat: 0
  gap: 1
  pyramid_slopes: 5
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 5
  stepping_stones: 1
  wave: 5
- discrete_obstacles: 2
  flat: 4
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 2
  pyramid_stairs: 4
  pyramid_stairs_pit: 1
  rough: 2
  stepping_stones: 1
  wave: 1
- discrete_obstacles: 1
  flat: 4
  gap: 0
  pyramid_slopes: 3
  pyramid_slopes_pit: 1
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 0
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 3
  flat: 2
  gap: 0
  pyramid_slopes: 4
  pyramid_slopes_pit: 2
  pyramid_stairs: 1
  pyramid_stairs_pit: 3
  rough: 3
  stepping_stones: 1
  wave: 3
- discrete_obstacles: 0
  flat: 3
  gap: 0
  pyramid_slopes: 3
  pyramid_slopes_pit: 3
  pyramid_stairs: 3
  pyramid_stairs_pit: 2
  rough: 5
  stepping_stones: 1
  wave: 3
- discrete_obstacles: 4
  flat: 3
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 2
  pyramid_stairs: 3
  pyramid_stairs_pit: 4
  rough: 2
  stepping_stones: 0
  wave: 1
- discrete_obstacles: 1
  flat: 5
  gap: 2
  pyramid_slopes: 2
  pyramid_slopes_pit: 0
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 7
  stepping_stones: 0
  wave: 3
- discrete_obstacles: 4
  flat: 1
  gap: 0
  pyramid_slopes: 5
  pyramid_slopes_pit: 4
  pyramid_stairs: 5
  pyramid_stairs_pit: 2
  rough: 1
  stepping_stones: 0
  wave: 3
steps: 475136
