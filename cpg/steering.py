"""Steering the CPG gaits: a trunk velocity command → per-leg step directions and stride scales. Pure numpy.

A foot in stance moves backwards under its hip at the velocity the trunk moves forwards
there. For a trunk at planar velocity (vx, vy) turning at ω about its centre, the point of
the trunk above foot i (at (x_i, y_i) in the trunk frame) moves at
v_i = (vx − ω·y_i, vy + ω·x_i); the leg's stride must run along v_i, so its step direction
ψ_i = atan2(v_i,y, v_i,x) (:func:`cpg.hopf.foot_xyz`) and its length is the straight
stride's times ‖v_i‖ / v_nominal, where v_nominal is the speed the gait walks straight
ahead at a stride scale of 1.

:func:`placement_feedback` closes the loop on the velocity the trunk really has: Raibert's
foot placement (Raibert, *Legged Robots That Balance*, 1986; the footstep heuristic of the MIT
Cheetah controllers), a foot put down ahead of its hip in the direction the trunk moves too
fast brakes it there, so each leg's stride centre moves by k·(v_i − v_i,c), the error of the
point above the foot, clipped.
"""

from __future__ import annotations

import math

import numpy as np

from cpg.hopf import CPGParams


def nominal_speed_m_s(params: CPGParams) -> float:
    """The forward speed (m/s) of a gait without slip: its stance sweeps the stride 2·d·√μ in
    half a stance period π / ω_stance."""
    return float(2.0 * params.d_step_m * np.sqrt(params.mu) * params.omega_stance_rad_s / np.pi)


def leg_strides(vx_m_s: float, vy_m_s: float, yaw_rate_rad_s: float, nominal_m_s: float,
                feet_xy_m: np.ndarray, max_scale: float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    """Per leg (4,), the step direction ψ (rad) and stride scale s that move the trunk at
    (vx, vy) m/s and turn it at ``yaw_rate_rad_s``, for a gait whose straight stride at scale 1
    moves it at ``nominal_m_s``; ``feet_xy_m`` (4, 2) are the stride centres in the trunk frame.
    Scales are clipped to [0, ``max_scale``]; a leg asked to stand still keeps ψ = 0."""
    if not (np.isfinite(nominal_m_s) and nominal_m_s > 0):
        raise ValueError(f"nominal_m_s must be positive and finite, got {nominal_m_s}")
    command = np.array([vx_m_s, vy_m_s, yaw_rate_rad_s], dtype=float)
    if not np.all(np.isfinite(command)):
        raise ValueError(f"the velocity command must be finite, got {command}")
    feet = np.asarray(feet_xy_m, dtype=float).reshape(4, 2)
    u_x = vx_m_s - yaw_rate_rad_s * feet[:, 1]
    u_y = vy_m_s + yaw_rate_rad_s * feet[:, 0]
    speed = np.hypot(u_x, u_y)
    psi = np.where(speed > 1e-9, np.arctan2(u_y, u_x), 0.0)
    return psi, np.clip(speed / nominal_m_s, 0.0, max_scale)


def placement_feedback(velocity_xy_m_s, yaw_rate_rad_s: float, command, feet_xy_m: np.ndarray, gain_s: float,
                       max_shift_m: float) -> np.ndarray:
    """Per leg (4, 2), the stride-centre shift (m, trunk frame) gain · (v_i − v_i,c), each
    component clipped to ±``max_shift_m``: v_i = (vx − ω·y_i, vy + ω·x_i) is the velocity of
    the trunk point above foot i (at ``feet_xy_m`` (4, 2)) measured, v_i,c the same for the
    command (vx, vy, ω)."""
    v = np.asarray(velocity_xy_m_s, dtype=float).reshape(2)
    c = np.asarray(command, dtype=float).reshape(3)
    vx, vy, cx, cy, cw = float(v[0]), float(v[1]), float(c[0]), float(c[1]), float(c[2])
    if not all(math.isfinite(x) for x in (vx, vy, float(yaw_rate_rad_s), cx, cy, cw)):
        raise ValueError(f"velocity and command must be finite, got {v}, {yaw_rate_rad_s}, {c}")
    feet = np.asarray(feet_xy_m, dtype=float).reshape(4, 2)
    dw = float(yaw_rate_rad_s) - cw
    error = np.empty((4, 2))
    error[:, 0] = (vx - cx) - dw * feet[:, 1]
    error[:, 1] = (vy - cy) + dw * feet[:, 0]
    limit = float(max_shift_m)
    return np.minimum(np.maximum(float(gain_s) * error, -limit), limit)  # np.clip without its call overhead
