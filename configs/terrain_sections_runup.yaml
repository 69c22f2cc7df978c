# configs/terrain_sections.yaml with the overspeed cost off over the gaps (the run-up on the join
# before them included): at the trot's fixed 6.4 Hz cadence a foot lands 0.12-0.24 m after its
# last footfall at ~1 m/s, and a 30 cm gap needs a 0.34 m step, a ~2 m/s run, which the overspeed
# term (weight 2, (v - 0.9)^2) made cost more than the progress it pays. Elsewhere it still
# applies, so the policy must brake again before the stairs and ramps.
extends: terrain_sections.yaml
env:
  task_options:
    overspeed_free_terrains: [gaps]
