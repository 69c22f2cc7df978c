"""Every reward term recomputed from what PyBullet reports, over recorded episodes.

``test_reward_reference.py`` pins the numbers the code produced before a refactor; this file
checks the formulas: each term of ``env.tasks.REWARD_TERMS`` is rebuilt here from PyBullet's
own joint states, base pose and velocity, link velocities, contact points and the terrain
bodies' bounding boxes, never from the env's state record:

- energy Σ|τ·q̇|·dt and torque Σ τ², with τ the joint PD law on the joint positions and
  velocities PyBullet held before each 1 ms physics step (one physics step per control step);
- orientation roll² + pitch² (terrain orientation: less the ground's pitch along the heading), heading yaw², yaw rate and lateral velocity in the body frame,
  velocity tracking, forward progress (and its clipped, tracking and overspeed forms) from the
  base frame's pose (the COM pose less the inertial offset PyBullet holds);
- height above the terrain under the trunk from the terrain boxes' AABBs;
- foot slip from the feet's link velocities and ground contact points; foot edges from the
  x-extents of the terrain boxes' tops; foot clearance from the feet's link frames and PyBullet's
  ray casts down onto the terrain at the points ahead of each foot.
"""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest

from env.a1 import FOOT_RADIUS_M
from env.pybullet_physics import TERRAIN_RAY_MASK
from env.quadruped_gym_env import QuadrupedGymEnv
from env.tasks import REWARD_TERMS

ALL_TERMS = {name: 1.0 for name in REWARD_TERMS}


def _base_frame(uid: int, cid: int):
    """(base frame origin, rotation matrix, world linear velocity, world angular velocity) from PyBullet."""
    com, orn = pb.getBasePositionAndOrientation(uid, physicsClientId=cid)
    rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
    inertial = np.array(pb.getDynamicsInfo(uid, -1, physicsClientId=cid)[3])
    lin, ang = pb.getBaseVelocity(uid, physicsClientId=cid)
    return np.array(com) - rot @ inertial, rot, np.array(lin), np.array(ang), orn


def _terrain_boxes(env) -> list[tuple[np.ndarray, np.ndarray]]:
    """AABBs of the terrain's boxes (the ground plane left out)."""
    cid = env.client_id
    boxes = []
    for body in env.terrain.body_ids:
        lo, hi = (np.array(v) for v in pb.getAABB(body, -1, physicsClientId=cid))
        if hi[0] - lo[0] < 100:  # the plane's box is unbounded
            boxes.append((lo, hi))
    return boxes


def _height_under(boxes, x: float, y: float) -> float:
    tops = [hi[2] for lo, hi in boxes if lo[0] <= x <= hi[0] and lo[1] <= y <= hi[1]]
    return max(tops) if tops else 0.0


def _feet_in_contact(env) -> np.ndarray:
    cid, uid = env.client_id, env.robot.uid
    links = {c[3] for c in pb.getContactPoints(bodyA=uid, physicsClientId=cid) if c[2] != uid}
    return np.array([foot in links for foot in env.robot.foot_ids])


def _stumbling_feet(env, c) -> int:
    """Feet whose contact normal forces lean more than ``stumble_normal_tilt_rad`` from vertical,
    from PyBullet's contact points (normal on the ground, normal force)."""
    cid, uid = env.client_id, env.robot.uid
    total, horizontal = np.zeros(4), np.zeros(4)
    for point in pb.getContactPoints(bodyA=uid, physicsClientId=cid):
        if point[2] != uid and point[3] in env.robot.foot_ids:
            k = env.robot.foot_ids.index(point[3])
            total[k] += point[9]
            horizontal[k] += point[9] * np.linalg.norm(np.array(point[7])[:2])
    return int(np.sum((horizontal > np.sin(c.stumble_normal_tilt_rad) * total) & (total >= c.stumble_min_force_n)))


def _clearance_deficits(env, c, yaw: float, contact: np.ndarray, shift_xy=(0.0, 0.0)) -> np.ndarray:
    """Per foot, its sole's depth below the highest ground ray-cast from 4 points from under it to
    ``clearance_lookahead_m`` ahead along the commanded travel (the heading without a command),
    plus the margin, while it swings (its oscillator's swing half; no contact without one);
    ``shift_xy`` (m) moves the rays, to bracket a point on a box's edge."""
    cid = env.client_id
    if c.name == "velocity":
        command = np.atleast_1d(env.command_now()).astype(float)
        travel = np.array([command[0], command[1] if command.size > 1 else 0.0])
        travel = np.array([np.cos(yaw) * travel[0] - np.sin(yaw) * travel[1],
                           np.sin(yaw) * travel[0] + np.cos(yaw) * travel[1]])
        norm = np.linalg.norm(travel)
        travel = travel / norm if norm > 1e-9 else np.zeros(2)
    else:
        travel = np.array([np.cos(yaw), np.sin(yaw)])
    feet = np.array([f[4] for f in pb.getLinkStates(env.robot.uid, env.robot.foot_ids, computeForwardKinematics=1,
                                                    physicsClientId=cid)])
    reach = np.linspace(0.0, c.clearance_lookahead_m, 4)
    points = [foot[:2] + d * travel + np.asarray(shift_xy) for foot in feet for d in reach]
    hits = pb.rayTestBatch([[x, y, 3.0] for x, y in points], [[x, y, -3.0] for x, y in points],
                           collisionFilterMask=TERRAIN_RAY_MASK, physicsClientId=cid)
    ground = np.array([h[3][2] for h in hits]).reshape(4, 4).max(axis=1)
    net = env.cpg_network
    swinging = np.sin(net.theta) > 0 if net is not None else ~contact
    return np.where(swinging, np.maximum(ground + c.clearance_margin_m - (feet[:, 2] - FOOT_RADIUS_M), 0.0), 0.0)


def _reference_terms(env, c, before: dict, action, previous_action, command, boxes) -> dict:
    """Each reward term from PyBullet's state after the step and ``before`` (the state before it);
    ``command`` a forward speed or the planar (vx, vy, ω_z)."""
    planar = np.array([command, 0.0, 0.0]) if np.ndim(command) == 0 else np.asarray(command, dtype=float)
    command = float(planar[0])
    uid, cid = env.robot.uid, env.client_id
    pos, rot, lin, ang, orn = _base_frame(uid, cid)
    roll, pitch, yaw = pb.getEulerFromQuaternion(orn)
    v_body, w_body = rot.T @ lin, rot.T @ ang
    dt = env.config.control_dt
    speed = (pos[0] - before["pos"][0]) / dt
    feet = pb.getLinkStates(uid, env.robot.foot_ids, computeLinkVelocity=1, physicsClientId=cid)
    contact = _feet_in_contact(env)
    foot_v = np.array([f[6][:2] for f in feet])
    foot_x = np.array([f[4][0] for f in feet])
    edges = np.unique(np.concatenate([[lo[0], hi[0]] for lo, hi in boxes])) if boxes else np.array([])
    near_edge = np.abs(foot_x[:, None] - edges[None, :]).min(axis=1) < c.edge_margin_m if edges.size else \
        np.zeros(4, bool)
    return {
        "forward_progress": speed,
        "progress_clipped": min(speed, c.progress_clip_m_s),
        "progress_tracking": np.exp(-(speed - c.progress_target_m_s) ** 2 / c.tracking_sigma_m2_s2),
        "overspeed": -max(speed - c.progress_clip_m_s, 0.0) ** 2,
        "velocity_tracking": np.exp(-((v_body[0] - command) ** 2 + v_body[1] ** 2) / c.tracking_sigma_m2_s2),
        "lin_vel_tracking": np.exp(-((v_body[0] - planar[0]) ** 2 + (v_body[1] - planar[1]) ** 2)
                                   / c.tracking_sigma_m2_s2),
        "yaw_tracking": np.exp(-(w_body[2] - planar[2]) ** 2 / c.tracking_yaw_sigma_rad2_s2),
        "alive": 1.0,
        "energy": -before.get("energy", np.nan),
        "torque": -before.get("torque_sq", np.nan),
        "action_rate": -np.abs(action - previous_action).sum(),
        "orientation": -(roll ** 2 + pitch ** 2),
        # the ground's pitch from the terrain's definition (tests/test_world.py checks it against rays)
        "terrain_orientation": -(roll ** 2 + (pitch - env.terrain.instance.level_pitch_rad(pos, yaw, env.terrain.world)) ** 2),
        "yaw_rate": -w_body[2] ** 2,
        "heading": -yaw ** 2,
        "lateral_velocity": -v_body[1] ** 2,
        "height": -(pos[2] - _height_under(boxes, pos[0], pos[1]) - c.base_height_target_m) ** 2,
        "foot_slip": -np.sum(np.linalg.norm(foot_v, axis=1) * contact),
        "foot_edge": -float(np.count_nonzero(contact & near_edge)),
        "foot_stumble": -float(_stumbling_feet(env, c)),
        "foot_clearance": -float(np.sum(_clearance_deficits(env, c, yaw, contact))),
        "termination": -1.0 if _fallen(env, c, pos, roll, pitch, boxes) else 0.0,
    }


def _fallen(env, c, pos, roll, pitch, boxes) -> bool:
    """The fall test from PyBullet's state (level ground under the trunk, no foot-depth test):
    trunk too low above the boxes, tilted beyond the limit, or the trunk touching anything."""
    trunk_contact = any(p[3] == -1 for p in pb.getContactPoints(bodyA=env.robot.uid, physicsClientId=env.client_id))
    return bool(pos[2] - _height_under(boxes, pos[0], pos[1]) < c.fall_height_m or abs(roll) > c.fall_tilt_rad
                or abs(pitch) > c.fall_tilt_rad or trunk_contact)


def _pd_energy_and_torque(env, q, qd) -> tuple[float, float]:
    """Σ|τ·q̇|·dt and Σ τ² of the joint PD law over the one physics step just taken."""
    gains, limit = env.config.robot.joint_gains, env.config.robot.torque_limit_nm
    q_des = np.array(env.targets.joint_rows[0])
    tau = np.clip(gains.kp_nm_per_rad * (q_des - q) - gains.kd_nm_s_per_rad * qd, -limit, limit)
    return float(np.sum(np.abs(tau * qd)) * env.config.robot.time_step_s), float(np.sum(tau * tau))


def test_joint_pd_episode_terms_match_pybullet():
    """PD mode on flat ground, one 1 ms physics step per control step, a smooth joint-target sweep:
    energy, torque, the velocity and orientation terms, height and foot slip from PyBullet."""
    e = QuadrupedGymEnv(motor_control_mode="PD", task="velocity", action_repeat=1,
                        task_options={"command_m_s": 0.8, "command_ramp_s": 0.0, "weights": ALL_TERMS})
    e.reset(seed=4)
    uid, cid = e.robot.uid, e.client_id
    c = e.config.task
    boxes = _terrain_boxes(e)
    previous = np.zeros(12)
    t = np.arange(12)
    checked = {name: 0 for name in REWARD_TERMS}
    for k in range(400):
        action = 0.4 * np.sin(0.02 * k + t)
        states = pb.getJointStates(uid, e.robot.joint_ids, physicsClientId=cid)
        q, qd = np.array([s[0] for s in states]), np.array([s[1] for s in states])
        before = {"pos": _base_frame(uid, cid)[0]}
        _, reward, terminated, _, info = e.step(action)
        before["energy"], before["torque_sq"] = _pd_energy_and_torque(e, q, qd)
        ref = _reference_terms(e, c, before, action, previous, 0.8, boxes)
        for name, value in info["reward_terms"].items():
            assert value == pytest.approx(ref[name], rel=1e-6, abs=1e-9), f"{name} at step {k}"
            checked[name] += abs(ref[name]) > 1e-9 or name in ("foot_edge", "foot_stumble", "overspeed", "termination")
        assert reward == pytest.approx(sum(info["reward_terms"].values()), rel=1e-9, abs=1e-9)
        previous = action
        if terminated:
            break
    assert k == 399, "the robot fell during a gentle joint sweep"
    assert info["reward_terms"]["energy"] < 0 and info["reward_terms"]["torque"] < 0
    nonzero = {name for name, n in checked.items() if n > 0}
    assert {"energy", "torque", "orientation", "yaw_rate", "lateral_velocity", "height", "foot_slip",
            "action_rate", "velocity_tracking", "forward_progress"} <= nonzero


def test_stairs_episode_height_and_foot_edge_terms_match_the_terrain_boxes():
    """The trot (CPG mode, zero action) walking onto a flight of stairs: the height term against
    the terrain boxes under the trunk, foot edges against the boxes' x-extents, foot slip against
    the feet's link velocities, every other term as above (energy and torque aside: ten physics
    steps per control step)."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="traverse", terrain="stairs",
                        terrain_options={"stair_height": 0.06, "stair_depth": 0.3, "num_stairs": 3},
                        action_options={"cpg": {"coupling_strength": 4.0}},
                        task_options={"weights": ALL_TERMS, "edge_margin_m": 0.05})
    e.reset(seed=2)
    uid, cid = e.robot.uid, e.client_id
    c = e.config.task
    boxes = _terrain_boxes(e)
    assert boxes, "the stairs course has no boxes"
    start_x = _base_frame(uid, cid)[0][0]
    previous = np.zeros(e.action_space.shape)
    heights, edge_hits, stumbles, short_swings = [], 0, 0, 0
    for k in range(600):
        action = np.zeros(e.action_space.shape)
        before = {"pos": _base_frame(uid, cid)[0]}
        _, _, terminated, _, info = e.step(action)
        ref = _reference_terms(e, c, before, action, previous, 0.0, boxes)
        for name, value in info["reward_terms"].items():
            if name in ("energy", "torque", "velocity_tracking", "lin_vel_tracking", "yaw_tracking"):
                continue
            if name == "height":  # the env ray-casts the boxes: the same surface to 0.1 mm
                assert np.sqrt(-value) == pytest.approx(np.sqrt(-ref[name]), abs=1e-4), f"height at step {k}"
                continue
            if name == "foot_clearance":  # rays 2 mm to each side bracket a point on a step's edge
                contact, yaw = _feet_in_contact(e), pb.getEulerFromQuaternion(_base_frame(uid, cid)[4])[2]
                bracket = [-np.sum(_clearance_deficits(e, c, yaw, contact, shift))
                           for shift in ((0.0, 0.0), (0.002, 0.0), (-0.002, 0.0), (0.0, 0.002), (0.0, -0.002))]
                assert min(bracket) - 4e-4 <= value <= max(bracket) + 4e-4, f"foot_clearance at step {k}"
                continue
            assert value == pytest.approx(ref[name], rel=1e-6, abs=1e-9), f"{name} at step {k}"
        pos = _base_frame(uid, cid)[0]
        heights.append(_height_under(boxes, pos[0], pos[1]))
        edge_hits += ref["foot_edge"] < 0
        stumbles += ref["foot_stumble"] < 0
        short_swings += ref["foot_clearance"] < -0.05
        previous = action
        if terminated:
            break
    assert _base_frame(uid, cid)[0][0] - start_x > 1.0
    assert max(heights) >= 0.06 - 1e-6, "the trunk never came over a step"
    assert edge_hits > 0, "no foot ever stood near an edge: the foot_edge term was not exercised"
    assert stumbles > 0, "no toe ever met a riser: the foot_stumble term was not exercised"
    assert short_swings > 0, "no swing ever passed 5 cm below a riser ahead: foot_clearance was not exercised"
    e.close()


def test_planar_command_tracking_terms_match_pybullet():
    """The planar command (vx, vy, ω_z) with the CPG's step directions turning the trot: both
    tracking terms from PyBullet's base velocity in the body frame, against the command in
    effect (the forward part ramping up over the first second, a new command at 1.5 s)."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity",
                        action_options={"cpg": {"coupling_strength": 4.0}, "cpg_steering": True},
                        task_options={"command_vx_m_s": [0.4, 0.8], "command_vy_m_s": [-0.3, 0.3],
                                      "command_yaw_rad_s": [-0.8, 0.8], "command_ramp_s": 1.0,
                                      "command_resample_s": 1.5, "weights": {"lin_vel_tracking": 1.0,
                                                                             "yaw_tracking": 1.0}})
    e.reset(seed=3)
    uid, cid = e.robot.uid, e.client_id
    c = e.config.task
    dt = e.config.control_dt
    turn = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.05, 0.05, -0.05, -0.05])  # a left turn
    yaw_terms, commands = [], []
    for k in range(250):
        command = c.planar_at(e.command, (k + 1) * dt)  # the reward reads the command after the step's clock tick
        _, _, terminated, _, info = e.step(turn)
        _, rot, lin, ang, _ = _base_frame(uid, cid)
        v, w = rot.T @ lin, rot.T @ ang
        lin_ref = np.exp(-((v[0] - command[0]) ** 2 + (v[1] - command[1]) ** 2) / c.tracking_sigma_m2_s2)
        yaw_ref = np.exp(-(w[2] - command[2]) ** 2 / c.tracking_yaw_sigma_rad2_s2)
        assert info["reward_terms"]["lin_vel_tracking"] == pytest.approx(lin_ref, rel=1e-6), f"step {k}"
        assert info["reward_terms"]["yaw_tracking"] == pytest.approx(yaw_ref, rel=1e-6), f"step {k}"
        yaw_terms.append(yaw_ref)
        commands.append(tuple(np.round(e.command, 9)))
        assert not terminated
    assert len(set(commands)) == 2, "the command was not redrawn at command_resample_s"
    assert np.ptp(yaw_terms) > 0.1, "the yaw term never moved: the test did not exercise it"
    e.close()


def test_termination_term_charges_the_step_that_falls_as_pybullet_shows_it():
    """PD mode with the legs folded: every step before the fall has termination 0, the step that
    ends the episode −1 (reward alive − weight), and PyBullet's own state agrees at each step."""
    e = QuadrupedGymEnv(motor_control_mode="PD", task="velocity",
                        task_options={"command_m_s": 0.5, "weights": {"alive": 1.0, "termination": 5.0}})
    e.reset(seed=1)
    c, boxes = e.config.task, _terrain_boxes(e)
    for k in range(300):
        _, reward, terminated, truncated, info = e.step(np.tile([0.0, 1.0, 1.0], 4))
        pos, _, _, _, orn = _base_frame(e.robot.uid, e.client_id)
        roll, pitch, _ = pb.getEulerFromQuaternion(orn)
        assert info["reward_terms"]["termination"] == (-1.0 if _fallen(e, c, pos, roll, pitch, boxes) else 0.0)
        if terminated:
            break
        assert reward == pytest.approx(1.0)
    assert terminated and not truncated and k < 299
    assert reward == pytest.approx(1.0 - 5.0) and info["reward_terms"]["termination"] == -1.0
    e.close()


def test_terrain_orientation_counts_the_tilt_against_the_slope_pybullet_holds_the_trunk_at():
    """A trunk put on a 20° pyramid slope, facing uphill and pitched with it: PyBullet's pitch is
    about the slope's, so ``orientation`` charges it (−pitch², about −0.13) and
    ``terrain_orientation`` hardly (the trunk level with the ground); both from PyBullet's pose."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="pyramid_slopes",
                        terrain_options={"slope_deg": 20.0, "tiles_per_side": 1},
                        task_options={"weights": {"orientation": 1.0, "terrain_orientation": 1.0}})
    try:
        e.reset(seed=0)
        x, yaw = 2.0, np.pi
        ground = e.terrain.world.height_at(np.array([[x, 0.0]]))[0]
        slope_pitch = e.terrain.instance.level_pitch_rad(np.array([x, 0.0]), yaw, e.terrain.world)
        e.robot.reset(base_position=np.array([x, 0.0, ground + 0.3]),
                      base_orientation=np.array(pb.getQuaternionFromEuler([0.0, slope_pitch, yaw])))
        e.sync_state()
        _, _, _, _, info = e.step(np.zeros(e.action_space.shape))
        roll, pitch, _ = pb.getEulerFromQuaternion(_base_frame(e.robot.uid, e.client_id)[4])
        terms = info["reward_terms"]
        assert abs(slope_pitch) == pytest.approx(np.radians(20.0), abs=0.02)
        assert terms["orientation"] == pytest.approx(-(roll ** 2 + pitch ** 2), rel=1e-6)
        assert terms["orientation"] < -0.1 and terms["terrain_orientation"] > -0.01
    finally:
        e.close()


@pytest.mark.parametrize("engine", ["pybullet", "mujoco"])
def test_the_feet_normal_forces_lean_as_far_as_the_ramp_they_stand_on(engine):
    """The A1 standing (joint PD on its nominal pose) in either engine on the middle of a 15°
    ramp and on the level start: a foot's normal force has a horizontal part of sin 15° of it on
    the ramp (the ramp's own normal, from the course's geometry) and none on the level; the
    stumble term stays silent on both, and counts the trot's toes against 10 cm risers."""
    from env.mujoco_env import MujocoQuadrupedGymEnv

    cls = QuadrupedGymEnv if engine == "pybullet" else MujocoQuadrupedGymEnv
    options = {"weights": {"foot_stumble": 1.0, "alive": 0.05}}
    slope = np.radians(15.0)
    e = cls(motor_control_mode="PD", task="traverse", terrain="slopes", task_options=options,
            terrain_options={"slope_deg": 15.0, "ramp_length_m": 3.0})
    stumbles = 0
    for x, lean_expected in ((0.0, 0.0), (1.5, np.sin(slope))):
        e.reset(seed=3)
        x_world = e.terrain.instance.start_length_m + x if x else 0.0
        ground = np.tan(slope) * x if x else 0.0
        pitch = -slope if x else 0.0  # nose up along a rising ramp: PyBullet's pitch is negative
        e.robot.reset(base_position=np.array([x_world, 0.0, ground + 0.32]),
                      base_orientation=np.array(pb.getQuaternionFromEuler([0.0, pitch, 0.0])))
        leans = []
        for k in range(200):
            _, _, terminated, _, info = e.step(np.zeros(12))
            assert not terminated, f"the standing robot fell at x = {x_world} m"
            stumbles += -info["reward_terms"]["foot_stumble"]
            s = e.state
            if k >= 100:
                assert s.foot_contact.all()
                leans.append(s.foot_normal_force_xy / s.foot_normal_force)
        np.testing.assert_allclose(np.array(leans), lean_expected, atol=2e-3)
    e.close()
    assert stumbles == 0

    e = cls(motor_control_mode="CPG", task="traverse", terrain="stairs", task_options=options,
            terrain_options={"stair_height": 0.1, "stair_depth": 0.3, "num_stairs": 3})
    e.reset(seed=1)
    for _ in range(500):
        _, _, terminated, _, info = e.step(np.zeros(e.action_space.shape))
        stumbles += -info["reward_terms"]["foot_stumble"]
        if terminated:
            break
    e.close()
    assert stumbles > 0, "the trot's 7 cm swing never met a 10 cm riser"


def test_foot_clearance_on_a_tile_world_matches_ray_casts():
    """In a pyramid-stairs pit (a tile, where the term's samples join the step's one merged ground
    query) the trot's foot_clearance term against PyBullet's ray casts, rays 2 mm to each side bracketing
    a sample on a step's edge, with swings short of the steps ahead at many steps."""
    e = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="pyramid_stairs_pit",
                        action_options={"cpg": {"coupling_strength": 4.0}},
                        task_options={"command_m_s": 0.8, "weights": {"foot_clearance": 1.0}})
    e.reset(seed=2)
    uid, cid, c = e.robot.uid, e.client_id, e.config.task
    short = 0
    for k in range(250):
        _, _, terminated, _, info = e.step(np.zeros(e.action_space.shape))
        contact, yaw = _feet_in_contact(e), pb.getEulerFromQuaternion(_base_frame(uid, cid)[4])[2]
        bracket = [-np.sum(_clearance_deficits(e, c, yaw, contact, shift))
                   for shift in ((0.0, 0.0), (0.002, 0.0), (-0.002, 0.0), (0.0, 0.002), (0.0, -0.002))]
        value = info["reward_terms"]["foot_clearance"]
        assert min(bracket) - 4e-4 <= value <= max(bracket) + 4e-4, f"foot_clearance at step {k}"
        short += value < -0.05
        if terminated:
            break
    e.close()
    assert short > 10, "the trot never swung 5 cm short of a step ahead: the term was not exercised"
