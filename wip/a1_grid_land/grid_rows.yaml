kind_rows:
- discrete_obstacles: 9
  flat: 3
  gap: 1
  pyramid_slopes: 7
  pyramid_slopes_pit: 2
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 3
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 8
  flat: 4
  gap: 0
  pyramid_slopes: 1
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 4
  stepping_stones: 1
  wave: 7
- discrete_obstacles: 5
  flat: 6
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 8
  stepping_stones: 0
  wave: 8
- discrete_obstacles: 5
  flat: 9
  gap: 0
  pyramid_slopes: 6
  pyramid_slopes_pit: 4
  pyramid_stairs: 4
  pyramid_stairs_pit: 5
  rough: 5
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 6
  flat: 2
  gap: 1
  pyramid_slopes: 7
  pyramid_slopes_pit: 5
  pyramid_stairs: 4
  pyramid_stairs_pit: 4
  rough: 1
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 5
  flat: 5
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 3
  pyramid_stairs_pit: 4
  rough: 7
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 9
  flat: 6
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 4
  pyramid_stairs_pit: 2
  rough: 2
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 9
  flat: 7
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 3
  pyramid_stairs: 2
  pyramid_stairs_pit: 2
  rough: 9
  stepping_stones: 0
  wave: 2
steps: 2224128
