"""The MuJoCo back end against PyBullet: the same robot, the same state conventions, a trot that walks.

Skipped only when the optional extra is not installed (``pip install -e ".[mujoco]"``; CI
installs it with the dev extra).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pybullet as pb
import pytest

from env import a1
from env.robot import Quadruped, make_world

mujoco = pytest.importorskip("mujoco", reason='the MuJoCo extra is not installed: pip install -e ".[mujoco]"')

from env.mujoco_env import MujocoQuadrupedGymEnv  # noqa: E402
from env.quadruped_gym_env import QuadrupedGymEnv  # noqa: E402
from env.mujoco_robot import MujocoQuadruped, quaternion_xyzw_to_rpy  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def pybullet_robot():
    client = make_world(plane=False)
    robot = Quadruped(client)
    pb.setGravity(0, 0, -a1.GRAVITY_M_S2, physicsClientId=client)
    yield robot
    pb.disconnect(client)


def test_model_has_the_urdf_masses_limits_and_step():
    robot = MujocoQuadruped()
    m = robot.model
    assert robot.total_mass_kg == pytest.approx(a1.TOTAL_MASS_KG, abs=1e-9)
    assert m.body("trunk").mass[0] == pytest.approx(a1.TRUNK_MASS_KG)
    assert m.opt.timestep == pytest.approx(0.001)
    for name, lo, hi in zip(a1.JOINT_NAMES, np.tile(a1.JOINT_LOWER_RAD, 4), np.tile(a1.JOINT_UPPER_RAD, 4)):
        np.testing.assert_allclose(m.joint(name).range, [lo, hi])
    np.testing.assert_allclose(m.body_ipos[robot.trunk_id], a1.TRUNK_COM_M)


def test_feet_and_trunk_pose_match_pybullet_for_the_same_configuration(pybullet_robot):
    """Same joint angles and base pose in both simulators: the same foot centres (the URDF's kinematics)."""
    rng = np.random.default_rng(0)
    robot = MujocoQuadruped()
    for _ in range(20):
        q = rng.uniform(np.tile(a1.JOINT_LOWER_RAD, 4), np.tile(a1.JOINT_UPPER_RAD, 4))
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        pos = rng.uniform(-1, 1, 3) + [0, 0, 1]
        pybullet_robot.reset(joint_position=q, base_position=pos, base_orientation=quat)
        robot.reset(joint_position=q, base_position=pos, base_orientation=quat)
        np.testing.assert_allclose(robot.foot_positions_world(), pybullet_robot.foot_positions_world(), atol=1e-6)
        p_pb, q_pb = pybullet_robot.base_pose()
        p_mj, q_mj = robot.base_pose()
        np.testing.assert_allclose(p_mj, p_pb, atol=1e-9)
        assert abs(abs(float(np.dot(q_mj, q_pb))) - 1) < 1e-9
        np.testing.assert_allclose(quaternion_xyzw_to_rpy(q_mj), pb.getEulerFromQuaternion(q_pb), atol=1e-6)


def test_free_flight_velocities_match_pybullet(pybullet_robot):
    """A tumbling throw: with the same start pose and the same centre-of-mass and angular
    velocities (PyBullet's convention, world frame), both simulators report the same velocities
    and poses over 0.2 s of flight (no contact: rigid-body dynamics only)."""
    q = a1.NOMINAL_Q_RAD
    pos, quat = np.array([0.0, 0.0, 2.0]), np.array(pb.getQuaternionFromEuler([0.3, -0.2, 0.5]))
    v_com, w = np.array([0.5, -0.3, 1.0]), np.array([0.4, 0.8, -0.6])
    pybullet_robot.reset(joint_position=q, base_position=pos, base_orientation=quat)
    pb.resetBaseVelocity(pybullet_robot.uid, v_com.tolist(), w.tolist(), physicsClientId=pybullet_robot.client_id)
    robot = MujocoQuadruped()
    robot.reset(joint_position=q, base_position=pos, base_orientation=quat)
    rot = np.array(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
    robot.data.qvel[0:3] = v_com - np.cross(w, rot @ robot._base_com_offset)
    robot.data.qvel[3:6] = rot.T @ w
    mujoco.mj_forward(robot.model, robot.data)
    s_mj, s_pb = robot.read_state(), pybullet_robot.read_state()
    np.testing.assert_allclose(s_mj.base_linear_velocity, v_com, atol=1e-9)
    np.testing.assert_allclose(s_mj.base_angular_velocity, w, atol=1e-9)
    np.testing.assert_allclose(s_pb.base_linear_velocity, v_com, atol=1e-9)
    hold = [a1.NOMINAL_Q_RAD.tolist()] * 200
    robot.run_joint_pd(hold, 100.0, 2.0)
    pybullet_robot.run_joint_pd(hold, 100.0, 2.0)
    s_mj, s_pb = robot.read_state(), pybullet_robot.read_state()
    np.testing.assert_allclose(s_mj.base_position, s_pb.base_position, atol=2e-3)
    np.testing.assert_allclose(s_mj.base_linear_velocity, s_pb.base_linear_velocity, atol=2e-2)
    np.testing.assert_allclose(s_mj.base_angular_velocity, s_pb.base_angular_velocity, atol=5e-2)
    assert s_mj.base_linear_velocity[2] == pytest.approx(v_com[2] - a1.GRAVITY_M_S2 * 0.2, abs=0.02)


def test_standing_feet_carry_the_weight():
    e = MujocoQuadrupedGymEnv(motor_control_mode="PD")
    e.reset(seed=0)
    forces = []
    for k in range(150):
        _, _, terminated, _, _ = e.step(np.zeros(12))
        assert not terminated
        if k >= 100:
            forces.append(e.state.foot_normal_force.sum())
    assert e.state.foot_contact.all()
    assert np.mean(forces) == pytest.approx(a1.TOTAL_MASS_KG * a1.GRAVITY_M_S2, rel=0.02)
    assert 0.28 < e.state.base_position[2] < 0.31
    e.close()


@pytest.mark.parametrize("robot", [a1.RobotConfig(), a1.RobotConfig(time_step_s=0.002, pd_in_engine=True)],
                         ids=["python_pd_1ms", "engine_pd_2ms"])
def test_two_second_trot_walks_in_mujoco(robot):
    """CI's MuJoCo rollout: the hand-tuned trot, 2 s, through the same CPG path as in PyBullet,
    with the joint PD in Python at 1 ms and in the engine's actuators at 2 ms: no fall, forward,
    diagonal pairs in phase."""
    from cpg.heading import HeadingCorrection
    from cpg.presets import get_preset
    from evaluation.rollouts import RolloutConfig, rollout_metrics, run_cpg_rollout

    preset = get_preset("trot")
    config = RolloutConfig(duration_s=2.0, seed=0, simulator="mujoco", robot=robot,
                           heading=HeadingCorrection(enabled=preset.heading_correction))
    log = run_cpg_rollout(preset.params, config)
    m = rollout_metrics(preset.params, config, log, settle_s=0.5)
    assert m["fell"] is False
    assert m["forward_speed_m_s"] > 0.2
    contact = np.asarray(log["foot_contact"], dtype=bool)[int(0.5 / robot.time_step_s):]
    # FR with RL and FL with RR move together (trot); the two pairs alternate.
    same = lambda a, b: np.mean(contact[:, a] == contact[:, b])  # noqa: E731
    assert same(0, 3) > 0.8 and same(1, 2) > 0.8 and same(0, 1) < 0.6


def test_the_pd_law_in_the_engines_actuators_is_the_clipped_joint_pd():
    """``pd_in_engine``: on the rack, the force MuJoCo's actuators apply over each step is
    kp (q_des - q) - kd q_dot of the state the step starts from, clipped to the motor limit (scaled
    by motor strength), computed here independently; and at 1 ms the joints follow a step of the
    targets as the Python law's do (the same law, its damping integrated implicitly)."""
    rng = np.random.default_rng(3)
    config = a1.RobotConfig(on_rack=True, pd_in_engine=True)
    robot = MujocoQuadruped(config)
    assert robot.model.nu == 12 and robot.model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    kp, kd = config.joint_gains.kp_nm_per_rad, config.joint_gains.kd_nm_s_per_rad
    for scale in (1.0, 0.8):
        limit = config.torque_limit_nm * scale
        for _ in range(40):
            row = a1.NOMINAL_Q_RAD + rng.normal(0.0, 0.6, 12)
            q, dq = robot.joint_states()
            q, dq = q.copy(), dq.copy()
            robot.run_joint_pd([row], kp, kd, torque_scale=scale)
            expected = np.clip(scale * (kp * (row - q) - kd * dq), -limit, limit)
            np.testing.assert_allclose(robot.data.actuator_force, expected, atol=1e-9)
    assert np.abs(robot.data.actuator_force).max() == pytest.approx(0.8 * config.torque_limit_nm)
    paths = []
    for in_engine in (False, True):
        r = MujocoQuadruped(a1.RobotConfig(on_rack=True, pd_in_engine=in_engine))
        target = a1.NOMINAL_Q_RAD + 0.3
        path = []
        for _ in range(200):
            r.run_joint_pd([target], kp, kd)
            path.append(r.joint_states()[0].copy())
        paths.append(np.array(path))
    assert np.abs(paths[0] - paths[1]).max() < 0.01
    assert np.abs(paths[1][-1] - (a1.NOMINAL_Q_RAD + 0.3)).max() < 0.05
    with pytest.raises(ValueError, match="needs simulator: mujoco"):
        QuadrupedGymEnv(robot_options={"pd_in_engine": True})
    with pytest.raises(ValueError, match="CARTESIAN_PD runs in Python"):
        MujocoQuadrupedGymEnv(motor_control_mode="CARTESIAN_PD", robot_options={"pd_in_engine": True})


def test_back_end_refuses_what_it_cannot_simulate():
    with pytest.raises(ValueError, match="renders nothing"):
        MujocoQuadrupedGymEnv(motor_control_mode="CPG", render_mode="rgb_array")
    with pytest.raises(ValueError, match="simulator must be one of"):
        QuadrupedGymEnv(simulator="isaac")
    with pytest.raises(ValueError, match="unknown simulator"):
        from evaluation.rollouts import RolloutConfig

        RolloutConfig(simulator="isaac")


def test_terrain_heightmap_and_randomisation_run_in_mujoco():
    """The mixed course with the heightmap and every randomisation: the heightmap is MuJoCo's own
    ray casts of the same world PyBullet builds (the two agree), the payload adds its mass, the
    friction reaches the terrain, and sim_handle is MuJoCo's (model, data)."""
    kwargs = dict(motor_control_mode="CPG", task="traverse", terrain="mixed", observation="heightmap",
                  randomization={"added_mass_kg_range": (3.0, 3.0), "friction_range": (0.6, 0.6), "push_interval_s": 0.5})
    envs = [QuadrupedGymEnv(**kwargs), MujocoQuadrupedGymEnv(**kwargs)]
    try:
        maps = []
        for e in envs:
            e.reset(seed=3)
            for _ in range(60):
                e.step(np.zeros(e.action_space.shape))
            e.robot.reset(base_position=np.array([2.0, 0.0, 0.6]))
            e.sync_state()
            maps.append(e.heightmap())
        np.testing.assert_allclose(maps[0], maps[1], atol=0.005)
        model, data = envs[1].sim_handle()
        payload = envs[1].robot.payload_id
        assert model.body_mass[payload] == pytest.approx(3.0)
        assert model.geom_friction[envs[1].robot.terrain_geom_ids[0], 0] == pytest.approx(
            0.6 * envs[1].config.robot.foot_lateral_friction)
        assert envs[1].dt == pytest.approx(0.01)
    finally:
        for e in envs:
            e.close()


@pytest.mark.slow
def test_sim2sim_benchmark_writes_its_table_and_plot(tmp_path):
    pytest.importorskip("onnxruntime", reason='the deploy extra is not installed: pip install -e ".[deploy]"')
    import importlib.util

    spec = importlib.util.spec_from_file_location("sim2sim", ROOT / "benchmarks" / "sim2sim.py")
    sim2sim = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sim2sim)
    for args, out in (([str(ROOT / "models" / "flat"), "--episodes", "1", "--commands", "1.0", "--duration", "3"],
                       tmp_path / "policy"),
                      (["--preset", "trot", "--episodes", "1", "--duration", "2"], tmp_path / "preset")):
        assert sim2sim.main([*args, "--out", str(out)]) == 0
        table = json.loads((out / "sim2sim.json").read_text())
        assert {r["simulator"] for r in table["rows"]} == {"pybullet", "mujoco"}
        assert len(table["comparison"]) == 1 and (out / "overlay.png").stat().st_size > 10_000
        assert (out / "sim2sim.csv").read_text().count("\n") == 3
    policy = json.loads((tmp_path / "policy" / "sim2sim.json").read_text())
    assert all(r["falls"] == 0 for r in policy["rows"])
