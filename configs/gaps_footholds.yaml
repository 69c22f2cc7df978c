# Gaps with foothold adaptation (env/footholds.py) under the policy: a swinging foot predicted
# within 5 cm of a rim or in a gap moves to the nearer safe side, by at most 15 cm.
extends: gaps_from_stairs.yaml
env:
  action_options:
    foothold_margin_m: 0.05
    foothold_max_shift_m: 0.15
    foothold_min_step_m: 0.08      # a foot less than 8 cm before the keep-out goes across, not short
