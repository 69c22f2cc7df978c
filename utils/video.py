"""Headless MP4 recording with a camera that follows the robot."""

from __future__ import annotations

from pathlib import Path

import imageio.v2 as imageio
import numpy as np

from env.camera import capture_frame


class FollowCamera:
    """Collects frames every 1/fps s of simulated time and writes them as an MP4."""

    def __init__(self, path, fps: int = 30, width: int = 1280, height: int = 720, distance_m: float = 1.0):
        if not (16 <= int(width) <= 4096 and 16 <= int(height) <= 4096):
            raise ValueError(f"video size must lie in 16 ... 4096 pixels, got {width} x {height}")
        self.path = Path(path)
        self.fps = fps
        self.width, self.height = width, height
        self.distance_m = distance_m
        self._next_t = 0.0
        self._frames: list[np.ndarray] = []

    def __call__(self, client: int, robot, t: float) -> None:
        if t + 1e-9 >= self._next_t:
            self.record(client, robot.base_pose()[0], t)

    def record(self, client: int, target, t: float) -> None:
        """Take a frame looking at ``target`` if 1/fps s of simulated time ``t`` has passed."""
        if t + 1e-9 < self._next_t:
            return
        self._next_t += 1.0 / self.fps
        self._frames.append(self.capture(client, target))

    def capture(self, client: int, target) -> np.ndarray:
        return capture_frame(client, target, self.width, self.height, self.distance_m)

    def save(self) -> Path | None:
        """Write the MP4 (H.264 through imageio-ffmpeg); None when no frame was taken."""
        if not self._frames:
            return None

        with imageio.get_writer(self.path, fps=self.fps, codec="libx264", quality=7, macro_block_size=16) as writer:
            for frame in self._frames:
                writer.append_data(frame)
        return self.path


class Snapshot:
    """One frame at ``t_s`` of simulated time, saved as a PNG (``load_sb3.py --snapshot``); a
    frame callback like :class:`FollowCamera`."""

    def __init__(self, path, t_s: float, width: int = 1280, height: int = 720, distance_m: float = 1.0):
        if not (np.isfinite(t_s) and t_s >= 0):
            raise ValueError(f"the snapshot time must be >= 0 s, got {t_s}")
        if not (16 <= int(width) <= 4096 and 16 <= int(height) <= 4096):
            raise ValueError(f"frame size must lie in 16 ... 4096 pixels, got {width} x {height}")
        self.path, self.t_s = Path(path), float(t_s)
        self.width, self.height, self.distance_m = int(width), int(height), distance_m
        self.frame: np.ndarray | None = None

    def __call__(self, client: int, robot, t: float) -> None:
        if self.frame is None and t + 1e-9 >= self.t_s:
            self.frame = capture_frame(client, robot.base_pose()[0], self.width, self.height, self.distance_m)

    def save(self) -> Path | None:
        """Write the PNG; None when the episode ended before ``t_s``."""
        if self.frame is None:
            return None

        imageio.imwrite(self.path, self.frame)
        return self.path


class Both:
    """Two frame callbacks as one (a video and a snapshot of the same episode)."""

    def __init__(self, *callbacks):
        self.callbacks = [c for c in callbacks if c is not None]

    def __call__(self, client: int, robot, t: float) -> None:
        for c in self.callbacks:
            c(client, robot, t)

    def save(self) -> None:
        for c in self.callbacks:
            c.save()
