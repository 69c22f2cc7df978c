"""Accuracy of the robot core, measured against PyBullet (the figures the README quotes).

    python benchmarks/robot_core.py

Prints FK error against PyBullet's foot links, Jacobian error against
pybullet.calculateJacobian and central differences, the IK round trip over the
workspace, standing heights and tilts under joint and Cartesian PD, and the RMS error
of Cartesian PD tracking a 2 Hz, 3 cm circle on the rack. The tests assert bounds on
the same quantities.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import numpy as np
import pybullet as pb

from env import a1, control, kinematics
from env.robot import Quadruped, make_world

NOMINAL_FEET = kinematics.forward_kinematics(a1.NOMINAL_Q_RAD.reshape(4, 3), kinematics.LEGS)


def kinematics_errors(rng: np.random.Generator) -> dict:
    client = make_world(plane=False)
    robot = Quadruped(client, a1.RobotConfig(on_rack=True))
    fk, jac_pb, jac_fd = [], [], []
    for _ in range(500):
        q = rng.uniform(a1.JOINT_LOWER_RAD, a1.JOINT_UPPER_RAD, (4, 3))
        quat = rng.normal(size=4)
        robot.reset(joint_position=q.reshape(12), base_orientation=quat / np.linalg.norm(quat))
        pos, orn = robot.base_pose()
        rot = np.array(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        feet = (robot.foot_positions_world() - pos) @ rot - a1.HIP_OFFSETS_M
        fk.append(np.abs(kinematics.forward_kinematics(q, kinematics.LEGS) - feet).max())
    eps = 1e-6
    for _ in range(200):
        q = rng.uniform(a1.JOINT_LOWER_RAD, a1.JOINT_UPPER_RAD, (4, 3))
        robot.reset(joint_position=q.reshape(12))
        for leg in range(4):
            lin, _ = pb.calculateJacobian(robot.uid, robot.foot_ids[leg], [0, 0, 0], q.reshape(12).tolist(),
                                          [0.0] * 12, [0.0] * 12, physicsClientId=client)
            jac = kinematics.jacobian(q[leg], leg)
            jac_pb.append(np.abs(np.array(lin)[:, 3 * leg : 3 * leg + 3] - jac).max())
            fd = np.stack([(kinematics.forward_kinematics(q[leg] + eps * e, leg)
                            - kinematics.forward_kinematics(q[leg] - eps * e, leg)) / (2 * eps) for e in np.eye(3)], 1)
            jac_fd.append(np.abs(fd - jac).max())
    pb.disconnect(client)
    grid = np.stack(np.meshgrid(np.linspace(-0.3, 0.3, 25), np.linspace(-0.25, 0.25, 21), np.linspace(-0.39, 0.1, 25),
                                indexing="ij"), axis=-1).reshape(-1, 3)
    ik, points = [], 0
    for leg in range(4):
        plane_sq = grid[:, 1] ** 2 + grid[:, 2] ** 2 - a1.HIP_TO_THIGH_M**2
        reach_sq = grid[:, 0] ** 2 + np.maximum(plane_sq, 0)
        p = grid[(plane_sq > 1e-4) & (reach_sq < 0.399**2) & (reach_sq > 1e-4)]
        ik.append(np.abs(kinematics.forward_kinematics(kinematics.inverse_kinematics(p, leg), leg) - p).max())
        points += len(p)
    return {"fk_max_m": max(fk), "jacobian_vs_pybullet": max(jac_pb), "jacobian_vs_fd": max(jac_fd),
            "ik_round_trip_max_m": max(ik), "ik_points": points}


def standing(cartesian: bool, seconds: float = 5.0) -> dict:
    client = make_world()
    robot = Quadruped(client)
    gains, cart = robot.config.joint_gains, robot.config.cartesian_gains
    heights, tilts = [], []
    for i in range(int(seconds / robot.config.time_step_s)):
        q, dq = robot.joint_states()
        target = {"p_des": NOMINAL_FEET} if cartesian else {"q_des": a1.NOMINAL_Q_RAD}
        robot.apply_torques(control.combined_pd(q, dq, gains, cart, **target))
        pb.stepSimulation(physicsClientId=client)
        if i >= 1000 and i % 10 == 0:
            state = robot.read_state()
            heights.append(state.base_position[2])
            tilts.append(np.degrees(np.abs(state.base_rpy[:2]).max()))
    pb.disconnect(client)
    return {"height_mean_m": float(np.mean(heights)), "height_ptp_m": float(np.ptp(heights)), "tilt_max_deg": max(tilts)}


def circle_rms(freq_hz: float = 2.0, radius_m: float = 0.03, seconds: float = 2.0) -> float:
    client = make_world(plane=False)
    robot = Quadruped(client, a1.RobotConfig(on_rack=True))
    dt, w = robot.config.time_step_s, 2 * np.pi * freq_hz
    errors = []
    for i in range(int(seconds / dt)):
        t = i * dt
        p_des = NOMINAL_FEET + radius_m * np.array([np.cos(w * t), 0.0, np.sin(w * t)])
        v_des = np.tile(radius_m * w * np.array([-np.sin(w * t), 0.0, np.cos(w * t)]), (4, 1))
        q, dq = robot.joint_states()
        robot.apply_torques(control.cartesian_pd(q, dq, p_des, robot.config.cartesian_gains, v_des=v_des))
        pb.stepSimulation(physicsClientId=client)
        if t >= 1.0 / freq_hz:
            target = NOMINAL_FEET + radius_m * np.array([np.cos(w * (t + dt)), 0.0, np.sin(w * (t + dt))])
            feet = kinematics.forward_kinematics(robot.joint_states()[0].reshape(4, 3), kinematics.LEGS)
            errors.append(np.linalg.norm(feet - target, axis=1))
    pb.disconnect(client)
    return float(np.sqrt(np.mean(np.square(errors))))


def main() -> None:
    k = kinematics_errors(np.random.default_rng(0))
    print(f"FK vs PyBullet foot links (500 configs): max {k['fk_max_m']:.1e} m")
    print(f"Jacobian vs pybullet.calculateJacobian: {k['jacobian_vs_pybullet']:.1e}; vs central differences: "
          f"{k['jacobian_vs_fd']:.1e}")
    print(f"IK round trip over {k['ik_points']} workspace points: max {k['ik_round_trip_max_m']:.1e} m")
    for name, cartesian in (("joint PD", False), ("Cartesian PD", True)):
        s = standing(cartesian)
        print(f"standing 5 s, {name}: height {s['height_mean_m']:.3f} m (peak-to-peak {1000 * s['height_ptp_m']:.1f} mm "
              f"after 1 s), roll/pitch max {s['tilt_max_deg']:.2f} deg")
    print(f"Cartesian PD on the rack, 2 Hz 3 cm circle: RMS error {1000 * circle_rms():.2f} mm")


if __name__ == "__main__":
    main()
