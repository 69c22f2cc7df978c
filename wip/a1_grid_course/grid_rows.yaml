kind_rows:
- discrete_obstacles: 6
  flat: 9
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 7
  stepping_stones: 1
  wave: 3
- discrete_obstacles: 5
  flat: 7
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 1
  stepping_stones: 0
  wave: 8
- discrete_obstacles: 6
  flat: 7
  gap: 0
  pyramid_slopes: 6
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 7
  stepping_stones: 1
  wave: 4
- discrete_obstacles: 4
  flat: 8
  gap: 1
  pyramid_slopes: 5
  pyramid_slopes_pit: 4
  pyramid_stairs: 5
  pyramid_stairs_pit: 2
  rough: 7
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 5
  flat: 9
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 8
  stepping_stones: 1
  wave: 7
- discrete_obstacles: 5
  flat: 7
  gap: 0
  pyramid_slopes: 3
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 0
  stepping_stones: 0
  wave: 8
steps: 2581816
