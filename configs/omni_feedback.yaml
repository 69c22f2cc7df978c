# models/omni's third gait: configs/omni_wide.yaml's wide, long-stance trot with Raibert's foot
# placement (env/actions.py cpg_velocity_feedback_s): each stride centre moves 0.1 s x the
# velocity error of the trunk above it (at most 8 cm), so side-steps and turns on the spot stand
# with constant actions where without it they roll over (docs/steering.md). A share of the
# commands on one axis alone, so those corners of the command box are trained.
extends: omni_wide.yaml
env:
  task_options:
    single_axis_share: 0.3
  action_options:
    cpg_velocity_feedback_s: 0.1
    cpg_velocity_feedback_max_m: 0.08
