# The terrain grid (docs/terrain.md): rows of rising difficulty, one kind of tile per column, 8 m
# tiles inside an 8 m border; each env moves up or down a row by how far it walked.
env:
  terrain: grid
  terrain_options:
    rows: 10
    tile_size_m: 8.0
    border_m: 8.0
    curriculum: true
