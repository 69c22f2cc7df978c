"""The MuJoCo back end: builds a :class:`env.terrain.World` and the A1 into one MuJoCo model, casts
rays, sets friction and payload: the same interface as :class:`env.pybullet_physics.PyBulletPhysics`.

The model is compiled once per world (:func:`env.mujoco_robot.build_model`); a reset puts the
robot back into it. ``mujoco`` is an optional extra (``pip install -e ".[mujoco]"``), imported
only by :mod:`env.mujoco_robot`. No window and no rendered frames (``render_mode`` must be None).
"""

from __future__ import annotations

import numpy as np

from env import a1
from env.mujoco_robot import MujocoQuadruped
from env.terrain.world import BuiltTerrain, World

RAY_BOTTOM_Z_M = -2.0
"""Where terrain ray casts end (m), as in the PyBullet back end."""


class MujocoPhysics:
    """One MuJoCo model and data holding one world and one A1."""

    name = "mujoco"

    def __init__(self, gui: bool = False):
        if gui:
            raise ValueError("the MuJoCo back end has no window (render_mode must be None)")
        self.robot: MujocoQuadruped | None = None
        self.terrain: BuiltTerrain | None = None

    def handle(self):
        """MuJoCo's own handle: the ``(model, data)`` pair."""
        return self.robot.model, self.robot.data

    def rebuild(self, instance, world: World, robot_config: a1.RobotConfig) -> MujocoQuadruped:
        self.robot = MujocoQuadruped(robot_config, ground_friction=float(instance.friction), world=world)
        self.terrain = BuiltTerrain(instance, world)
        return self.robot

    def set_ground_friction(self, friction: float) -> None:
        self.robot.set_ground_friction(friction)

    def set_payload(self, mass_kg: float, offset_xy: np.ndarray, trunk_start: np.ndarray) -> None:
        self.robot.set_payload(mass_kg, offset_xy)

    def refresh_contacts(self) -> None:
        """MuJoCo's reset already ran ``mj_forward``: the contacts are those of the current pose."""

    def terrain_height(self, position: np.ndarray) -> float:
        return float(self.ground_heights(np.asarray(position[:2], dtype=float)[None], float(position[2]) + 0.5)[0])

    def ground_heights(self, xy: np.ndarray, top_z: float) -> np.ndarray:
        return self.robot.ray_heights(np.asarray(xy, dtype=float), top_z, RAY_BOTTOM_Z_M)

    def foot_velocities_xy(self) -> np.ndarray:
        return self.robot.foot_velocities_world()[:, :2]

    def render_frame(self, target, width: int, height: int) -> np.ndarray:
        raise ValueError("the MuJoCo back end renders no frames (render_mode must be None)")

    def update_view(self, target, sim_time_s: float) -> None:
        raise ValueError("the MuJoCo back end has no window (render_mode must be None)")

    def close(self) -> None:
        self.robot = None
