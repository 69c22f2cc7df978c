# models/terrain's PPO fine-tuning on the mixed course, anchored to the three specialists
# (utils/kickstart.py): the distilled student keeps the teachers' actions on the states it
# reaches while PPO improves on them; the anchor's weight falls linearly from 1 (PPO's own scale)
# over 3 M env steps. The teachers are the distill stage's, handed over 0.3 m behind the trunk.
extends: terrain_mixed.yaml
training:
  vec: dummy
  kickstart:
    teachers: {gaps: models/gaps, stairs: models/stairs, slopes: wip/slopes_teacher}
    weight: 1.0
    decay_steps: 3000000
    teacher_lag_m: 0.3
