"""Open-loop CPG gaits on the simulated A1: CPG → foot targets → IK → PD, logged.

One physics step is one control step (1 ms): the CPG is integrated, its foot
targets go through the analytic IK into joint PD (optionally plus Cartesian PD
on the same foot targets), and the state is logged at that rate.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
import pybullet as pb

from cpg.gaits import gait_phases
from cpg.hopf import CPGParams, HopfNetwork
from env import a1, control, kinematics
from env.robot import Quadruped, make_world
from utils.gait_analysis import locomotion_metrics


@dataclass(frozen=True)
class HeadingCorrection:
    """Closed-loop straightening, off unless a preset or flag asks for it.

    The robot steers back to its start line by lengthening the strides on one side:
    yaw setpoint = −clip(lateral_gain_rad_per_m · y, ±max_yaw_setpoint_rad), and the
    left legs' step length is scaled by 1 + k, the right legs' by 1 − k, with
    k = clip(yaw_gain_per_rad · (yaw − setpoint), ±max_step_change).
    """

    enabled: bool = False
    yaw_gain_per_rad: float = 2.0
    lateral_gain_rad_per_m: float = 2.0
    max_yaw_setpoint_rad: float = 0.3
    max_step_change: float = 0.5

    def step_scale(self, lateral_m: float, yaw_rad: float) -> np.ndarray:
        """Per-leg step-length multipliers (FR, FL, RR, RL)."""
        if not self.enabled:
            return np.ones(4)
        setpoint = -np.clip(self.lateral_gain_rad_per_m * lateral_m, -self.max_yaw_setpoint_rad, self.max_yaw_setpoint_rad)
        k = float(np.clip(self.yaw_gain_per_rad * (yaw_rad - setpoint), -self.max_step_change, self.max_step_change))
        return 1.0 + k * np.array([-1.0, 1.0, -1.0, 1.0])


@dataclass(frozen=True)
class RolloutConfig:
    """How a CPG rollout is run.

    duration_s: simulated time (s).
    seed: perturbs the oscillators' initial phases and the ground friction.
    cartesian_pd: add Cartesian PD on the foot targets to the joint PD.
    friction_range: ground/foot friction coefficient drawn uniformly per seed.
    ramp_s: the step length rises linearly from 0 to its full value over this time,
        so fast gaits start from a stand instead of a lurch.
    fall_height_m / fall_tilt_rad: a fall is a trunk below this height, or tilted
        beyond this roll/pitch, or any non-foot link touching the ground.
    """

    duration_s: float = 10.0
    seed: int = 0
    cartesian_pd: bool = False
    friction_range: tuple[float, float] = (0.8, 1.0)
    ramp_s: float = 0.5
    fall_height_m: float = 0.12
    fall_tilt_rad: float = 1.0
    heading: HeadingCorrection = field(default_factory=HeadingCorrection)
    robot: a1.RobotConfig = field(default_factory=a1.RobotConfig)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.duration_s) and self.duration_s > 0):
            raise ValueError(f"duration must be positive, got {self.duration_s}")
        lo, hi = self.friction_range
        if not (0 < lo <= hi):
            raise ValueError(f"friction_range must satisfy 0 < low <= high, got {self.friction_range}")


LOG_KEYS = (
    "t", "base_position", "base_orientation", "base_velocity", "base_angular_velocity",
    "joint_position", "joint_position_desired", "joint_velocity", "joint_torque",
    "foot_position", "foot_position_desired", "foot_position_world", "foot_contact",
    "foot_normal_force", "link_com_position", "cpg_r", "cpg_theta", "cpg_dr", "cpg_dtheta",
)


def run_cpg_rollout(params: CPGParams, config: RolloutConfig, gui: bool = False, frame_callback=None) -> dict:
    """Simulate the gait and return the log (arrays keyed by :data:`LOG_KEYS`) plus link masses.

    ``frame_callback(client, robot, t)`` is called after every physics step (for video).
    """
    rng = np.random.default_rng(config.seed)
    friction = rng.uniform(*config.friction_range)
    client = make_world(gui=gui, time_step_s=config.robot.time_step_s, ground_friction=friction)
    try:
        robot = Quadruped(client, config.robot)
        network = HopfNetwork(params)
        # The seed perturbs the initial phases around the gait table.
        network.reset(theta=network.theta + rng.uniform(-0.3, 0.3, 4))
        return _simulate(client, robot, network, config, friction, frame_callback)
    finally:
        pb.disconnect(client)


def _simulate(client, robot: Quadruped, network: HopfNetwork, config: RolloutConfig, friction, frame_callback) -> dict:
    dt = config.robot.time_step_s
    steps = int(round(config.duration_s / dt))
    joint_gains, cart_gains = config.robot.joint_gains, config.robot.cartesian_gains
    link_ids = list(range(pb.getNumJoints(robot.uid, physicsClientId=client)))
    masses = np.array(
        [pb.getDynamicsInfo(robot.uid, j, physicsClientId=client)[0] for j in [-1] + link_ids]
    )
    log = {key: [] for key in LOG_KEYS}
    fell_at = None
    state = robot.read_state()
    yaw = state.base_rpy[2]
    for i in range(steps):
        network.step()
        ramp = min(1.0, (i * dt) / config.ramp_s) if config.ramp_s > 0 else 1.0
        p_des = network.foot_targets(ramp * config.heading.step_scale(state.base_position[1], yaw))
        q_des = kinematics.inverse_kinematics(p_des, kinematics.LEGS, clamp=True).reshape(12)
        q, dq = robot.joint_states()
        tau = control.combined_pd(
            q, dq, joint_gains, cart_gains, q_des=q_des,
            p_des=p_des if config.cartesian_pd else None, limit_nm=config.robot.torque_limit_nm,
        )
        robot.apply_torques(tau)
        pb.stepSimulation(physicsClientId=client)
        state = robot.read_state()
        yaw = yaw + float(np.angle(np.exp(1j * (state.base_rpy[2] - yaw))))
        links = pb.getLinkStates(robot.uid, link_ids, physicsClientId=client)
        com = pb.getBasePositionAndOrientation(robot.uid, physicsClientId=client)[0]
        _append(log, i * dt + dt, state, q_des, p_des, network, robot, links, com)
        if frame_callback is not None:
            frame_callback(client, robot, (i + 1) * dt)
        if fell_at is None and _fallen(state, config):
            fell_at = (i + 1) * dt
    out = {key: np.asarray(value) for key, value in log.items()}
    out["link_mass"] = masses
    out["friction"] = np.float64(friction)
    out["fell_at"] = np.float64(np.nan if fell_at is None else fell_at)
    return out


def _append(log, t, state, q_des, p_des, network, robot, links, com) -> None:
    q = state.joint_position
    log["t"].append(t)
    log["base_position"].append(state.base_position)
    log["base_orientation"].append(state.base_orientation)
    log["base_velocity"].append(state.base_linear_velocity)
    log["base_angular_velocity"].append(state.base_angular_velocity)
    log["joint_position"].append(q)
    log["joint_position_desired"].append(q_des)
    log["joint_velocity"].append(state.joint_velocity)
    log["joint_torque"].append(state.joint_torque)
    log["foot_position"].append(kinematics.forward_kinematics(q.reshape(4, 3), kinematics.LEGS))
    log["foot_position_desired"].append(p_des)
    log["foot_position_world"].append(np.array([links[f][4] for f in robot.foot_ids]))
    log["foot_contact"].append(state.foot_contact)
    log["foot_normal_force"].append(state.foot_normal_force)
    log["link_com_position"].append(np.array([com] + [link[0] for link in links]))
    log["cpg_r"].append(network.r)
    log["cpg_theta"].append(network.theta)
    log["cpg_dr"].append(network.dr)
    log["cpg_dtheta"].append(network.dtheta)


def _fallen(state, config: RolloutConfig) -> bool:
    roll, pitch, _ = state.base_rpy
    return bool(
        state.base_position[2] < config.fall_height_m
        or abs(roll) > config.fall_tilt_rad
        or abs(pitch) > config.fall_tilt_rad
        or state.non_foot_contact
    )


def rollout_metrics(params: CPGParams, config: RolloutConfig, log: dict, settle_s: float = 1.0) -> dict:
    """The metrics of a CPG rollout (see :func:`utils.gait_analysis.locomotion_metrics`) and what was commanded."""
    metrics = locomotion_metrics(log, config.robot.time_step_s, settle_s=settle_s, table_phases=gait_phases(params.gait))
    fell_at = float(log["fell_at"])
    metrics.update(
        fell=bool(np.isfinite(fell_at)),
        fell_at_s=fell_at if np.isfinite(fell_at) else None,
        gait_table_phases=gait_phases(params.gait).tolist(),
        commanded_duty_factor=params.duty_factor,
        commanded_frequency_hz=params.frequency_hz,
        commanded=asdict(params),
        heading_correction=config.heading.enabled,
        cartesian_pd=config.cartesian_pd,
        seed=config.seed,
        ground_friction=float(log["friction"]),
        stability_margin_note=(
            "zmp_margin_mean_m: signed distance (m, + inside) from the ZMP of the multi-body formula "
            "(all link masses, link accelerations from smoothed finite differences) to the support polygon "
            "of the feet in contact, averaged over samples with at least one foot down; with one or two feet "
            "down the polygon is a point or segment and the margin is never positive. com_margin_mean_m: the "
            "same for the centre-of-mass projection (quasi-static)."
        ),
    )
    return metrics
