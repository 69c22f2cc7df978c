"""Joint PD, Cartesian PD and their sum (the course's low-level controllers), pure numpy.

    τ_joint     = Kp (q_d − q) + Kd (q̇_d − q̇)
    τ_Cartesian = Jᵀ(q) [Kp_c (p_d − p) + Kd_c (v_d − v)],  p = FK(q), v = J q̇
    τ           = clip(τ_joint + τ_Cartesian, ±τ_max)

Arrays are (12,) joint vectors or (4, 3) per-leg foot vectors in the leg frames.
"""

from __future__ import annotations

import numpy as np

from env import kinematics
from env.a1 import LEG_SIDE_SIGN, TORQUE_LIMIT_NM, CartesianPDGains, JointPDGains
from env.a1 import checked_array as _array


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


def joint_plus_cartesian_pd_unchecked(q, dq, q_des, p_des, joint_gains: JointPDGains,
                                      cartesian_gains: CartesianPDGains) -> np.ndarray:
    """Joint PD on ``q_des`` plus Cartesian PD on ``p_des`` (zero desired velocities), unclipped.

    The hot-loop version of :func:`combined_pd` for trusted (12,) / (4, 3) float arrays.
    """
    q4, dq4 = q.reshape(4, 3), dq.reshape(4, 3)
    foot, jac = kinematics.fk_and_jacobian_unchecked(q4, LEG_SIDE_SIGN)
    v = np.einsum("lij,lj->li", jac, dq4)
    force = np.asarray(cartesian_gains.kp_n_per_m) * (p_des - foot) - np.asarray(cartesian_gains.kd_n_s_per_m) * v
    tau_c = np.einsum("lji,lj->li", jac, force).reshape(12)
    return joint_gains.kp_nm_per_rad * (q_des - q) - joint_gains.kd_nm_s_per_rad * dq + tau_c
