kind_rows:
- discrete_obstacles: 2
  flat: 3
  gap: 0
  pyramid_slopes: 5
  pyramid_slopes_pit: 3
  pyramid_stairs: 4
  pyramid_stairs_pit: 1
  rough: 6
  stepping_stones: 2
  wave: 6
- discrete_obstacles: 5
  flat: 5
  gap: 0
  pyramid_slopes: 7
  pyramid_slopes_pit: 3
  pyramid_stairs: 4
  pyramid_stairs_pit: 1
  rough: 5
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 7
  flat: 8
  gap: 1
  pyramid_slopes: 7
  pyramid_slopes_pit: 2
  pyramid_stairs: 5
  pyramid_stairs_pit: 1
  rough: 0
  stepping_stones: 0
  wave: 6
- discrete_obstacles: 6
  flat: 6
  gap: 2
  pyramid_slopes: 9
  pyramid_slopes_pit: 2
  pyramid_stairs: 5
  pyramid_stairs_pit: 2
  rough: 6
  stepping_stones: 0
  wave: 9
- discrete_obstacles: 6
  flat: 5
  gap: 1
  pyramid_slopes: 7
  pyramid_slopes_pit: 2
  pyramid_stairs: 5
  pyramid_stairs_pit: 3
  rough: 8
  stepping_stones: 0
  wave: 4
- discrete_obstacles: 6
  flat: 8
  gap: 1
  pyramid_slopes: 2
  pyramid_slopes_pit: 2
  pyramid_stairs: 5
  pyramid_stairs_pit: 1
  rough: 1
  stepping_stones: 0
  wave: 8
- discrete_obstacles: 6
  flat: 5
  gap: 1
  pyramid_slopes: 8
  pyramid_slopes_pit: 3
  pyramid_stairs: 6
  pyramid_stairs_pit: 2
  rough: 9
  stepping_stones: 0
  wave: 7
- discrete_obstacles: 7
  flat: 6
  gap: 1
  pyramid_slopes: 9
  pyramid_slopes_pit: 2
  pyramid_stairs: 4
  pyramid_stairs_pit: 1
  rough: 5
  stepping_stones: 0
  wave: 6
steps: 5046280
