# The CPG's per-leg step direction (+-0.5 rad), as a correction on the one the command asks for
# (the steering prior, docs/steering.md), and the exploration noise of its new actions.
env:
  action_options:
    cpg_steering: true
    cpg_steering_prior: true
    cpg_steering_max_rad: 0.5
hyperparams:
  policy_kwargs:
    log_std_init: -1.6                 # the noise of the new step-direction actions (a: 0.2, psi: 0.1 rad)
