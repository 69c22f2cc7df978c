# The last stage of recipes/terrain.yaml: PPO on the mixed course with the difficulty held near the
# target course's (0.6: 20 cm gaps, 10 cm steps, 20 degree ramps), from 0.45 to 0.75, instead of
# configs/terrain_mixed.yaml's 0-1 climb. Continuing on that climb sent most envs to difficulty
# 0.7-1.0 and lost 11-14 successes of 80 on the target course (docs/history.md); here the envs
# promote and demote within the band around the target, a little harder than it for a margin.
extends: terrain_mixed.yaml
curriculum: !replace
  parameter: difficulty
  values: [0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75]
  start_level_max: 6
  demote_speed_m_s: 0.4
