"""Camera helpers of the env: off-screen frames that follow the robot, and the live GUI view."""

from __future__ import annotations

import time

import numpy as np
import pybullet as pb

CAMERA_YAW_DEG = 30.0
CAMERA_PITCH_DEG = -20.0
CAMERA_TARGET_HEIGHT_M = 0.2
"""Where the camera looks (m) above the ground under a robot standing at its nominal height."""
NOMINAL_TRUNK_HEIGHT_M = 0.28


def camera_target(target) -> list[float]:
    """The point the camera looks at for a trunk at ``target``: its x and y, and a height that
    follows the trunk up stairs and ramps (CAMERA_TARGET_HEIGHT_M on flat ground)."""
    z = max(float(target[2]) - NOMINAL_TRUNK_HEIGHT_M, 0.0) + CAMERA_TARGET_HEIGHT_M if len(target) > 2 else \
        CAMERA_TARGET_HEIGHT_M
    return [float(target[0]), float(target[1]), z]


def capture_frame(client: int, target, width: int, height: int, distance_m: float = 1.0) -> np.ndarray:
    """An RGB frame (height, width, 3) looking at ``target`` (m) from behind and to the side."""
    view = pb.computeViewMatrixFromYawPitchRoll(
        cameraTargetPosition=camera_target(target),
        distance=distance_m, yaw=CAMERA_YAW_DEG, pitch=CAMERA_PITCH_DEG, roll=0.0, upAxisIndex=2,
        physicsClientId=client,
    )
    proj = pb.computeProjectionMatrixFOV(60.0, width / height, 0.05, 20.0, physicsClientId=client)
    _, _, rgba, _, _ = pb.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER,
                                         physicsClientId=client)
    return np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)[:, :, :3]


class LiveView:
    """The PyBullet window of ``--gui``: side panels hidden, the camera following the trunk,
    and the simulation paced to real time."""

    def __init__(self, client: int, distance_m: float = 1.2, frame_s: float = 1.0 / 60.0,
                 clock=time.perf_counter, sleep=time.sleep):
        self.client = client
        self.distance_m = distance_m
        self.frame_s = frame_s
        self._clock, self._sleep = clock, sleep  # injectable, so the pacing rule is tested without a wall clock
        self._wall_start = None
        self._sim_start = 0.0
        self._last_update = -np.inf
        pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=client)

    def update(self, target, sim_time_s: float) -> None:
        """Point the camera at ``target`` and sleep until wall time catches up with ``sim_time_s``
        (at most every ``frame_s`` of simulated time, so 1 kHz rollouts are not slowed by the window)."""
        if 0 <= sim_time_s - self._last_update < self.frame_s:
            return
        self._last_update = sim_time_s
        pb.resetDebugVisualizerCamera(self.distance_m, CAMERA_YAW_DEG, CAMERA_PITCH_DEG,
                                      camera_target(target),
                                      physicsClientId=self.client)
        now = self._clock()
        if self._wall_start is None or sim_time_s < self._sim_start:
            self._wall_start, self._sim_start = now, sim_time_s
            return
        ahead = (sim_time_s - self._sim_start) - (now - self._wall_start)
        if ahead > 0:
            self._sleep(ahead)
