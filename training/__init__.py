"""Training: the trainer, its callbacks, PPO with auxiliary terms, warm starts, recipes, checkpoint
selection, distillation and hyperparameter studies."""
