"""The terrain-aware swing (env/swing.py): the rule, and what the env measures in PyBullet."""

import numpy as np
import pybullet as pb
import pytest

from env.a1 import FOOT_RADIUS_M
from env.pybullet_physics import TERRAIN_RAY_MASK
from env.quadruped_gym_env import QuadrupedGymEnv
from env.swing import TerrainSwingLift, swing_clearance_deficit, swing_path_points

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


def test_the_path_points_run_ahead_along_the_travel_and_only_swinging_feet_fall_short():
    feet = np.array([[0.2, -0.1], [0.2, 0.1], [-0.2, -0.1], [-0.2, 0.1]])
    points = swing_path_points(feet, np.array([0.0, 1.0]), 0.09, samples=4)
    assert points.shape == (16, 2)
    np.testing.assert_allclose(points[:4], [[0.2, -0.1], [0.2, -0.07], [0.2, -0.04], [0.2, -0.01]])
    np.testing.assert_allclose(swing_path_points(feet, np.zeros(2), 0.09).reshape(4, 4, 2), feet[:, None, :].repeat(4, 1))
    ground = np.zeros(16)
    ground[3] = 0.1  # a riser 9 cm ahead of the first foot
    sole = np.array([0.05, 0.01, 0.2, 0.0])
    deficit = swing_clearance_deficit(sole, ground, np.array([True, True, True, False]), margin_m=0.03)
    np.testing.assert_allclose(deficit, [0.08, 0.02, 0.0, 0.0])  # the last foot stands: never short


def _clearance_cost(terrain: str, clearance: float, steps: int = 400) -> float:
    """The trot (zero action but its swing-height channel, -1..1 for 0-14 cm) on ``terrain``, a
    10 cm riser 1.5 m ahead on ``stairs``: the foot_clearance term's mean over control steps
    150-400, when the trot is at the riser."""
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", terrain=terrain,
                          terrain_options={"stair_height": 0.1, "stair_depth": 0.3, "num_stairs": 3}
                          if terrain == "stairs" else None,
                          action_options={"cpg": {"coupling_strength": 4.0}, "cpg_clearance_range_m": (0.0, 0.14)},
                          task_options={"weights": {"foot_clearance": 1.0}})
    env.reset(seed=1)
    action = np.zeros(env.action_space.shape)
    action[env.config.action.cpg_channels().index("clearance") * 4:][:4] = clearance
    costs = []
    for _ in range(steps):
        _, _, terminated, _, info = env.step(action)
        costs.append(-info["reward_terms"]["foot_clearance"])
        assert not terminated
    env.close()
    return float(np.mean(costs[150:]))


def test_foot_clearance_charges_swings_below_a_riser_ahead_and_less_the_higher_they_swing():
    """The trot swinging 7 cm high pays twice as much at a 10 cm riser as on flat ground; swinging
    14 cm high, it pays under half of that at the riser, and less on flat ground too."""
    mid_flat, mid_riser = _clearance_cost("flat", 0.0), _clearance_cost("stairs", 0.0)
    high_flat, high_riser = _clearance_cost("flat", 1.0), _clearance_cost("stairs", 1.0)
    assert mid_riser > 1.6 * mid_flat
    assert high_riser < 0.5 * mid_riser
    assert high_flat < 0.7 * mid_flat
