"""Stable-Baselines3 callbacks of run_sb3.py: a progress bar with returns, and saving statistics."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback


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
        from tqdm import tqdm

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


class SaveVecNormalize(BaseCallback):
    """Save the training VecNormalize statistics next to a new best model."""

    def __init__(self, path: Path):
        super().__init__()
        self.path = Path(path)

    def _on_step(self) -> bool:
        env = self.model.get_vec_normalize_env()
        if env is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            env.save(str(self.path))
        return True


def restore_eval_history(callback, log_dir: Path) -> int:
    """Continue an ``EvalCallback``'s curve and best score from ``log_dir/evaluations.npz``.

    Without this a resumed run's first evaluation would overwrite the saved curve and
    replace ``best/`` even with a worse policy. Returns the number of restored evaluations.
    """
    path = Path(log_dir) / "evaluations.npz"
    if not path.is_file():
        return 0
    with np.load(path) as data:
        callback.evaluations_timesteps = [int(t) for t in data["timesteps"]]
        callback.evaluations_results = [list(r) for r in data["results"]]
        callback.evaluations_length = [list(n) for n in data["ep_lengths"]]
        if "successes" in data:
            callback.evaluations_successes = [list(s) for s in data["successes"]]
    if callback.evaluations_results:
        callback.best_mean_reward = float(max(np.mean(r) for r in callback.evaluations_results))
    return len(callback.evaluations_timesteps)


class CurriculumLog(BaseCallback):
    """After every rollout: the curriculum's level distribution to TensorBoard and to
    ``<run>/curriculum.yaml`` (the per-env levels that ``--resume`` restarts from)."""

    def __init__(self, path: Path, num_levels: int):
        super().__init__()
        self.path = Path(path)
        self.num_levels = num_levels
        self.levels: list[int] = []

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        from env.curriculum import level_histogram

        self.levels = [int(v) for v in self.training_env.get_attr("level")]
        counts = level_histogram(self.levels, self.num_levels)
        self.logger.record("curriculum/level_mean", float(np.mean(self.levels)))
        self.logger.record("curriculum/level_max", int(max(self.levels)))
        for level, count in enumerate(counts):
            self.logger.record(f"curriculum/fraction_level_{level:02d}", count / len(self.levels))
        save_levels(self.path, self.levels, self.model.num_timesteps)


def save_levels(path: Path, levels: list[int], steps: int) -> None:
    import yaml

    tmp = Path(path).with_suffix(".tmp")
    tmp.write_text(yaml.safe_dump({"steps": int(steps), "levels": [int(v) for v in levels]}))
    tmp.replace(path)


def load_levels(path: Path, n_envs: int) -> list[int] | None:
    """Per-env levels saved by :class:`CurriculumLog` (cycled if the env count changed)."""
    import yaml

    if not Path(path).is_file():
        return None
    levels = yaml.safe_load(Path(path).read_text()).get("levels") or []
    return [int(levels[i % len(levels)]) for i in range(n_envs)] if levels else None
