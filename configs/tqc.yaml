# TQC defaults (run_sb3.py --algo tqc; sb3-contrib): SAC with distributional critics whose top
# quantiles are dropped against overestimation (Kuznetsov et al., ICML 2020).
extends: sac.yaml
algo: tqc
hyperparams:
  top_quantiles_to_drop_per_net: 2
  policy_kwargs:
    net_arch: [256, 256]
    n_critics: 2
    n_quantiles: 25
