kind_rows:
- discrete_obstacles: 7
  flat: 3
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 4
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 7
  stepping_stones: 0
  wave: 8
- discrete_obstacles: 8
  flat: 8
  gap: 0
  pyramid_slopes: 9
  pyramid_slopes_pit: 3
  pyramid_stairs: 4
  pyramid_stairs_pit: 4
  rough: 4
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 5
  flat: 3
  gap: 0
  pyramid_slopes: 7
  pyramid_slopes_pit: 8
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 8
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 7
  flat: 3
  gap: 0
  pyramid_slopes: 7
  pyramid_slopes_pit: 4
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 9
  stepping_stones: 0
  wave: 9
steps: 1949696
