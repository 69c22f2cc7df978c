"""What a user sees: the A1 meshes (visual only: the physics is the same to the digit), the
terrain's section colours, the camera following the trunk."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pybullet as pb
import pybullet_data
import pytest

from a1_description.build_urdf import build_urdf
from env import a1
from env.camera import CAMERA_TARGET_HEIGHT_M, camera_target
from env.quadruped_gym_env import QuadrupedGymEnv
from env.terrain import SECTION_COLOURS, section_colour


def test_mesh_urdf_is_generated_and_differs_only_in_visuals():
    assert a1.MESH_URDF_PATH.read_text() == build_urdf(meshes=True)
    plain, meshes = (ET.fromstring(build_urdf(m)) for m in (False, True))
    assert [link.get("name") for link in plain.iter("link")] == [link.get("name") for link in meshes.iter("link")]
    for a, b in zip(plain.iter("link"), meshes.iter("link")):
        for tag in ("collision", "inertial"):
            assert ET.tostring(a.find(tag)) == ET.tostring(b.find(tag)), (a.get("name"), tag)
    assert [ET.tostring(j) for j in plain.iter("joint")] == [ET.tostring(j) for j in meshes.iter("joint")]
    files = [m.get("filename") for m in meshes.iter("mesh")]
    assert len(files) == 13  # trunk, and hip, thigh, calf of four legs
    root = Path(pybullet_data.getDataPath())
    assert all((root / f).is_file() for f in files), files


def _trajectory(visual_meshes: bool, steps: int = 300) -> list[np.ndarray]:
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="stairs",
                        terrain_options={"stair_height": 0.05, "num_stairs": 2},
                        action_options={"cpg": {"coupling_strength": 4.0}},
                        robot_options={"visual_meshes": visual_meshes})
    obs, _ = e.reset(seed=3)
    shapes = pb.getVisualShapeData(e.robot.uid, physicsClientId=e.client_id)
    assert any(s[2] == pb.GEOM_MESH for s in shapes) == visual_meshes
    rng = np.random.default_rng(0)
    rows = [np.asarray(obs, dtype=np.float64)]
    for _ in range(steps):
        obs, reward, *_ = e.step(rng.uniform(-0.5, 0.5, e.action_space.shape))
        rows.append(np.r_[obs, reward, e.state.base_position, e.state.joint_torque])
    e.close()
    return rows


def test_the_meshes_change_nothing_but_the_pictures():
    """The same seeded episode with the primitive and the mesh visuals: every observation,
    reward, base position and joint torque equal to the last bit."""
    a, b = _trajectory(False), _trajectory(True)
    assert len(a) == len(b) == 301
    for x, y in zip(a, b):
        assert np.array_equal(x, y)


def test_rendered_env_shows_the_meshes_unless_told_otherwise():
    e = QuadrupedGymEnv(render_mode="rgb_array")
    e.reset(seed=0)
    assert e.config.robot.visual_meshes
    assert any(s[2] == pb.GEOM_MESH for s in pb.getVisualShapeData(e.robot.uid, physicsClientId=e.client_id))
    e.close()
    e = QuadrupedGymEnv(render_mode="rgb_array", robot_options={"visual_meshes": False})
    e.reset(seed=0)
    assert not any(s[2] == pb.GEOM_MESH for s in pb.getVisualShapeData(e.robot.uid, physicsClientId=e.client_id))
    e.close()
    assert not QuadrupedGymEnv().config.robot.visual_meshes  # training: the cheaper primitives


def test_terrain_sections_have_their_own_colours_and_alternate_shades():
    hues = {k: np.array(section_colour(k, 1)[:3]) / np.linalg.norm(section_colour(k, 1)[:3]) for k in SECTION_COLOURS}
    for a_name, a_hue in hues.items():
        for b_name, b_hue in hues.items():
            if a_name < b_name:
                assert np.degrees(np.arccos(np.clip(a_hue @ b_hue, -1, 1))) > 5, (a_name, b_name)
    assert section_colour("stairs", 1) != section_colour("stairs", 2)
    e = QuadrupedGymEnv(terrain="mixed", terrain_options={"section_order": "fixed"})
    e.reset(seed=0)
    colours = {}
    for body in e.terrain.body_ids:
        rgba = pb.getVisualShapeData(body, physicsClientId=e.client_id)[0][7]
        x = pb.getBasePositionAndOrientation(body, physicsClientId=e.client_id)[0][0]
        colours[x] = tuple(np.round(rgba[:3], 3))
    used = set(colours.values())
    for kind in ("gaps", "stairs", "slopes"):
        assert {tuple(np.round(section_colour(kind, i)[:3], 3)) for i in (1, 2)} & used, kind
    e.close()


def test_camera_follows_the_trunk_up_and_down():
    assert camera_target([1.0, 2.0, 0.28]) == pytest.approx([1.0, 2.0, CAMERA_TARGET_HEIGHT_M])
    assert camera_target([1.0, 2.0, 0.78])[2] == pytest.approx(CAMERA_TARGET_HEIGHT_M + 0.5)
    assert camera_target([0.0, 0.0, 0.1])[2] == pytest.approx(CAMERA_TARGET_HEIGHT_M)
