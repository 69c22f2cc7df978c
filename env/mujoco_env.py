"""``QuadrupedGymEnv`` with MuJoCo as the simulator (flat ground): the sim-to-sim check.

Everything but the physics is the PyBullet env's own code, inherited: the action modes and
the CPG planner (:class:`env.actions.ActionMapper`), the observation layout, the tasks'
rewards, fall test and success, commands, latency and the heading assist. Only the world
differs: :class:`env.mujoco_robot.MujocoQuadruped` on a plane whose friction is the terrain's.
So a policy or a hand-tuned gait runs here unchanged, and any difference in what it does is
the simulators' (contact model, friction combination, solver), not the controller's.

Flat ground only (the terrain builder's boxes are PyBullet bodies); no randomisation,
heightmap or edge observations, no GUI. PyBullet stays the project's default simulator and
``mujoco`` an optional extra.
"""

from __future__ import annotations

import numpy as np

from env.mujoco_robot import MujocoQuadruped
from env.quadruped_gym_env import QuadrupedGymEnv
from env.terrain import TerrainInstance


class _PlaneWorld:
    """What the env keeps of a built terrain: its instance, and no PyBullet bodies."""

    def __init__(self, instance: TerrainInstance):
        self.instance = instance
        self.body_ids: list[int] = []


class MujocoQuadrupedGymEnv(QuadrupedGymEnv):
    """See the module docstring; the constructor takes ``QuadrupedGymEnv``'s arguments."""

    _world_friction = None  # the ground friction the MuJoCo model was compiled with

    def __init__(self, **kwargs):
        if kwargs.get("render_mode") is not None:
            raise ValueError("the MuJoCo back end renders nothing (render_mode must be None)")
        super().__init__(**kwargs)
        c = self.config
        if c.terrain.name != "flat":
            self.close()
            raise ValueError(f"the MuJoCo back end simulates flat ground only, not terrain {c.terrain.name!r}")
        if c.randomization.enabled:
            self.close()
            raise ValueError("the MuJoCo back end has no randomisation (randomization must be off)")
        if c.observation.preset == "heightmap" or c.observation.foot_edges or c.observation.landing_edges:
            self.close()
            raise ValueError("the MuJoCo back end has no heightmap or edge observations")
        if c.robot.on_rack:
            self.close()
            raise ValueError("the MuJoCo back end has no rack")

    def _rebuild_world(self, instance: TerrainInstance) -> None:
        friction = float(instance.friction)
        if not isinstance(self.robot, MujocoQuadruped) or self._world_friction != friction:
            self.robot = MujocoQuadruped(self.config.robot, ground_friction=friction)
            self._world_friction = friction
        self._terrain = _PlaneWorld(instance)
        self._edges_x = np.array([])

    def _foot_velocity_xy(self) -> np.ndarray:
        return self.robot.foot_velocities_world()[:, :2]

    def sync_state(self):
        self._state = self.robot.read_state()
        self._feet_step = -1
        return self._state

    @property
    def simulator(self) -> str:
        return "mujoco"
