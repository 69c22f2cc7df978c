"""Observation presets, their real bounds, noise, and the heightmap grid.

``default`` (proprioceptive), in this order:
joint angles (12, rad), joint velocities (12, rad/s), base roll-pitch-yaw (3, rad),
base linear velocity in the body frame (3, m/s), base angular velocity in the body
frame (3, rad/s), foot contacts (4, 0/1), the previous action (n), then in CPG mode
the oscillator states r, θ, ṙ, θ̇ (16), and for the ``velocity`` task the commanded
forward speed (1, m/s).

``heightmap`` appends terrain heights relative to the trunk (m) on a grid in the
trunk's yaw-aligned frame: x from ``grid_x_m`` (ahead and behind), y from ``grid_y_m``,
measured with one batched PyBullet ray cast per control step.

Values are clipped to the bounds after noise (the bounds are physical: joint limits
with margin, motor speed limits with margin); a test checks raw observations of
random rollouts stay inside them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from env import a1

OBSERVATION_PRESETS = ("default", "heightmap")


@dataclass(frozen=True)
class ObservationConfig:
    """Which observation preset, its noise, and the heightmap grid.

    noise_std: standard deviation of Gaussian noise added to every entry, scaled per
        group by its typical magnitude (0 = off).
    grid_x_m / grid_y_m: heightmap sample coordinates (m) in the yaw-aligned trunk frame.
    """

    preset: str = "default"
    noise_std: float = 0.0
    grid_x_m: tuple[float, ...] = (-0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9)
    grid_y_m: tuple[float, ...] = (-0.2, -0.1, 0.0, 0.1, 0.2)

    def __post_init__(self) -> None:
        if self.preset not in OBSERVATION_PRESETS:
            raise ValueError(f"unknown observation preset {self.preset!r}; known: {', '.join(OBSERVATION_PRESETS)}")
        if not (np.isfinite(self.noise_std) and self.noise_std >= 0):
            raise ValueError(f"noise_std must be non-negative, got {self.noise_std}")

    @property
    def grid_points(self) -> np.ndarray:
        """(N, 2) heightmap sample points in the yaw-aligned trunk frame."""
        gx, gy = np.meshgrid(self.grid_x_m, self.grid_y_m, indexing="ij")
        return np.stack([gx.ravel(), gy.ravel()], axis=1)


def observation_bounds(config: ObservationConfig, action_size: int, cpg: bool, command: bool,
                       mu_max: float = 4.0, omega_max: float = 40.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(low, high, noise scale) of the observation vector."""
    lower, upper = a1.limits_for_all_joints()
    parts = [
        (lower - 0.2, upper + 0.2, 0.01),
        (np.full(12, -3 * a1.VELOCITY_LIMIT_RAD_S), np.full(12, 3 * a1.VELOCITY_LIMIT_RAD_S), 0.2),
        (np.full(3, -np.pi), np.full(3, np.pi), 0.01),
        (np.full(3, -10.0), np.full(3, 10.0), 0.05),
        (np.full(3, -40.0), np.full(3, 40.0), 0.05),
        (np.zeros(4), np.ones(4), 0.0),
        (np.full(action_size, -1.0), np.full(action_size, 1.0), 0.0),
    ]
    if cpg:
        r_max = np.sqrt(mu_max) * 1.5 + 0.5
        dr_max = 50.0 * (mu_max + r_max**2) * r_max
        parts += [
            (np.zeros(4), np.full(4, r_max), 0.0),
            (np.zeros(4), np.full(4, 2 * np.pi), 0.0),
            (np.full(4, -dr_max), np.full(4, dr_max), 0.0),
            (np.full(4, -omega_max - 50.0), np.full(4, omega_max + 50.0), 0.0),
        ]
    if command:
        parts.append((np.full(1, -5.0), np.full(1, 5.0), 0.0))
    if config.preset == "heightmap":
        n = len(config.grid_points)
        parts.append((np.full(n, -3.0), np.full(n, 3.0), 0.01))
    low = np.concatenate([p[0] for p in parts]).astype(np.float32)
    high = np.concatenate([p[1] for p in parts]).astype(np.float32)
    scale = np.concatenate([np.full(len(p[0]), p[2]) for p in parts])
    return low, high, scale
