"""PPO with auxiliary loss terms, and the mirror-symmetry term.

:class:`AuxiliaryPPO` is SB3's PPO update (clipped surrogate, value loss, entropy bonus, KL
early stop) with named extra terms added to every minibatch's loss, each with its weight
(:meth:`AuxiliaryPPO.auxiliary_losses`). A saved model is a plain PPO zip.

The one term it has itself is **mirror symmetry** (``training.symmetry: {weight: w}``): the
squared distance between the actor's action mean on the mirrored state and the mirror of its
action mean on the state, sum_i (mu(M_o s)_i - (M_a mu(s))_i)^2 / (2 sigma_i^2) with sigma
detached, averaged over the minibatch (Yu, Turk & Liu, SIGGRAPH 2018). The maps M_o and M_a are
:mod:`env.symmetry`'s signed permutations of raw observations; the policy sees observations
normalised by VecNormalize, so the mirrored input is normalise(M_o · unnormalise(obs)) with the
statistics of the moment. In the units of PPO's own policy term (a KL between Gaussians of the
policy's width), so a weight of 1 is on PPO's scale. Why: a policy trained by RL on a symmetric
robot need not be symmetric, and ours was not (it turned left while walking and over-turned to
the right, ``docs/steering.md``); the term makes every rollout teach both sides.

``states: straight`` restricts the term to states whose planar command is straight (vy = ω = 0).
Under the env's ``mirror_right_commands`` the policy acts only on the left half of the command
space and the right half is its mirror by construction; the straight commands are the seam, their
own mirror images, where nothing but this term ties the policy to its mirror (walking straight it
can turn to one side, and a mirror share of straight episodes does not change that: the mirror
world is the same problem). A policy symmetric there has no side to drift to.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch as th
import torch.nn.functional as F
from stable_baselines3 import PPO
from stable_baselines3.common.utils import explained_variance


@dataclass(frozen=True)
class SymmetryConfig:
    """The ``training.symmetry`` section: ``weight`` of the mirror term (1 = PPO's own scale) and
    the ``states`` it is on: ``all``, or ``straight`` (those whose planar command has vy = ω = 0)."""

    weight: float = 1.0
    states: str = "all"

    def __post_init__(self) -> None:
        if not (np.isfinite(float(self.weight)) and float(self.weight) > 0):
            raise ValueError(f"symmetry weight must be a finite number > 0, got {self.weight}")
        if self.states not in ("all", "straight"):
            raise ValueError(f"symmetry states must be 'all' or 'straight', got {self.states!r}")

    @classmethod
    def from_dict(cls, section) -> "SymmetryConfig":
        if not isinstance(section, dict):
            raise ValueError("training.symmetry must be a mapping, e.g. {weight: 1.0}")
        unknown = set(section) - {"weight", "states"}
        if unknown:
            raise ValueError(f"unknown symmetry keys {sorted(unknown)}; known: states, weight")
        return cls(**section)


def mean_kl(mean: th.Tensor, target: th.Tensor, std: th.Tensor) -> th.Tensor:
    """Batch mean of sum_i (mean_i - target_i)^2 / (2 std_i^2) with std detached: the KL between
    two Gaussians of the policy's width, the unit of every auxiliary term here."""
    return (((mean - target) / std.detach()) ** 2).sum(dim=-1).mean() / 2


class AuxiliaryPPO(PPO):
    """PPO whose minibatch loss adds ``weight x term`` for each of :meth:`auxiliary_losses`."""

    symmetry_weight: float = 0.0
    _mirrors = None
    _straight_index = None

    #: |vy|, |ω| of a raw command below this (m/s, rad/s) count as zero after the normalisation's round trip
    STRAIGHT_TOLERANCE = 1e-3

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "symmetry_weight", "_mirrors", "_straight_index"]

    def set_symmetry(self, observation_mirror, action_mirror, weight: float, straight_index=None) -> None:
        """Switch the mirror term on: the raw-observation and action maps (``env.symmetry``) and its
        weight; ``straight_index`` (the observation indices of the command's vy and ω) limits it
        to states whose command is straight."""
        if observation_mirror.size != int(np.prod(self.observation_space.shape)) or \
                action_mirror.size != int(np.prod(self.action_space.shape)):
            raise ValueError(f"the mirror maps ({observation_mirror.size} observations, {action_mirror.size} actions) "
                             f"do not fit the model's spaces {self.observation_space.shape}, {self.action_space.shape}")
        self._mirrors = tuple(th.as_tensor(v, dtype=dtype, device=self.device)
                              for p in (observation_mirror, action_mirror)
                              for v, dtype in ((p.index, th.long), (p.sign, th.float32)))
        self.symmetry_weight = float(weight)
        self._straight_index = None if straight_index is None else th.as_tensor(list(straight_index), dtype=th.long)

    def _statistics(self, obs: th.Tensor):
        """(mean, std, clip) of the current VecNormalize observation statistics, or None without them."""
        vecnorm = self.get_vec_normalize_env()
        if vecnorm is None or not vecnorm.norm_obs:
            return None
        mean = th.as_tensor(vecnorm.obs_rms.mean, dtype=th.float32, device=obs.device)
        std = th.sqrt(th.as_tensor(vecnorm.obs_rms.var, dtype=th.float32, device=obs.device) + vecnorm.epsilon)
        return mean, std, vecnorm.clip_obs

    def _raw(self, obs: th.Tensor) -> th.Tensor:
        """The observations in raw units under the current VecNormalize statistics."""
        stats = self._statistics(obs)
        return obs if stats is None else obs * stats[1] + stats[0]

    def straight_mask(self, obs: th.Tensor) -> th.Tensor:
        """Which observations (normalised) show a straight command: |vy| and |ω| under the tolerance."""
        command = self._raw(obs)[..., self._straight_index.to(obs.device)]
        return (command.abs() < self.STRAIGHT_TOLERANCE).all(dim=-1)

    def mirror_observations(self, obs: th.Tensor) -> th.Tensor:
        """The normalised observations of the mirrored states, under the current VecNormalize statistics."""
        o_index, o_sign, _, _ = self._mirrors
        stats = self._statistics(obs)
        if stats is None:
            return obs[..., o_index] * o_sign
        mean, std, clip = stats
        mirrored = (obs * std + mean)[..., o_index] * o_sign
        return th.clamp((mirrored - mean) / std, -clip, clip)

    def symmetry_loss(self, obs: th.Tensor) -> th.Tensor:
        """Batch mean of sum_i (mu(M_o s)_i - (M_a mu(s))_i)^2 / (2 sigma_i^2), sigma detached
        (with ``states: straight``, over the straight-command states of the batch; 0 without any)."""
        _, _, a_index, a_sign = self._mirrors
        if self._straight_index is not None:
            keep = self.straight_mask(obs)
            if not bool(keep.any()):
                return obs.new_zeros(())
            obs = obs[keep]
        normal = self.policy.get_distribution(obs).distribution
        mirrored = self.policy.get_distribution(self.mirror_observations(obs)).distribution
        return mean_kl(mirrored.mean, normal.mean[..., a_index] * a_sign, mirrored.stddev)

    def auxiliary_losses(self, batch) -> dict[str, tuple[float, th.Tensor]]:
        """Name -> (weight, term) of the extra terms on one minibatch."""
        if self._mirrors is None:
            return {}
        return {"symmetry_loss": (self.symmetry_weight, self.symmetry_loss(batch.observations))}

    def record_auxiliary(self) -> None:
        """Log what the terms' weights were for this update."""
        if self._mirrors is not None:
            self.logger.record("train/symmetry_weight", self.symmetry_weight)

    def train(self) -> None:
        """SB3's PPO update plus the auxiliary terms."""
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)
        clip_range = self.clip_range(self._current_progress_remaining)
        clip_range_vf = None if self.clip_range_vf is None else self.clip_range_vf(self._current_progress_remaining)
        logs = {"entropy_loss": [], "policy_gradient_loss": [], "value_loss": [], "clip_fraction": []}
        approx_kl_divs = []
        loss = th.zeros(())
        for _ in range(self.n_epochs):
            approx_kl_divs = []
            stop = False
            for batch in self.rollout_buffer.get(self.batch_size):
                values, log_prob, entropy = self.policy.evaluate_actions(batch.observations, batch.actions)
                values = values.flatten()
                advantages = batch.advantages
                if self.normalize_advantage and len(advantages) > 1:
                    advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
                ratio = th.exp(log_prob - batch.old_log_prob)
                policy_loss = -th.min(advantages * ratio,
                                      advantages * th.clamp(ratio, 1 - clip_range, 1 + clip_range)).mean()
                values_pred = values if clip_range_vf is None else \
                    batch.old_values + th.clamp(values - batch.old_values, -clip_range_vf, clip_range_vf)
                value_loss = F.mse_loss(batch.returns, values_pred)
                entropy_loss = th.mean(log_prob) if entropy is None else -th.mean(entropy)
                loss = policy_loss + self.ent_coef * entropy_loss + self.vf_coef * value_loss
                for name, (weight, term) in self.auxiliary_losses(batch).items():
                    loss = loss + weight * term
                    logs.setdefault(name, []).append(term.item())
                for key, value in (("policy_gradient_loss", policy_loss), ("value_loss", value_loss),
                                   ("entropy_loss", entropy_loss)):
                    logs[key].append(value.item())
                logs["clip_fraction"].append(th.mean((th.abs(ratio - 1) > clip_range).float()).item())
                with th.no_grad():
                    log_ratio = log_prob - batch.old_log_prob
                    approx_kl = th.mean((th.exp(log_ratio) - 1) - log_ratio).item()
                approx_kl_divs.append(approx_kl)
                if self.target_kl is not None and approx_kl > 1.5 * self.target_kl:
                    stop = True
                    break
                self.policy.optimizer.zero_grad()
                loss.backward()
                th.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
                self.policy.optimizer.step()
            self._n_updates += 1
            if stop:
                break
        for key, values in logs.items():
            self.logger.record(f"train/{key}", float(np.mean(values)) if values else float("nan"))
        self.record_auxiliary()
        self.logger.record("train/approx_kl", float(np.mean(approx_kl_divs)) if approx_kl_divs else float("nan"))
        self.logger.record("train/loss", loss.item())
        self.logger.record("train/explained_variance",
                           explained_variance(self.rollout_buffer.values.flatten(), self.rollout_buffer.returns.flatten()))
        if hasattr(self.policy, "log_std"):
            self.logger.record("train/std", th.exp(self.policy.log_std).mean().item())
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/clip_range", clip_range)
