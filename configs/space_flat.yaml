# A small search space for the CPG flat-ground config (tune_sb3.py --space configs/space_flat.yaml):
# dotted paths into the training config, each with its distribution.
hyperparams.learning_rate: {type: float, low: 1.0e-4, high: 1.5e-3, log: true}
hyperparams.n_epochs: {type: int, low: 3, high: 12}
env.action_options.cpg.coupling_strength: {type: float, low: 0.0, high: 8.0}
