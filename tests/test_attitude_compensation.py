"""The CPG's attitude compensation (``cpg_attitude_compensation``) against PyBullet's link states."""

import numpy as np
import pybullet as pb
import pytest

from env import a1, kinematics
from env.actions import ActionConfig, ActionMapper, MotorControlMode, check_mode_options
from env.robot import Quadruped


@pytest.fixture
def rack_robot(empty_world):
    return Quadruped(empty_world, a1.RobotConfig(on_rack=True))


def _mapper(share: float) -> ActionMapper:
    return ActionMapper(MotorControlMode.CPG, ActionConfig(cpg_steering=True, cpg_attitude_compensation=share), 5, 0.002)


def _hip_to_foot_world(robot: Quadruped) -> np.ndarray:
    """Each foot's centre less its hip joint's position (4, 3), in the world, from the engine."""
    position, orientation = robot.base_pose()
    rot = np.array(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
    return robot.foot_positions_world() - (position + a1.HIP_OFFSETS_M @ rot.T)


def test_levelled_targets_hang_from_the_hips_along_gravity_in_pybullet(rack_robot):
    """At share 1, the joint targets put each foot where the trunk-frame planner meant it, but in
    a frame that only yaws: the world hip-to-foot vector, turned back by the yaw alone, is the
    untilted plan; at share 0 it is the plan turned with the trunk (the test can fail)."""
    rng = np.random.default_rng(7)
    for _ in range(20):
        roll, pitch, yaw = rng.uniform(-0.35, 0.35), rng.uniform(-0.4, 0.4), rng.uniform(-np.pi, np.pi)
        action = rng.uniform(-0.5, 0.5, size=_mapper(0.0).size)
        level, trunk = _mapper(1.0), _mapper(0.0)
        for _ in range(int(rng.integers(1, 30))):  # the same oscillator states in both
            wanted = trunk.targets(action)
            got = level.targets(action, attitude_rp_rad=(roll, pitch))
        rack_robot.reset(joint_position=np.array(got.joint_rows[-1]),
                         base_orientation=pb.getQuaternionFromEuler([roll, pitch, yaw]))
        c, s = np.cos(yaw), np.sin(yaw)
        unyawed = _hip_to_foot_world(rack_robot) @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        np.testing.assert_allclose(unyawed, wanted.feet[-1], atol=1e-6)
        rack_robot.reset(joint_position=np.array(wanted.joint_rows[-1]),
                         base_orientation=pb.getQuaternionFromEuler([roll, pitch, yaw]))
        tilted = _hip_to_foot_world(rack_robot) @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        if max(abs(roll), abs(pitch)) > 0.1:
            assert np.abs(tilted - wanted.feet[-1]).max() > 0.02


def test_a_share_between_turns_by_that_share_of_the_attitude():
    rng = np.random.default_rng(3)
    action = rng.uniform(-0.5, 0.5, size=_mapper(0.0).size)
    half, full = _mapper(0.5), _mapper(1.0)
    got = half.targets(action, attitude_rp_rad=(0.2, -0.3)).feet
    expected = full.targets(action, attitude_rp_rad=(0.1, -0.15)).feet
    np.testing.assert_allclose(got, expected, atol=1e-12)


def test_bad_shares_and_a_missing_attitude_are_refused_with_one_line():
    for share in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="cpg_attitude_compensation must lie in"):
            ActionConfig(cpg_attitude_compensation=share)
    with pytest.raises(ValueError, match="not read in motor_control_mode PD"):
        check_mode_options("PD", {"cpg_attitude_compensation": 0.5})
    with pytest.raises(ValueError, match="pass attitude_rp_rad"):
        _mapper(0.5).targets(np.zeros(_mapper(0.5).size))


TROT = dict(cpg={"coupling_strength": 4.0, "y_offset_m": 0.06}, cpg_steering=True, cpg_steering_prior=True,
            cpg_steering_max_rad=0.5, cpg_duty_factor=0.7, cpg_velocity_feedback_s=0.1, cpg_steering_slow_m_s=0.8)


def _trot_env(share: float):
    from env.quadruped_gym_env import QuadrupedGymEnv

    return QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                           task_options={"command_vx_m_s": 0.6, "command_vy_m_s": 0.0, "command_yaw_rad_s": 0.0},
                           action_options={**TROT, "cpg_attitude_compensation": share})


def test_the_env_turns_its_first_targets_by_the_attitude_it_starts_the_step_with():
    """Two envs reset alike plan the same first step; the levelled one's targets are the other's
    turned by half the roll and pitch its state read before the step (the start pose is tilted)."""
    envs = [_trot_env(share) for share in (0.0, 0.5)]
    try:
        for env in envs:
            env.reset(seed=5)
            state = env.state
            env.robot.reset(joint_position=state.joint_position, base_position=state.base_position,
                            base_orientation=pb.getQuaternionFromEuler([0.12, -0.2, 0.3]))
            env.sync_state()
        roll, pitch = envs[1].state.base_rpy[:2]
        assert abs(roll - 0.12) < 1e-6 and abs(pitch + 0.2) < 1e-6
        for env in envs:
            env.step(np.zeros(env.action_space.shape))
        expected = kinematics.levelled_feet(envs[0].targets.feet, 0.5 * roll, 0.5 * pitch)
        np.testing.assert_allclose(envs[1].targets.feet, expected, atol=1e-9)
        assert np.abs(expected - envs[0].targets.feet).max() > 0.01
    finally:
        for env in envs:
            env.close()


def test_models_a1s_trot_walks_with_half_the_tilt_levelled():
    """models/a1's trot (zero action, 0.6 m/s) walks 8 s with half the tilt levelled, as far as
    without it within 10 % (it loses about 2 %: less pitch stiffness in stance)."""
    distances = {}
    for share in (0.0, 0.5):
        env = _trot_env(share)
        try:
            env.reset(seed=3)
            for step in range(800):
                _, _, _, _, info = env.step(np.zeros(env.action_space.shape))
                assert not info["fell"], f"share {share}: fell at step {step}"
            distances[share] = float(env.state.base_position[0])
        finally:
            env.close()
    assert distances[0.5] > 2.5
    assert abs(distances[0.5] / distances[0.0] - 1) < 0.10, distances
