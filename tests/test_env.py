"""The Gymnasium env: API conformance, reproducibility, bad input, rewards, bounds, termination."""

import gc
import tracemalloc
import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pybullet as pb
import pytest
from gymnasium.utils.env_checker import check_env

import env as env_pkg
from env import a1
from env.actions import MotorControlMode
from env.quadruped_gym_env import QuadrupedGymEnv
from env.tasks import TASK_NAMES
from env.terrain import COURSE_NAMES

MODES = tuple(m.value for m in MotorControlMode)


PROJECT_DIR = str(Path(__file__).resolve().parents[1])


def _findings(caught) -> list[str]:
    """Of recorded warnings, the findings about the env: gymnasium checker's own ("WARN: ...")
    and any warning raised from this project's code. Deprecation notices one dependency raises
    about another are not findings about the env, so a new release of either does not fail the suite."""
    return [f"{w.category.__name__}: {w.message} ({w.filename}:{w.lineno})" for w in caught
            if "WARN:" in str(w.message) or (w.filename.startswith(PROJECT_DIR) and "site-packages" not in w.filename
                                              and ".venv" not in w.filename)]


def _check_env_findings(e) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(e, skip_render_check=True)
    return _findings(caught)


def test_check_env_findings_keep_the_checkers_warnings_and_drop_dependency_deprecations():
    class Broken(QuadrupedGymEnv):
        def step(self, action):  # a float64 observation far outside the declared float32 box
            obs, reward, terminated, truncated, info = super().step(action)
            return obs.astype(np.float64) + 1e6, reward, terminated, truncated, info

    e = Broken(motor_control_mode="PD")
    assert any("WARN:" in f for f in _check_env_findings(e))
    e.close()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        warnings.warn_explicit("pkg_resources is deprecated", DeprecationWarning, gym.__file__, 1)
        warnings.warn_explicit("overflow in exp", RuntimeWarning, str(Path(PROJECT_DIR) / "env" / "tasks.py"), 88)
    found = _findings(caught)
    assert len(found) == 1 and "overflow in exp" in found[0]


@pytest.mark.parametrize("terrain", COURSE_NAMES)  # tile worlds: tests/test_peer_checkers.py
@pytest.mark.parametrize("mode", MODES)
def test_check_env_passes_without_warnings(mode, terrain):
    e = QuadrupedGymEnv(motor_control_mode=mode, terrain=terrain)
    assert _check_env_findings(e) == []
    e.close()


@pytest.mark.parametrize("kwargs", [
    {"terrain": "gaps", "observation": "heightmap", "task": "traverse",
     "observation_options": {"grid_x_m": [-0.2, 0.0, 0.2, 0.4, 0.6], "grid_y_m": [-0.13, 0.13], "foot_edges": True,
                             "landing_edges": True},
     "action_options": {"cpg_foot_x_offset_m": 0.07}},
    {"terrain": "stairs", "observation": "heightmap",
     "action_options": {"cpg_foot_x_offset_m": 0.05, "cpg_clearance_range_m": (0.03, 0.16), "cpg_cartesian_pd": True}},
    {"terrain": "slopes", "task": "velocity", "action_options": {"cpg_action": "stride_scale"}},
    {"terrain": "gaps", "task": "traverse", "action_options": {"cpg_action": "stride_scale", "foothold_margin_m": 0.05}},
    {"terrain": "stairs", "task": "traverse", "action_options": {"foothold_margin_m": 0.04,
                                                                 "foothold_max_shift_m": 0.08}},
    {"terrain": "stairs", "observation": "heightmap", "task": "traverse",
     "action_options": {"cpg_action": "stride_scale", "cpg_foot_x_offset_m": 0.07,
                        "cpg_clearance_range_m": (0.04, 0.16), "cpg_foot_z_offset_m": 0.08}},
])
def test_check_env_passes_with_the_optional_cpg_channels(kwargs):
    e = QuadrupedGymEnv(motor_control_mode="CPG", **kwargs)
    assert _check_env_findings(e) == []
    e.close()


def test_registered_id_and_time_limit():
    e = gym.make(env_pkg.ENV_ID, motor_control_mode="CPG", terrain="gaps", max_episode_steps=5)
    e.reset(seed=0)
    for _ in range(5):
        _, _, terminated, truncated, _ = e.step(np.zeros(8, dtype=np.float32))
        assert not terminated
    assert truncated
    assert gym.spec(env_pkg.ENV_ID).max_episode_steps == 1000
    e.close()


@pytest.mark.parametrize("mode, terrain", [("PD", "random"), ("CARTESIAN_PD", "stairs"), ("CPG", "gaps")])
def test_same_seed_same_actions_same_observations(mode, terrain):
    options = {"gap_width": (0.1, 0.3)} if terrain == "gaps" else None
    envs = [QuadrupedGymEnv(motor_control_mode=mode, terrain=terrain, terrain_options=options,
                            observation_options={"noise_std": 1.0}, randomization=True) for _ in range(2)]
    actions = np.random.default_rng(5).uniform(-1, 1, size=(30, envs[0].action_space.shape[0]))
    traces = []
    for e in envs:
        obs, info = e.reset(seed=42)
        trace = [obs]
        for a in actions:
            trace.append(e.step(a)[0])
        traces.append((np.array(trace), info["terrain"]))
        e.close()
    np.testing.assert_array_equal(traces[0][0], traces[1][0])
    assert traces[0][1] == traces[1][1]


def test_reset_reuses_the_world_unless_the_terrain_changes():
    e = QuadrupedGymEnv(terrain="stairs")
    e.reset(seed=0)
    bodies = pb.getNumBodies(physicsClientId=e.client_id)
    ids = list(e.terrain.body_ids)
    for _ in range(5):
        for _ in range(20):
            e.step(e.action_space.sample())
        e.reset()
    assert pb.getNumBodies(physicsClientId=e.client_id) == bodies
    assert e.terrain.body_ids == ids
    ranged = QuadrupedGymEnv(terrain="gaps", terrain_options={"gap_width": (0.1, 0.2)})
    ranged.reset(seed=0)
    first = ranged.terrain.instance.gap_width
    ranged.reset()
    assert ranged.terrain.instance.gap_width != first
    e.close()
    ranged.close()


@pytest.mark.parametrize("mode", MODES)
def test_bad_actions_raise(mode):
    e = QuadrupedGymEnv(motor_control_mode=mode)
    e.reset(seed=0)
    n = e.action_space.shape[0]
    for bad in (np.zeros(n + 1), np.zeros((1, n)), np.full(n, np.nan), np.full(n, np.inf), np.full(n, 1.5)):
        with pytest.raises(ValueError):
            e.step(bad)
    e.close()


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"motor_control_mode": "TORQUE"}, "known modes"),
        ({"task": "dance"}, "known tasks"),
        ({"observation": "lidar"}, "known"),
        ({"terrain": "lava"}, "known terrains"),
        ({"terrain": "gaps", "terrain_options": {"gap_width": -1}}, "gap_width"),
        ({"terrain": "gaps", "terrain_options": {"gap_wdth": 0.1}}, "unknown terrain options"),
        ({"render_mode": "video"}, "render_mode"),
        ({"action_repeat": 0}, "action_repeat"),
        ({"task_options": {"weights": {"speed": 1.0}}}, "unknown reward terms"),
    ],
)
def test_bad_configuration_raises(kwargs, message):
    with pytest.raises(ValueError, match=message):
        QuadrupedGymEnv(**kwargs)


@pytest.mark.parametrize("task", TASK_NAMES)
@pytest.mark.parametrize("mode", MODES)
def test_reward_terms_read_what_pybullet_reports_and_sum_to_the_reward(task, mode):
    """Over 20 random steps: the progress, orientation, yaw-rate, lateral-velocity and tracking
    terms equal what PyBullet's own base pose and velocity give for them, and the reward is
    their weighted sum."""
    terrain = "gaps" if task == "traverse" else "flat"
    e = QuadrupedGymEnv(motor_control_mode=mode, task=task, terrain=terrain)
    e.reset(seed=1)
    uid, cid, dt = e.robot.uid, e.client_id, e.dt
    sigma = e.config.task.tracking_sigma_m2_s2
    com_offset = np.array(pb.getDynamicsInfo(uid, -1, physicsClientId=cid)[3])  # the trunk origin to its COM

    def trunk_origin():
        com, orientation = pb.getBasePositionAndOrientation(uid, physicsClientId=cid)
        rot = np.array(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
        return np.array(com) - rot @ com_offset, orientation, rot

    for _ in range(20):
        before = trunk_origin()[0]
        _, reward, terminated, _, info = e.step(e.action_space.sample())
        position, orientation, rot = trunk_origin()
        linear, angular = pb.getBaseVelocity(uid, physicsClientId=cid)
        v_body, w_body = np.array(linear) @ rot, np.array(angular) @ rot
        roll, pitch, _ = pb.getEulerFromQuaternion(orientation)
        expected = {"forward_progress": (position[0] - before[0]) / dt, "orientation": -(roll ** 2 + pitch ** 2),
                    "yaw_rate": -w_body[2] ** 2, "lateral_velocity": -v_body[1] ** 2, "alive": 1.0}
        if task == "velocity":
            expected["velocity_tracking"] = np.exp(-((v_body[0] - info["command"]) ** 2 + v_body[1] ** 2) / sigma)
        terms, weights = info["reward_terms"], info["reward_weights"]
        for name, value in expected.items():
            if name in terms:
                assert terms[name] == pytest.approx(value, rel=1e-6, abs=1e-9), name
        assert set(terms) == set(weights)
        assert reward == pytest.approx(sum(weights[k] * terms[k] for k in terms))
        if terminated:
            break
    e.close()


@pytest.mark.parametrize("mode, terrain, observation", [
    ("PD", "flat", "default"), ("CARTESIAN_PD", "random", "default"), ("CPG", "stairs", "heightmap"),
    ("CPG", "gaps", "default"), ("PD", "slopes", "heightmap"),
])
def test_raw_observations_stay_inside_the_bounds(mode, terrain, observation):
    e = QuadrupedGymEnv(motor_control_mode=mode, terrain=terrain, observation=observation, task="velocity")
    space = e.observation_space
    rng = np.random.default_rng(0)
    e.reset(seed=0)
    for _ in range(300):
        _, _, terminated, _, _ = e.step(rng.uniform(-1, 1, e.action_space.shape[0]))
        raw = e.raw_observation
        assert np.all(raw >= space.low) and np.all(raw <= space.high), np.flatnonzero((raw < space.low) | (raw > space.high))
        if terminated:
            e.reset()
    e.close()


def test_heightmap_sees_the_stairs_ahead():
    e = QuadrupedGymEnv(terrain="stairs", observation="heightmap", terrain_options={"stair_height": 0.1, "start_length_m": 1.0})
    e.reset(seed=0)
    grid = e.config.observation.grid_points
    e.robot.reset(base_position=np.array([0.6, 0.0, 0.305]))
    z = e.sync_state().base_position[2]
    heights = e.heightmap() + z
    ahead = grid[:, 0] + 0.6
    np.testing.assert_allclose(heights[ahead < 0.99], 0.0, atol=1e-6)
    np.testing.assert_allclose(heights[(ahead > 1.01) & (ahead < 1.29)], 0.1, atol=1e-6)
    e.close()


def test_fall_terminates_and_traverse_success_terminates():
    e = QuadrupedGymEnv(motor_control_mode="PD")
    e.reset(seed=0)
    e.robot.reset(base_orientation=pb.getQuaternionFromEuler([1.2, 0, 0]))
    _, _, terminated, _, info = e.step(np.zeros(12))
    assert terminated and info["fell"] and not info["is_success"]
    assert "roll" in info["fall_causes"] and info["fall_section"] is None  # flat ground has no sections
    t = QuadrupedGymEnv(task="traverse", terrain="gaps", terrain_options={"num_gaps": 1})
    _, reset_info = t.reset(seed=0)
    finish = reset_info["finish_x"]
    t.robot.reset(base_position=np.array([finish + 0.5, 0.0, 0.305]))
    t.sync_state()
    _, reward, terminated, _, info = t.step(np.zeros(12))
    assert terminated and info["is_success"] and not info["fell"]
    assert info["fall_causes"] == [] and "fall_section" not in info
    # The finishing step pays the weighted terms plus the success bonus, once.
    weighted = sum(info["reward_weights"][k] * v for k, v in info["reward_terms"].items())
    assert t.config.task.success_bonus > 0
    assert reward == pytest.approx(weighted + t.config.task.success_bonus, abs=1e-9)
    e.close()
    t.close()


def test_an_episode_reports_why_and_where_it_fell_as_pybullet_shows_it():
    """Joint targets that throw the trunk over: the episode's fall record names the pitch, and its
    trunk pose and time are PyBullet's at the last step."""
    from evaluation.rollouts import policy_episode

    e = gym.wrappers.TimeLimit(QuadrupedGymEnv(motor_control_mode="PD"), 300)
    base = e.unwrapped
    out = policy_episode(e, lambda obs: np.tile([1.0, -1.0, 1.0], 4), 0, record=False)
    fall = out["fall"]
    com, orientation = pb.getBasePositionAndOrientation(base.robot.uid, physicsClientId=base.client_id)
    com_offset = pb.getDynamicsInfo(base.robot.uid, -1, physicsClientId=base.client_id)[3]
    turn = np.array(pb.getMatrixFromQuaternion(orientation)).reshape(3, 3)
    position = np.array(com) - turn @ np.array(com_offset)  # the trunk frame's origin, not its centre of mass
    pitch = pb.getEulerFromQuaternion(orientation)[1]
    assert fall is not None and out["fell"] and out["length"] < 300
    assert "pitch" in fall["causes"] and abs(pitch) > base.config.task.fall_tilt_rad
    np.testing.assert_allclose(fall["position_m"], position, atol=1e-9)
    assert fall["rpy_rad"][1] == pytest.approx(pitch, abs=1e-9)
    assert fall["time_s"] == pytest.approx(out["length"] * base.config.control_dt)
    standing = policy_episode(e, lambda obs: np.zeros(12), 0, record=False)
    assert standing["fall"] is None and standing["length"] == 300
    e.close()


def test_standing_still_does_not_terminate():
    e = QuadrupedGymEnv(motor_control_mode="PD")
    e.reset(seed=0)
    for _ in range(300):
        _, _, terminated, _, info = e.step(np.zeros(12))
        assert not terminated
    assert 0.25 < info["base_position"][2] < 0.32
    e.close()


def test_cpg_mode_walks_with_a_constant_action():
    """The open-loop baseline of the CPG action space moves forward without falling."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity")
    e.reset(seed=0)
    action = np.array([-1.0] * 4 + [0.0] * 4)  # mu = 1, omega = 6 pi rad/s (3 Hz)
    for _ in range(500):
        _, _, terminated, _, info = e.step(action)
        assert not terminated
    assert info["distance"] / 5.0 > 0.3
    e.close()


def test_randomisation_changes_friction_mass_and_strength():
    e = QuadrupedGymEnv(randomization={"added_mass_kg_range": (2.0, 3.0)})
    seen = set()
    for seed in range(3):
        e.reset(seed=seed)
        friction = pb.getDynamicsInfo(e.terrain.body_ids[1], -1, physicsClientId=e.client_id)[1]
        drawn = e.applied_randomization
        payload_mass = drawn["added_mass_kg"]
        assert 2.0 <= payload_mass <= 3.0 and friction == pytest.approx(drawn["friction"])
        seen.add((round(friction, 6), round(payload_mass, 6), round(drawn["motor_strength"], 6)))
    assert len(seen) == 3
    for _ in range(200):
        _, _, terminated, _, info = e.step(np.zeros(12))
    assert not terminated
    e.close()


def _standing_normal_force(payload_kg: float) -> tuple[float, float]:
    """(Σ ground normal forces on the robot after 1.5 s of standing, the mass PyBullet holds for
    the robot and its payload) with a payload of ``payload_kg`` on the trunk."""
    e = QuadrupedGymEnv(motor_control_mode="PD", randomization={
        "friction_range": None, "added_mass_kg_range": (payload_kg, payload_kg), "motor_strength_range": (1.0, 1.0)})
    e.reset(seed=0)
    cid, uid = e.client_id, e.robot.uid
    forces = []
    for k in range(150):
        e.step(np.zeros(12))
        if k >= 100:  # the mean over the last 0.5 s: standing still, the ground carries the weight
            forces.append(sum(c[9] for c in pb.getContactPoints(bodyA=uid, physicsClientId=cid)))
    masses = [pb.getDynamicsInfo(uid, link, physicsClientId=cid)[0] for link in range(-1, pb.getNumJoints(uid, physicsClientId=cid))]
    payload = [pb.getDynamicsInfo(b, -1, physicsClientId=cid)[0] for b in range(pb.getNumBodies(physicsClientId=cid))
               if b != uid and b not in e.terrain.body_ids]
    e.close()
    return float(np.mean(forces)), float(sum(masses) + sum(payload))


def test_payload_is_carried_by_the_feet():
    """A 5 kg payload: PyBullet holds its mass, and the standing feet carry (robot + payload)·g."""
    force_0, mass_0 = _standing_normal_force(0.0)
    force_5, mass_5 = _standing_normal_force(5.0)
    g = 9.81
    assert mass_0 == pytest.approx(a1.TOTAL_MASS_KG, abs=0.01)
    assert mass_5 == pytest.approx(a1.TOTAL_MASS_KG + 5.0, abs=0.01)
    assert force_0 == pytest.approx(a1.TOTAL_MASS_KG * g, rel=0.03)
    assert force_5 == pytest.approx((a1.TOTAL_MASS_KG + 5.0) * g, rel=0.03)


def _one_step(strength: float, action: np.ndarray, torques: np.ndarray | None = None):
    """(joint velocities PyBullet reports 1 ms after a PD action at motor ``strength``, the
    torques the env's controller sent), the robot held 1 m above the ground at rest (no contact:
    the velocity change is linear in the torque). With ``torques`` the controller is bypassed
    and exactly these are applied instead."""
    e = QuadrupedGymEnv(motor_control_mode="PD", action_repeat=1, randomization={
        "friction_range": None, "added_mass_kg_range": (0.0, 0.0), "motor_strength_range": (strength, strength)})
    e.reset(seed=3)
    e.robot.reset(base_position=np.array([0.0, 0.0, 1.0]))
    e.sync_state()
    cid, uid, joints = e.client_id, e.robot.uid, e.robot.joint_ids
    if torques is None:
        e.step(action)
        sent = e.state.joint_torque.copy()
    else:
        pb.setJointMotorControlArray(uid, joints, pb.TORQUE_CONTROL, forces=torques.tolist(), physicsClientId=cid)
        pb.stepSimulation(physicsClientId=cid)
        sent = torques
    velocity = np.array([st[1] for st in pb.getJointStates(uid, joints, physicsClientId=cid)])
    e.close()
    return velocity, sent


def test_motor_strength_scales_the_applied_torques():
    """What PyBullet does with motor strength: from the same state the joints' velocity response
    to a PD action is linear in the strength (half the strength, half the torque); a far target
    at strength 0.5 saturates at half the torque limit, and those torques applied by hand move
    the joints exactly as the env's step did."""
    small = np.full(12, 0.05)
    v = {s: _one_step(s, small)[0] for s in (0.25, 0.5, 1.0)}
    response = v[1.0] - v[0.5]
    assert np.abs(response).max() > 1e-3
    np.testing.assert_allclose(v[0.5] - v[0.25], response / 2, rtol=1e-6, atol=1e-9)
    far = np.ones(12)
    saturated, sent = _one_step(0.5, far)
    assert np.abs(sent).max() == pytest.approx(0.5 * a1.TORQUE_LIMIT_NM)
    assert np.all(np.abs(sent) <= 0.5 * a1.TORQUE_LIMIT_NM + 1e-9)
    assert np.sum(np.isclose(np.abs(sent), 0.5 * a1.TORQUE_LIMIT_NM)) >= 4
    np.testing.assert_allclose(saturated, _one_step(1.0, far, torques=sent)[0], rtol=1e-9, atol=1e-12)
    assert np.abs(_one_step(1.0, far)[1]).max() == pytest.approx(a1.TORQUE_LIMIT_NM)


def test_action_latency_delays_actions():
    e = QuadrupedGymEnv(motor_control_mode="PD", action_latency_steps=2)
    e.reset(seed=0)
    q0 = e.robot.joint_states()[0].copy()
    e.step(np.ones(12))
    e.step(np.ones(12))
    moved_late = np.abs(e.robot.joint_states()[0] - q0).max()
    e.step(np.ones(12))
    e.step(np.ones(12))
    moved = np.abs(e.robot.joint_states()[0] - q0).max()
    assert moved > 5 * moved_late
    e.close()


@pytest.mark.parametrize("mode", ["PD", "CARTESIAN_PD"])
def test_motor_latency_of_one_control_step_shifts_the_joint_trajectory_by_one_step(mode):
    """With ``latency_s_range`` of a whole control step (5 physics steps of 2 ms), the simulated
    joints under actions a1, a2, a3 follow the no-latency joints under 0 (the start pose), a1, a2;
    a latency of 3 physics steps lands in between."""
    rand = {"friction_range": None, "added_mass_kg_range": (0.0, 0.0), "motor_strength_range": (1.0, 1.0),
            "payload_offset_m_range": (0.0, 0.0)}
    actions = np.random.default_rng(3).uniform(-0.6, 0.6, (3, 12))

    def joints(latency_s, sequence):
        e = QuadrupedGymEnv(motor_control_mode=mode, time_step=0.002, action_repeat=5, initial_joint_noise_rad=0.0,
                            randomization={**rand, "latency_s_range": (latency_s, latency_s)})
        e.reset(seed=0)
        out = []
        for a in sequence:
            e.step(a)
            out.append(e.robot.joint_states()[0].copy())
        assert e.applied_randomization.get("latency_s", 0.0) == pytest.approx(latency_s)
        e.close()
        return np.array(out)

    late = joints(0.01, actions)
    shifted = joints(0.0, np.vstack([np.zeros(12), actions[:-1]]))
    np.testing.assert_allclose(late, shifted, atol=1e-6)
    partly = joints(0.006, actions)
    prompt = joints(0.0, actions)
    assert 1e-3 < np.abs(partly - prompt).max() and 1e-3 < np.abs(partly - late).max()
    with pytest.raises(ValueError, match="latency_s_range"):
        QuadrupedGymEnv(randomization={"latency_s_range": (0.0, 0.5)})


def test_rgb_render():
    e = QuadrupedGymEnv(render_mode="rgb_array")
    e.reset(seed=0)
    frame = e.render()
    assert frame.shape == (320, 480, 3) and frame.dtype == np.uint8 and frame.std() > 5
    e.close()


def test_exact_reset_makes_episodes_independent_of_history():
    action = np.array([-1.0] * 4 + [0.0] * 4)

    def rollout(e, seed, steps=300):
        obs, _ = e.reset(seed=seed)
        trace = [obs]
        for _ in range(steps):
            trace.append(e.step(action)[0])
        return np.array(trace)

    fresh = QuadrupedGymEnv(motor_control_mode="CPG", exact_reset=True)
    used = QuadrupedGymEnv(motor_control_mode="CPG", exact_reset=True)
    rollout(used, 7, 100)
    np.testing.assert_array_equal(rollout(fresh, 5), rollout(used, 5))
    fresh.close()
    used.close()


def test_reset_observation_has_the_new_contacts():
    e = QuadrupedGymEnv(motor_control_mode="PD")
    first, _ = e.reset(seed=0)
    for _ in range(50):
        e.step(np.ones(12))
    again, _ = e.reset(seed=0)
    contacts = e.observation_layout["foot_contact"]
    np.testing.assert_array_equal(first[contacts], again[contacts])
    e.close()


def test_coupled_cpg_mode_pulls_noisy_start_phases_onto_the_trot_table():
    """With coupling (an action option), phases that start 0.5 rad off the table lock to trot
    even though the policy's per-leg frequencies differ; uncoupled they keep their offsets."""
    from cpg.gaits import coupling_phase_matrix, wrap_to_pi

    phi = coupling_phase_matrix("trot")
    errors = {}
    for coupling in (0.0, 4.0):
        e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", initial_joint_noise_rad=0.0,
                            action_options={"cpg": {"coupling_strength": coupling}, "initial_phase_noise_rad": 0.5})
        e.reset(seed=4)
        th0 = e.cpg_network.theta
        start_error = np.abs(wrap_to_pi(th0[None, :] - th0[:, None] - phi)).max()
        action = np.array([-0.5] * 4 + [0.0, 0.02, -0.02, 0.0])
        for _ in range(200):
            e.step(action)
        th = e.cpg_network.theta
        errors[coupling] = np.abs(wrap_to_pi(th[None, :] - th[:, None] - phi)).max()
        e.close()
    assert start_error > 0.3
    assert errors[4.0] < 0.1
    assert errors[0.0] > 0.3


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"action_options": {"cpg": {"coupling": 1.0}}}, "unknown CPG options"),
        ({"action_options": {"cpg": {"coupling_strength": -1.0}}}, "coupling_strength"),
        ({"action_options": {"initial_phase_noise_rad": 4.0}}, "initial_phase_noise_rad"),
        ({"initial_joint_noise_rad": float("nan")}, "initial_joint_noise_rad"),
        ({"initial_joint_noise_rad": -0.1}, "initial_joint_noise_rad"),
    ],
)
def test_bad_initial_state_and_cpg_options_raise(kwargs, message):
    with pytest.raises(ValueError, match=message):
        QuadrupedGymEnv(motor_control_mode="CPG", **kwargs)


def test_command_ramp_rises_linearly_in_the_observation_and_the_reward():
    """command_ramp_s: the observed command starts at the ramp start and reaches the episode's command."""
    from types import SimpleNamespace

    from env.tasks import reward_velocity_tracking

    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                        task_options={"command_m_s": 2.0, "command_ramp_s": 0.5, "command_ramp_start_m_s": 0.5})
    obs, info = e.reset(seed=0)
    assert info["command"] == 2.0
    cmd = e.observation_layout["command"]
    assert e.raw_observation[cmd][0] == pytest.approx(0.5)
    seen = []
    for _ in range(60):
        _, _, _, _, info = e.step(np.zeros(8))
        seen.append(e.raw_observation[cmd][0])
        body = SimpleNamespace(base_velocity_body=e.state.base_linear_velocity_body, command_m_s=seen[-1])
        expected = reward_velocity_tracking(body, e.config.task)
        assert info["reward_terms"]["velocity_tracking"] == pytest.approx(expected)
        assert info["command"] == 2.0
    t = np.arange(1, 61) * 0.01
    np.testing.assert_allclose(seen, np.minimum(0.5 + 3.0 * t, 2.0), atol=1e-12)
    # A command below the ramp start is used from the first step.
    e.reset(seed=1, options={"command": 0.3})
    assert e.raw_observation[cmd][0] == pytest.approx(0.3)
    e.close()


def test_cpg_start_pose_stands_on_the_ground_in_the_commanded_pose():
    """cpg_start_pose: the first joint targets match the start pose, and PyBullet's lowest
    foot is as high above the ground as in the nominal stance."""
    import pybullet as pb

    lowest = {}
    for start_pose in (False, True):
        e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", initial_joint_noise_rad=0.0,
                            action_options={"cpg_start_pose": start_pose, "initial_phase_noise_rad": 0.3})
        e.reset(seed=5)
        feet = [pb.getLinkState(e.robot.uid, f, physicsClientId=e.client_id)[0][2] for f in e.robot.foot_ids]
        lowest[start_pose] = min(feet)
        if start_pose:
            first = np.array(e.action_mapper.targets(np.zeros(8)).joint_rows[0])
            assert np.abs(first - e.state.joint_position).max() < 0.05
            assert e.state.base_position[2] < 0.30
        e.close()
    assert lowest[True] == pytest.approx(lowest[False], abs=1e-3)


class _FakeClock:
    """A wall clock that advances only by what the code sleeps plus a fixed cost per reading."""

    def __init__(self, cost_s: float):
        self.t, self.cost_s, self.sleeps = 100.0, cost_s, []

    def __call__(self) -> float:
        self.t += self.cost_s
        return self.t

    def sleep(self, seconds: float) -> None:
        self.sleeps.append(seconds)
        self.t += seconds


@pytest.mark.parametrize("cost_s, paced", [(0.001, True), (0.05, False)], ids=["sim-faster-than-real", "sim-slower"])
def test_live_view_paces_the_simulation_to_real_time(cost_s, paced):
    """--gui: the view sleeps just enough that simulated time
    never runs ahead of wall time (none when the simulation is slower than real time). A fake
    clock stands in for the wall, so the rule is measured, not the machine's load."""
    from env.camera import LiveView

    client = pb.connect(pb.DIRECT)
    clock = _FakeClock(cost_s)
    view = LiveView(client, frame_s=0.0, clock=clock, sleep=clock.sleep)
    start = None
    for k in range(31):
        view.update(np.array([0.05 * k, 0.0, 0.3]), k / 50.0)
        start = clock.t if start is None else start
        # after each update, the wall clock is at or past the simulated time since the first frame
        assert clock.t - start >= k / 50.0 - 1e-9
    pb.disconnect(client)
    if paced:
        assert clock.t - start == pytest.approx(0.6, abs=2 * cost_s)  # 0.6 s simulated, 0.6 s of wall time
        assert len(clock.sleeps) == 30
    else:
        assert clock.sleeps == []


def test_pushes_change_the_trunk_velocity_at_the_drawn_times_and_stay_seeded():
    rand = {"push_interval_s": 0.5, "push_velocity_m_s": (0.4, 0.8), "friction_range": None,
            "added_mass_kg_range": (0.0, 0.0), "motor_strength_range": (1.0, 1.0)}
    runs = []
    for randomization in (rand, rand, {**rand, "push_interval_s": 0.0}):
        e = QuadrupedGymEnv(motor_control_mode="PD", randomization=randomization)
        obs, _ = e.reset(seed=11)
        pushes, observations = [], [obs]
        for k in range(120):
            obs, _, _, _, info = e.step(np.zeros(12))
            observations.append(obs)
            if "push_velocity_m_s" in info:
                pushes.append((k, np.asarray(info["push_velocity_m_s"])))
        runs.append((pushes, np.array(observations)))
        e.close()
    (pushes, obs_a), (pushes_b, obs_b), (none, obs_c) = runs
    assert [k for k, _ in pushes] == [50, 100] and not none  # every 0.5 s = 50 control steps
    assert all(0.4 <= np.linalg.norm(v) <= 0.8 for _, v in pushes)
    assert len({tuple(np.round(v, 9)) for _, v in pushes}) == 2  # a new draw each time
    np.testing.assert_array_equal(obs_a, obs_b)  # same seed, same pushes, same episode
    assert [tuple(v) for _, v in pushes] == [tuple(v) for _, v in pushes_b]
    np.testing.assert_array_equal(obs_a[:51], obs_c[:51])  # identical until the first push
    assert np.abs(obs_a[51:] - obs_c[51:]).max() > 0.05


def test_a_push_adds_exactly_the_velocity_change(world):
    from env.robot import Quadruped

    robot = Quadruped(world)
    pb.resetBaseVelocity(robot.uid, [0.2, 0.0, 0.0], [0.0, 0.0, 0.1], physicsClientId=world)
    robot.add_base_velocity(np.array([0.3, -0.4, 0.0]))
    lin, ang = pb.getBaseVelocity(robot.uid, physicsClientId=world)
    np.testing.assert_allclose(lin, [0.5, -0.4, 0.0], atol=1e-12)
    np.testing.assert_allclose(ang, [0.0, 0.0, 0.1], atol=1e-12)


def test_nominal_randomization_fixes_only_what_is_named():
    from env.quadruped_gym_env import RandomizationConfig

    r = RandomizationConfig.nominal(added_mass_kg_range=6)
    assert r.enabled and r.added_mass_kg_range == (6.0, 6.0) and r.friction_range is None
    assert r.motor_strength_range == (1.0, 1.0) and r.push_interval_s == 0.0
    e = QuadrupedGymEnv(motor_control_mode="PD", terrain_options={"friction": 0.7},
                        randomization=dict(vars(r)) | {"enabled": True})
    e.reset(seed=0)
    assert e.applied_randomization == {"friction": 0.7, "added_mass_kg": 6.0, "payload_offset_m": [0.0, 0.0],
                                       "motor_strength": 1.0}
    e.close()
    with pytest.raises(ValueError, match="unknown randomization fields"):
        RandomizationConfig.nominal(gravity=3)
    with pytest.raises(ValueError, match="push_interval_s"):
        RandomizationConfig(push_interval_s=-1.0)


def test_mixed_course_in_the_env_heightmap_fall_slope_and_success():
    """On a mixed course the heightmap sees each section where its span says, the fall test
    measures pitch against the ramp under the trunk, and success is the one finish line."""
    e = QuadrupedGymEnv(terrain="mixed", task="traverse", observation="heightmap",
                        terrain_options={"sections": ["stairs", "slopes"], "section_order": "fixed",
                                         "stair_height": 0.1, "num_stairs": 2, "stair_depth": 0.3,
                                         "slope_deg": 15.0, "ramp_length_m": 1.5, "join_length_m": 1.0})
    _, info = e.reset(seed=0)
    inst = e.terrain.instance
    assert info["terrain"]["sections"] == ("stairs", "slopes")
    (_, s0, s1), (_, r0, r1) = inst.section_spans()
    assert r0 - s1 == pytest.approx(1.0) and info["finish_x"] == pytest.approx(r1)
    grid = e.config.observation.grid_points
    e.robot.reset(base_position=np.array([s0 - 0.35, 0.0, 0.305]))
    z = e.sync_state().base_position[2]
    heights = e.heightmap() + z
    ahead = grid[:, 0] + s0 - 0.35
    np.testing.assert_allclose(heights[ahead < s0 - 0.01], 0.0, atol=1e-6)
    np.testing.assert_allclose(heights[(ahead > s0 + 0.01) & (ahead < s0 + 0.29)], 0.1, atol=1e-6)
    # Pitched along the 15 degree ramp at its middle: not a fall; nose down 1 rad against the ramp
    # (0.74 rad below level, but 1 rad off the ramp's slope): a fall.
    slope = np.radians(15.0)
    x = r0 + 0.75
    z = 0.75 * np.tan(slope) + 0.3
    for pitch, fell in ((-slope, False), (-slope + 1.0, True)):
        e.reset(seed=0)
        e.robot.reset(base_position=np.array([x, 0.0, z]), base_orientation=pb.getQuaternionFromEuler([0, pitch, 0]))
        e.sync_state()
        _, _, terminated, _, step_info = e.step(np.zeros(12))
        assert step_info["fell"] == fell
    e.reset(seed=0)
    e.robot.reset(base_position=np.array([inst.finish_x + 0.5, 0.0, 0.305]))
    e.sync_state()
    _, _, terminated, _, step_info = e.step(np.zeros(12))
    assert terminated and step_info["is_success"]
    e.close()


def test_mixed_course_sections_reorder_with_the_seed():
    e = QuadrupedGymEnv(terrain="mixed", terrain_options={"gap_width": 0.1, "stair_height": 0.05})
    orders = set()
    for seed in range(8):
        _, info = e.reset(seed=seed)
        orders.add(info["terrain"]["sections"])
        assert sorted(info["terrain"]["sections"]) == ["gaps", "slopes", "stairs"]
    assert len(orders) >= 3
    _, again = e.reset(seed=3)
    _, first = QuadrupedGymEnv(terrain="mixed", terrain_options={"gap_width": 0.1, "stair_height": 0.05}).reset(seed=3)
    assert again["terrain"] == first["terrain"]
    e.close()


@pytest.mark.parametrize("simulator", ["pybullet", "mujoco"])
def test_the_2_ms_physics_step_walks_and_a_coarser_one_is_refused(simulator):
    """At 2 ms × 5 (the validated setting) the CPG's trot walks 3 s forward without a fall in both
    engines; 5 ms is refused with one line unless asked for explicitly."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", time_step=0.002, action_repeat=5, simulator=simulator)
    e.reset(seed=0)
    start = e.state.base_position.copy()
    for _ in range(300):
        _, _, terminated, _, _ = e.step(np.zeros(e.action_space.shape))
        assert not terminated
    assert e.state.base_position[0] - start[0] > 0.3
    e.close()
    with pytest.raises(ValueError, match="coarser than the validated"):
        QuadrupedGymEnv(time_step=0.005, action_repeat=2, simulator=simulator)
    QuadrupedGymEnv(time_step=0.005, action_repeat=2, simulator=simulator,
                    robot_options={"allow_unvalidated_time_step": True}).close()


def test_scaled_randomization_draws_from_nominal_toward_the_full_ranges():
    """At scale s the env draws from ranges s of the way from nominal to the config's: what PyBullet
    holds for the ground's friction and the payload's mass is what was drawn, and the pushes'
    sizes stay within s times the configured ones."""
    from env.quadruped_gym_env import RandomizationConfig

    rand = {"friction_range": (0.3, 1.25), "added_mass_kg_range": (1.0, 5.0), "motor_strength_range": (0.9, 1.1),
            "push_interval_s": 0.2, "push_velocity_m_s": (0.5, 1.0), "latency_s_range": (0.0, 0.01)}
    full = RandomizationConfig(enabled=True, **rand)
    assert full.scaled(1.0) is full
    half = full.scaled(0.5)
    assert half.friction_range == pytest.approx((0.65, 1.125)) and half.added_mass_kg_range == pytest.approx((1.0, 3.0))
    assert half.motor_strength_range == pytest.approx((0.95, 1.05)) and half.push_velocity_m_s == (0.5, 0.75)
    assert half.latency_s_range == (0.0, 0.005) and half.push_interval_s == 0.2
    zero = full.scaled(0.0)
    assert zero.friction_range == (1.0, 1.0) and zero.added_mass_kg_range == (1.0, 1.0)  # nominal 0 kg, clipped
    assert zero.push_velocity_m_s == (0.5, 0.5) and zero.motor_strength_range == (1.0, 1.0)
    assert RandomizationConfig(enabled=True, friction_range=(0.2, 0.6)).scaled(0.0).friction_range == (0.6, 0.6)
    for bad in (-0.1, 1.5, float("nan"), "half"):
        with pytest.raises(ValueError, match="randomization scale"):
            full.scaled(bad)
    e = QuadrupedGymEnv(motor_control_mode="PD", randomization=rand)
    with pytest.raises(ValueError, match="randomization scale"):
        e.set_randomization_scale(2.0)
    for scale, spans in ((0.0, zero), (0.5, half)):
        e.set_randomization_scale(scale)
        for seed in range(4):
            e.reset(seed=seed)
            drawn = e.applied_randomization
            friction = pb.getDynamicsInfo(e.terrain.body_ids[1], -1, physicsClientId=e.client_id)[1]
            assert friction == pytest.approx(drawn["friction"])
            assert spans.friction_range[0] - 1e-9 <= friction <= spans.friction_range[1] + 1e-9
            assert spans.added_mass_kg_range[0] - 1e-9 <= drawn["added_mass_kg"] <= spans.added_mass_kg_range[1] + 1e-9
            assert drawn["latency_s"] <= spans.latency_s_range[1] + 1e-9 and drawn["scale"] == scale
            pushes = []
            for _ in range(60):
                _, _, terminated, _, info = e.step(np.zeros(12))
                if "push_velocity_m_s" in info:
                    pushes.append(np.linalg.norm(info["push_velocity_m_s"]))
                if terminated:
                    break
            assert pushes and all(spans.push_velocity_m_s[0] - 1e-9 <= p <= spans.push_velocity_m_s[1] + 1e-9
                                  for p in pushes)
    e.close()


def test_rebuilding_a_world_of_meshes_keeps_none_of_them_in_memory():
    """pybullet 3.2's mesh calls keep references to the Python lists they read; the back end gives
    them back. Rebuilding a small grid of rough and wave tiles (6,724 mesh vertices) for three
    exact resets grew Python's traced memory by 10 MB before; it must stay within 0.5 MB."""
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="grid", exact_reset=True,
                          terrain_options={"rows": 2, "columns": 2, "kinds": ["rough", "wave"], "tile_size_m": 4.0,
                                           "border_m": 1.0})
    try:
        env.reset(seed=0)
        assert env.terrain.world.heightfields, "no mesh to leak: the test measures nothing"
        tracemalloc.start()
        env.reset(seed=1)
        gc.collect()
        first = tracemalloc.get_traced_memory()[0]
        for seed in (2, 3, 4):
            env.reset(seed=seed)
        gc.collect()
        growth = tracemalloc.get_traced_memory()[0] - first
    finally:
        tracemalloc.stop()
        env.close()
    assert growth < 0.5 * 2**20, f"three rebuilds kept {growth / 2**20:.1f} MB"
