"""Peers' own checks: Gymnasium's and SB3's env checkers on every action mode and task on flat
ground, and on every terrain with the CPG mode, in both engines."""

import warnings

import pytest
from gymnasium.utils.env_checker import check_env as gymnasium_check
from stable_baselines3.common.env_checker import check_env as sb3_check

from env.quadruped_gym_env import QuadrupedGymEnv
from env.terrain import COURSE_NAMES, GRID_NAME, TERRAIN_NAMES

SIMULATORS = ["pybullet", pytest.param("mujoco", marks=pytest.mark.skipif(
    __import__("importlib").util.find_spec("mujoco") is None, reason="needs the mujoco extra"))]


def small(terrain: str) -> dict:
    """Terrain options that keep a tile world small (the checkers reset it many times)."""
    if terrain in COURSE_NAMES:
        return {}
    return {"rows": 2} if terrain == GRID_NAME else {"tiles_per_side": 3}


def both_checkers(env) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error", UserWarning)  # a checker's complaint fails the test
        gymnasium_check(env, skip_render_check=True)
        sb3_check(env, warn=True, skip_render_check=True)


@pytest.mark.parametrize("simulator", SIMULATORS)
@pytest.mark.parametrize("task", ["forward", "velocity", "traverse"])
@pytest.mark.parametrize("mode", ["PD", "CARTESIAN_PD", "CPG"])
def test_every_mode_and_task_passes_both_checkers_on_flat_ground(mode, task, simulator):
    env = QuadrupedGymEnv(motor_control_mode=mode, task=task, simulator=simulator)
    try:
        both_checkers(env)
    finally:
        env.close()


@pytest.mark.parametrize("simulator", SIMULATORS)
@pytest.mark.parametrize("terrain", TERRAIN_NAMES)
def test_every_terrain_passes_both_checkers_in_cpg_mode(terrain, simulator):
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="traverse" if terrain in COURSE_NAMES else "velocity",
                          terrain=terrain, observation="heightmap", terrain_options=small(terrain),
                          simulator=simulator)
    try:
        both_checkers(env)
    finally:
        env.close()
