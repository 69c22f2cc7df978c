kind_rows:
- discrete_obstacles: 7
  flat: 5
  gap: 0
  pyramid_slopes: 2
  pyramid_slopes_pit: 6
  pyramid_stairs: 4
  pyramid_stairs_pit: 2
  rough: 4
  stepping_stones: 0
  wave: 8
- discrete_obstacles: 6
  flat: 5
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 4
  pyramid_stairs: 4
  pyramid_stairs_pit: 4
  rough: 6
  stepping_stones: 1
  wave: 6
- discrete_obstacles: 5
  flat: 3
  gap: 2
  pyramid_slopes: 3
  pyramid_slopes_pit: 5
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 6
  stepping_stones: 1
  wave: 7
- discrete_obstacles: 9
  flat: 7
  gap: 2
  pyramid_slopes: 9
  pyramid_slopes_pit: 4
  pyramid_stairs: 3
  pyramid_stairs_pit: 4
  rough: 7
  stepping_stones: 0
  wave: 9
steps: 3001152
