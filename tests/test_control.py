"""Joint and Cartesian PD in simulation: standing, rack tracking, and bad input."""

import numpy as np
import pybullet as pb
import pytest

from env import a1, control, kinematics
from env.robot import Quadruped

GAINS = a1.JointPDGains()
CART = a1.CartesianPDGains()
NOMINAL_FEET = kinematics.forward_kinematics(a1.NOMINAL_Q_RAD.reshape(4, 3), kinematics.LEGS)


def stand(client, robot, torque_fn, seconds=5.0):
    """Run the controller, return base heights and roll/pitch sampled every 10 ms after a 1 s settle."""
    heights, tilts = [], []
    steps = int(seconds / robot.config.time_step_s)
    settle = int(1.0 / robot.config.time_step_s)
    for i in range(steps):
        q, dq = robot.joint_states()
        robot.apply_torques(torque_fn(q, dq))
        pb.stepSimulation(physicsClientId=client)
        if i >= settle and i % 10 == 0:
            state = robot.read_state()
            heights.append(state.base_position[2])
            tilts.append(np.abs(state.base_rpy[:2]).max())
    return np.array(heights), np.degrees(np.array(tilts))


def test_joint_pd_stands(world):
    robot = Quadruped(world)
    heights, tilts = stand(world, robot, lambda q, dq: control.combined_pd(q, dq, GAINS, CART, q_des=a1.NOMINAL_Q_RAD))
    assert np.ptp(heights) < 0.01
    assert tilts.max() < 2.0
    assert 0.27 < heights.mean() < 0.32
    assert robot.read_state().foot_contact.all()


def test_cartesian_pd_stands(world):
    robot = Quadruped(world)
    heights, tilts = stand(world, robot, lambda q, dq: control.combined_pd(q, dq, GAINS, CART, p_des=NOMINAL_FEET))
    assert np.ptp(heights) < 0.01
    assert tilts.max() < 2.0
    assert 0.24 < heights.mean() < 0.32
    state = robot.read_state()
    assert state.foot_contact.all()
    assert state.foot_normal_force.sum() == pytest.approx(a1.TOTAL_MASS_KG * a1.GRAVITY_M_S2, rel=0.05)


def circle_tracking_rms(client, robot, freq_hz=2.0, radius_m=0.03, seconds=2.0):
    """Cartesian PD (plus velocity feed-forward) on a foot circle in the x-z plane; RMS error after 1 cycle."""
    dt = robot.config.time_step_s
    errors = []
    w = 2 * np.pi * freq_hz
    for i in range(int(seconds / dt)):
        t = i * dt
        offset = radius_m * np.array([np.cos(w * t), 0.0, np.sin(w * t)])
        vel = radius_m * w * np.array([-np.sin(w * t), 0.0, np.cos(w * t)])
        p_des = NOMINAL_FEET + offset
        q, dq = robot.joint_states()
        tau = control.cartesian_pd(q, dq, p_des, CART, v_des=np.tile(vel, (4, 1)))
        robot.apply_torques(control.clip_torques(tau))
        pb.stepSimulation(physicsClientId=client)
        if t >= 1.0 / freq_hz:
            p = kinematics.forward_kinematics(robot.joint_states()[0].reshape(4, 3), kinematics.LEGS)
            errors.append(np.linalg.norm(p - (NOMINAL_FEET + radius_m * np.array(
                [np.cos(w * (t + dt)), 0.0, np.sin(w * (t + dt))])), axis=1))
    return float(np.sqrt(np.mean(np.square(errors))))


def test_cartesian_pd_tracks_circle_on_rack(empty_world):
    robot = Quadruped(empty_world, a1.RobotConfig(on_rack=True))
    robot.reset(joint_position=a1.NOMINAL_Q_RAD)
    rms = circle_tracking_rms(empty_world, robot)
    print(f"Cartesian PD 2 Hz, 3 cm circle on the rack: RMS error {rms * 1000:.2f} mm")
    assert rms < 0.005


def test_pd_terms_sum_and_clip():
    rng = np.random.default_rng(0)
    q = a1.NOMINAL_Q_RAD + rng.normal(scale=0.1, size=12)
    dq = rng.normal(size=12)
    q_des = a1.NOMINAL_Q_RAD
    tau_j = control.joint_pd(q, dq, q_des, GAINS)
    np.testing.assert_allclose(tau_j, 100 * (q_des - q) - 2 * dq)
    tau_c = control.cartesian_pd(q, dq, NOMINAL_FEET, CART)
    big = control.combined_pd(q, dq, GAINS, CART, q_des=q_des, p_des=NOMINAL_FEET, limit_nm=1e9)
    np.testing.assert_allclose(big, tau_j + tau_c)
    clipped = control.combined_pd(q + 1.0, dq, GAINS, CART, q_des=q_des)
    assert np.abs(clipped).max() == pytest.approx(a1.TORQUE_LIMIT_NM)


def test_cartesian_pd_is_jacobian_transpose_of_spring_force():
    q = a1.NOMINAL_Q_RAD.copy()
    offset = np.array([0.01, -0.02, 0.005])
    tau = control.cartesian_pd(q, np.zeros(12), NOMINAL_FEET + offset, CART)
    jac = kinematics.jacobian(q[:3], 0)
    np.testing.assert_allclose(tau[:3], jac.T @ (1000 * offset), atol=1e-9)


@pytest.mark.parametrize(
    "call",
    [
        lambda: control.joint_pd(np.zeros(11), np.zeros(12), np.zeros(12), GAINS),
        lambda: control.joint_pd(np.zeros(12), np.zeros(12), np.full(12, np.nan), GAINS),
        lambda: control.cartesian_pd(np.zeros(12), np.zeros(12), np.zeros((3, 4)), CART),
        lambda: control.cartesian_pd(np.zeros(12), np.zeros(12), np.full((4, 3), np.inf), CART),
        lambda: control.combined_pd(np.zeros(12), np.zeros(12), GAINS, CART),
        lambda: a1.JointPDGains(kp_nm_per_rad=float("nan")),
        lambda: a1.JointPDGains(kd_nm_s_per_rad=-1.0),
        lambda: a1.CartesianPDGains(kp_n_per_m=(1.0, 2.0)),
        lambda: a1.CartesianPDGains(kd_n_s_per_m=(1.0, np.nan, 1.0)),
        lambda: a1.RobotConfig(time_step_s=0.0),
    ],
)
def test_bad_controller_input(call):
    with pytest.raises(ValueError):
        call()


def test_robot_rejects_bad_torques_and_poses(world):
    robot = Quadruped(world)
    with pytest.raises(ValueError, match="shape"):
        robot.apply_torques(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        robot.apply_torques(np.full(12, np.nan))
    with pytest.raises(ValueError, match="shape"):
        robot.reset(joint_position=np.zeros(4))


def test_reset_restores_pose_without_reloading(world):
    robot = Quadruped(world)
    bodies = pb.getNumBodies(physicsClientId=world)
    for _ in range(300):
        robot.apply_torques(np.full(12, 5.0))
        pb.stepSimulation(physicsClientId=world)
    robot.reset()
    state = robot.read_state()
    assert pb.getNumBodies(physicsClientId=world) == bodies
    np.testing.assert_allclose(state.joint_position, a1.NOMINAL_Q_RAD, atol=1e-9)
    np.testing.assert_allclose(state.base_position, [0, 0, robot.config.start_height_m], atol=1e-9)
    np.testing.assert_allclose(state.joint_velocity, 0, atol=1e-9)
    np.testing.assert_allclose(state.base_linear_velocity, 0, atol=1e-9)


def test_state_frames_are_consistent(world):
    robot = Quadruped(world)
    yaw = 0.7
    robot.reset(base_orientation=pb.getQuaternionFromEuler([0, 0, yaw]))
    pb.resetBaseVelocity(robot.uid, [1.0, 0.0, 0.0], [0, 0, 0.5], physicsClientId=world)
    state = robot.read_state()
    np.testing.assert_allclose(state.base_rpy, [0, 0, yaw], atol=1e-9)
    np.testing.assert_allclose(state.base_linear_velocity_body, [np.cos(yaw), -np.sin(yaw), 0], atol=1e-9)
    np.testing.assert_allclose(state.base_angular_velocity_body, [0, 0, 0.5], atol=1e-9)


def test_fast_combined_pd_matches_the_checked_one():
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = a1.NOMINAL_Q_RAD + rng.normal(scale=0.3, size=12)
        dq = rng.normal(size=12)
        q_des = a1.NOMINAL_Q_RAD + rng.normal(scale=0.1, size=12)
        p_des = NOMINAL_FEET + rng.normal(scale=0.02, size=(4, 3))
        fast = control.joint_plus_cartesian_pd_floats(q.tolist(), dq.tolist(), q_des.tolist(), p_des.tolist(),
                                                      GAINS.kp_nm_per_rad, GAINS.kd_nm_s_per_rad,
                                                      tuple(CART.kp_n_per_m), tuple(CART.kd_n_s_per_m))
        slow = control.joint_pd(q, dq, q_des, GAINS) + control.cartesian_pd(q, dq, p_des, CART)
        np.testing.assert_allclose(fast, slow, atol=1e-9)
