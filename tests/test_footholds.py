"""Foothold adaptation and the heading assist: the maths (pure numpy) and what the simulated trot does with them."""

import numpy as np
import pytest

from env.footholds import FootholdGuard, keep_out_intervals, touchdown_corrections
from env.quadruped_gym_env import QuadrupedGymEnv
from env.terrain import TerrainConfig

TROT_FAST = {"gait": "trot", "omega_swing_rad_s": 79.07, "omega_stance_rad_s": 40.5, "d_step_m": 0.089,
             "h_m": 0.226, "g_c_m": 0.087, "coupling_strength": 2.0, "x_offset_m": 0.02}


def test_keep_out_intervals_widen_gaps_and_edges_and_merge_overlaps():
    gaps = np.array([[1.0, 1.2], [1.5, 1.6]])
    ko = keep_out_intervals(np.array([2.0, 2.05]), gaps, 0.05)
    np.testing.assert_allclose(ko, [[0.95, 1.25], [1.45, 1.65], [1.95, 2.10]])
    assert keep_out_intervals(np.zeros(0), np.zeros((0, 2)), 0.05).shape == (0, 2)


def test_terrain_keep_out_matches_the_built_course():
    gaps = TerrainConfig(name="gaps", gap_width=0.2, gap_spacing=0.6, num_gaps=3).sample(np.random.default_rng(0))
    ko = gaps.keep_out_x(0.05)
    rims = gaps.edges_x()
    np.testing.assert_allclose(ko[:, 0], rims[0::2] - 0.05)
    np.testing.assert_allclose(ko[:, 1] - ko[:, 0], 0.3)
    stairs = TerrainConfig(name="stairs", stair_height=0.1, stair_depth=0.3, num_stairs=2).sample(np.random.default_rng(0))
    np.testing.assert_allclose(stairs.keep_out_x(0.04).mean(axis=1), stairs.edges_x())
    flat = TerrainConfig(name="flat").sample(np.random.default_rng(0))
    assert flat.keep_out_x(0.05).shape == (0, 2)


def test_corrections_take_the_nearer_border_within_reach():
    ko = np.array([[1.0, 1.3]])
    shift, side = touchdown_corrections(np.array([0.9, 1.05, 1.25, 1.16]), ko, 0.12)
    np.testing.assert_allclose(shift, [0.0, -0.05, 0.05, 0.12], atol=1e-12)
    np.testing.assert_array_equal(side, [0, -1, 1, 1])
    # A side already taken is kept while it is within reach, and given up when it is not.
    shift, side = touchdown_corrections(np.array([1.25, 1.25]), ko, 0.3, side=np.array([-1, 0]))
    np.testing.assert_allclose(shift, [-0.25, 0.05])
    shift, side = touchdown_corrections(np.array([1.25]), ko, 0.12, side=np.array([-1]))
    np.testing.assert_allclose(shift, [0.05])
    assert side[0] == 1
    # Neither border within reach: as far as it goes towards the nearer one.
    shift, side = touchdown_corrections(np.array([1.12]), ko, 0.1)
    np.testing.assert_allclose(shift, [-0.1])
    assert side[0] == -1


def test_a_foot_already_at_the_rim_goes_across_instead_of_stopping_short():
    ko = np.array([[1.0, 1.3]])
    # Nearer border behind, but the foot is 3 cm before it: stopping short would stall it.
    shift, side = touchdown_corrections(np.array([1.1, 1.1]), ko, 0.25, x_now=np.array([0.97, 0.8]),
                                        min_step_m=0.08)
    np.testing.assert_allclose(shift, [0.2, -0.1])
    np.testing.assert_array_equal(side, [1, -1])


def test_guard_shifts_in_swing_and_holds_the_shift_through_stance():
    guard = FootholdGuard(max_shift_m=0.2)
    ko = np.array([[1.0, 1.3]])
    swing, stance = np.full(4, 1.0), np.full(4, 4.0)
    pred = np.array([1.05, 0.5, 1.2, 1.16])
    np.testing.assert_allclose(guard.update(swing, pred, ko), [-0.05, 0.0, 0.1, 0.14])
    # The prediction drifts across the middle: the side stays as chosen.
    np.testing.assert_allclose(guard.update(swing, pred - np.array([0, 0, 0, 0.04]), ko)[3], 0.18)
    held = guard.update(stance, np.full(4, 0.0), ko)
    np.testing.assert_allclose(held, [-0.05, 0.0, 0.1, 0.18])
    # Next lift-off: a fresh decision, and no shift for a safe prediction.
    np.testing.assert_allclose(guard.update(swing, np.full(4, 2.0), ko), 0.0)


def _run(width: float, seed: int, margin: float, steps: int = 260):
    options = {"cpg": TROT_FAST, "cpg_action": "stride_scale", "cpg_foot_x_offset_m": 0.07,
               "initial_phase_noise_rad": 0.1}
    if margin:
        options.update(foothold_margin_m=margin, foothold_max_shift_m=0.12)
    e = QuadrupedGymEnv(motor_control_mode="CPG", terrain="gaps", task="traverse", task_options={"fall_foot_depth_m": 0.12},
                        terrain_options={"gap_width": width, "gap_spacing": 0.6, "num_gaps": 4},
                        action_options=options)
    e.reset(seed=seed)
    gaps = e._terrain.instance.gaps_x()
    action = np.zeros(e.action_space.shape)
    contact = np.zeros(4, bool)
    landings, x_max = [], 0.0
    for _ in range(steps):
        _, _, terminated, _, info = e.step(action)
        now = info["foot_contact"].astype(bool)
        feet = e.robot.foot_positions_world()
        landings += [feet[i, 0] for i in np.flatnonzero(now & ~contact)]
        contact = now
        x_max = max(x_max, info["base_position"][0])
        if terminated:
            break
    e.close()
    return np.array(landings), gaps, x_max, info["fell"]


@pytest.mark.parametrize("seed", [3, 8])
def test_the_open_loop_trot_with_foothold_adaptation_steps_over_a_20cm_gap(seed):
    """PyBullet's touchdowns, not the plan: without adaptation the trot-fast CPG falls into the
    first 20 cm gap; with it, no foot lands inside that gap and the trunk crosses it."""
    landings, gaps, x_max, fell = _run(0.2, seed, 0.0)
    assert fell and x_max < gaps[0, 1] + 0.3
    landings, gaps, x_max, _ = _run(0.2, seed, 0.05)
    first = gaps[0]
    # The prediction errs by a few cm (test_landing_edges_...): a foot centre up to 3 cm past
    # a rim still rests on it (foot radius 2 cm); deeper in, it is in the gap.
    in_first_gap = (landings > first[0] + 0.03) & (landings < first[1] - 0.03)
    assert not in_first_gap.any(), landings[in_first_gap]
    assert x_max > first[1] + 0.4, x_max


def test_foothold_options_are_checked():
    with pytest.raises(ValueError, match="foothold_margin_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"foothold_margin_m": -0.01})
    with pytest.raises(ValueError, match="foothold_margin_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"foothold_margin_m": float("nan")})
    with pytest.raises(ValueError, match="foothold_max_shift_m"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"foothold_margin_m": 0.05,
                                                                   "foothold_max_shift_m": 0.0})
    with pytest.raises(ValueError, match="not read in motor_control_mode PD"):
        QuadrupedGymEnv(motor_control_mode="PD", action_options={"foothold_margin_m": 0.05})


def _turning_run(gain: float) -> tuple[float, float]:
    """Yaw (rad) and lateral position (m) after 3 s of a trot whose left strides the action
    makes 20 % longer than its right ones (so it turns right)."""
    options = {"cpg": TROT_FAST, "cpg_action": "stride_scale", "initial_phase_noise_rad": 0.0}
    if gain:
        options["heading_assist_gain_per_rad"] = gain
    e = QuadrupedGymEnv(motor_control_mode="CPG", action_options=options)
    e.reset(seed=0)
    action = np.array([-0.1, 0.1, -0.1, 0.1])
    for _ in range(300):
        _, _, terminated, _, info = e.step(action)
        assert not terminated
    yaw, y = float(e.state.base_rpy[2]), float(e.state.base_position[1])
    e.close()
    return yaw, y


def test_heading_assist_straightens_a_turning_trot_in_pybullet():
    yaw_open, y_open = _turning_run(0.0)
    yaw_assist, y_assist = _turning_run(1.0)
    assert abs(yaw_open) > 0.3, yaw_open
    assert abs(yaw_assist) < 0.3 * abs(yaw_open) and abs(y_assist) < 0.5 * abs(y_open), (yaw_assist, y_assist, y_open)
    with pytest.raises(ValueError, match="heading_assist_gain_per_rad"):
        QuadrupedGymEnv(motor_control_mode="CPG", action_options={"heading_assist_gain_per_rad": -1.0})
    with pytest.raises(ValueError, match="not read in motor_control_mode PD"):
        QuadrupedGymEnv(motor_control_mode="PD", action_options={"heading_assist_gain_per_rad": 1.0})
