kind_rows:
- discrete_obstacles: 6
  flat: 4
  gap: 2
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 6
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 6
  flat: 7
  gap: 0
  pyramid_slopes: 9
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 1
  stepping_stones: 1
  wave: 9
- discrete_obstacles: 8
  flat: 9
  gap: 0
  pyramid_slopes: 4
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 8
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 5
  flat: 5
  gap: 1
  pyramid_slopes: 4
  pyramid_slopes_pit: 5
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 8
  stepping_stones: 1
  wave: 9
- discrete_obstacles: 4
  flat: 2
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 6
  pyramid_stairs: 3
  pyramid_stairs_pit: 2
  rough: 3
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 8
  flat: 9
  gap: 0
  pyramid_slopes: 6
  pyramid_slopes_pit: 4
  pyramid_stairs: 4
  pyramid_stairs_pit: 5
  rough: 1
  stepping_stones: 2
  wave: 9
steps: 3001656
