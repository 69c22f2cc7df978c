"""Steering (issue: omnidirectional commands): the CPG's step direction, the steered hand-tuned
gaits, the planar velocity command of the velocity task, teleop and scripted drives.

Pure maths is checked against closed forms; the gaits and the channel by what the simulated
robot does (PyBullet's base pose and velocity)."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

from cpg.hopf import CPGParams, foot_xyz, foot_xz, foot_y
from cpg.presets import get_preset
from cpg.steering import leg_strides, nominal_speed_m_s
from env import a1
from env.quadruped_gym_env import QuadrupedGymEnv
from env.tasks import TaskConfig
from evaluation.rollouts import CommandSchedule, RolloutConfig, rollout_metrics, run_cpg_rollout
from utils.teleop import KEY_TRIGGERED, KeyboardTeleop, TeleopDriver, stick_command


# ----------------------------------------------------------------- pure maths
def test_foot_xyz_turns_the_stride_about_the_vertical():
    p = CPGParams(gait="trot", d_step_m=0.06, x_offset_m=0.02)
    r = np.full(4, 1.3)
    theta = np.array([0.3, 2.0, 3.5, 5.0])
    x0, z0 = foot_xz(r, theta, p, 1.0, 0.01)
    x, y, z = foot_xyz(r, theta, p, 1.0, 0.01, direction_rad=0.0)
    np.testing.assert_allclose(x, x0)
    np.testing.assert_allclose(y, foot_y(p))
    np.testing.assert_allclose(z, z0)
    stride = x0 - 0.02 - 0.01
    x, y, z = foot_xyz(r, theta, p, 1.0, 0.01, direction_rad=np.pi / 2)
    np.testing.assert_allclose(x, 0.03, atol=1e-12)           # the stride centre stays
    np.testing.assert_allclose(y - foot_y(p), stride, atol=1e-12)  # the stride runs sideways
    x, y, _ = foot_xyz(r, theta, p, 1.0, 0.01, direction_rad=np.pi)
    np.testing.assert_allclose(x - 0.03, -stride, atol=1e-12)  # backwards
    psi = np.array([0.0, 0.5, -1.0, 2.5])
    x, y, _ = foot_xyz(r, theta, p, 1.0, 0.0, direction_rad=psi)
    np.testing.assert_allclose(np.hypot(x - 0.02, y - foot_y(p)), np.abs(x0 - 0.03), atol=1e-12)  # length kept


def test_leg_strides_follow_the_trunk_velocity_above_each_foot():
    feet = a1.HIP_OFFSETS_M[:, :2]
    psi, s = leg_strides(0.5, 0.0, 0.0, 0.5, feet)
    np.testing.assert_allclose(psi, 0.0)
    np.testing.assert_allclose(s, 1.0)
    psi, s = leg_strides(0.0, 0.25, 0.0, 0.5, feet)
    np.testing.assert_allclose(psi, np.pi / 2)
    np.testing.assert_allclose(s, 0.5)
    psi, s = leg_strides(0.0, 0.0, 1.0, 0.5, feet)  # turning on the spot: strides tangent to the circle
    direction = np.column_stack([np.cos(psi), np.sin(psi)])
    np.testing.assert_allclose(np.sum(direction * feet, axis=1), 0.0, atol=1e-12)
    np.testing.assert_allclose(s, np.linalg.norm(feet, axis=1) / 0.5)
    assert feet[0, 0] * direction[0, 1] - feet[0, 1] * direction[0, 0] > 0  # counter-clockwise: a left turn
    _, s = leg_strides(3.0, 0.0, 0.0, 0.5, feet, max_scale=2.0)
    np.testing.assert_allclose(s, 2.0)
    with pytest.raises(ValueError, match="nominal_m_s"):
        leg_strides(0.5, 0, 0, 0.0, feet)
    with pytest.raises(ValueError, match="finite"):
        leg_strides(np.nan, 0, 0, 0.5, feet)
    p = get_preset("trot").params
    assert nominal_speed_m_s(p) == pytest.approx(2 * p.d_step_m * np.sqrt(p.mu) * p.omega_stance_rad_s / np.pi)


# ------------------------------------------------------------ steered gaits
def _steered(turn=0.0, lateral=0.0, heading=None, seed=0, duration=4.0):
    preset = get_preset("trot")
    from cpg.heading import HeadingCorrection

    config = RolloutConfig(duration_s=duration, seed=seed, turn_rate_rad_s=turn, lateral_m_s=lateral,
                           heading=HeadingCorrection(enabled=preset.heading_correction if heading is None else heading))
    log = run_cpg_rollout(preset.params, config)
    return rollout_metrics(preset.params, config, log)


@pytest.mark.parametrize("turn", [0.6, -0.6])
def test_hand_tuned_trot_turns_at_the_commanded_rate(turn):
    """Closed loop (the trot's heading correction holding yaw on turn · t): within 15 %, no fall."""
    m = _steered(turn=turn)
    assert not m["fell"]
    assert m["turn_rate_rad_s"] == pytest.approx(turn, rel=0.15)


def test_open_loop_steering_turns_the_right_way_and_straight_does_not():
    left, straight = _steered(turn=0.6, heading=False), _steered(heading=False)
    assert not left["fell"] and not straight["fell"]
    assert left["turn_rate_rad_s"] > 0.2 and abs(straight["turn_rate_rad_s"]) < 0.1


@pytest.mark.parametrize("lateral", [0.15, -0.15])
def test_hand_tuned_trot_side_steps(lateral):
    m = _steered(lateral=lateral)
    assert not m["fell"]
    assert np.sign(m["body_lateral_speed_m_s"]) == np.sign(lateral)
    assert abs(m["body_lateral_speed_m_s"]) == pytest.approx(0.15, rel=0.4)
    assert abs(m["turn_rate_rad_s"]) < 0.1


def test_rollout_config_refuses_impossible_steering():
    with pytest.raises(ValueError, match="turn_rate_rad_s"):
        RolloutConfig(turn_rate_rad_s=5.0)
    with pytest.raises(ValueError, match="lateral_m_s"):
        RolloutConfig(lateral_m_s=np.nan)


# --------------------------------------------------------- the env channel
def _trot_env(task="forward", task_options=None, seed=0):
    """The hand-tuned trot in the env's CPG mode (stride scales) with the step-direction channel."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task=task, task_options=task_options,
                        action_options={"cpg": get_preset("trot").params, "cpg_action": "stride_scale",
                                        "cpg_steering": True})
    e.reset(seed=seed)
    return e


@pytest.mark.parametrize("a", [0.5, -0.5])
def test_step_direction_channel_walks_the_trot_sideways_in_pybullet(a):
    """Every leg's step direction at ±π/2 (a = ±0.5, half strides): the trunk moves to that side
    more than along its length; straight (a = 0) it walks forwards; the foot targets leave the
    hips' sagittal planes."""
    moved = {}
    for psi in (a, 0.0):
        e = _trot_env()
        assert e.action_space.shape == (8,)
        start = e.state.base_position.copy()
        spread = []
        for _ in range(300):
            _, _, terminated, _, _ = e.step(np.r_[np.full(4, -0.5), np.full(4, psi)])
            assert not terminated
            spread.append(np.ptp(e.targets.feet[:, :, 1], axis=0).max())
        moved[psi] = e.state.base_position - start
        assert (max(spread) > 0.005) == (psi != 0.0)
        e.close()
    side = moved[a]
    assert np.sign(side[1]) == np.sign(a) and abs(side[1]) > 0.3 and abs(side[1]) > abs(side[0])
    assert moved[0.0][0] > 0.2 and abs(moved[0.0][1]) < 0.1


def test_action_config_refuses_a_bad_steering_range():
    from env.actions import ActionConfig

    with pytest.raises(ValueError, match="cpg_steering_max_rad"):
        ActionConfig(cpg_steering=True, cpg_steering_max_rad=4.0)
    assert ActionConfig(cpg_steering=True).cpg_channels() == ("mu", "omega", "step_direction")


def _prior_env(command, seed=0):
    """The hand-tuned trot (stride scales) steered by the planar command through the steering
    prior, its step-direction corrections at 0, the yaw hidden from the observation."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                        task_options={"command_vx_m_s": 0.5, "command_vy_m_s": 0.0, "command_yaw_rad_s": 0.0},
                        observation_options={"heading_free": True},
                        action_options={"cpg": get_preset("trot").params, "cpg_action": "stride_scale",
                                        "cpg_steering": True, "cpg_steering_prior": True,
                                        "cpg_steering_max_rad": 0.5})
    e.reset(seed=seed)
    e.set_command(command)
    return e


def test_command_steering_directions_and_stride_ratios():
    """The prior of a command: straight ahead ψ = 0, sideways ψ = ±π/2, backwards π, all with
    ratio 1; turning in place every stride runs perpendicular to its foot's radius; turning
    while walking the outer (right, for a left turn) strides are the longer ones, mean 1."""
    from env.actions import ActionConfig, ActionMapper, MotorControlMode, stride_centres_m

    mapper = ActionMapper(MotorControlMode.CPG, ActionConfig(cpg_steering=True, cpg_steering_prior=True), 10, 0.001)
    for command, psi in [((1.0, 0, 0), 0.0), ((0, 0.4, 0), np.pi / 2), ((0, -0.4, 0), -np.pi / 2),
                         ((-0.5, 0, 0), np.pi)]:
        directions, ratio = mapper.command_steering(command)
        np.testing.assert_allclose(np.cos(directions - psi), 1.0, atol=1e-12)
        np.testing.assert_allclose(ratio, 1.0)
    centres = stride_centres_m(mapper.config.cpg)
    directions, ratio = mapper.command_steering((0, 0, 0.8))
    along = np.column_stack([np.cos(directions), np.sin(directions)])
    np.testing.assert_allclose(np.sum(along * centres, axis=1), 0.0, atol=1e-12)
    assert np.all(centres[:, 0] * along[:, 1] - centres[:, 1] * along[:, 0] > 0)  # counter-clockwise: a left turn
    np.testing.assert_allclose(ratio, np.hypot(*centres.T) / np.hypot(*centres.T).mean())
    _, ratio = mapper.command_steering((0.8, 0, 0.6))
    right = a1.LEG_SIDE_SIGN < 0
    assert np.all(ratio[right] > 1.0) and np.all(ratio[~right] < 1.0) and np.isclose(ratio.mean(), 1.0)
    np.testing.assert_allclose(mapper.command_steering((0, 0, 0))[1], 1.0)


@pytest.mark.parametrize("command, axis, sign", [((0.0, 0.3, 0.0), "vy", 1), ((0.0, -0.3, 0.0), "vy", -1),
                                                 ((0.0, 0.0, 0.8), "yaw", 1), ((0.0, 0.0, -0.8), "yaw", -1)])
def test_steering_prior_walks_the_trot_where_the_command_points_in_pybullet(command, axis, sign):
    """With the prior and zero corrections, the trot side-steps (body frame) or turns the
    commanded way in PyBullet (1.5 s: untrained, side-stepping also yaws and rolls it, which is
    what the policy learns to correct); the observation's yaw stays 0 while the trunk's turns,
    roll and pitch pass through."""
    e = _prior_env(command)
    sl = e.observation_layout["base_rpy"]
    start = e.state.base_position.copy()
    yaws, body = [], []
    for _ in range(150):
        obs, _, terminated, _, _ = e.step(np.zeros(8))
        assert not terminated
        yaws.append(e.state.base_rpy[2])
        body.append(e.state.base_linear_velocity_body[:2])
        np.testing.assert_allclose(obs[sl], [*e.state.base_rpy[:2], 0.0], atol=1e-5)
    vx, vy = np.mean(body[50:], axis=0)
    turned = np.unwrap(yaws)[-1] - yaws[0]
    moved = e.state.base_position - start
    e.close()
    assert abs(turned) > 0.2  # the yaw the observation hides is not 0
    if axis == "vy":
        assert sign * vy > 0.2 and abs(vy) > 2 * abs(vx)
    else:
        assert sign * turned > 1.0 and np.hypot(*moved[:2]) < 0.3


def test_steering_prior_needs_the_channel_and_a_planar_command():
    from env.actions import ActionConfig

    with pytest.raises(ValueError, match="needs cpg_steering"):
        ActionConfig(cpg_steering_prior=True)
    with pytest.raises(ValueError, match="planar velocity command"):
        QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                        action_options={"cpg_steering": True, "cpg_steering_prior": True})


# ---------------------------------------------------------- planar command
PLANAR = {"command_vx_m_s": [-0.5, 1.5], "command_vy_m_s": [-0.5, 0.5], "command_yaw_rad_s": [-1.0, 1.0]}


def test_task_config_planar_command_validation_and_sampling():
    c = TaskConfig(name="velocity", **PLANAR)
    assert c.planar and not TaskConfig(name="velocity").planar
    assert "lin_vel_tracking" in c.resolved_weights() and "velocity_tracking" not in c.resolved_weights()
    rng = np.random.default_rng(0)
    draws = np.array([c.sample_planar(rng) for _ in range(500)])
    assert np.all(draws.min(axis=0) >= [-0.5, -0.5, -1.0]) and np.all(draws.max(axis=0) <= [1.5, 0.5, 1.0])
    assert np.all(np.ptp(draws, axis=0) > [1.5, 0.8, 1.6])
    zero = TaskConfig(name="velocity", zero_command_share=0.3, **PLANAR)
    draws = np.array([zero.sample_planar(rng) for _ in range(1000)])
    share = np.mean(np.all(draws == 0, axis=1))
    assert 0.25 < share < 0.35
    single = TaskConfig(name="velocity", zero_command_share=0.1, single_axis_share=0.5, **PLANAR)
    draws = np.array([single.sample_planar(rng) for _ in range(3000)])
    alone = np.count_nonzero(draws, axis=1) == 1
    assert 0.40 < np.mean(alone) < 0.50 and 0.07 < np.mean(np.all(draws == 0, axis=1)) < 0.13
    for axis in range(3):   # each axis alone about equally often, over its whole range
        mine = draws[alone & (draws[:, axis] != 0), axis]
        assert 0.12 < len(mine) / len(draws) < 0.18 and np.ptp(mine) > 0.8 * np.ptp(single.planar_ranges()[axis])
    np.testing.assert_array_equal(TaskConfig(name="velocity", **PLANAR).sample_planar(np.random.default_rng(3)),
                                  TaskConfig(name="velocity", single_axis_share=0.0, **PLANAR).sample_planar(
                                      np.random.default_rng(3)))
    turning = TaskConfig(name="velocity", single_axis_share=0.3, walk_turn_share=0.5, **PLANAR)
    draws = np.array([turning.sample_planar(rng) for _ in range(3000)])
    walk_turn = (draws[:, 1] == 0) & (draws[:, 0] != 0) & (draws[:, 2] != 0)
    assert 0.30 < np.mean(walk_turn) < 0.40             # 0.7 × 0.5 of the draws
    assert np.ptp(draws[walk_turn, 0]) > 1.8 and np.ptp(draws[walk_turn, 2]) > 1.8
    assert 0.25 < np.mean(np.count_nonzero(draws, axis=1) == 1) < 0.35
    assert 0.30 < np.mean(np.count_nonzero(draws, axis=1) == 3) < 0.40
    edges = TaskConfig(name="velocity", edge_share=1.0, **PLANAR)
    draws = np.array([edges.sample_planar(rng) for _ in range(2000)])
    low, high = edges.planar_ranges().T
    quarter = (high - low) / 4
    near_low, near_high = draws <= low + quarter + 1e-12, draws >= high - quarter - 1e-12
    assert np.all(near_low | near_high) and np.all(draws >= low) and np.all(draws <= high)
    corners = {tuple(row) for row in near_high.astype(int)}
    assert len(corners) == 8                             # every corner of the box
    assert np.all(np.abs(near_high.mean(axis=0) - 0.5) < 0.05)
    only_yaw = TaskConfig(name="velocity", command_yaw_rad_s=0.5)
    np.testing.assert_array_equal(only_yaw.sample_planar(rng), [0.0, 0.0, 0.5])
    ramp = TaskConfig(name="velocity", command_ramp_s=1.0, command_ramp_start_m_s=0.5, **PLANAR)
    np.testing.assert_allclose(ramp.planar_at(np.array([1.5, 0.3, -0.4]), 0.5), [1.0, 0.3, -0.4])
    for bad, match in [({"name": "traverse", "command_vx_m_s": 1.0}, "needs the velocity task"),
                       ({"name": "traverse", "command_resample_s": 5.0}, r"\['command_resample_s'\] are for the planar"),
                       ({"name": "velocity", "walk_turn_share": 0.4}, "which this task has not"),
                       ({"name": "velocity", "command_vy_m_s": [0.5, -0.5]}, "ranges"),
                       ({"name": "velocity", "command_yaw_rad_s": 9.0}, "ranges"),
                       ({"name": "velocity", "command_vx_m_s": 1.0, "zero_command_share": 1.5}, "zero_command_share"),
                       ({"name": "velocity", "command_vx_m_s": 1.0, "single_axis_share": -0.1}, "single_axis_share"),
                       ({"name": "velocity", "command_vx_m_s": 1.0, "walk_turn_share": 1.2}, "walk_turn_share"),
                       ({"name": "velocity", "command_vx_m_s": 1.0, "edge_share": float("nan")}, "edge_share"),
                       ({"name": "velocity", "command_vx_m_s": 1.0, "command_resample_s": 0.0}, "command_resample_s"),
                       ({"name": "velocity", "command_vx_m_s": [1.0, 2.0, 3.0]}, "number or")]:
        with pytest.raises(ValueError, match=match):
            TaskConfig(**bad)


def test_env_observes_the_planar_command_and_redraws_it_on_time():
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                        task_options={**PLANAR, "command_resample_s": 0.5},
                        action_options={"cpg": {"coupling_strength": 4.0}, "cpg_steering": True})
    obs, info = e.reset(seed=5)
    sl = e._layout.slices["command"]
    assert sl.stop - sl.start == 3
    np.testing.assert_allclose(e.raw_observation[sl], info["command"])
    first = list(info["command"])
    seen = []
    for k in range(60):
        _, _, _, _, info = e.step(np.zeros(12))
        seen.append(info["command"])
        np.testing.assert_allclose(e.raw_observation[sl], e.config.task.planar_at(e.command, (k + 1) * 0.01))
    assert seen[48] == first and seen[49] != first  # redrawn after the step that reaches 0.5 s
    assert seen[98 - 50] == seen[48]
    e.set_command([0.3, -0.2, 0.4])
    np.testing.assert_allclose(e.command, [0.3, -0.2, 0.4])
    e.set_command(0.7)
    np.testing.assert_allclose(e.command, [0.7, 0.0, 0.0])
    with pytest.raises(ValueError, match="within"):
        e.set_command([0.0, 0.0, 9.0])
    with pytest.raises(ValueError, match="forward speed or"):
        e.set_command([1.0, 2.0])
    obs, info = e.reset(seed=6, options={"command": [1.0, 0.0, -0.5]})
    assert info["command"] == [1.0, 0.0, -0.5]
    e.close()
    plain = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity")
    plain.reset(seed=0)
    assert plain._layout.slices["command"].stop - plain._layout.slices["command"].start == 1
    with pytest.raises(ValueError, match="forward speed only"):
        plain.set_command([1.0, 0.0, 0.2])
    plain.close()


# ----------------------------------------------------------------- teleop
def _press(*keys):
    return {k: KEY_TRIGGERED for k in keys}


def test_keyboard_teleop_maps_keys_to_commands_within_the_ranges():
    ranges = np.array([[-0.5, 1.5], [-0.5, 0.5], [-1.0, 1.0]])
    t = KeyboardTeleop(ranges)
    np.testing.assert_allclose(t.update(_press(pb.B3G_UP_ARROW)), [0.1, 0.0, 0.0])
    np.testing.assert_allclose(t.update(_press(ord("w"))), [0.2, 0.0, 0.0])
    np.testing.assert_allclose(t.update(_press(ord("a"), ord("q"))), [0.2, 0.1, 0.2])
    np.testing.assert_allclose(t.update(_press(pb.B3G_RIGHT_ARROW)), [0.2, 0.0, 0.2])
    np.testing.assert_allclose(t.update(_press(ord("e"))), [0.2, 0.0, 0.0])
    np.testing.assert_allclose(t.update({ord("w"): pb.KEY_IS_DOWN}), [0.2, 0.0, 0.0])  # held, not a new press
    for _ in range(10):
        t.update(_press(ord("d")))
    np.testing.assert_allclose(t.command, [0.2, -0.5, 0.0])  # clipped at the range
    for _ in range(20):
        t.update(_press(pb.B3G_DOWN_ARROW))
    np.testing.assert_allclose(t.command[0], -0.5)
    np.testing.assert_allclose(t.update(_press(ord(" "))), [0.0, 0.0, 0.0])
    np.testing.assert_allclose(stick_command([1.0, -1.0, 0.05], ranges), [1.5, -0.5, 0.0])
    np.testing.assert_allclose(stick_command([-0.5, 0.5, -1.0], ranges), [-0.25, 0.25, -1.0])


def test_gamepad_without_pygame_is_a_clear_error(monkeypatch):
    import sys

    from utils.teleop import GamepadTeleop

    monkeypatch.setitem(sys.modules, "pygame", None)  # as if the teleop extra were not installed
    with pytest.raises(RuntimeError, match="needs pygame"):
        GamepadTeleop(np.zeros((3, 2)))


def test_teleop_driver_sets_the_env_command_from_scripted_keys():
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", task_options=PLANAR,
                        action_options={"cpg": {"coupling_strength": 4.0}, "cpg_steering": True})
    e.reset(seed=0)

    class Scripted:
        """Key presses at given poll numbers, through the real keyboard mapping."""

        def __init__(self):
            self.keys = KeyboardTeleop(e.config.task.planar_ranges())
            self.polls = 0
            self.script = {2: (ord("w"),), 4: (ord("a"), ord("q"))}

        def poll(self, client):
            self.polls += 1
            return self.keys.update(_press(*self.script.get(self.polls, ())))

    driver = TeleopDriver(Scripted(), poll_s=0.05)
    for k in range(30):
        driver(e, k * 0.01)
        e.step(np.zeros(12))
    np.testing.assert_allclose(e.command, [0.1, 0.1, 0.2])
    assert [c for _, c in driver.changes] == [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.1, 0.1, 0.2]]
    e.close()


# --------------------------------------------------------------- schedules
def test_command_schedule_parses_rows_and_refuses_bad_files():
    s = CommandSchedule.from_text("# t vx vy wz\n0 1.0 0 0\n2, 0.5, 0, 0.8\n\n5 0 0.3 0  # side\n")
    assert s.times_s == (0.0, 2.0, 5.0) and s.end_s == 8.0
    np.testing.assert_allclose(s.command_at(1.99), [1.0, 0.0, 0.0])
    np.testing.assert_allclose(s.command_at(2.0), [0.5, 0.0, 0.8])
    np.testing.assert_allclose(s.command_at(7.5), [0.0, 0.3, 0.0])
    assert [seg[:2] for seg in s.segments()] == [(0.0, 2.0), (2.0, 5.0), (5.0, 8.0)]
    straight = CommandSchedule.from_text("0 0.5 0.1 0\n", end_s=2.0).path(0.01)
    np.testing.assert_allclose(straight[-1], [1.0, 0.2], atol=1e-9)
    circle = CommandSchedule.from_text("0 0.6 0 0.6\n", end_s=2 * np.pi / 0.6).path(0.001)
    np.testing.assert_allclose(circle[-1], [0.0, 0.0], atol=5e-3)  # one full turn closes the loop
    assert circle[:, 1].max() == pytest.approx(2.0, abs=5e-3)  # radius v / w = 1 m, to the left
    for text, match in [("", "no rows"), ("0 1 0\n", "expected 4"), ("1 1 0 0\n", "start at 0"),
                        ("0 1 0 0\n0 1 0 0\n", "increase"), ("0 a 0 0\n", "not numbers"), ("0 nan 0 0\n", "finite")]:
        with pytest.raises(ValueError, match=match):
            CommandSchedule.from_text(text)


def test_policy_episode_reports_per_segment_errors_against_pybullet():
    """A scripted drive with the steered hand-tuned trot as the 'policy': each segment's mean
    velocity is PyBullet's body-frame base velocity averaged over the segment after its settle."""
    import gymnasium as gym

    from evaluation.rollouts import policy_episode

    e = _trot_env(task="velocity", task_options=PLANAR)
    env = gym.wrappers.TimeLimit(e, max_episode_steps=300)
    schedule = CommandSchedule.from_text("0 0.3 0 0\n1.5 0.3 0 0.6\n", end_s=3.0)
    params = get_preset("trot").params
    centres = a1.HIP_OFFSETS_M[:, :2] + np.column_stack([np.full(4, params.x_offset_m), foot_y(params)])
    samples = []

    def act(obs):
        samples.append((e.state.base_linear_velocity_body[0], e.state.base_angular_velocity_body[2]))
        nominal = nominal_speed_m_s(params)
        psi, scale = leg_strides(nominal, 0.0, e.command[2], nominal, centres)
        return np.r_[np.clip(scale - 1.0, -1, 1), psi / np.pi]

    out = policy_episode(env, act, seed=1, schedule=schedule, settle_s=0.5, record=False)
    assert [seg["command"] for seg in out["segments"]] == [[0.3, 0.0, 0.0], [0.3, 0.0, 0.6]]
    first, second = out["segments"]
    assert first["steps_measured"] == 100 and second["steps_measured"] == 100
    # The velocity after step k is what act() sees before step k + 1.
    v = np.array(samples[1:] + [(e.state.base_linear_velocity_body[0], e.state.base_angular_velocity_body[2])])
    np.testing.assert_allclose(first["velocity"][0], v[50:150, 0].mean(), rtol=1e-9)
    np.testing.assert_allclose(second["velocity"][2], v[200:300, 1].mean(), rtol=1e-9)
    np.testing.assert_allclose(second["error"][2], abs(second["velocity"][2] - 0.6), rtol=1e-9)
    assert second["velocity"][2] > 0.3 and abs(first["velocity"][2]) < 0.15  # the turn segment turned left
    env.close()


@pytest.mark.slow
def test_init_from_a_forward_speed_policy_into_planar_steering_then_scripted_replay(tmp_path, capsys):
    """A forward-speed CPG policy starts a planar-command run with the step-direction channel:
    the carried actions are the source's, the new ones 0 (learning rate 0); the new run replays
    from a command schedule (per-segment errors in eval.json, the path plot) and from 3-D
    commands; bad requests exit 2 with a clear message."""
    import json

    import yaml
    from conftest import warm_started_pair
    from stable_baselines3 import PPO

    from training.warm_start import warm_start_maps

    base = {"env": {"max_episode_steps": 60},
            "training": {"n_envs": 2, "checkpoint_freq": 128, "eval_freq": 128, "eval_episodes": 1},
            "hyperparams": {"n_steps": 64, "batch_size": 64, "n_epochs": 2, "policy_kwargs": {"net_arch": [32, 32]}}}
    omni = {**base, "env": {**base["env"], "task_options": {"command_vx_m_s": [-0.5, 1.5],
                                                              "command_vy_m_s": [-0.5, 0.5],
                                                              "command_yaw_rad_s": [-1.0, 1.0]},
                            "action_options": {"cpg_steering": True}}}
    source, tuned, stdout = warm_started_pair(tmp_path, base, omni)
    assert "6 observation entries and 4 actions are new" in stdout
    a, b = PPO.load(source / "model.zip", device="cpu"), PPO.load(tuned / "model.zip", device="cpu")
    maps = warm_start_maps(source, yaml.safe_load((tuned / "config.yaml").read_text()))
    obs = np.random.default_rng(0).uniform(-1, 1, (6, b.observation_space.shape[0])).astype(np.float32)
    kept = maps.obs >= 0
    source_obs = np.empty((6, a.observation_space.shape[0]), np.float32)
    source_obs[:, maps.obs[kept]] = obs[:, kept]
    pa, pb_ = a.predict(source_obs, deterministic=True)[0], b.predict(obs, deterministic=True)[0]
    np.testing.assert_allclose(pb_[:, :8], pa, atol=1e-6)
    np.testing.assert_allclose(pb_[:, 8:], 0.0, atol=1e-7)

    schedule = tmp_path / "drive.txt"
    schedule.write_text("0 0.8 0 0\n1.5 0.5 0.0 0.5\n")
    import load_sb3

    assert load_sb3.main([str(tuned), "--command-schedule", str(schedule), "--episodes", "1", "--out",
                          str(tmp_path / "ev"), "--settle", "0.5"]) == 0
    ev = json.loads((tmp_path / "ev" / "eval.json").read_text())
    segments = ev["schedule"]["segments"]
    assert [s["command"] for s in segments] == [[0.8, 0.0, 0.0], [0.5, 0.0, 0.5]]
    assert ev["episode_length_mean"] == 300  # the schedule sets the episode's length (3 s)
    assert all(len(s["error_mean"]) == 3 and np.all(np.isfinite(s["error_mean"])) for s in segments)
    assert (tmp_path / "ev" / "path.png").stat().st_size > 10_000
    assert load_sb3.main([str(tuned), "--command", "1.0,0.2,-0.3", "0.5", "--episodes", "1", "--out",
                          str(tmp_path / "e3")]) == 0
    ev = json.loads((tmp_path / "e3" / "eval.json").read_text())
    assert set(ev["per_command"]) == {"1,0.2,-0.3", "0.5,0,0"}
    assert [e["command"] for e in ev["per_episode"]] == [[1.0, 0.2, -0.3], [0.5, 0.0, 0.0]]
    for e in ev["per_episode"]:
        np.testing.assert_allclose(e["planar_error"], np.abs(np.subtract(e["settled_velocity"], e["command"])))
    for args, message in [((source, "--command", "1,0,0.2"), "forward speed only"),
                          ((tuned, "--teleop"), "--teleop needs --gui"),
                          ((source, "--command-schedule", schedule), "needs a planar-command policy"),
                          ((tuned, "--command", "1,2"), "one finite number or three"),
                          ((tuned, "--command", "0.5", "0", "0.3"), "--command 0.5,0,0.3")]:
        with pytest.raises(SystemExit) as bad:
            load_sb3.main([*map(str, args), "--episodes", "1", "--out", str(tmp_path / "bad")])
        assert bad.value.code == 2 and message in capsys.readouterr().err


def test_negative_planar_commands_parse_as_values():
    import load_sb3

    args = load_sb3.build_parser().parse_args(["models/flat", "--command", "-0.4,0,0.5", "1.0", "-0.5", "--episodes",
                                               "2"])
    assert [load_sb3.parse_command(c, planar=True) for c in args.command] == [[-0.4, 0.0, 0.5], [1.0, 0.0, 0.0],
                                                                              [-0.5, 0.0, 0.0]]
    assert args.episodes == 2
    with pytest.raises(ValueError, match="forward speed only"):
        load_sb3.parse_command("-0.4,0,0.5", planar=False)


# ------------------------------------------------------------- duty factor
def _phases(config, action, steps):
    """The oscillators' phases (steps, 4) after each control step of a constant action."""
    from env.actions import ActionMapper, MotorControlMode

    mapper = ActionMapper(MotorControlMode.CPG, config, 10, 0.001)
    mapper.reset(None)
    out = []
    for _ in range(steps):
        mapper.targets(mapper.validate(action))
        out.append(mapper.network.theta)
    return mapper, np.array(out)


@pytest.mark.parametrize("duty", [None, 0.6, 0.7])
def test_duty_factor_splits_the_cycle_and_keeps_the_commanded_period(duty):
    """The modulate action's ω at 2 Hz: every leg spends the duty factor of its time in stance
    (sin θ < 0; half with None) to within the 10 ms the env holds each speed (2 % of a cycle),
    and completes 2 cycles a second either way."""
    from env.actions import ActionConfig

    config = ActionConfig(cpg={"coupling_strength": 0.0}, cpg_duty_factor=duty)
    omega = 2 * np.pi * 2.0
    lo, hi = config.omega_range_rad_s
    action = np.r_[np.zeros(4), np.full(4, (omega - 0.5 * (lo + hi)) / (0.5 * (hi - lo)))]
    _, theta = _phases(config, action, 2000)   # 20 s at 10 ms: 40 cycles
    stance = np.mean(np.sin(theta) < 0, axis=0)
    np.testing.assert_allclose(stance, 0.5 if duty is None else duty, atol=0.02)
    cycles = np.unwrap(theta, axis=0)
    np.testing.assert_allclose((cycles[-1] - cycles[0]) / (2 * np.pi) / (1999 * 0.01), 2.0, rtol=0.01)


def test_duty_factor_touchdown_prediction_matches_the_oscillators():
    """``touchdowns`` (foothold adaptation's clock) predicts when each leg next reaches θ = π
    with the split speeds: within a control step of when the network gets there."""
    from env.actions import ActionConfig

    config = ActionConfig(cpg={"coupling_strength": 0.0}, cpg_duty_factor=0.7)
    action = np.r_[np.zeros(4), np.full(4, -0.5)]           # ω = 3π rad/s: 1.5 Hz
    mapper, _ = _phases(config, action, 37)
    _, t_pred = mapper.touchdowns()
    _, theta = _phases(config, action, 37 + 120)
    # steps after the 37th until each leg's phase passes π (swing → stance)
    crossed = (np.sin(theta[37:-1]) > 0) & (np.sin(theta[38:]) <= 0)
    first = np.argmax(crossed, axis=0) + 1
    np.testing.assert_allclose(t_pred, first * 0.01, atol=0.011)


def test_duty_factor_needs_the_modulate_action_and_a_sensible_share():
    from env.actions import ActionConfig

    with pytest.raises(ValueError, match="needs cpg_action: modulate"):
        ActionConfig(cpg_action="stride_scale", cpg_duty_factor=0.7)
    for bad in (0.1, 0.95, float("nan")):
        with pytest.raises(ValueError, match="cpg_duty_factor must lie in"):
            ActionConfig(cpg_duty_factor=bad)


def _constant_action_walks(config_name: str, commands, seed: int = 1):
    """Per command and constant action (μ 1, 1.5, 2 x 2, 3 Hz on every leg, no step-direction
    correction) of the omni recipe's stage ``config_name``'s env, 4 s each in PyBullet: (command, μ, Hz,
    fell, mean body-frame (vx, vy, ω) after the first second, or None if it fell)."""
    from training.recipes import stage_config_of
    from utils.config import env_kwargs

    kwargs = env_kwargs(stage_config_of(f"recipes/omni.yaml:{config_name}"))
    kwargs["task_options"] = dict(kwargs["task_options"], command_resample_s=None)
    e = QuadrupedGymEnv(**kwargs)
    out = []
    for command in commands:
        for mu in (1.0, 1.5, 2.0):
            for hz in (2.0, 3.0):
                action = np.r_[np.full(4, (mu - 2.5) / 1.5), np.full(4, hz / 3.0 - 1.0), np.zeros(4)]
                e.reset(seed=seed, options={"command": command})
                moved, fell = [], False
                for k in range(400):
                    _, _, fell, _, _ = e.step(action)
                    if fell:
                        break
                    if k >= 100:
                        moved.append([*e.state.base_linear_velocity_body[:2], e.state.base_angular_velocity_body[2]])
                out.append((command, mu, hz, fell, None if fell else np.mean(moved, axis=0)))
    e.close()
    return out


def _standing(config_name: str, commands, seed: int = 1):
    """:func:`_constant_action_walks` without the cells that fell: (command, μ, Hz, mean (vx, vy, ω))."""
    return [(command, mu, hz, moved) for command, mu, hz, fell, moved in _constant_action_walks(config_name, commands, seed)
            if not fell]


@pytest.mark.slow
def test_wide_long_stance_trot_walks_backwards_and_sideways_where_the_even_one_rolls_over():
    """recipes/omni.yaml:omni_wide's gait (feet 6 cm out, duty 0.7) under the steering prior, six
    constant actions (μ 1, 1.5, 2 × 2, 3 Hz, no step-direction correction) per command,
    backwards and either side, 4 s each in PyBullet: most walk, and every one that stands moves
    the commanded way (body frame); recipes/omni.yaml:omni's gait (feet under the hips, even split)
    rolls over on most of the same actions (what stopped the first omni stage, docs/steering.md;
    measured 15 and 5 of 18)."""
    commands = [(-0.4, 0.0, 0.0), (0.0, 0.4, 0.0), (0.0, -0.4, 0.0)]
    stood = {name: _standing(name, commands) for name in ("omni", "omni_wide")}
    for command, mu, hz, (vx, vy, _) in stood["omni_wide"]:
        assert (vx < -0.1) if command[0] < 0 else (vy * np.sign(command[1]) > 0.05), (command, mu, hz)
    assert len(stood["omni_wide"]) >= 12 and len(stood["omni"]) <= 8, {k: len(v) for k, v in stood.items()}


# ------------------------------------------------- foot-placement feedback
def test_placement_feedback_moves_each_stride_centre_by_the_velocity_error_above_it():
    """Zero error, no shift; a trunk too fast to the left puts every foot further left by
    gain x error; a trunk turning faster than commanded shifts each foot along the tangent of
    its radius (front feet left, hind feet right, for a left turn); clipped; NaN refused."""
    from cpg.steering import placement_feedback
    from env.actions import stride_centres_m

    centres = stride_centres_m(CPGParams())
    np.testing.assert_allclose(placement_feedback((0.3, 0.2), 0.5, (0.3, 0.2, 0.5), centres, 0.1, 0.08), 0.0)
    shift = placement_feedback((0.0, 0.4), 0.0, (0.0, 0.1, 0.0), centres, 0.1, 0.08)
    np.testing.assert_allclose(shift, np.tile([0.0, 0.03], (4, 1)), atol=1e-12)
    shift = placement_feedback((0.0, 0.0), 0.6, (0.0, 0.0, 0.0), centres, 0.1, 0.08)
    np.testing.assert_allclose(np.sum(shift * centres, axis=1), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.hypot(*shift.T), 0.06 * np.hypot(*centres.T))
    front = centres[:, 0] > 0
    assert np.all(shift[front, 1] > 0) and np.all(shift[~front, 1] < 0)
    np.testing.assert_allclose(placement_feedback((3.0, -3.0), 0.0, (0.0, 0.0, 0.0), centres, 0.1, 0.08),
                               np.tile([0.08, -0.08], (4, 1)))
    with pytest.raises(ValueError, match="finite"):
        placement_feedback((np.nan, 0.0), 0.0, (0.0, 0.0, 0.0), centres, 0.1, 0.08)


def test_env_feedback_shifts_the_foot_targets_by_pybullets_own_velocity_error():
    """recipes/omni.yaml:omni_feedback's env, turning so the heading moves: at every step the foot
    targets differ from the same step without feedback by gain x (v - command) computed here
    from PyBullet's base velocity, rotated into the trunk frame, at the trunk point above each
    foot (clipped to 8 cm)."""
    import copy
    from pathlib import Path

    from env.actions import stride_centres_m
    from training.recipes import stage_config_of
    from utils.config import env_kwargs

    kwargs = env_kwargs(stage_config_of("recipes/omni.yaml:omni_feedback"))
    kwargs["task_options"] = dict(kwargs["task_options"], command_resample_s=None, command_ramp_s=0.0)
    e = QuadrupedGymEnv(**kwargs)
    command = (0.3, 0.2, 0.8)
    e.reset(seed=3, options={"command": command})
    uid, cid = e.robot.uid, e.client_id
    centres = stride_centres_m(e._mapper.config.cpg)
    action = np.r_[np.full(4, -0.5), np.full(4, -0.2), np.zeros(4)]
    largest = 0.0
    for k in range(80):
        v_world, w_world = (np.array(v) for v in pb.getBaseVelocity(uid, physicsClientId=cid))
        rot = np.array(pb.getMatrixFromQuaternion(pb.getBasePositionAndOrientation(uid, physicsClientId=cid)[1],
                                                  physicsClientId=cid)).reshape(3, 3)
        v_body, w_body = rot.T @ v_world, rot.T @ w_world
        dw = w_body[2] - command[2]
        error = np.column_stack([v_body[0] - command[0] - dw * centres[:, 1], v_body[1] - command[1] + dw * centres[:, 0]])
        expected = np.clip(0.1 * error, -0.08, 0.08)
        reference = copy.deepcopy(e._mapper)
        psi, ratio = reference.command_steering(e.command_now())
        without = reference.targets(action, None, ratio, psi)
        e.step(action)
        got = e._targets
        np.testing.assert_allclose(got.feet[..., 0] - without.feet[..., 0], np.broadcast_to(expected[:, 0], (10, 4)),
                                   atol=1e-9)
        np.testing.assert_allclose(got.feet[..., 1] - without.feet[..., 1], np.broadcast_to(expected[:, 1], (10, 4)),
                                   atol=1e-9)
        largest = max(largest, float(np.abs(expected).max()))
    heading = e.state.base_rpy[2]
    e.close()
    assert largest > 0.02 and abs(heading) > 0.3, (largest, heading)


@pytest.mark.slow
def test_feedback_makes_side_steps_and_turns_on_the_spot_stand_where_the_wide_trot_rolls_over():
    """The constant-action probe of docs/steering.md in PyBullet, one seed: 6 actions (μ 1,
    1.5, 2 x 2, 3 Hz, no corrections) per command, side-stepping at ±0.5 m/s and turning on
    the spot at ±1 rad/s, 4 s each. With the feedback (recipes/omni.yaml:omni_feedback) all 24
    stand and each moves the commanded way; recipes/omni.yaml:omni_wide's gait without it rolls
    over in some (measured 24 and 19)."""
    commands = [(0.0, 0.5, 0.0), (0.0, -0.5, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0)]
    stood = {name: _standing(name, commands) for name in ("omni_wide", "omni_feedback")}
    for command, mu, hz, (_, vy, wz) in stood["omni_feedback"]:
        assert (vy * np.sign(command[1]) > 0.1) if command[1] else (wz * np.sign(command[2]) > 0.3), \
            (command, mu, hz, vy, wz)
    assert len(stood["omni_feedback"]) == 24 and len(stood["omni_wide"]) <= 21, {k: len(v) for k, v in stood.items()}


def test_feedback_needs_the_steering_channel_a_planar_command_and_sane_gains():
    from env.actions import ActionConfig

    with pytest.raises(ValueError, match="needs cpg_steering"):
        ActionConfig(cpg_velocity_feedback_s=0.1)
    for bad in (-0.1, 0.6, float("nan")):
        with pytest.raises(ValueError, match="cpg_velocity_feedback_s must lie"):
            ActionConfig(cpg_steering=True, cpg_velocity_feedback_s=bad)
    with pytest.raises(ValueError, match="cpg_velocity_feedback_max_m must lie"):
        ActionConfig(cpg_steering=True, cpg_velocity_feedback_s=0.1, cpg_velocity_feedback_max_m=0.0)
    with pytest.raises(ValueError, match="planar velocity command"):
        QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                        action_options={"cpg_steering": True, "cpg_velocity_feedback_s": 0.1})


# ------------------------------------------------- slow commands in the steering prior
def test_slow_prior_scales_strides_below_its_speed_and_leaves_faster_commands_alone():
    """With ``cpg_steering_slow_m_s`` = 0.5 the stride ratios are ‖v_i‖ / max(mean ‖v_j‖, 0.5):
    a 1 m/s walk keeps ratio 1, a 0.25 m/s one takes half strides, a zero command steps in
    place, a turn on the spot at 1 rad/s takes strides of radius / 0.5; a fast turning walk
    gets the same ratios as without it; the directions never change."""
    from env.actions import ActionConfig, ActionMapper, MotorControlMode, stride_centres_m

    def mapper(slow):
        return ActionMapper(MotorControlMode.CPG, ActionConfig(cpg_steering=True, cpg_steering_prior=True,
                                                               cpg_steering_slow_m_s=slow), 10, 0.001)

    plain, slow = mapper(0.0), mapper(0.5)
    radius = np.hypot(*stride_centres_m(slow.config.cpg).T)
    assert radius.mean() < 0.5
    for command, expected in [((1.0, 0, 0), np.ones(4)), ((0.25, 0, 0), np.full(4, 0.5)),
                              ((0, -0.1, 0), np.full(4, 0.2)), ((0, 0, 0), np.zeros(4)), ((0, 0, 1.0), radius / 0.5),
                              ((0, 0, 0.5), radius / 1.0)]:
        directions, ratio = slow.command_steering(command)
        np.testing.assert_allclose(ratio, expected, atol=1e-12, err_msg=str(command))
        np.testing.assert_allclose(directions, plain.command_steering(command)[0], atol=1e-12)
    for command in [(0.8, 0, 0.6), (-0.6, 0.3, 0.0)]:
        np.testing.assert_allclose(slow.command_steering(command)[1], plain.command_steering(command)[1], atol=1e-12)


@pytest.mark.slow
def test_slow_prior_turns_on_the_spot_at_the_commanded_rate_and_steps_in_place_in_pybullet():
    """Constant actions (μ 1, 1.5, 2 x 2, 3 Hz, no corrections), 4 s each in PyBullet, turning
    on the spot at 1 and 0.5 rad/s and at a zero command. recipes/omni.yaml:omni_feedback's prior
    turns at the gait's rate whatever the command (measured: the 0.5 rad/s turn 0.92-0.96 of the
    1 rad/s one) and walks off at 0.23-0.40 m/s at a zero command; recipes/omni.yaml:omni_slow's halves
    the turn rate with the command (0.50-0.52) and steps in place (drift at most 0.14 m/s), every
    action standing."""
    commands = [(0.0, 0.0, 1.0), (0.0, 0.0, 0.5), (0.0, 0.0, 0.0)]
    for name in ("omni_feedback", "omni_slow"):
        rows = _constant_action_walks(name, commands)
        by_action = {}
        for command, mu, hz, fell, moved in rows:
            if name == "omni_slow":
                assert not fell, (command, mu, hz)
            if not fell:
                by_action.setdefault((mu, hz), {})[command] = moved
        ratios = [a[(0.0, 0.0, 0.5)][2] / a[(0.0, 0.0, 1.0)][2] for a in by_action.values() if len(a) == 3]
        drift = [np.hypot(*a[(0.0, 0.0, 0.0)][:2]) for a in by_action.values() if len(a) == 3]
        assert len(ratios) >= 4, (name, by_action)
        if name == "omni_slow":
            assert all(0.3 < r < 0.7 for r in ratios) and max(drift) < 0.2, (ratios, drift)
        else:
            assert np.median(ratios) > 0.8 and np.median(drift) > 0.2, (ratios, drift)


def test_slow_prior_needs_the_prior_and_a_sane_speed():
    from env.actions import ActionConfig

    with pytest.raises(ValueError, match="needs cpg_steering_prior"):
        ActionConfig(cpg_steering=True, cpg_steering_slow_m_s=0.5)
    for bad in (-0.1, 4.0, float("nan")):
        with pytest.raises(ValueError, match="cpg_steering_slow_m_s must lie"):
            ActionConfig(cpg_steering=True, cpg_steering_prior=True, cpg_steering_slow_m_s=bad)


@pytest.mark.slow
def test_models_omni_walks_turns_steps_and_backs_up():
    """The shipped planar policy on seeds it was neither trained, selected nor evaluated on:
    walking straight at 0.5 m/s (where the sixth stage turned right at up to 0.8 rad/s),
    side-stepping left and right at 0.5 m/s (the right step is the left one mirrored,
    mirror_right_commands), a walking turn at 0.8 m/s (where the ninth stage turned 0.3 rad/s too
    fast), backing up at 0.5 m/s (0.24 m/s too slow there) and turning right on the spot stand
    and track within the issue's 0.15 m/s and 0.2 rad/s."""
    from pathlib import Path

    from evaluation.replay import LoadedPolicy, episode_outcomes, replay_config

    policy = LoadedPolicy(Path(__file__).resolve().parent.parent / "models" / "omni")
    config = replay_config(policy.config)
    rows = episode_outcomes(policy, config, list(range(31, 37)),
                            commands=[(0.5, 0.0, 0.0), (0.0, 0.5, 0.0), (0.0, -0.5, 0.0), (0.8, 0.0, 0.6),
                                      (-0.5, 0.0, 0.0), (0.0, 0.0, -1.0)])
    assert len(rows) == 6
    for row in rows:
        vx, vy, wz = row["planar_error"]
        assert not row["fell"] and vx < 0.15 and vy < 0.15 and wz < 0.2, row
