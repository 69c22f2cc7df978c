# Stairs fine-tuning: speed above the 0.9 m/s clip costs (v - 0.9)^2 at weight 0.5 (the trot ran
# down the flight at 1.3-1.9 m/s and rolled over at its foot), and a small entropy bonus with
# the action noise of a --reset-log-std at sigma 0.15, so the fine-tuned policy keeps exploring.
extends: stairs_trot.yaml
env:
  task_options:
    weights: {overspeed: 0.5}
hyperparams:
  policy_kwargs:
    log_std_init: -1.9             # sigma 0.15 (used by --reset-log-std)
  ent_coef: 0.002
