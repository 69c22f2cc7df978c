"""Joint PD, Cartesian PD and their sum (the course's low-level controllers), pure numpy.

    τ_joint     = Kp (q_d − q) + Kd (q̇_d − q̇)
    τ_Cartesian = Jᵀ(q) [Kp_c (p_d − p) + Kd_c (v_d − v)],  p = FK(q), v = J q̇
    τ           = clip(τ_joint + τ_Cartesian, ±τ_max)

Arrays are (12,) joint vectors or (4, 3) per-leg foot vectors in the leg frames.
"""

from __future__ import annotations

import math

import numpy as np

from env import kinematics
from env.a1 import CALF_LENGTH_M, HIP_TO_THIGH_M, LEG_SIDE_SIGN, THIGH_LENGTH_M, TORQUE_LIMIT_NM, CartesianPDGains, JointPDGains
from env.a1 import checked_array as _array

_L2, _L3 = THIGH_LENGTH_M, CALF_LENGTH_M
_SIDE_L1 = tuple(float(s) * HIP_TO_THIGH_M for s in LEG_SIDE_SIGN)


def joint_pd(q, dq, q_des, gains: JointPDGains, dq_des=None) -> np.ndarray:
    """Joint PD torques (N·m), (12,); ``dq_des`` defaults to zero."""
    q = _array("q", q, (12,))
    dq = _array("dq", dq, (12,))
    q_des = _array("q_des", q_des, (12,))
    dq_des = np.zeros(12) if dq_des is None else _array("dq_des", dq_des, (12,))
    return gains.kp_nm_per_rad * (q_des - q) + gains.kd_nm_s_per_rad * (dq_des - dq)


def cartesian_pd(q, dq, p_des, gains: CartesianPDGains, v_des=None) -> np.ndarray:
    """Cartesian PD torques (N·m), (12,), for foot targets ``p_des`` (4, 3) in the leg frames."""
    q = _array("q", q, (12,)).reshape(4, 3)
    dq = _array("dq", dq, (12,)).reshape(4, 3)
    p_des = _array("p_des", p_des, (4, 3))
    v_des = np.zeros((4, 3)) if v_des is None else _array("v_des", v_des, (4, 3))
    jac = kinematics.jacobian(q, kinematics.LEGS)
    p = kinematics.forward_kinematics(q, kinematics.LEGS)
    v = np.einsum("lij,lj->li", jac, dq)
    kp = np.asarray(gains.kp_n_per_m, dtype=float)
    kd = np.asarray(gains.kd_n_s_per_m, dtype=float)
    force = kp * (p_des - p) + kd * (v_des - v)
    return np.einsum("lji,lj->li", jac, force).reshape(12)


def clip_torques(tau, limit_nm: float = TORQUE_LIMIT_NM) -> np.ndarray:
    """Clip torques to the motor limit ±limit_nm."""
    return np.clip(tau, -limit_nm, limit_nm)


def combined_pd(
    q,
    dq,
    joint_gains: JointPDGains,
    cartesian_gains: CartesianPDGains,
    q_des=None,
    p_des=None,
    limit_nm: float = TORQUE_LIMIT_NM,
) -> np.ndarray:
    """Joint PD on ``q_des`` plus Cartesian PD on ``p_des`` (either may be None), clipped."""
    if q_des is None and p_des is None:
        raise ValueError("combined_pd needs q_des, p_des or both")
    tau = np.zeros(12)
    if q_des is not None:
        tau += joint_pd(q, dq, q_des, joint_gains)
    if p_des is not None:
        tau += cartesian_pd(q, dq, p_des, cartesian_gains)
    return clip_torques(tau, limit_nm)


def joint_plus_cartesian_pd_floats(q, dq, q_des, p_des, kp_joint: float, kd_joint: float, kp_cart, kd_cart) -> list:
    """Joint PD on ``q_des`` plus Cartesian PD on ``p_des`` (zero desired velocities), unclipped.

    The hot loop of Cartesian PD at every 1 ms step: FK and the 3×3 leg Jacobian are short
    closed forms that plain Python on floats evaluates faster than numpy for one leg.
    ``q``, ``dq``, ``q_des``: 12 floats; ``p_des``: 4 rows of (x, y, z) in the leg frames;
    ``kp_cart``/``kd_cart``: per-axis gains (3 floats each). Returns 12 torques (N·m).
    """
    sin, cos = math.sin, math.cos
    kpx, kpy, kpz = kp_cart
    kdx, kdy, kdz = kd_cart
    tau = []
    for leg in range(4):
        i = 3 * leg
        q0, q1, q2 = q[i], q[i + 1], q[i + 2]
        d0, d1, d2 = dq[i], dq[i + 1], dq[i + 2]
        s0, c0 = sin(q0), cos(q0)
        s1, c1 = sin(q1), cos(q1)
        s12, c12 = sin(q1 + q2), cos(q1 + q2)
        y_thigh = _SIDE_L1[leg]
        z_thigh = -_L2 * c1 - _L3 * c12
        x = -_L2 * s1 - _L3 * s12
        y = c0 * y_thigh - s0 * z_thigh
        z = s0 * y_thigh + c0 * z_thigh
        dz1, dz2 = -x, _L3 * s12
        j01, j02 = z_thigh, -_L3 * c12
        j10, j11, j12 = -s0 * y_thigh - c0 * z_thigh, -s0 * dz1, -s0 * dz2
        j20, j21, j22 = y, c0 * dz1, c0 * dz2
        vx = j01 * d1 + j02 * d2
        vy = j10 * d0 + j11 * d1 + j12 * d2
        vz = j20 * d0 + j21 * d1 + j22 * d2
        px, py, pz = p_des[leg]
        fx = kpx * (px - x) - kdx * vx
        fy = kpy * (py - y) - kdy * vy
        fz = kpz * (pz - z) - kdz * vz
        tau.append(kp_joint * (q_des[i] - q0) - kd_joint * d0 + j10 * fy + j20 * fz)
        tau.append(kp_joint * (q_des[i + 1] - q1) - kd_joint * d1 + j01 * fx + j11 * fy + j21 * fz)
        tau.append(kp_joint * (q_des[i + 2] - q2) - kd_joint * d2 + j02 * fx + j12 * fy + j22 * fz)
    return tau
