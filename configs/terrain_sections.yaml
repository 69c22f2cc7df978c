# models/terrain's swing stage with one curriculum level per kind of section (per_section): the
# gaps, the stairs and the ramps each get harder as soon as the policy crosses them, where the one
# shared level stopped at 0.6-0.8 (20-25 cm gaps, 10-12 cm steps, 20-25 degree ramps), the hardest
# mixed course its weakest skill crosses, so 15 cm steps and 30 cm gaps were never trained on. The
# hard ends lie past the targets (35 cm, 18 cm, 35 degrees) so no skill's frontier sits at the top.
extends: terrain_swing.yaml
curriculum:
  per_section: true
  num_levels: 13
  ranges:
    gap_width: [0.05, 0.35]
    stair_height: [0.02, 0.18]
    slope_deg: [5.0, 35.0]
