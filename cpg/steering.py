"""Steering the CPG gaits: a trunk velocity command → per-leg step directions and stride scales. Pure numpy.

A foot in stance moves backwards under its hip at the velocity the trunk moves forwards
there. For a trunk at planar velocity (vx, vy) turning at ω about its centre, the point of
the trunk above foot i (at (x_i, y_i) in the trunk frame) moves at
v_i = (vx − ω·y_i, vy + ω·x_i); the leg's stride must run along v_i, so its step direction
ψ_i = atan2(v_i,y, v_i,x) (:func:`cpg.hopf.foot_xyz`) and its length is the straight
stride's times ‖v_i‖ / v_nominal, where v_nominal is the speed the gait walks straight
ahead at a stride scale of 1.
"""

from __future__ import annotations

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
