kind_rows:
- discrete_obstacles: 2
  flat: 0
  gap: 0
  pyramid_slopes: 5
  pyramid_slopes_pit: 3
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 5
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 1
  flat: 4
  gap: 0
  pyramid_slopes: 1
  pyramid_slopes_pit: 2
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 2
  stepping_stones: 1
  wave: 2
- discrete_obstacles: 0
  flat: 5
  gap: 0
  pyramid_slopes: 3
  pyramid_slopes_pit: 1
  pyramid_stairs: 5
  pyramid_stairs_pit: 4
  rough: 2
  stepping_stones: 1
  wave: 4
- discrete_obstacles: 3
  flat: 4
  gap: 1
  pyramid_slopes: 6
  pyramid_slopes_pit: 2
  pyramid_stairs: 1
  pyramid_stairs_pit: 3
  rough: 4
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 0
  flat: 4
  gap: 0
  pyramid_slopes: 3
  pyramid_slopes_pit: 3
  pyramid_stairs: 5
  pyramid_stairs_pit: 2
  rough: 7
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 5
  flat: 4
  gap: 1
  pyramid_slopes: 7
  pyramid_slopes_pit: 3
  pyramid_stairs: 3
  pyramid_stairs_pit: 3
  rough: 2
  stepping_stones: 0
  wave: 1
- discrete_obstacles: 2
  flat: 6
  gap: 1
  pyramid_slopes: 2
  pyramid_slopes_pit: 0
  pyramid_stairs: 4
  pyramid_stairs_pit: 3
  rough: 7
  stepping_stones: 0
  wave: 3
- discrete_obstacles: 3
  flat: 2
  gap: 0
  pyramid_slopes: 5
  pyramid_slopes_pit: 5
  pyramid_stairs: 6
  pyramid_stairs_pit: 3
  rough: 1
  stepping_stones: 0
  wave: 4
steps: 689904
