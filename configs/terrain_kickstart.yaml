# models/terrain's PPO fine-tuning on the mixed course, anchored to the three specialists
# (utils/kickstart.py): the distilled student keeps the teachers' actions on the states it
# reaches while PPO improves on them, at a constant weight of 0.1: on this course the anchor term
# is ~20 (KL units) on the student's states, so a weight of 1 outweighs PPO's own gradient many
# times (it moved the policy ~0.8 nats per update against ~0.15 for unanchored PPO) and makes the
# fine-tuning DAgger again. The teachers are the distill stage's, handed over 0.3 m behind the trunk.
extends: terrain_mixed.yaml
training:
  vec: dummy
  kickstart:
    teachers: {gaps: models/gaps, stairs: models/stairs, slopes: wip/slopes_teacher}
    weight: 0.1
    decay_steps: 0
    teacher_lag_m: 0.3
