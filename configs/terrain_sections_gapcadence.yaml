# configs/terrain_sections_runup.yaml with the trot at 0.6 of its cadence over the gaps (the run-up
# on the join before them included): a foot's step is its stance sweep over the duty factor at any
# cadence, but the trunk must cover that sweep within one stance. At 6.4 Hz the 0.34 m step a 30 cm
# gap needs is a 2.7 m/s sweep (models/terrain tops out at 1.5-1.7 m/s over gaps and lands its feet
# 0.12-0.24 m apart); at 3.8 Hz it is 1.6 m/s. Without the overspeed cost there, the run it takes
# costs nothing; the ramps and stairs keep the 6.4 Hz trot and the cost.
extends: terrain_sections_runup.yaml
env:
  action_options:
    cpg_terrain_cadence: {gaps: 0.6}
