"""Kinematics against PyBullet's own link states and Jacobians, and against finite differences."""

import numpy as np
import pybullet as pb
import pytest

from env import a1, kinematics
from env.robot import Quadruped

RNG_SEED = 1234


def random_joint_angles(rng, n):
    lo, hi = a1.JOINT_LOWER_RAD, a1.JOINT_UPPER_RAD
    return rng.uniform(lo, hi, size=(n, 4, 3))


def random_quaternion(rng):
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


@pytest.fixture
def rack_robot(empty_world):
    return Quadruped(empty_world, a1.RobotConfig(on_rack=True))


def test_forward_kinematics_matches_pybullet_links(rack_robot):
    rng = np.random.default_rng(RNG_SEED)
    errors = []
    for q in random_joint_angles(rng, 500):
        rack_robot.reset(joint_position=q.reshape(12), base_orientation=random_quaternion(rng))
        base_pos, base_orn = rack_robot.base_pose()
        rot = np.array(pb.getMatrixFromQuaternion(base_orn)).reshape(3, 3)
        feet_trunk = (rack_robot.foot_positions_world() - base_pos) @ rot
        feet_leg = feet_trunk - a1.HIP_OFFSETS_M
        errors.append(np.abs(kinematics.forward_kinematics(q, kinematics.LEGS) - feet_leg).max())
    assert max(errors) < 1e-3
    assert max(errors) < 1e-6, f"FK error {max(errors)} m is larger than float noise"


def test_jacobian_matches_finite_differences():
    rng = np.random.default_rng(RNG_SEED)
    eps = 1e-6
    for q in random_joint_angles(rng, 200):
        jac = kinematics.jacobian(q, kinematics.LEGS)
        for k in range(3):
            dq = np.zeros(3)
            dq[k] = eps
            fd = (kinematics.forward_kinematics(q + dq, kinematics.LEGS) - kinematics.forward_kinematics(q - dq, kinematics.LEGS)) / (2 * eps)
            np.testing.assert_allclose(jac[:, :, k], fd, atol=1e-8)


def test_jacobian_matches_pybullet(rack_robot, empty_world):
    rng = np.random.default_rng(RNG_SEED)
    worst = 0.0
    for q in random_joint_angles(rng, 100):
        rack_robot.reset(joint_position=q.reshape(12))
        zeros = [0.0] * 12
        for leg in range(4):
            lin, _ = pb.calculateJacobian(
                rack_robot.uid, rack_robot.foot_ids[leg], [0, 0, 0], q.reshape(12).tolist(), zeros, zeros,
                physicsClientId=empty_world,
            )
            pb_jac = np.array(lin)[:, 3 * leg : 3 * leg + 3]
            worst = max(worst, np.abs(pb_jac - kinematics.jacobian(q[leg], leg)).max())
    assert worst < 1e-4


def test_ik_round_trip_over_workspace_grid():
    xs = np.linspace(-0.3, 0.3, 25)
    ys = np.linspace(-0.25, 0.25, 21)
    zs = np.linspace(-0.39, 0.1, 25)
    grid = np.stack(np.meshgrid(xs, ys, zs, indexing="ij"), axis=-1).reshape(-1, 3)
    tested = 0
    for leg in range(4):
        plane_sq = grid[:, 1] ** 2 + grid[:, 2] ** 2 - a1.HIP_TO_THIGH_M**2
        reach_sq = grid[:, 0] ** 2 + np.maximum(plane_sq, 0)
        ok = (plane_sq > 1e-4) & (reach_sq < 0.399**2) & (reach_sq > 0.01**2)
        p = grid[ok]
        q = kinematics.inverse_kinematics(p, leg)
        np.testing.assert_allclose(kinematics.forward_kinematics(q, leg), p, atol=1e-6)
        assert np.all(q[:, 2] <= 0), "knee must bend backwards"
        tested += len(p)
    assert tested > 10000


def test_ik_inverts_fk_on_the_knee_backwards_branch():
    rng = np.random.default_rng(RNG_SEED)
    q = random_joint_angles(rng, 1000).reshape(-1, 3)
    legs = np.tile(kinematics.LEGS, 1000)
    below_thigh_axis = -np.cos(q[:, 1]) - np.cos(q[:, 1] + q[:, 2]) < -0.05
    q, legs = q[below_thigh_axis], legs[below_thigh_axis]
    assert len(q) > 1000
    p = kinematics.forward_kinematics(q, legs)
    np.testing.assert_allclose(kinematics.inverse_kinematics(p, legs), q, atol=1e-6)


def test_nominal_pose_foot_position():
    p = kinematics.forward_kinematics(a1.NOMINAL_Q_RAD.reshape(4, 3), kinematics.LEGS)
    np.testing.assert_allclose(p[:, 1], a1.LEG_SIDE_SIGN * 0.0838)
    np.testing.assert_allclose(p[:, 2], -0.4 * np.cos(np.pi / 4))


def test_unreachable_targets_raise_or_clamp():
    with pytest.raises(ValueError, match="unreachable"):
        kinematics.inverse_kinematics([0.0, -0.0838, -0.45], 0)
    with pytest.raises(ValueError, match="unreachable"):
        kinematics.inverse_kinematics([0.0, 0.0, 0.0], 0)
    q = kinematics.inverse_kinematics([0.0, -0.0838, -0.45], 0, clamp=True)
    p = kinematics.forward_kinematics(q, 0)
    assert np.linalg.norm(p - [0, -0.0838, 0]) == pytest.approx(0.4, abs=1e-9)


def test_foot_velocity_and_force_map_match_pybullets_link_velocities(rack_robot, empty_world):
    """At random joint angles and rates on the rack: each foot's velocity in the leg frame is the one
    PyBullet reports for the foot link (turned into the trunk frame), and the torques of a foot
    force do its power, F·v = τ·q̇, with that simulated velocity."""
    rng = np.random.default_rng(RNG_SEED)
    worst_v = worst_power = 0.0
    for q in random_joint_angles(rng, 50):
        dq = rng.normal(0.0, 3.0, (4, 3))
        rack_robot.reset(joint_position=q.reshape(12))
        for j, rate in zip(rack_robot.joint_ids, dq.reshape(12)):
            angle = pb.getJointState(rack_robot.uid, j, physicsClientId=empty_world)[0]
            pb.resetJointState(rack_robot.uid, j, angle, rate, physicsClientId=empty_world)
        _, base_orn = rack_robot.base_pose()
        rot = np.array(pb.getMatrixFromQuaternion(base_orn)).reshape(3, 3)
        for leg in range(4):
            state = pb.getLinkState(rack_robot.uid, rack_robot.foot_ids[leg], computeLinkVelocity=1,
                                    physicsClientId=empty_world)
            simulated = np.array(state[6]) @ rot
            worst_v = max(worst_v, np.abs(kinematics.foot_velocity(q[leg], dq[leg], leg) - simulated).max())
            force = rng.normal(size=3)
            tau = kinematics.joint_torques_from_force(q[leg], force, leg)
            worst_power = max(worst_power, abs(force @ simulated - tau @ dq[leg]))
    assert worst_v < 1e-6 and worst_power < 1e-6


@pytest.mark.parametrize("bad_leg", [-1, 4, 1.5, "FR"])
def test_bad_leg_index(bad_leg):
    with pytest.raises(ValueError, match="leg"):
        kinematics.forward_kinematics([0, 0.7, -1.4], bad_leg)


@pytest.mark.parametrize("bad_q", [[0, 1], [[0, 1]], [0, np.nan, -1], [np.inf, 0, -1]])
def test_bad_joint_arrays(bad_q):
    with pytest.raises(ValueError):
        kinematics.forward_kinematics(bad_q, 0)
    with pytest.raises(ValueError):
        kinematics.jacobian(bad_q, 0)
    with pytest.raises(ValueError):
        kinematics.inverse_kinematics(bad_q, 0)


def test_sagittal_ik_matches_the_general_ik():
    rng = np.random.default_rng(11)
    x = rng.uniform(-0.2, 0.2, (50, 4))
    z = rng.uniform(-0.38, -0.1, (50, 4))
    feet = np.stack([x, np.broadcast_to(a1.LEG_SIDE_SIGN * a1.HIP_TO_THIGH_M, x.shape), z], axis=-1)
    general = kinematics.inverse_kinematics(feet.reshape(-1, 3), np.tile(kinematics.LEGS, 50), clamp=True)
    np.testing.assert_allclose(kinematics.sagittal_inverse_kinematics(x, z).reshape(-1, 3), general, atol=1e-9)


def test_link_centres_of_mass_match_pybullet(rack_robot, empty_world):
    rng = np.random.default_rng(5)
    for q in random_joint_angles(rng, 50):
        rack_robot.reset(joint_position=q.reshape(12), base_orientation=random_quaternion(rng))
        base_pos, base_orn = rack_robot.base_pose()
        rot = np.array(pb.getMatrixFromQuaternion(base_orn)).reshape(3, 3)
        links = pb.getLinkStates(rack_robot.uid, list(range(16)), computeForwardKinematics=True,
                                 physicsClientId=empty_world)
        com = pb.getBasePositionAndOrientation(rack_robot.uid, physicsClientId=empty_world)[0]
        expected = np.array([com] + [link[0] for link in links])
        np.testing.assert_allclose(kinematics.link_centres_of_mass(q.reshape(12), base_pos, rot), expected, atol=1e-6)


def _diagonal(inertia) -> np.ndarray:
    ixx, _, _, iyy, _, izz = inertia
    return np.array([ixx, iyy, izz])


def test_published_masses_inertias_and_trunk_box_are_the_urdf_pybullet_loads(empty_world):
    """env/a1.py's published link masses and inertias (a1_parameters.md) are what PyBullet reads
    from the URDF: per link its mass and the diagonal of its inertia tensor (what PyBullet keeps of
    it), and the trunk's collision box; the FR leg's values hold for every leg (mirrored)."""
    uid = Quadruped(empty_world).uid  # a free base: PyBullet reports a fixed base's mass as 0
    names = {pb.getJointInfo(uid, j, physicsClientId=empty_world)[12].decode(): j
             for j in range(pb.getNumJoints(uid, physicsClientId=empty_world))}
    trunk = pb.getDynamicsInfo(uid, -1, physicsClientId=empty_world)
    assert trunk[0] == pytest.approx(a1.TRUNK_MASS_KG, rel=1e-4)
    np.testing.assert_allclose(trunk[2], _diagonal(a1.TRUNK_INERTIA), rtol=1e-6)
    for leg in ("FR", "FL", "RR", "RL"):
        for link, mass, inertia in (("hip", a1.HIP_MASS_KG, a1.HIP_INERTIA_FR),
                                    ("thigh", a1.THIGH_MASS_KG, a1.THIGH_INERTIA_FR),
                                    ("calf", a1.CALF_MASS_KG, a1.CALF_INERTIA)):
            info = pb.getDynamicsInfo(uid, names[f"{leg}_{link}"], physicsClientId=empty_world)
            assert info[0] == pytest.approx(mass, rel=1e-4), (leg, link)
            np.testing.assert_allclose(info[2], _diagonal(inertia), rtol=1e-6, err_msg=f"{leg} {link}")
    boxes = [shape for shape in pb.getCollisionShapeData(uid, -1, physicsClientId=empty_world) if shape[2] == pb.GEOM_BOX]
    assert any(np.allclose(shape[3], a1.TRUNK_SIZE_M, atol=1e-6) for shape in boxes), boxes
