kind_rows:
- discrete_obstacles: 5
  flat: 8
  gap: 2
  pyramid_slopes: 8
  pyramid_slopes_pit: 6
  pyramid_stairs: 6
  pyramid_stairs_pit: 3
  rough: 7
  stepping_stones: 0
  wave: 3
- discrete_obstacles: 4
  flat: 4
  gap: 0
  pyramid_slopes: 7
  pyramid_slopes_pit: 3
  pyramid_stairs: 4
  pyramid_stairs_pit: 2
  rough: 8
  stepping_stones: 1
  wave: 9
- discrete_obstacles: 7
  flat: 5
  gap: 0
  pyramid_slopes: 6
  pyramid_slopes_pit: 6
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 9
  stepping_stones: 2
  wave: 6
- discrete_obstacles: 4
  flat: 8
  gap: 1
  pyramid_slopes: 4
  pyramid_slopes_pit: 5
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 5
  stepping_stones: 1
  wave: 9
- discrete_obstacles: 3
  flat: 7
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 6
  pyramid_stairs: 4
  pyramid_stairs_pit: 4
  rough: 7
  stepping_stones: 1
  wave: 7
- discrete_obstacles: 5
  flat: 7
  gap: 1
  pyramid_slopes: 3
  pyramid_slopes_pit: 4
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 7
  stepping_stones: 1
  wave: 9
steps: 2150400
