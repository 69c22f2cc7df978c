"""The shipped URDF, loaded in PyBullet, matches the published A1 parameters."""

import numpy as np
import pybullet as pb
import pytest

from a1_description.build_urdf import build_urdf
from env import a1
from env.robot import Quadruped


def test_shipped_urdf_is_what_the_generator_writes():
    assert a1.URDF_PATH.read_text() == build_urdf()


def test_mass_names_lengths_and_limits(empty_world):
    robot = Quadruped(empty_world)
    robot.reset(joint_position=np.zeros(12))
    assert robot.total_mass_kg == pytest.approx(12.453, abs=1e-6)
    assert pb.getDynamicsInfo(robot.uid, -1, physicsClientId=empty_world)[0] == pytest.approx(4.713)
    for leg in range(4):
        hip, thigh, calf = robot.joint_ids[3 * leg : 3 * leg + 3]
        info = [pb.getJointInfo(robot.uid, j, physicsClientId=empty_world) for j in (hip, thigh, calf)]
        foot = pb.getJointInfo(robot.uid, robot.foot_ids[leg], physicsClientId=empty_world)
        frames = pb.getLinkStates(robot.uid, [hip, thigh, calf, robot.foot_ids[leg]], computeForwardKinematics=True,
                                  physicsClientId=empty_world)
        origins = [robot.base_pose()[0]] + [np.array(f[4]) for f in frames]
        steps = np.diff(origins, axis=0)
        np.testing.assert_allclose(steps[0], a1.HIP_OFFSETS_M[leg], atol=1e-6)
        np.testing.assert_allclose(steps[1], [0, a1.LEG_SIDE_SIGN[leg] * 0.0838, 0], atol=1e-6)
        np.testing.assert_allclose(steps[2], [0, 0, -0.2], atol=1e-6)
        np.testing.assert_allclose(steps[3], [0, 0, -0.2], atol=1e-6)
        np.testing.assert_allclose([i[13] for i in info], [(1, 0, 0), (0, 1, 0), (0, 1, 0)])
        np.testing.assert_allclose([i[8] for i in info], [-0.803, -1.047, -2.697])
        np.testing.assert_allclose([i[9] for i in info], [0.803, 4.189, -0.916])
        assert all(i[10] == pytest.approx(33.5) and i[11] == pytest.approx(21.0) for i in info)
        assert foot[12].decode() == f"{a1.LEG_NAMES[leg]}_foot"
        radius = pb.getCollisionShapeData(robot.uid, robot.foot_ids[leg], physicsClientId=empty_world)[0][3][0]
        assert radius == pytest.approx(0.02)


def test_missing_model_file_gives_clear_error(empty_world, monkeypatch, tmp_path):
    monkeypatch.setattr(a1, "URDF_PATH", tmp_path / "nope.urdf")
    with pytest.raises(FileNotFoundError, match="A1 model not found"):
        Quadruped(empty_world)
