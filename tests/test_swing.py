"""The terrain-aware swing (env/swing.py): the rule, and what the env measures in PyBullet."""

import numpy as np
import pytest

from env.quadruped_gym_env import QuadrupedGymEnv
from env.swing import TerrainSwingLift

TROT = {"cpg_action": "stride_scale", "cpg_foot_x_offset_m": 0.07,
        "cpg": {"gait": "trot", "omega_swing_rad_s": 60.0, "omega_stance_rad_s": 30.0, "d_step_m": 0.07, "h_m": 0.24}}


def test_the_lift_is_set_at_lift_off_clipped_and_follows_sin_theta():
    asked = []

    def rise(legs):
        asked.append(list(legs))
        return np.array([0.3, -0.1])[: len(legs)]

    lift = TerrainSwingLift(0.1)
    stance = np.array([4.0, 4.0, 4.0, 4.0])
    assert np.all(lift.update(stance, rise) == 0) and asked == []
    theta = np.array([0.2, 0.2, 4.0, 4.0])  # legs 0 and 1 lift off
    np.testing.assert_allclose(lift.update(theta, rise), [0.1 * np.sin(0.2), 0.0, 0.0, 0.0])
    assert asked == [[0, 1]]
    np.testing.assert_allclose(lift.update(np.array([1.5, 1.5, 4.0, 4.0]), rise), [0.1 * np.sin(1.5), 0, 0, 0])
    assert asked == [[0, 1]]  # held for the swing, not asked again
    assert np.all(lift.update(stance, rise) == 0)
    with pytest.raises(ValueError, match="positive"):
        TerrainSwingLift(0.0)


def _first_lifts(terrain: str, options: dict | None = None, steps: int = 120) -> np.ndarray:
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", terrain=terrain, terrain_options=options,
                          action_options={**TROT, "swing_terrain_lift_max_m": 0.15})
    env.reset(seed=1)
    lifts = []
    for _ in range(steps):
        _, _, terminated, _, _ = env.step(np.zeros(8))
        lifts.append(env.action_term("terrain_swing").lift._lift.copy())
        if terminated:
            break
    env.close()
    return np.array(lifts)


def test_swings_are_raised_by_the_riser_ahead_and_not_on_flat_ground():
    """Walking at a flight of 8 cm steps, a swing that lifts off below a riser is raised by
    the riser's height above the foot (ray casts and the foot's link state in PyBullet); on
    flat ground no swing is raised."""
    assert np.abs(_first_lifts("flat", steps=80)).max() < 0.002  # the feet sink a few µm into the plane
    lifts = _first_lifts("stairs", {"stair_height": 0.08, "stair_depth": 0.3, "num_stairs": 4}, steps=400)
    raised = lifts[lifts > 0.005]
    # Up to the riser's height: less for a foot that lifts off above its tread (still lagging up).
    assert raised.size and raised.max() == pytest.approx(0.08, abs=0.005) and np.mean(raised > 0.075) > 0.3


def test_the_terrain_swing_needs_cpg_mode_and_a_sane_maximum():
    with pytest.raises(ValueError, match="swing_terrain_lift_max_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={**TROT, "swing_terrain_lift_max_m": 0.5})
    with pytest.raises(ValueError, match="not read in motor_control_mode PD"):
        QuadrupedGymEnv(motor_control_mode="PD", action_options={"swing_terrain_lift_max_m": 0.1})
