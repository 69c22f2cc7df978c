"""The deterministic actor of an SB3 model as a torch module: what replay acts with and what the
ONNX export traces (:mod:`evaluation.export`)."""

from __future__ import annotations

import torch


def actor_module(model):
    """(torch module: normalised observation -> pre-squash action, squashed) of an SB3 model."""
    policy = model.policy
    if hasattr(policy, "action_net"):  # on-policy actor-critic (PPO)
        if getattr(policy, "use_sde", False):
            raise ValueError("policies with state-dependent exploration (use_sde) are not exported")

        class Mean(torch.nn.Module):
            def __init__(self):
                super().__init__()
                self.features = policy.pi_features_extractor if hasattr(policy, "pi_features_extractor") else \
                    policy.features_extractor
                self.latent = policy.mlp_extractor.policy_net
                self.head = policy.action_net

            def forward(self, obs):
                return self.head(self.latent(self.features(obs)))

        return Mean(), False
    actor = getattr(policy, "actor", None)
    if actor is None or not hasattr(actor, "mu"):
        raise ValueError(f"cannot export a {type(policy).__name__}: no actor with a mean head")
    if getattr(actor, "use_sde", False):
        raise ValueError("policies with state-dependent exploration (use_sde) are not exported")

    class SquashedMean(torch.nn.Module):
        def __init__(self):
            super().__init__()
            self.features = actor.features_extractor
            self.latent = actor.latent_pi
            self.head = actor.mu

        def forward(self, obs):
            return torch.tanh(self.head(self.latent(self.features(obs))))

    return SquashedMean(), True
