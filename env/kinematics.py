"""Forward/inverse kinematics and Jacobian of one A1 leg, pure numpy.

Positions are in the leg frame: origin at the hip joint, axes parallel to the
trunk's (x forward, y left, z up). The chain is hip (about x) -> lateral offset
``±HIP_TO_THIGH_M`` -> thigh (about y) -> ``THIGH_LENGTH_M`` down -> calf (about y)
-> ``CALF_LENGTH_M`` down to the foot centre.

Every function accepts one leg (``q`` of shape (3,), ``leg`` an int) or a batch
(``q`` of shape (..., 3) with ``leg`` an int or an integer array broadcastable to
``q.shape[:-1]``), so the four legs are handled in one call with ``leg=LEGS``.
"""

from __future__ import annotations

import numpy as np

from env.a1 import (
    CALF_LENGTH_M,
    HIP_OFFSETS_M,
    HIP_TO_THIGH_M,
    JOINT_LOWER_RAD,
    LEG_SIDE_SIGN,
    THIGH_LENGTH_M,
    TRUNK_COM_M,
    link_com_offsets_m,
)

#: Leg indices FR, FL, RR, RL for batched calls over the four legs.
LEGS = np.arange(4)

#: Rows of the four feet in :func:`link_centres_of_mass` (trunk first, then hip, thigh, calf, foot per leg).
FOOT_COM_ROWS = [4, 8, 12, 16]

_L1, _L2, _L3 = HIP_TO_THIGH_M, THIGH_LENGTH_M, CALF_LENGTH_M
_EQUAL_LINKS = _L2 == _L3


def _side(leg) -> np.ndarray:
    leg_arr = np.asarray(leg)
    if not np.issubdtype(leg_arr.dtype, np.integer):
        raise ValueError(f"leg must be an integer in 0..3 (FR, FL, RR, RL), got {leg!r}")
    if np.any((leg_arr < 0) | (leg_arr > 3)):
        raise ValueError(f"leg must be in 0..3 (FR, FL, RR, RL), got {leg!r}")
    return LEG_SIDE_SIGN[leg_arr]


def _vec3(name: str, value) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (3,) or (..., 3), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr}")
    return arr


def forward_kinematics(q, leg) -> np.ndarray:
    """Foot position (m) in the leg frame for joint angles ``q`` (rad)."""
    q = _vec3("q", q)
    s = _side(leg)
    q0, q1, q2 = q[..., 0], q[..., 1], q[..., 2]
    x = -_L2 * np.sin(q1) - _L3 * np.sin(q1 + q2)
    z_thigh = -_L2 * np.cos(q1) - _L3 * np.cos(q1 + q2)
    y_thigh = s * _L1
    c0, s0 = np.cos(q0), np.sin(q0)
    y = c0 * y_thigh - s0 * z_thigh
    z = s0 * y_thigh + c0 * z_thigh
    return np.stack(np.broadcast_arrays(x, y, z), axis=-1)


def jacobian(q, leg) -> np.ndarray:
    """d(foot position)/dq, shape (..., 3, 3): rows x, y, z; columns hip, thigh, calf."""
    return fk_and_jacobian_unchecked(_vec3("q", q), _side(leg))[1]


def fk_and_jacobian_unchecked(q: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Foot positions and Jacobians sharing one set of sines (trusted input, ``s`` the side signs)."""
    q0, q1, q2 = q[..., 0], q[..., 1], q[..., 2]
    s1, c1 = np.sin(q1), np.cos(q1)
    s12, c12 = np.sin(q1 + q2), np.cos(q1 + q2)
    c0, s0 = np.cos(q0), np.sin(q0)
    y_thigh = s * _L1
    z_thigh = -_L2 * c1 - _L3 * c12
    # Derivatives of the sagittal-plane point (x, z_thigh) before the hip rotation.
    dx_dq1 = -_L2 * c1 - _L3 * c12
    dx_dq2 = -_L3 * c12
    dz_dq1 = _L2 * s1 + _L3 * s12
    dz_dq2 = _L3 * s12
    zero = np.zeros_like(dx_dq1)
    rows = [
        [zero, dx_dq1, dx_dq2],
        [-s0 * y_thigh - c0 * z_thigh, -s0 * dz_dq1, -s0 * dz_dq2],
        [c0 * y_thigh - s0 * z_thigh, c0 * dz_dq1, c0 * dz_dq2],
    ]
    rows = [np.stack(np.broadcast_arrays(*row), axis=-1) for row in rows]
    x = -_L2 * s1 - _L3 * s12
    foot = np.stack(np.broadcast_arrays(x, c0 * y_thigh - s0 * z_thigh, s0 * y_thigh + c0 * z_thigh), axis=-1)
    return foot, np.stack(rows, axis=-2)


def inverse_kinematics(p, leg, clamp: bool = False) -> np.ndarray:
    """Joint angles (rad) that put the foot at ``p`` (m, leg frame) on the robot's branch.

    The branch the robot uses has the knee bent backwards (calf angle ≤ 0) and the
    foot below the thigh axis in the leg plane (the other hip solution, with the foot
    above the hip, is never returned).

    Closed form: the hip angle comes from the leg's projection on the y-z plane, the
    knee from the law of cosines, the thigh from the planar two-link geometry.

    An unreachable target raises ``ValueError``. With ``clamp=True`` it is instead
    moved onto the workspace boundary: the y-z distance is raised to the hip offset
    and the hip-to-foot distance in the leg plane is clipped to [0.04 m, 0.4 m] (10 % to 100 % of full reach).
    The hip angle is wrapped to (−π, π] and the thigh angle to
    [thigh lower limit, thigh lower limit + 2π), which holds its whole joint range.
    Joint limits are not applied here (the PD controllers clip to them).
    """
    return _inverse_kinematics(_vec3("p", p), _side(leg), clamp)


def inverse_kinematics_unchecked(p: np.ndarray, side: np.ndarray, clamp: bool = True) -> np.ndarray:
    """:func:`inverse_kinematics` for trusted float arrays, with ``side`` = LEG_SIDE_SIGN[leg] given.

    Skips input validation: for hot loops that build ``p`` themselves.
    """
    return _inverse_kinematics(p, side, clamp)


def _inverse_kinematics(p: np.ndarray, s: np.ndarray, clamp: bool) -> np.ndarray:
    x, y, z = p[..., 0], p[..., 1], p[..., 2]
    plane_sq = y * y + z * z - _L1 * _L1
    reach_max = _L2 + _L3
    reach_min = 0.1 * reach_max
    if plane_sq.min() < 0.0:
        if not clamp and plane_sq.min() < -1e-12:
            raise ValueError(
                f"foot target {p} is unreachable: closer than {_L1} m to the hip axis in the y-z plane"
            )
        plane_sq = np.maximum(plane_sq, 0.0)
    z_plane = -np.sqrt(plane_sq)
    q0 = np.arctan2(z, y) - np.arctan2(z_plane, s * _L1)
    dist_sq = x * x + z_plane * z_plane
    if clamp and (dist_sq.max() > reach_max**2 or dist_sq.min() < reach_min**2):
        dist = np.sqrt(dist_sq)
        scale = np.clip(dist, reach_min, reach_max) / np.maximum(dist, 1e-12)
        x = x * scale
        z_plane = np.where(dist > 1e-12, z_plane * scale, -reach_min)
        dist_sq = x * x + z_plane * z_plane
    elif not clamp and dist_sq.max() > reach_max**2 * (1 + 1e-12):
        raise ValueError(
            f"foot target {p} is unreachable: farther than {reach_max} m from the thigh joint"
        )
    cos_knee = np.clip((dist_sq - _L2**2 - _L3**2) / (2 * _L2 * _L3), -1.0, 1.0)
    sin_knee = -np.sqrt(1.0 - cos_knee * cos_knee)  # the knee bends backwards: q2 in [−π, 0]
    out = np.empty(np.broadcast(x, s).shape + (3,))
    out[..., 0] = (q0 + np.pi) % (2 * np.pi) - np.pi
    q1 = np.arctan2(-x, -z_plane) - np.arctan2(_L3 * sin_knee, _L2 + _L3 * cos_knee)
    out[..., 1] = JOINT_LOWER_RAD[1] + (q1 - JOINT_LOWER_RAD[1]) % (2 * np.pi)
    out[..., 2] = -np.arccos(cos_knee)
    return out


def sagittal_inverse_kinematics(x: np.ndarray, z: np.ndarray) -> np.ndarray:
    """IK for feet in their hip's sagittal plane (y = ±HIP_TO_THIGH_M, z < 0): the hip angle is 0.

    The hot path of CPG mode, for trusted arrays; the hip-to-foot distance in the leg
    plane is clamped to [10 %, 100 %] of full reach as in ``inverse_kinematics(clamp=True)``.
    Returns (..., 3) joint angles on the knee-backwards branch.
    """
    reach_max, reach_min = _L2 + _L3, 0.1 * (_L2 + _L3)
    dist_sq = x * x + z * z
    if dist_sq.max() > reach_max**2 or dist_sq.min() < reach_min**2:
        dist = np.sqrt(dist_sq)
        scale = np.clip(dist, reach_min, reach_max) / np.maximum(dist, 1e-12)
        x, z = x * scale, z * scale
        dist_sq = x * x + z * z
    cos_knee = dist_sq - _L2**2
    cos_knee -= _L3**2
    cos_knee /= 2 * _L2 * _L3
    np.minimum(cos_knee, 1.0, out=cos_knee)
    np.maximum(cos_knee, -1.0, out=cos_knee)
    out = np.zeros(x.shape + (3,))
    q2 = np.arccos(cos_knee)
    np.negative(q2, out=q2)
    if _EQUAL_LINKS:
        # With equal thigh and calf, atan2(L sin q2, L + L cos q2) = q2 / 2 exactly.
        q1 = np.arctan2(-x, -z) - 0.5 * q2
    else:
        q1 = np.arctan2(-x, -z) - np.arctan2(_L3 * np.sin(q2), _L2 + _L3 * np.cos(q2))
    out[..., 1] = JOINT_LOWER_RAD[1] + (q1 - JOINT_LOWER_RAD[1]) % (2 * np.pi)
    out[..., 2] = q2
    return out


def _rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def link_centres_of_mass(q, base_position, base_rotation) -> np.ndarray:
    """World positions (m) of the 17 link centres of mass, in PyBullet's link order.

    Row 0 is the trunk, then per leg (FR, FL, RR, RL) hip, thigh, calf and foot. ``q`` is
    (12,), ``base_position`` the trunk frame origin and ``base_rotation`` its 3×3 rotation.
    Computed from the kinematic chain, so logging the ZMP inputs needs no simulator call.
    """
    q = np.asarray(q, dtype=float).reshape(4, 3)
    rot = np.asarray(base_rotation, dtype=float)
    points = [np.asarray(TRUNK_COM_M)]
    for leg in range(4):
        hip_com, thigh_com, calf_com = link_com_offsets_m(leg)
        q0, q1, q2 = q[leg]
        r_hip = _rot_x(q0)
        hip = HIP_OFFSETS_M[leg]
        thigh_origin = hip + r_hip @ np.array([0.0, LEG_SIDE_SIGN[leg] * _L1, 0.0])
        r_thigh = r_hip @ _rot_y(q1)
        calf_origin = thigh_origin + r_thigh @ np.array([0.0, 0.0, -_L2])
        r_calf = r_hip @ _rot_y(q1 + q2)
        foot = calf_origin + r_calf @ np.array([0.0, 0.0, -_L3])
        points += [hip + r_hip @ hip_com, thigh_origin + r_thigh @ thigh_com, calf_origin + r_calf @ calf_com, foot]
    return np.asarray(base_position) + np.array(points) @ rot.T


def foot_velocity(q, dq, leg) -> np.ndarray:
    """Foot linear velocity v = J(q) q̇ (m/s) in the leg frame."""
    dq = _vec3("dq", dq)
    return np.einsum("...ij,...j->...i", jacobian(q, leg), dq)


def joint_torques_from_force(q, force, leg) -> np.ndarray:
    """Joint torques τ = J(q)ᵀ F (N·m) that make the foot push with force F (N)."""
    force = _vec3("force", force)
    return np.einsum("...ji,...j->...i", jacobian(q, leg), force)


def quaternion_xyzw_to_matrix(q) -> np.ndarray:
    """The rotation matrix (3, 3) of a unit quaternion (x, y, z, w), PyBullet's order."""
    x, y, z, w = (float(v) for v in q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def yaw_quaternion_xyzw(yaw_rad: float) -> np.ndarray:
    """The quaternion (x, y, z, w) of a turn by ``yaw_rad`` about the vertical."""
    return np.array([0.0, 0.0, np.sin(yaw_rad / 2), np.cos(yaw_rad / 2)])


def levelled_feet(feet_m: np.ndarray, roll_rad: float, pitch_rad: float) -> np.ndarray:
    """Foot positions (..., 3) given from each hip in a frame that turns with the trunk's yaw but
    not its roll or pitch, expressed in the leg frames of a trunk at ``roll_rad``, ``pitch_rad``
    (PyBullet's and MuJoCo's Z-Y-X Euler angles): ``(R_y(pitch) R_x(roll))ᵀ p``. A target below
    the hip in the level frame stays below it along gravity however the trunk tilts."""
    tilt = _rot_y(float(pitch_rad)) @ _rot_x(float(roll_rad))
    return np.asarray(feet_m, dtype=float) @ tilt
