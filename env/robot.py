"""The simulated A1: the one place that talks to PyBullet about the robot.

``Quadruped`` loads the project's URDF into a given PyBullet client, turns the
default velocity motors off so joints are torque-driven, applies torques, and
reads the state. Reset puts the robot back without reloading the URDF.

Base position conventions: ``base_position`` is the origin of the trunk's URDF
frame (the geometric centre the hip offsets are measured from), not PyBullet's
base centre of mass; base velocities are those PyBullet reports for the base
centre of mass (they differ from the frame origin's by ω × 13 mm).
"""

from __future__ import annotations

import hashlib
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb
import pybullet_data

from env import a1, control
from env.a1 import checked_array as _checked


@dataclass
class RobotState:
    """A snapshot of the robot, arrays in FR, FL, RR, RL order.

    base_position: trunk frame origin in world (m), (3,).
    base_orientation: quaternion x, y, z, w, (4,).
    base_rpy: roll, pitch, yaw (rad), (3,).
    base_linear_velocity / base_angular_velocity: world frame (m/s, rad/s), (3,).
    base_linear_velocity_body / base_angular_velocity_body: trunk frame, (3,).
    joint_position (rad), joint_velocity (rad/s), joint_torque (N·m, last applied): (12,).
    foot_contact: bool (4,); foot_normal_force: N (4,).
    foot_normal_force_xy: the horizontal part of each foot's contact normal forces (N, (4,)):
        near 0 on level ground, sin(slope) of ``foot_normal_force`` on a ramp, most of it when a
        foot pushes against a riser or a box's side.
    trunk_contact: the trunk touches another body (a fall).
    non_foot_contact: any link but the feet (trunk, hips, thighs, calves) touches another body.
    """

    base_position: np.ndarray
    base_orientation: np.ndarray
    base_rpy: np.ndarray
    base_linear_velocity: np.ndarray
    base_angular_velocity: np.ndarray
    base_linear_velocity_body: np.ndarray
    base_angular_velocity_body: np.ndarray
    joint_position: np.ndarray
    joint_velocity: np.ndarray
    joint_torque: np.ndarray
    foot_contact: np.ndarray
    foot_normal_force: np.ndarray
    foot_normal_force_xy: np.ndarray
    trunk_contact: bool = False
    non_foot_contact: bool = False


def _mesh_urdf(path: Path) -> Path:
    """The mesh URDF with its ``a1/meshes/`` file names pointing into this ``pybullet_data``
    (PyBullet looks for meshes only beside the URDF), written once to a temporary folder."""

    meshes = Path(pybullet_data.getDataPath()) / "a1" / "meshes"
    if not (meshes / "trunk.obj").is_file():
        raise FileNotFoundError(f"the A1 meshes are not in this pybullet_data ({meshes}); "
                                "use the primitive visuals (robot_options visual_meshes: false)")
    text = path.read_text().replace('filename="a1/meshes/', f'filename="{meshes.as_posix()}/')
    out = Path(tempfile.gettempdir()) / f"quadruped_cpg_rl_a1_{hashlib.sha1(text.encode()).hexdigest()[:12]}.urdf"
    if not out.is_file():
        partial = out.with_suffix(f".{__import__('os').getpid()}.part")
        partial.write_text(text)
        partial.replace(out)
    return out


class Quadruped:
    """The A1 in one PyBullet client (``client_id`` from ``pybullet.connect``)."""

    def __init__(self, client_id: int, config: a1.RobotConfig | None = None):
        self.config = config or a1.RobotConfig()
        self.client_id = client_id
        path = a1.MESH_URDF_PATH if self.config.visual_meshes else a1.URDF_PATH
        if not path.is_file():
            raise FileNotFoundError(f"A1 model not found at {path}")
        if self.config.visual_meshes:
            path = _mesh_urdf(path)
        start = self._start_position()
        self.uid = pb.loadURDF(
            str(path),
            start,
            useFixedBase=self.config.on_rack,
            flags=pb.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=client_id,
        )
        self._map_joints()
        self._base_com_offset = np.array(pb.getDynamicsInfo(self.uid, -1, physicsClientId=client_id)[3])
        pb.setJointMotorControlArray(
            self.uid,
            self.joint_ids,
            pb.VELOCITY_CONTROL,
            forces=[0.0] * a1.NUM_JOINTS,
            physicsClientId=client_id,
        )
        for foot in self.foot_ids:
            pb.changeDynamics(
                self.uid, foot, lateralFriction=self.config.foot_lateral_friction, physicsClientId=client_id
            )
        for joint in self.joint_ids:
            pb.changeDynamics(self.uid, joint, linearDamping=0.0, angularDamping=0.0, physicsClientId=client_id)
        pb.changeDynamics(self.uid, -1, linearDamping=0.0, angularDamping=0.0, physicsClientId=client_id)
        self._last_torque = np.zeros(a1.NUM_JOINTS)
        self._carried_states = None
        self.reset()

    def _start_position(self) -> list[float]:
        height = self.config.rack_height_m if self.config.on_rack else self.config.start_height_m
        return [0.0, 0.0, height]

    def _map_joints(self) -> None:
        by_name: dict[str, int] = {}
        for j in range(pb.getNumJoints(self.uid, physicsClientId=self.client_id)):
            info = pb.getJointInfo(self.uid, j, physicsClientId=self.client_id)
            by_name[info[1].decode()] = j
            by_name[info[12].decode()] = j
        missing = [n for n in a1.JOINT_NAMES + a1.FOOT_NAMES if n not in by_name]
        if missing:
            raise ValueError(f"URDF {a1.URDF_PATH} lacks the joints/links {missing}")
        self.joint_ids = [by_name[n] for n in a1.JOINT_NAMES]
        self.foot_ids = [by_name[n] for n in a1.FOOT_NAMES]
        self._foot_slot = {link: i for i, link in enumerate(self.foot_ids)}

    def link_masses(self) -> np.ndarray:
        """Masses (kg) PyBullet simulates, trunk first, then the links in PyBullet's order (17,)."""
        links = [-1] + list(range(pb.getNumJoints(self.uid, physicsClientId=self.client_id)))
        return np.array([pb.getDynamicsInfo(self.uid, j, physicsClientId=self.client_id)[0] for j in links])

    @property
    def total_mass_kg(self) -> float:
        """Sum of the link masses PyBullet simulates."""
        return float(self.link_masses().sum())

    def reset(
        self,
        joint_position: np.ndarray | None = None,
        base_position: np.ndarray | None = None,
        base_orientation: np.ndarray | None = None,
    ) -> None:
        """Put the robot back in a pose with zero velocity, without reloading the URDF."""
        q = a1.NOMINAL_Q_RAD if joint_position is None else _checked("joint_position", joint_position, (12,))
        pos = np.array(self._start_position()) if base_position is None else _checked("base_position", base_position, (3,))
        orn = np.array([0.0, 0.0, 0.0, 1.0]) if base_orientation is None else _checked("base_orientation", base_orientation, (4,))
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        com = pos + rot @ self._base_com_offset
        pb.resetBasePositionAndOrientation(self.uid, com.tolist(), orn.tolist(), physicsClientId=self.client_id)
        pb.resetBaseVelocity(self.uid, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], physicsClientId=self.client_id)
        for joint, angle in zip(self.joint_ids, q):
            pb.resetJointState(self.uid, joint, float(angle), 0.0, physicsClientId=self.client_id)
        self._last_torque = np.zeros(a1.NUM_JOINTS)
        self._carried_states = None

    def apply_torques(self, torque: np.ndarray) -> np.ndarray:
        """Clip to the motor limit, send to the joints, and return what was applied."""
        tau = _checked("torque", torque, (12,))
        limit = self.config.torque_limit_nm
        tau = np.clip(tau, -limit, limit)
        pb.setJointMotorControlArray(
            self.uid, self.joint_ids, pb.TORQUE_CONTROL, forces=tau.tolist(), physicsClientId=self.client_id
        )
        self._last_torque = tau
        return tau

    def run_joint_pd(self, q_des_rows, kp: float, kd: float, torque_scale: float = 1.0) -> tuple[float, float]:
        """Joint PD at every physics step, one step per row of ``q_des_rows`` (sequences of 12 floats).

        This is the hot loop of the Gymnasium env: one batched state read, plain-Python
        PD on the 12 tuples (faster than numpy at this size), one batched torque write
        and one physics step per row. The state read after the last step (by
        :meth:`read_state`) serves the first step of the next call. ``torque_scale``
        models motor strength. Returns (Σ|τ·q̇| dt in J, mean Σ τ² over the steps).
        """
        uid, ids, cid = self.uid, self.joint_ids, self.client_id
        limit = self.config.torque_limit_nm * torque_scale
        kp, kd = kp * torque_scale, kd * torque_scale
        get_states, set_motors, step = pb.getJointStates, pb.setJointMotorControlArray, pb.stepSimulation
        torque_mode = pb.TORQUE_CONTROL
        states = self._carried_states
        energy = 0.0
        torque_sq = 0.0
        tau = None
        for row in q_des_rows:
            if states is None:
                states = get_states(uid, ids, physicsClientId=cid)
            tau = []
            push = tau.append
            # PD, clip and the energy/torque sums in one pass over the joints.
            for qd, st in zip(row, states):
                v = st[1]
                t = kp * (qd - st[0]) - kd * v
                if t > limit:
                    t = limit
                elif t < -limit:
                    t = -limit
                push(t)
                power = t * v
                energy += power if power > 0 else -power
                torque_sq += t * t
            set_motors(uid, ids, torque_mode, forces=tau, physicsClientId=cid)
            step(physicsClientId=cid)
            states = None
        self._carried_states = None
        if tau is not None:
            self._last_torque = np.array(tau)
        n = max(len(q_des_rows), 1)
        return energy * self.config.time_step_s, torque_sq / n

    def run_cartesian_pd(self, q_des_rows, feet_rows, joint_gains: a1.JointPDGains,
                         cartesian_gains: a1.CartesianPDGains, torque_scale: float = 1.0) -> tuple[float, float]:
        """Joint PD on ``q_des_rows`` plus Cartesian PD on ``feet_rows`` (per physics step: 12
        floats and 4 (x, y, z) rows in the leg frames), the loop of :meth:`run_joint_pd` with
        FK and Jacobian in plain Python (:func:`env.control.joint_plus_cartesian_pd_floats`)."""
        uid, ids, cid = self.uid, self.joint_ids, self.client_id
        limit = self.config.torque_limit_nm * torque_scale
        # The law is linear in its gains, so motor strength scales them once.
        kp, kd = joint_gains.kp_nm_per_rad * torque_scale, joint_gains.kd_nm_s_per_rad * torque_scale
        kp_c = tuple(torque_scale * g for g in cartesian_gains.kp_n_per_m)
        kd_c = tuple(torque_scale * g for g in cartesian_gains.kd_n_s_per_m)
        law = control.joint_plus_cartesian_pd_floats
        set_motors, step, torque_mode = pb.setJointMotorControlArray, pb.stepSimulation, pb.TORQUE_CONTROL
        states = self._carried_states
        energy = torque_sq = 0.0
        tau = None
        for row, feet in zip(q_des_rows, feet_rows):
            if states is None:
                states = pb.getJointStates(uid, ids, physicsClientId=cid)
            dq = [st[1] for st in states]
            tau = law([st[0] for st in states], dq, row, feet, kp, kd, kp_c, kd_c)
            for k, (t, v) in enumerate(zip(tau, dq)):
                if t > limit:
                    t = tau[k] = limit
                elif t < -limit:
                    t = tau[k] = -limit
                power = t * v
                energy += power if power > 0 else -power
                torque_sq += t * t
            set_motors(uid, ids, torque_mode, forces=tau, physicsClientId=cid)
            step(physicsClientId=cid)
            states = None
        self._carried_states = None
        if tau is not None:
            self._last_torque = np.array(tau)
        return energy * self.config.time_step_s, torque_sq / max(len(q_des_rows), 1)

    def add_base_velocity(self, delta_m_s: np.ndarray) -> None:
        """Add ``delta_m_s`` (world frame, m/s) to the trunk's linear velocity (a push)."""
        lin, ang = pb.getBaseVelocity(self.uid, physicsClientId=self.client_id)
        new = (np.asarray(lin) + _checked("delta_m_s", delta_m_s, (3,))).tolist()
        pb.resetBaseVelocity(self.uid, new, ang, physicsClientId=self.client_id)

    def joint_states(self) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (rad) and velocities (rad/s), (12,) each."""
        states = pb.getJointStates(self.uid, self.joint_ids, physicsClientId=self.client_id)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def base_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Trunk frame origin (m) and orientation quaternion (x, y, z, w) in world."""
        com, orn = pb.getBasePositionAndOrientation(self.uid, physicsClientId=self.client_id)
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return np.array(com) - rot @ self._base_com_offset, np.array(orn)

    def contacts(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool, bool]:
        """Per-foot contact flag, summed foot normal force (N) and its horizontal part (N),
        whether the trunk touches anything, and whether any non-foot link (trunk included) does.

        One PyBullet contact query; self-contacts are ignored.
        """
        force = np.zeros(a1.NUM_LEGS)
        force_xy = np.zeros(a1.NUM_LEGS)
        contact = np.zeros(a1.NUM_LEGS, dtype=bool)
        trunk = other = False
        for point in pb.getContactPoints(bodyA=self.uid, physicsClientId=self.client_id):
            if point[2] == self.uid:
                continue
            slot = self._foot_slot.get(point[3])
            if slot is not None:
                contact[slot] = True
                force[slot] += point[9]
                force_xy[slot] += point[9] * math.hypot(point[7][0], point[7][1])
            else:
                other = True
                trunk = trunk or point[3] == -1
        return contact, force, force_xy, trunk, other

    def foot_positions_world(self) -> np.ndarray:
        """World positions (m) of the four foot centres, (4, 3), from PyBullet's link states."""
        states = pb.getLinkStates(
            self.uid, self.foot_ids, computeForwardKinematics=True, physicsClientId=self.client_id
        )
        return np.array([s[4] for s in states])

    def read_state(self) -> RobotState:
        """Everything the controllers, observations and logs need, read once.

        The joint states read here are kept for the first PD step of the next
        :meth:`run_joint_pd` call (nothing moves in between).
        """
        cid = self.client_id
        com, orn = pb.getBasePositionAndOrientation(self.uid, physicsClientId=cid)
        lin, ang = pb.getBaseVelocity(self.uid, physicsClientId=cid)
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        states = pb.getJointStates(self.uid, self.joint_ids, physicsClientId=cid)
        self._carried_states = states
        lin, ang = np.array(lin), np.array(ang)
        contact, force, force_xy, trunk, other = self.contacts()
        return RobotState(
            base_position=np.array(com) - rot @ self._base_com_offset,
            base_orientation=np.array(orn),
            base_rpy=np.array(pb.getEulerFromQuaternion(orn)),
            base_linear_velocity=lin,
            base_angular_velocity=ang,
            base_linear_velocity_body=lin @ rot,
            base_angular_velocity_body=ang @ rot,
            joint_position=np.array([st[0] for st in states]),
            joint_velocity=np.array([st[1] for st in states]),
            joint_torque=self._last_torque.copy(),
            foot_contact=contact,
            foot_normal_force=force,
            trunk_contact=trunk,
            non_foot_contact=other,
            foot_normal_force_xy=force_xy,
        )


def make_world(gui: bool = False, time_step_s: float = 0.001, plane: bool = True, ground_friction: float = 1.0) -> int:
    """Connect a PyBullet client with gravity, the time step and (optionally) the ground plane of pybullet_data."""
    client = pb.connect(pb.GUI if gui else pb.DIRECT)
    pb.setGravity(0, 0, -a1.GRAVITY_M_S2, physicsClientId=client)
    pb.setTimeStep(time_step_s, physicsClientId=client)
    if plane:
        plane_id = pb.loadURDF(
            str(pybullet_data.getDataPath() + "/plane.urdf"), physicsClientId=client
        )
        pb.changeDynamics(plane_id, -1, lateralFriction=ground_friction, physicsClientId=client)
    return client
