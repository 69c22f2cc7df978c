"""Headless MP4 recording with a camera that follows the robot."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as pb


class FollowCamera:
    """Collects frames every 1/fps s of simulated time and writes them as an MP4."""

    def __init__(self, path, fps: int = 30, width: int = 480, height: int = 320, distance_m: float = 1.0):
        self.path = Path(path)
        self.fps = fps
        self.width, self.height = width, height
        self.distance_m = distance_m
        self._next_t = 0.0
        self._frames: list[np.ndarray] = []

    def __call__(self, client: int, robot, t: float) -> None:
        if t + 1e-9 < self._next_t:
            return
        self._next_t += 1.0 / self.fps
        self._frames.append(self.capture(client, robot.base_pose()[0]))

    def capture(self, client: int, target) -> np.ndarray:
        view = pb.computeViewMatrixFromYawPitchRoll(
            cameraTargetPosition=[float(target[0]), float(target[1]), 0.2],
            distance=self.distance_m, yaw=30.0, pitch=-20.0, roll=0.0, upAxisIndex=2, physicsClientId=client,
        )
        proj = pb.computeProjectionMatrixFOV(60.0, self.width / self.height, 0.05, 20.0, physicsClientId=client)
        _, _, rgba, _, _ = pb.getCameraImage(
            self.width, self.height, view, proj, renderer=pb.ER_TINY_RENDERER, physicsClientId=client
        )
        return np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)[:, :, :3]

    def save(self) -> Path | None:
        """Write the MP4 (H.264 through imageio-ffmpeg); None when no frame was taken."""
        if not self._frames:
            return None
        import imageio.v2 as imageio

        with imageio.get_writer(self.path, fps=self.fps, codec="libx264", quality=7, macro_block_size=16) as writer:
            for frame in self._frames:
                writer.append_data(frame)
        return self.path
