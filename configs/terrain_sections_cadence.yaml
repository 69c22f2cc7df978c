# configs/terrain_sections.yaml with the stride-cadence coupling (γ 0.5): the per-section levels
# push the gaps past 25 cm, where the fixed 6.4 Hz trot needs a 1.8-2 m/s run to step across; with
# the cadence slowed as the stride grows, a 30 cm step is a 1.6 m/s one.
extends: terrain_sections.yaml
env:
  action_options:
    cpg_cadence_stride_exponent: 0.5
