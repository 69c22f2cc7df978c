# The fixed 4.8 Hz trot the course policies ride (models/stairs, models/gaps, models/terrain): per
# leg the policy sets a stride scale on the trot (cpg_action stride_scale), a +-7 cm stride shift
# (DeepTransition's foot-placement channel), a 4-16 cm swing height and a +-8 cm foot height; its
# network and its exploration around the trot.
env:
  motor_control_mode: CPG
  action_options:
    cpg: {gait: trot, omega_swing_rad_s: 60.0, omega_stance_rad_s: 30.0, d_step_m: 0.07, h_m: 0.24,
          g_c_m: 0.08, coupling_strength: 2.0, x_offset_m: 0.02}
    cpg_action: stride_scale
    cpg_foot_x_offset_m: 0.07
    cpg_clearance_range_m: [0.04, 0.16]
    cpg_foot_z_offset_m: 0.08
hyperparams:
  policy_kwargs:
    net_arch: {pi: [256, 256], vf: [256, 256]}
    log_std_init: -1.5             # explore around the trot (stride scale 1 +- 0.22)
