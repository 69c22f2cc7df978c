"""Evaluation: rollouts of gaits and policies, replay of run folders into eval.json, and export."""
