# A tenth stage for models/omni, in training (wip/README.md): configs/omni_slow_symmetry.yaml with
# the slow-stride threshold at 0.65 m/s instead of 0.8. The ninth stage backs up at 0.5 m/s 0.24
# m/s slow (its prior shortens those strides to 0.5/0.8); replayed at 0.65 with no training it
# backs up within 0.04, turns on the spot within 0.02 rad/s and walks straight at 0.5 m/s 0.12 m/s
# fast (seed 6300), which the training has to take down.
extends: omni_slow_symmetry.yaml
env:
  action_options:
    cpg_steering_slow_m_s: 0.65
