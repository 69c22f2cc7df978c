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
