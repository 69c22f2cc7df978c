"""Kickstarting: PPO with an auxiliary loss that pulls the actor towards teachers' actions.

Schmitt et al., "Kickstarting Deep Reinforcement Learning" (2018): a student trained by RL on
its own rollouts, with an extra term in its loss that matches the teachers' actions on the
states it visits, weighted by a coefficient that decays so the student can end up better than
its teachers. Here the teachers are run folders with the student's action space (as for
:mod:`utils.distillation`), the teacher of a state is the one for the terrain section under
the trunk (``teacher_lag_m`` behind it, as in DAgger), and the term is the squared distance
between the actor's action mean and the teacher's clipped deterministic action in units of the
policy's own standard deviation, sum_i (mu_i - a_i)^2 / (2 sigma_i^2) with sigma held fixed:
the part of the negative log-likelihood of the teacher's action (kickstarting's cross-entropy)
that moves the mean, and the KL divergence between two Gaussians of that width, so a weight of 1
puts it on the scale of PPO's own policy-gradient term and the anchor does not shrink the
exploration noise. A
fine-tuning of a distilled student keeps what the distillation taught while PPO improves it:
unanchored, PPO fine-tunings of the student here drifted 10-20 points down the success rate in
a million steps (``docs/history/runs.md``).

``training.kickstart`` in a config switches it on (PPO with ``vec: dummy`` only: the labels
need the envs' terrain and trunk position)::

    kickstart:
      teachers: {gaps: models/gaps, stairs: models/stairs, slopes: wip/slopes_teacher}
      weight: 1.0          # coefficient of the anchor term at the start of the run
      decay_steps: 1000000 # env steps over which it falls linearly to 0 (0: constant)
      teacher_lag_m: 0.3

:class:`TeacherLabels` labels every state as it is collected and writes the label into the
rollout buffer beside the observation; :class:`KickstartPPO` is :class:`utils.auxiliary_ppo.AuxiliaryPPO`
(SB3's PPO update with extra terms) with the anchor term added to each minibatch's loss. A saved model is a plain PPO zip.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch as th
from stable_baselines3.common.buffers import RolloutBuffer
from stable_baselines3.common.callbacks import BaseCallback

from utils.auxiliary_ppo import AuxiliaryPPO, mean_kl
from utils.distillation import check_teachers, teacher_key


@dataclass(frozen=True)
class KickstartConfig:
    """The ``training.kickstart`` section.

    teachers: section terrain (``gaps``, ``stairs``, ``slopes``, ``random``, ``flat``) or
        ``default`` -> run folder of the teacher whose actions anchor the actor there.
    weight: coefficient of the anchor term (the mean-only Gaussian KL to the teacher's action,
        see the module docstring) at the run's start; 1 is PPO's own scale.
    decay_steps: env steps of the run (its step count, so a resumed run carries on where it
        stopped) over which the coefficient falls linearly to 0; 0 keeps it constant.
    teacher_lag_m: the teacher is the one of the section at the trunk's x minus this (m).
    """

    teachers: dict
    weight: float = 1.0
    decay_steps: int = 0
    teacher_lag_m: float = 0.0

    def __post_init__(self) -> None:
        check_teachers(self.teachers, self.teacher_lag_m, "kickstart")
        if not (np.isfinite(float(self.weight)) and float(self.weight) >= 0):
            raise ValueError(f"kickstart weight must be a finite number >= 0, got {self.weight}")
        if int(self.decay_steps) < 0:
            raise ValueError(f"kickstart decay_steps must be >= 0, got {self.decay_steps}")

    @classmethod
    def from_dict(cls, section: dict) -> "KickstartConfig":
        if not isinstance(section, dict):
            raise ValueError("training.kickstart must be a mapping")
        known = {"teachers", "weight", "decay_steps", "teacher_lag_m"}
        unknown = set(section) - known
        if unknown:
            raise ValueError(f"unknown kickstart keys {sorted(unknown)}; known: {', '.join(sorted(known))}")
        return cls(**section)

    def weight_at(self, steps_into_run: int) -> float:
        """The anchor coefficient after ``steps_into_run`` env steps of the run."""
        if int(self.decay_steps) == 0:
            return float(self.weight)
        return float(self.weight) * max(0.0, 1.0 - steps_into_run / int(self.decay_steps))


class LabelledSamples(NamedTuple):
    observations: th.Tensor
    actions: th.Tensor
    old_values: th.Tensor
    old_log_prob: th.Tensor
    advantages: th.Tensor
    returns: th.Tensor
    labels: th.Tensor


class LabelledRolloutBuffer(RolloutBuffer):
    """A rollout buffer with a teacher action beside every observation (``labels``)."""

    def reset(self) -> None:
        self.labels = np.zeros((self.buffer_size, self.n_envs, int(np.prod(self.action_space.shape))),
                               dtype=np.float32)
        super().reset()

    def get(self, batch_size=None):
        if not self.generator_ready:
            self.labels = self.swap_and_flatten(self.labels)
        yield from super().get(batch_size)

    def _get_samples(self, batch_inds, env=None) -> LabelledSamples:
        return LabelledSamples(*super()._get_samples(batch_inds, env), self.to_torch(self.labels[batch_inds]))


class KickstartPPO(AuxiliaryPPO):
    """PPO whose loss adds ``anchor_weight`` x the anchor term (module docstring) on every minibatch.

    ``anchor_weight`` is set before each update (by :class:`TeacherLabels`); with 0 the update
    is PPO's own. Saved as a plain PPO model.
    """

    anchor_weight: float = 0.0

    def _setup_model(self) -> None:
        self.rollout_buffer_class = LabelledRolloutBuffer
        super()._setup_model()

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "rollout_buffer_class", "anchor_weight"]

    def anchor_loss(self, obs: th.Tensor, labels: th.Tensor) -> th.Tensor:
        """Batch mean of sum_i (mu_i - label_i)^2 / (2 sigma_i^2), sigma detached."""
        normal = self.policy.get_distribution(obs).distribution
        return mean_kl(normal.mean, labels, normal.stddev)

    def auxiliary_losses(self, batch) -> dict:
        return {"anchor_loss": (float(self.anchor_weight), self.anchor_loss(batch.observations, batch.labels)),
                **super().auxiliary_losses(batch)}

    def record_auxiliary(self) -> None:
        super().record_auxiliary()
        self.logger.record("train/anchor_weight", float(self.anchor_weight))


class TeacherLabels(BaseCallback):
    """Label each collected state with its teacher's action and set the anchor coefficient.

    On every env step the label of the state just acted on goes into the rollout buffer at the
    row the step is about to be stored in, and the envs' new states (reset ones included: the
    vectorised env has already reset them) are labelled for the next step. Teachers see their
    own observation statistics (:class:`utils.evaluation.LoadedPolicy`).
    """

    def __init__(self, config: KickstartConfig, root: Path = Path(".")):
        super().__init__()
        self.config = config
        self.root = Path(root)
        self.current = None
        self.policies = None
        self.teacher_counts = {}

    def load_teachers(self, env) -> None:
        """Load every teacher and check it acts on ``env``'s spaces (RunFolderError naming it)."""
        from utils.evaluation import LoadedPolicy
        from utils.training import RunFolderError, check_run_folder

        self.policies = {}
        for key, run in self.config.teachers.items():
            path = Path(run) if Path(run).is_absolute() else self.root / run
            try:
                self.policies[key] = LoadedPolicy(check_run_folder(path))
                self.policies[key].check_spaces(env)
            except RunFolderError as err:
                raise RunFolderError(f"kickstart teacher {key}: {err}") from None

    def _on_training_start(self) -> None:
        from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

        if not isinstance(self.model, KickstartPPO):
            raise ValueError("training.kickstart needs the KickstartPPO learner (algo: ppo)")
        venv = self.training_env
        if not isinstance(venv, VecNormalize) or not isinstance(venv.venv, DummyVecEnv):
            raise ValueError("training.kickstart needs normalised envs in one process (training.vec: dummy)")
        self.vecnorm, self.envs = venv, [e.unwrapped for e in venv.venv.envs]
        if self.policies is None:
            self.load_teachers(venv.venv.envs[0])
        space = venv.action_space
        self.low, self.high = space.low, space.high
        self.current = self._label(venv.get_original_obs())

    def _label(self, raw_obs: np.ndarray) -> np.ndarray:
        labels = np.empty((len(self.envs), *self.low.shape), dtype=np.float32)
        for i, env in enumerate(self.envs):
            key = teacher_key(self.config.teachers, env.terrain.instance, env.state.base_position[0],
                              self.config.teacher_lag_m)
            self.teacher_counts[key] = self.teacher_counts.get(key, 0) + 1
            labels[i] = np.clip(self.policies[key].act(raw_obs[i]), self.low, self.high)
        return labels

    def _on_rollout_start(self) -> None:
        self.model.anchor_weight = self.config.weight_at(self.model.num_timesteps)

    def _on_step(self) -> bool:
        buffer = self.model.rollout_buffer
        buffer.labels[buffer.pos] = self.current
        self.current = self._label(self.vecnorm.get_original_obs())
        return True
