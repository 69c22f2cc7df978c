"""The periodic evaluation's episodes on worker processes (``training.eval_workers``).

A training's evaluation plays its episodes in the main process while the training's own
workers wait: on the grid, eight 20 s episodes every 100 k steps are about an eighth of the
wall time, on one core of two. Here each of ``workers`` processes keeps its own evaluation env
(built once, from the same factory) and plays its share of the seeds (``seeds[w::workers]``)
with a copy of the current policy and the training's observation statistics, normalised and
acted on exactly as :meth:`training.callbacks.PeriodicEvaluation.evaluate` does in-process.
An env's fast resets carry PyBullet's caches from one episode to the next (the env module's
docstring), so an episode's outcome may differ in its last digits from the one-process
evaluation's, where the same seed follows other episodes; each pool evaluation is itself
reproducible.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence

import numpy as np
import torch
from stable_baselines3.common.vec_env.base_vec_env import CloudpickleWrapper

from evaluation.rollouts import policy_episode
from training.vec_envs import start_workers, stop_workers

OUTCOME_KEYS = ("return", "is_success", "length", "distance_m", "dt")
"""What the periodic evaluation keeps of each episode."""


def _normalizer(statistics: dict | None) -> Callable[[np.ndarray], np.ndarray]:
    """VecNormalize's ``normalize_obs`` on one observation, from its statistics (None: identity)."""
    if statistics is None:
        return lambda obs: obs
    mean, scale, clip = statistics["mean"], np.sqrt(statistics["var"] + statistics["epsilon"]), statistics["clip_obs"]
    return lambda obs: np.clip((obs[None, :] - mean) / scale, -clip, clip).astype(np.float32)[0]


def _serve(remote, parent_remote, env_fn: CloudpickleWrapper) -> None:
    """A worker: build the evaluation env, then play the episodes it is sent until ``close``."""
    parent_remote.close()
    torch.set_num_threads(1)
    env = env_fn.var()
    try:
        while True:
            command, data = remote.recv()
            if command == "close":
                return
            policy_bytes, statistics, seeds = data
            policy = torch.load(io.BytesIO(policy_bytes), map_location="cpu", weights_only=False)
            policy.set_training_mode(False)
            normalize = _normalizer(statistics)

            def act(obs, policy=policy, normalize=normalize):
                return policy.predict(normalize(obs), deterministic=True)[0]

            outcomes = [policy_episode(env, act, seed, record=False) for seed in seeds]
            remote.send([{k: o[k] for k in OUTCOME_KEYS} for o in outcomes])
    except (EOFError, KeyboardInterrupt):
        return
    finally:
        env.close()
        remote.close()


class EvalPool:
    """``workers`` processes, each with an evaluation env from ``env_fn``, playing seeded
    episodes of a policy (:meth:`episodes`)."""

    def __init__(self, env_fn: Callable, workers: int, start_method: str | None = None):
        if not (isinstance(workers, int) and workers >= 2):
            raise ValueError(f"an evaluation pool needs 2 or more workers, got {workers!r}")
        self.remotes, self.processes = start_workers(_serve, [env_fn] * workers, start_method)
        self.closed = False

    def episodes(self, policy, statistics: dict | None, seeds: Sequence[int]) -> list[dict]:
        """The outcome of every seed's episode, in the order of ``seeds``: the worker ``w`` plays
        ``seeds[w::workers]``. ``statistics``: the observation mean, var, epsilon and clip_obs
        of the training's VecNormalize (None: observations unnormalised)."""
        buffer = io.BytesIO()
        torch.save(policy, buffer)
        payload = buffer.getvalue()
        n = len(self.remotes)
        shares = [list(seeds[w::n]) for w in range(n)]
        for remote, share in zip(self.remotes, shares, strict=True):
            remote.send(("evaluate", (payload, statistics, share)))
        answers = [remote.recv() for remote in self.remotes]
        out = [None] * len(seeds)
        for w, answer in enumerate(answers):
            for k, outcome in enumerate(answer):
                out[w + k * n] = outcome
        return out

    def close(self) -> None:
        if not self.closed:
            stop_workers(self.remotes, self.processes)
            self.closed = True


def observation_statistics(vecnorm) -> dict | None:
    """What :class:`EvalPool` needs of a VecNormalize (None without one, or without observation normalisation)."""
    if vecnorm is None or not vecnorm.norm_obs:
        return None
    return {"mean": vecnorm.obs_rms.mean.copy(), "var": vecnorm.obs_rms.var.copy(), "epsilon": vecnorm.epsilon,
            "clip_obs": vecnorm.clip_obs}
