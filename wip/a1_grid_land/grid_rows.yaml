kind_rows:
- discrete_obstacles: 1
  flat: 6
  gap: 0
  pyramid_slopes: 5
  pyramid_slopes_pit: 2
  pyramid_stairs: 3
  pyramid_stairs_pit: 1
  rough: 5
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 7
  flat: 8
  gap: 0
  pyramid_slopes: 5
  pyramid_slopes_pit: 4
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 7
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 5
  flat: 5
  gap: 2
  pyramid_slopes: 7
  pyramid_slopes_pit: 3
  pyramid_stairs: 3
  pyramid_stairs_pit: 4
  rough: 9
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 9
  flat: 9
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 4
  stepping_stones: 1
  wave: 6
- discrete_obstacles: 7
  flat: 5
  gap: 0
  pyramid_slopes: 7
  pyramid_slopes_pit: 6
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 4
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 7
  flat: 7
  gap: 1
  pyramid_slopes: 6
  pyramid_slopes_pit: 5
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 2
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 3
  flat: 9
  gap: 2
  pyramid_slopes: 8
  pyramid_slopes_pit: 2
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 3
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 4
  flat: 9
  gap: 0
  pyramid_slopes: 8
  pyramid_slopes_pit: 5
  pyramid_stairs: 4
  pyramid_stairs_pit: 2
  rough: 1
  stepping_stones: 0
  wave: 3
steps: 3003584
