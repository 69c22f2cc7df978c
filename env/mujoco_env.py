"""``QuadrupedGymEnv`` with MuJoCo as the simulator: the sim-to-sim check.

``gym.make("QuadrupedA1-v0", simulator="mujoco", ...)`` is the same env; this class is that
env with ``simulator`` fixed. Everything but the physics is the env's own code: the action
modes and the CPG planner, the observation layout (heightmap from MuJoCo's own ray casts),
the tasks' rewards, fall test and success, commands, latency, randomisation, and every terrain
(:mod:`env.terrain`, built by :mod:`env.mujoco_physics` from the same world description as in
PyBullet). So a policy or a hand-tuned gait runs here unchanged, and any difference in what it
does is the simulators' (contact model, friction combination, solver), not the controller's.
No window and no rendered frames; PyBullet stays the project's default simulator and
``mujoco`` an optional extra.
"""

from __future__ import annotations

from env.quadruped_gym_env import QuadrupedGymEnv


class MujocoQuadrupedGymEnv(QuadrupedGymEnv):
    """See the module docstring; the constructor takes ``QuadrupedGymEnv``'s arguments."""

    def __init__(self, **kwargs):
        if kwargs.pop("simulator", "mujoco") != "mujoco":
            raise ValueError("MujocoQuadrupedGymEnv simulates with MuJoCo (simulator must be 'mujoco')")
        super().__init__(simulator="mujoco", **kwargs)
