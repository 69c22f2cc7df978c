"""The project's A1 in MuJoCo: a second simulator behind the same robot interface as :mod:`env.robot`.

The model is compiled from the project's own URDF (``a1_description/a1.urdf``: the same
masses, inertias, joint limits and primitive collision shapes) with static links kept as
bodies (the feet), a free joint on the trunk, a ground plane and 1 ms steps. Torques go in
as generalised forces on the joint DoFs (``qfrc_applied``) from the same joint PD law and
clip as :meth:`env.robot.Quadruped.run_joint_pd`, at every physics step; the state is read
into the same :class:`env.robot.RobotState` in PyBullet's conventions (quaternion x, y, z, w;
linear velocity of the trunk's centre of mass and angular velocity, both in the world frame).

Friction: PyBullet multiplies the two bodies' coefficients, MuJoCo takes the larger; the floor
and the feet both get foot friction × ground friction, so a foot on the floor sees PyBullet's
value. MuJoCo's contacts are soft, PyBullet's rigid with a penetration correction: the feet
and floor get a stiffer contact than MuJoCo's default (:data:`CONTACT_SOLREF`) and an elliptic
friction cone; what still differs is what ``benchmarks/sim2sim.py`` measures.
``mujoco`` is an optional extra (``pip install -e ".[mujoco]"``); it is imported only here.
"""

from __future__ import annotations

import math

import numpy as np

from env import a1, control
from env.robot import RobotState


def quaternion_xyzw_to_rpy(q: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (rad) of a quaternion (x, y, z, w), PyBullet's ``getEulerFromQuaternion`` convention."""
    x, y, z, w = q
    roll = np.arctan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return np.array([roll, pitch, yaw])


def _import_mujoco():
    try:
        import mujoco
    except ImportError:
        raise ImportError('the MuJoCo back end needs the mujoco package: pip install -e ".[mujoco]"') from None
    return mujoco


CONTACT_SOLREF = (0.005, 1.0)
"""MuJoCo contact time constant (s) and damping ratio of the feet and the floor. MuJoCo's
default (0.02 s) lets a landing foot sink ~10 mm (PyBullet: ~2 mm) and the slow trot then
walks 41 % faster than in PyBullet; at 0.005 s the feet sink ~2 mm (measured in
``benchmarks/sim2sim.py``'s overlay, see the README)."""


TERRAIN_GEOM_GROUP = 2
"""MuJoCo geom group of the terrain: ray casts that enable only this group see terrain only."""
PAYLOAD_HALF_EXTENTS_M = (0.05, 0.05, 0.02)
"""The payload box on the trunk (collision-free), as in the PyBullet back end."""


def build_model(config: a1.RobotConfig, ground_friction: float = 1.0, solref=None, cone: str = "elliptic",
                world=None):
    """The compiled ``mujoco.MjModel`` of the A1 on a ground plane, or in ``world`` (an
    :class:`env.terrain.World`: its boxes as boxes, its heightfields as MuJoCo heightfields, in
    geom group :data:`TERRAIN_GEOM_GROUP`); a collision-free payload body rides on the trunk."""
    mujoco = _import_mujoco()
    if not a1.URDF_PATH.is_file():
        raise FileNotFoundError(f"A1 model not found at {a1.URDF_PATH}")
    spec = mujoco.MjSpec.from_file(str(a1.URDF_PATH))
    spec.compiler.fusestatic = False
    spec.option.timestep = config.time_step_s
    spec.option.gravity = [0.0, 0.0, -a1.GRAVITY_M_S2]
    trunk = spec.body("trunk")
    if config.on_rack:
        trunk.pos = [0.0, 0.0, config.rack_height_m]
    else:
        trunk.add_freejoint()
    payload = trunk.add_body(name="payload", pos=[0.0, 0.0, 0.08], mass=1e-6, inertia=[1e-9, 1e-9, 1e-9])
    payload.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=list(PAYLOAD_HALF_EXTENTS_M), contype=0, conaffinity=0,
                     group=3, mass=0.0, rgba=[0.2, 0.2, 0.2, 0.0])
    mu = float(config.foot_lateral_friction) * float(ground_friction)
    solref = list(CONTACT_SOLREF if solref is None else solref)
    spec.option.cone = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}[cone]
    friction = [mu, 0.005, 0.0001]
    if world is None:
        spec.worldbody.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[50.0, 50.0, 0.1],
                                friction=friction, solref=solref, group=TERRAIN_GEOM_GROUP)
    else:
        _add_world(mujoco, spec, world, friction, solref)
    for leg in a1.LEG_NAMES:
        for geom in spec.body(f"{leg}_foot").geoms:
            geom.friction = friction
            geom.solref = solref
    if config.pd_in_engine:
        spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        for name in a1.JOINT_NAMES:
            actuator = spec.add_actuator(name=f"{name}_pd", target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
            actuator.set_to_position(kp=config.joint_gains.kp_nm_per_rad, kv=config.joint_gains.kd_nm_s_per_rad)
            actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            actuator.forcerange = [-config.torque_limit_nm, config.torque_limit_nm]
    return spec.compile()


def _add_world(mujoco, spec, world, friction, solref) -> None:
    """The world's boxes and heightfields as static geoms of MuJoCo's world body."""
    for k, box in enumerate(world.boxes):
        half = box.pitch_rad / 2
        spec.worldbody.add_geom(name="floor" if k == 0 else f"terrain_box{k}", type=mujoco.mjtGeom.mjGEOM_BOX,
                                size=list(box.half_extents), pos=list(box.centre),
                                quat=[np.cos(half), 0.0, np.sin(half), 0.0], rgba=list(box.rgba),
                                friction=friction, solref=solref, group=TERRAIN_GEOM_GROUP)
    for k, field in enumerate(world.heightfields):
        h = field.heights_m
        low, high = float(h.min()), float(h.max())
        elevation = max(high - low, 1e-6)
        sx, sy = field.size_m
        nx, ny = h.shape
        spec.add_hfield(name=f"terrain_hfield{k}", size=[sx / 2, sy / 2, elevation, low - field.base_z_m],
                        nrow=ny, ncol=nx, userdata=((h - low) / elevation).T.ravel().tolist())
        spec.worldbody.add_geom(name=f"terrain_field{k}", type=mujoco.mjtGeom.mjGEOM_HFIELD,
                                hfieldname=f"terrain_hfield{k}",
                                pos=[field.origin_xy[0] + sx / 2, field.origin_xy[1] + sy / 2, low],
                                rgba=list(field.rgba), friction=friction, solref=solref, group=TERRAIN_GEOM_GROUP)


class MujocoQuadruped:
    """The A1 in its own MuJoCo model and data: reset, read_state and the PD loops of :class:`env.robot.Quadruped`."""

    def __init__(self, config: a1.RobotConfig | None = None, ground_friction: float = 1.0, world=None):
        mujoco = _import_mujoco()
        self._mj = mujoco
        self.config = config or a1.RobotConfig()
        self.model = build_model(self.config, ground_friction, world=world)
        self.data = mujoco.MjData(self.model)
        m = self.model
        joint = [m.joint(name) for name in a1.JOINT_NAMES]
        self._qadr = np.array([j.qposadr[0] for j in joint])
        self._dadr = np.array([j.dofadr[0] for j in joint])
        self.trunk_id = m.body("trunk").id
        self.foot_body_ids = [m.body(f"{leg}_foot").id for leg in a1.LEG_NAMES]
        self.foot_geom_ids = [int(np.flatnonzero(m.geom_bodyid == b)[0]) for b in self.foot_body_ids]
        self._is_terrain = np.asarray(m.geom_group) == TERRAIN_GEOM_GROUP
        self.terrain_geom_ids = np.flatnonzero(self._is_terrain)
        self.payload_id = m.body("payload").id
        self._ray_groups = np.zeros(6, dtype=np.uint8)
        self._ray_groups[TERRAIN_GEOM_GROUP] = 1
        self._ray_geom = np.zeros(1, dtype=np.int32)
        self._foot_slot = {g: i for i, g in enumerate(self.foot_geom_ids)}
        self._trunk_geoms = set(np.flatnonzero(m.geom_bodyid == self.trunk_id).tolist())
        self._base_com_offset = np.array(m.body_ipos[self.trunk_id])
        self._free = not self.config.on_rack
        self._last_torque = np.zeros(a1.NUM_JOINTS)
        self._force = np.zeros(6)
        self._engine_gains = None
        self.reset()

    @property
    def time_step_s(self) -> float:
        return float(self.model.opt.timestep)

    def link_masses(self) -> np.ndarray:
        """Masses (kg) MuJoCo simulates, trunk first, then every other body (feet included; the
        payload body, massless unless :meth:`set_payload` gave it a mass, left out)."""
        masses = np.array(self.model.body_mass)
        order = [self.trunk_id] + [b for b in range(1, self.model.nbody) if b not in (self.trunk_id, self.payload_id)]
        return masses[order]

    @property
    def total_mass_kg(self) -> float:
        return float(self.link_masses().sum())

    def reset(self, joint_position: np.ndarray | None = None, base_position: np.ndarray | None = None,
              base_orientation: np.ndarray | None = None) -> None:
        """Put the robot in a pose at rest (orientation as x, y, z, w)."""
        mj, m, d = self._mj, self.model, self.data
        mj.mj_resetData(m, d)
        q = a1.NOMINAL_Q_RAD if joint_position is None else np.asarray(joint_position, dtype=float)
        if q.shape != (12,) or not np.all(np.isfinite(q)):
            raise ValueError(f"joint_position must be 12 finite angles, got {q}")
        d.qpos[self._qadr] = q
        if self._free:
            pos = np.array([0.0, 0.0, self.config.start_height_m]) if base_position is None else np.asarray(base_position)
            x, y, z, w = (0.0, 0.0, 0.0, 1.0) if base_orientation is None else np.asarray(base_orientation)
            d.qpos[0:3] = pos
            d.qpos[3:7] = [w, x, y, z]
        d.qvel[:] = 0.0
        d.qfrc_applied[:] = 0.0
        mj.mj_forward(m, d)
        self._last_torque = np.zeros(a1.NUM_JOINTS)

    def _rotation(self) -> np.ndarray:
        return np.array(self.data.xmat[self.trunk_id]).reshape(3, 3)

    def base_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """Trunk frame origin (m) and orientation (x, y, z, w) in world."""
        w, x, y, z = self.data.xquat[self.trunk_id]
        return np.array(self.data.xpos[self.trunk_id]), np.array([x, y, z, w])

    def joint_states(self) -> tuple[np.ndarray, np.ndarray]:
        return np.array(self.data.qpos[self._qadr]), np.array(self.data.qvel[self._dadr])

    def contacts(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, bool, bool]:
        """Per-foot contact, normal force (N) and its horizontal part (N), trunk contact and any
        non-foot contact (self-contacts ignored)."""
        mj, m, d = self._mj, self.model, self.data
        contact = np.zeros(a1.NUM_LEGS, dtype=bool)
        force = np.zeros(a1.NUM_LEGS)
        force_xy = np.zeros(a1.NUM_LEGS)
        trunk = other = False
        for i in range(d.ncon):
            c = d.contact[i]
            g1, g2 = int(c.geom1), int(c.geom2)
            t1, t2 = self._is_terrain[g1], self._is_terrain[g2]
            if t1 == t2:
                continue  # the robot with itself (or two terrain geoms)
            robot_geom = g2 if t1 else g1
            slot = self._foot_slot.get(robot_geom)
            if slot is not None:
                mj.mj_contactForce(m, d, i, self._force)
                contact[slot] = True
                normal = abs(self._force[0])
                force[slot] += normal
                force_xy[slot] += normal * math.hypot(c.frame[0], c.frame[1])  # the frame's first axis: the normal
            else:
                other = True
                trunk = trunk or robot_geom in self._trunk_geoms
        return contact, force, force_xy, trunk, other

    def foot_positions_world(self) -> np.ndarray:
        return np.array(self.data.xpos[self.foot_body_ids])

    def foot_velocities_world(self) -> np.ndarray:
        """Linear velocities (m/s, world frame) of the foot centres, (4, 3)."""
        out = np.zeros((4, 3))
        v = np.zeros(6)
        for k, body in enumerate(self.foot_body_ids):
            self._mj.mj_objectVelocity(self.model, self.data, self._mj.mjtObj.mjOBJ_BODY, body, v, 0)
            out[k] = v[3:]
        return out

    def set_ground_friction(self, friction: float) -> None:
        """Ground friction coefficient ``friction``: PyBullet's product with the feet's, given to both
        the terrain and the feet (MuJoCo takes the larger of the two)."""
        mu = float(self.config.foot_lateral_friction) * float(friction)
        self.model.geom_friction[self.terrain_geom_ids, 0] = mu
        self.model.geom_friction[self.foot_geom_ids, 0] = mu

    def set_payload(self, mass_kg: float, offset_xy: np.ndarray) -> None:
        """A payload of ``mass_kg`` fixed 8 cm above the trunk's origin, offset by ``offset_xy`` (m)."""
        m = self.model
        mass = max(float(mass_kg), 1e-6)
        hx, hy, hz = PAYLOAD_HALF_EXTENTS_M
        m.body_mass[self.payload_id] = mass
        m.body_inertia[self.payload_id] = mass / 3 * np.array([hy**2 + hz**2, hx**2 + hz**2, hx**2 + hy**2])
        m.body_pos[self.payload_id] = [float(offset_xy[0]), float(offset_xy[1]), 0.08]

    def ray_heights(self, xy: np.ndarray, top_z: float, bottom_z: float) -> np.ndarray:
        """Terrain heights (m) at the points ``xy`` (n, 2): vertical rays from ``top_z`` that see
        terrain geoms only; ``bottom_z`` where a ray meets nothing above it."""
        mj, m, d = self._mj, self.model, self.data
        down = np.array([0.0, 0.0, -1.0])
        out = np.empty(len(xy))
        start = np.empty(3)
        for k, (x, y) in enumerate(xy):
            start[:] = (x, y, top_z)
            dist = mj.mj_ray(m, d, start, down, self._ray_groups, 1, -1, self._ray_geom)
            out[k] = top_z - dist if 0 <= dist <= top_z - bottom_z else bottom_z
        return out

    def add_base_velocity(self, delta_m_s: np.ndarray) -> None:
        """Add ``delta_m_s`` (world frame, m/s) to the trunk's linear velocity (a push)."""
        if self._free:
            self.data.qvel[0:3] += np.asarray(delta_m_s, dtype=float)
            self._mj.mj_forward(self.model, self.data)

    def read_state(self) -> RobotState:
        d = self.data
        rot = self._rotation()
        pos, orn = self.base_pose()
        if self._free:
            w_body = np.array(d.qvel[3:6])  # MuJoCo's free joint: angular velocity in the body frame
            ang = rot @ w_body
            lin = np.array(d.qvel[0:3]) + np.cross(ang, rot @ self._base_com_offset)  # at the COM, as PyBullet
        else:
            ang = np.zeros(3)
            lin = np.zeros(3)
        contact, force, force_xy, trunk, other = self.contacts()
        q, dq = self.joint_states()
        return RobotState(
            base_position=pos, base_orientation=orn, base_rpy=quaternion_xyzw_to_rpy(orn),
            base_linear_velocity=lin, base_angular_velocity=ang,
            base_linear_velocity_body=lin @ rot, base_angular_velocity_body=ang @ rot,
            joint_position=q, joint_velocity=dq, joint_torque=self._last_torque.copy(),
            foot_contact=contact, foot_normal_force=force, foot_normal_force_xy=force_xy, trunk_contact=trunk,
            non_foot_contact=other,
        )

    def _run(self, n_rows: int, laws, limit: float) -> tuple[float, float]:
        """One physics step per torque law ``law(q, dq) -> τ`` (unclipped), each clipped to
        ±``limit``; returns (Σ|τ·q̇| dt in J, mean Σ τ² over the steps)."""
        mj, m, d = self._mj, self.model, self.data
        energy = torque_sq = 0.0
        tau = None
        for law in laws:
            q, dq = d.qpos[self._qadr], d.qvel[self._dadr]
            tau = np.clip(law(q, dq), -limit, limit)
            energy += float(np.abs(tau * dq).sum())
            torque_sq += float(tau @ tau)
            d.qfrc_applied[self._dadr] = tau
            mj.mj_step(m, d)
        if tau is not None:
            self._last_torque = tau.copy()
        return energy * self.time_step_s, torque_sq / max(n_rows, 1)

    def _run_in_engine(self, q_des_rows, kp: float, kd: float, limit: float) -> tuple[float, float]:
        """The joint PD in the position actuators (``pd_in_engine``): their gains and force range set
        to this call's, each row their targets for one physics step; (Σ|τ·q̇| dt in J, mean Σ τ²),
        τ the actuators' forces over the step and q̇ the rates it started from."""
        mj, m, d = self._mj, self.model, self.data
        gains = (kp, kd, limit)
        if gains != self._engine_gains:
            m.actuator_gainprm[:, 0] = kp
            m.actuator_biasprm[:, 1] = -kp
            m.actuator_biasprm[:, 2] = -kd
            m.actuator_forcerange[:] = (-limit, limit)
            self._engine_gains = gains
        energy = torque_sq = 0.0
        tau = None
        for row in q_des_rows:
            dq = d.qvel[self._dadr].copy()
            d.ctrl[:] = row
            mj.mj_step(m, d)
            tau = d.actuator_force
            energy += float(np.abs(tau * dq).sum())
            torque_sq += float(tau @ tau)
        if tau is not None:
            self._last_torque = tau.copy()
        return energy * self.time_step_s, torque_sq / max(len(q_des_rows), 1)

    def run_joint_pd(self, q_des_rows, kp: float, kd: float, torque_scale: float = 1.0) -> tuple[float, float]:
        """Joint PD at every physics step (the law and clip of :meth:`env.robot.Quadruped.run_joint_pd`,
        in the engine's actuators with ``pd_in_engine``); returns (Σ|τ·q̇| dt in J, mean Σ τ² over the steps)."""
        if self.config.pd_in_engine:
            return self._run_in_engine(q_des_rows, kp * torque_scale, kd * torque_scale,
                                       self.config.torque_limit_nm * torque_scale)
        kp, kd = kp * torque_scale, kd * torque_scale
        laws = (lambda q, dq, row=row: kp * (np.asarray(row) - q) - kd * dq for row in q_des_rows)
        return self._run(len(q_des_rows), laws, self.config.torque_limit_nm * torque_scale)

    def run_cartesian_pd(self, q_des_rows, feet_rows, joint_gains: a1.JointPDGains,
                         cartesian_gains: a1.CartesianPDGains, torque_scale: float = 1.0) -> tuple[float, float]:
        """Joint PD plus Cartesian PD (:func:`env.control.joint_plus_cartesian_pd_floats`) at every physics step."""
        if self.config.pd_in_engine:
            raise ValueError("pd_in_engine runs the joint PD law in the engine; Cartesian PD runs in Python: "
                             "drop pd_in_engine for the CARTESIAN_PD mode")
        kp, kd = joint_gains.kp_nm_per_rad * torque_scale, joint_gains.kd_nm_s_per_rad * torque_scale
        kp_c = tuple(torque_scale * g for g in cartesian_gains.kp_n_per_m)
        kd_c = tuple(torque_scale * g for g in cartesian_gains.kd_n_s_per_m)
        law = control.joint_plus_cartesian_pd_floats
        laws = (lambda q, dq, row=row, feet=feet: np.asarray(law(q.tolist(), dq.tolist(), row, feet, kp, kd, kp_c, kd_c))
                for row, feet in zip(q_des_rows, feet_rows))
        return self._run(len(q_des_rows), laws, self.config.torque_limit_nm * torque_scale)
