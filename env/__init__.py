"""The simulated A1: model constants, kinematics, control, terrain, tasks and the Gymnasium env.

Importing the package registers ``QuadrupedA1-v0`` (10 s episodes at 100 Hz).
"""

import gymnasium

ENV_ID = "QuadrupedA1-v0"
MAX_EPISODE_STEPS = 1000

if ENV_ID not in gymnasium.registry:
    gymnasium.register(
        id=ENV_ID,
        entry_point="env.quadruped_gym_env:QuadrupedGymEnv",
        max_episode_steps=MAX_EPISODE_STEPS,
    )
