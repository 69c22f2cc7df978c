"""Stable-Baselines3 callbacks of run_sb3.py: a progress bar with returns, and saving statistics."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import torch
import yaml
from stable_baselines3.common.callbacks import BaseCallback
from tqdm import tqdm

from env.curriculum import level_histogram
from evaluation.rollouts import policy_episode
from training.eval_pool import observation_statistics


class ProgressBar(BaseCallback):
    """tqdm bar over this run's env steps, showing the mean return and length of recent episodes."""

    def __init__(self, total_steps: int, refresh_steps: int = 2000):
        super().__init__()
        self.total_steps = total_steps
        self.refresh_steps = refresh_steps
        self._bar = None
        self._start = 0
        self._last = 0

    def _on_training_start(self) -> None:
        self._start = self._last = self.model.num_timesteps
        self._bar = tqdm(total=self.total_steps, unit="step", dynamic_ncols=True, smoothing=0.05)

    def _on_step(self) -> bool:
        done = self.model.num_timesteps - self._start
        if done - (self._last - self._start) >= self.refresh_steps:
            self._bar.update(done - self._bar.n)
            self._last = self.model.num_timesteps
            episodes = self.model.ep_info_buffer
            if episodes:
                self._bar.set_postfix(
                    ep_return=f"{np.mean([e['r'] for e in episodes]):.1f}",
                    ep_len=f"{np.mean([e['l'] for e in episodes]):.0f}",
                )
        return True

    def _on_training_end(self) -> None:
        if self._bar is not None:
            self._bar.update(self.model.num_timesteps - self._start - self._bar.n)
            self._bar.close()


class PeriodicEvaluation(BaseCallback):
    """Every ``every_calls`` training steps: ``episodes`` deterministic episodes on a separate env
    (the same seeds each time) through :func:`evaluation.rollouts.policy_episode`, observations
    normalised with the training statistics.

    Writes ``<run>/eval/evaluations.npz`` (timesteps, results, ep_lengths, successes, the
    format of SB3's EvalCallback, and each episode's mean forward speed in ``speeds``) and keeps the best model with its statistics in
    ``<run>/best/``. ``metric`` ranks evaluations: ``return`` (mean return) or ``success``
    (success rate, mean return breaking ties). :meth:`restore` continues a resumed run's
    curve and best score instead of overwriting them. ``every_calls`` 0: never (``eval_freq: 0``).
    ``pool`` (:class:`training.eval_pool.EvalPool`, ``training.eval_workers``): the episodes on its
    worker processes instead of ``env``.
    """

    def __init__(self, env, run: Path, every_calls: int, episodes: int, seed: int, metric: str = "return",
                 pool=None):
        super().__init__()
        if metric not in ("return", "success"):
            raise ValueError(f"eval metric must be 'return' or 'success', got {metric!r}")
        self.env, self.run, self.every_calls, self.episodes, self.seed = env, Path(run), every_calls, episodes, seed
        self.pool = pool
        self.metric = metric
        self.evaluations_timesteps: list[int] = []
        self.evaluations_results: list[list[float]] = []
        self.evaluations_length: list[list[int]] = []
        self.evaluations_successes: list[list[bool]] = []
        self.evaluations_speeds: list[list[float]] = []
        self.best_score = -np.inf

    def score(self, returns, successes) -> float:
        if self.metric == "success":
            return float(np.mean(successes)) * 1e6 + float(np.mean(returns))
        return float(np.mean(returns))

    def restore(self, up_to_steps: int | None = None) -> int:
        """Load an earlier curve of this run folder (only evaluations at or before ``up_to_steps``,
        when a run continues from an older checkpoint); returns the number restored."""
        path = self.run / "eval" / "evaluations.npz"
        if not path.is_file():
            return 0
        with np.load(path) as data:
            self.evaluations_timesteps = [int(t) for t in data["timesteps"]]
            self.evaluations_results = [list(map(float, r)) for r in data["results"]]
            self.evaluations_length = [list(map(int, n)) for n in data["ep_lengths"]]
            successes = data["successes"] if "successes" in data else np.zeros_like(data["results"], dtype=bool)
            self.evaluations_successes = [list(map(bool, s)) for s in successes]
            speeds = data["speeds"] if "speeds" in data else np.full_like(data["results"], np.nan)
            self.evaluations_speeds = [list(map(float, v)) for v in speeds]
        if up_to_steps is not None:
            keep = sum(t <= up_to_steps for t in self.evaluations_timesteps)
            for name in ("evaluations_timesteps", "evaluations_results", "evaluations_length", "evaluations_successes",
                         "evaluations_speeds"):
                setattr(self, name, getattr(self, name)[:keep])
        self.best_score = max((self.score(r, s) for r, s in zip(self.evaluations_results, self.evaluations_successes)),
                              default=-np.inf)
        return len(self.evaluations_timesteps)

    def _on_step(self) -> bool:
        if self.every_calls and self.n_calls % self.every_calls == 0:
            self.evaluate()
        return True

    def evaluate(self) -> None:
        vecnorm = self.model.get_vec_normalize_env()

        def act(obs):
            if vecnorm is not None:
                obs = vecnorm.normalize_obs(obs[None, :])[0]
            return self.model.predict(obs, deterministic=True)[0]

        seeds = [self.seed + k for k in range(self.episodes)]
        if self.pool is not None:
            outcomes = self.pool.episodes(self.model.policy, observation_statistics(vecnorm), seeds)
        else:
            outcomes = [policy_episode(self.env, act, seed, record=False) for seed in seeds]
        returns = [float(o["return"]) for o in outcomes]
        successes = [bool(o["is_success"]) for o in outcomes]
        self.evaluations_timesteps.append(int(self.num_timesteps))
        self.evaluations_results.append(returns)
        self.evaluations_length.append([int(o["length"]) for o in outcomes])
        self.evaluations_successes.append(successes)
        self.evaluations_speeds.append([o["distance_m"] / (o["length"] * o["dt"]) for o in outcomes])
        (self.run / "eval").mkdir(parents=True, exist_ok=True)
        target = self.run / "eval" / "evaluations.npz"
        with open(target.with_suffix(".partial"), "wb") as f:
            np.savez(f, timesteps=self.evaluations_timesteps, results=self.evaluations_results,
                     ep_lengths=self.evaluations_length, successes=self.evaluations_successes,
                     speeds=self.evaluations_speeds)
        os.replace(target.with_suffix(".partial"), target)
        self.logger.record("eval/mean_reward", float(np.mean(returns)))
        self.logger.record("eval/mean_ep_length", float(np.mean(self.evaluations_length[-1])))
        self.logger.record("eval/success_rate", float(np.mean(successes)))
        score = self.score(returns, successes)
        if score > self.best_score:
            self.best_score = score
            best = self.run / "best"
            best.mkdir(parents=True, exist_ok=True)
            save_model_and_statistics(self.model, best / "best_model.zip", best / "vecnormalize.pkl")


class CurriculumLog(BaseCallback):
    """After every rollout: the curriculum's level distribution to TensorBoard and to
    ``<run>/curriculum.yaml`` (the per-env levels that ``--resume`` restarts from; with
    per-section levels, each env's level per kind of section as well); ``indices``: the envs the
    curriculum drives (None: all; an env group's, ``training.env_groups``)."""

    def __init__(self, path: Path, num_levels: int, per_section: bool = False, indices: list[int] | None = None):
        super().__init__()
        self.path = Path(path)
        self.indices = indices
        self.num_levels = num_levels
        self.per_section = per_section
        self.levels: list[int] = []
        self.section_levels: list[dict] = []

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        self.levels = [int(v) for v in self.training_env.get_attr("level", self.indices)]
        counts = level_histogram(self.levels, self.num_levels)
        self.logger.record("curriculum/level_mean", float(np.mean(self.levels)))
        self.logger.record("curriculum/level_max", int(max(self.levels)))
        for level, count in enumerate(counts):
            self.logger.record(f"curriculum/fraction_level_{level:02d}", count / len(self.levels))
        if self.per_section:
            self.section_levels = [dict(v) for v in self.training_env.get_attr("section_levels", self.indices)]
            for kind in self.section_levels[0]:
                self.logger.record(f"curriculum/{kind}_level_mean", float(np.mean([v[kind] for v in self.section_levels])))
        save_levels(self.path, self.levels, self.model.num_timesteps, self.section_levels or None)


def save_levels(path: Path, levels: list[int], steps: int, section_levels: list[dict] | None = None) -> None:
    content = {"steps": int(steps), "levels": [int(v) for v in levels]}
    if section_levels:
        content["section_levels"] = [{k: int(v) for k, v in d.items()} for d in section_levels]
    _write_yaml(path, content)


def _write_yaml(path: Path, content: dict) -> None:
    """``content`` to ``path`` as YAML through a temporary file and a rename (never half written)."""
    tmp = Path(path).with_suffix(".tmp")
    tmp.write_text(yaml.safe_dump(content))
    tmp.replace(path)


def load_levels(path: Path, n_envs: int) -> list | None:
    """Per-env levels saved by :class:`CurriculumLog` (cycled if the env count changed): the
    per-section levels (dicts) where it saved them, else one level per env."""
    if not Path(path).is_file():
        return None
    saved = yaml.safe_load(Path(path).read_text()) or {}
    sections = saved.get("section_levels") or []
    if sections:
        return [{k: int(v) for k, v in sections[i % len(sections)].items()} for i in range(n_envs)]
    levels = saved.get("levels") or []
    return [int(levels[i % len(levels)]) for i in range(n_envs)] if levels else None


def load_grid_rows(monitor_dir: Path, n_envs: int) -> list | None:
    """Per env, the grid row (``terrain_level``) its last monitored episode ended on, from the newest
    start's Monitor CSVs (cycled if the env count changed); None without such a log."""
    rows = []
    for i in range(n_envs):
        files = sorted(Path(monitor_dir).glob(f"start*-env{i}.monitor.csv"),
                       key=lambda f: int(f.name.split("-")[0][len("start"):]))
        row = None
        for path in reversed(files):
            lines = path.read_text().splitlines()
            header = lines[1].split(",") if len(lines) > 1 else []
            if "terrain_level" in header and len(lines) > 2:
                row = int(float(lines[-1].split(",")[header.index("terrain_level")]))
                break
        rows.append(row)
    known = [r for r in rows if r is not None]
    return [r if r is not None else known[i % len(known)] for i, r in enumerate(rows)] if known else None


class GridRowLog(BaseCallback):
    """After every rollout on a grid with ``rows_per_kind``: each kind's mean row over the envs to
    TensorBoard (``grid/<kind>_row_mean``) and every env's rows to ``<run>/grid_rows.yaml``, which
    ``--resume`` restarts them from; ``envs``: how many of the first envs are on the grid (the
    others, ``training.env_groups``, may not be; None: all)."""

    def __init__(self, path: Path, envs: int | None = None):
        super().__init__()
        self.path = Path(path)
        self.envs = envs
        self.means: dict[str, float] = {}

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        indices = None if self.envs is None else list(range(self.envs))
        rows = [{k: int(v) for k, v in r.items()} for r in self.training_env.get_attr("kind_rows", indices)]
        if not all(rows):
            return  # before every env's first reset
        self.means = {kind: float(np.mean([r[kind] for r in rows])) for kind in rows[0]}
        for kind, mean in self.means.items():
            self.logger.record(f"grid/{kind}_row_mean", mean)
        _write_yaml(self.path, {"steps": int(self.model.num_timesteps), "kind_rows": rows})

    def summary(self) -> dict:
        """Each kind's mean row at the last rollout (empty before one)."""
        return {k: round(v, 2) for k, v in self.means.items()}


def load_kind_rows(path: Path, n_envs: int) -> list | None:
    """Per env, its rows per kind from ``grid_rows.yaml`` (cycled if the env count changed); None
    without the file."""
    if not Path(path).exists():
        return None
    saved = yaml.safe_load(Path(path).read_text()) or {}
    rows = saved.get("kind_rows") or []
    return [{k: int(v) for k, v in rows[i % len(rows)].items()} for i in range(n_envs)] if rows else None


def save_model_and_statistics(model, model_path: Path, stats_path: Path) -> None:
    """Write the model and its VecNormalize statistics atomically (a temporary file each, then a
    rename; the statistics first, so a complete model file always has its statistics): a
    training killed mid-save never leaves a half-written file."""
    model_path, stats_path = Path(model_path), Path(stats_path)
    vecnorm = model.get_vec_normalize_env()
    if vecnorm is not None:
        tmp = stats_path.with_name(stats_path.stem + ".partial.pkl")
        vecnorm.save(str(tmp))
        os.replace(tmp, stats_path)
    tmp = model_path.with_name(model_path.stem + ".partial.zip")
    model.save(str(tmp))
    os.replace(tmp, model_path)


class StopOnRequest(BaseCallback):
    """Ends ``learn()`` at the next env step once ``requested`` is set. The trainer's SIGINT and
    SIGTERM handlers only set it, so a Ctrl-C never lands inside a checkpoint's or best model's
    file write (an exception raised there left torch's zip writer half-closed and the run
    without a model)."""

    requested = False

    def _on_step(self) -> bool:
        return not self.requested


class AtomicCheckpoint(BaseCallback):
    """Every ``every_calls`` training steps: ``checkpoints/model_<steps>_steps.zip`` and
    ``model_vecnormalize_<steps>_steps.pkl``, written atomically (SB3's file names)."""

    def __init__(self, folder: Path, every_calls: int):
        super().__init__()
        self.folder, self.every_calls = Path(folder), every_calls

    def _on_step(self) -> bool:
        if self.n_calls % self.every_calls == 0:
            self.folder.mkdir(parents=True, exist_ok=True)
            steps = self.model.num_timesteps
            save_model_and_statistics(self.model, self.folder / f"model_{steps}_steps.zip",
                                      self.folder / f"model_vecnormalize_{steps}_steps.pkl")
        return True


class CriticWarmup(BaseCallback):
    """Hold a PPO actor fixed for the first ``steps`` env steps of a run, training only the critic.

    A fine-tuning that starts from another run's weights (a distilled student, a specialist
    on new terrain) inherits a value network fitted to other returns; its first advantages are
    noise, and PPO's first updates then move a good actor at random. With the actor's
    parameters (``mlp_extractor.policy_net``, ``action_net``, ``log_std``) frozen, the updates
    fit the critic alone; they are released at the first rollout after ``steps``. Steps count
    from the run's total (a resumed run past the warm-up trains both at once).
    """

    def __init__(self, steps: int):
        super().__init__()
        if int(steps) < 0:
            raise ValueError(f"critic_warmup_steps must be >= 0, got {steps}")
        self.steps = int(steps)
        self.frozen = False

    def actor_parameters(self):
        policy = self.model.policy
        if not hasattr(policy, "action_net") or not hasattr(policy.mlp_extractor, "policy_net"):
            raise ValueError(f"critic_warmup_steps needs an actor-critic policy, not {type(policy).__name__}")
        params = list(policy.mlp_extractor.policy_net.parameters()) + list(policy.action_net.parameters())
        if isinstance(getattr(policy, "log_std", None), torch.nn.Parameter):
            params.append(policy.log_std)
        return params

    def _set_frozen(self, frozen: bool) -> None:
        for param in self.actor_parameters():
            param.requires_grad_(not frozen)
        self.frozen = frozen

    def _on_training_start(self) -> None:
        if self.model.num_timesteps < self.steps:
            self._set_frozen(True)

    def _on_rollout_start(self) -> None:
        if self.frozen and self.model.num_timesteps >= self.steps:
            self._set_frozen(False)

    def _on_step(self) -> bool:
        return True

    def _on_training_end(self) -> None:
        if self.frozen:
            self._set_frozen(False)


class RandomizationRamp(BaseCallback):
    """Bring the training envs' randomisation in linearly over the run's first ``steps`` env steps.

    A policy that meets pushes, low friction, payload and latency all at once on terrain it cannot
    yet cross falls in most episodes and learns little of either; at each rollout's start every env
    is set to draw its randomisation ``min(1, num_timesteps / steps)`` of the way from nominal to
    its configured ranges (from its next reset on). Steps count from the run's total, so a resumed
    run continues the ramp where it was.
    """

    def __init__(self, steps: int):
        super().__init__()
        if int(steps) <= 0:
            raise ValueError(f"randomization_ramp_steps must be > 0, got {steps}")
        self.steps = int(steps)
        self.scale = None

    def _on_rollout_start(self) -> None:
        scale = min(1.0, self.model.num_timesteps / self.steps)
        if scale != self.scale:
            self.training_env.env_method("set_randomization_scale", scale)
            self.scale = scale

    def _on_step(self) -> bool:
        return True


class UpdateThreads(BaseCallback):
    """Torch's threads: ``update`` while the algorithm updates, ``collect`` while it collects.

    While the envs' worker processes step, they hold the cores and a second torch thread only
    competes with them in every policy forward; while the update runs, they wait, so the update
    can have the cores to itself. Set at each rollout's end (before the update) and start (after it).
    """

    def __init__(self, update: int, collect: int):
        super().__init__()
        if int(update) < 1 or int(collect) < 1:
            raise ValueError(f"torch threads must be >= 1, got update {update}, collect {collect}")
        self.update, self.collect = int(update), int(collect)

    def _on_rollout_start(self) -> None:
        torch.set_num_threads(self.collect)

    def _on_rollout_end(self) -> None:
        torch.set_num_threads(self.update)

    def _on_training_end(self) -> None:
        torch.set_num_threads(self.collect)

    def _on_step(self) -> bool:
        return True
