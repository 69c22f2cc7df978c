"""Rewards, terms and observations of fixed action sequences match a recording made before the
env was restructured (one CPG planner, tasks owning termination, the observation layout table).

``tests/data/reward_reference.npz`` was recorded on the commit before that change from fresh
envs; the same seeds and actions must give the same numbers (the physics is deterministic).
The ``foot_slip`` term and the rewards were re-recorded once, every other term and observation
checked unchanged: the feet's link velocities had been read against link frames left from the
last forward-kinematics pass (up to 0.14 % off, and different by what ran before them).
"""

from pathlib import Path

import numpy as np
import pytest

from env.quadruped_gym_env import QuadrupedGymEnv

REFERENCE = np.load(Path(__file__).parent / "data" / "reward_reference.npz")
CASES = [("PD", "forward", "flat", "default"), ("CPG", "velocity", "flat", "default"),
         ("CARTESIAN_PD", "traverse", "gaps", "heightmap"), ("CPG", "traverse", "stairs", "heightmap"),
         ("CPG", "velocity", "slopes", "default")]


@pytest.mark.parametrize("k", range(len(CASES)))
def test_same_rewards_terms_and_observations_as_recorded(k):
    mode, task, terrain, observation = CASES[k]
    env = QuadrupedGymEnv(motor_control_mode=mode, task=task, terrain=terrain, observation=observation,
                          task_options={"command_m_s": 1.0, "command_ramp_s": 0.5} if task == "velocity" else None,
                          action_options={"cpg": {"coupling_strength": 4.0}} if mode == "CPG" else None)
    obs, _ = env.reset(seed=100 + k)
    names = list(REFERENCE[f"case{k}_term_names"])
    rewards, terms, observations = [], [], [obs]
    for action in REFERENCE[f"case{k}_actions"]:
        obs, reward, _, _, info = env.step(action)
        rewards.append(reward)
        terms.append([info["reward_terms"][n] for n in names])
        observations.append(obs)
    env.close()
    assert sorted(info["reward_terms"]) == names
    np.testing.assert_allclose(rewards, REFERENCE[f"case{k}_rewards"], rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(terms, REFERENCE[f"case{k}_terms"], rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(observations, REFERENCE[f"case{k}_observations"], rtol=1e-6, atol=1e-6)
