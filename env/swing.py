"""Terrain-aware swing height: a swing is raised over the highest ground between the foot and
its touchdown.

A CPG swing rises to a fixed apex above the foot's nominal height, so a foot that lifts off a
tread below a riser goes up as high as on flat ground and, on the terrain policies' fast trot
(a 52 ms swing the PD-driven leg lags by 4-8 cm), often not over the riser: the front feet then
press on the face and the trunk stalls. Model-based legged controllers plan the swing over the
heightmap instead. Here, at each lift-off, the leg's swing is raised by the rise of the ground
along its path: the highest terrain between the foot and its predicted touchdown (plus a
margin), above the terrain under the foot, clipped to [0, ``max_lift_m``]; the raise follows
sin θ over the swing (0 at lift-off and touchdown), so the foot lands where the gait puts it.
Pure numpy apart from the ground heights, which the env ray-casts.

:func:`swing_path_points` and :func:`swing_clearance_deficit` are the other side of it, for a
reward: how far each swinging foot's sole is below the ground it is asked to pass over.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np


class TerrainSwingLift:
    """Per-leg raise of the swing apex (m), set at lift-off from the ground ahead of the foot."""

    def __init__(self, max_lift_m: float):
        if not (np.isfinite(max_lift_m) and max_lift_m > 0):
            raise ValueError(f"the swing lift's maximum must be positive (m), got {max_lift_m}")
        self.max_lift_m = float(max_lift_m)
        self.reset()

    def reset(self) -> None:
        self._lift = np.zeros(4)
        self._was_swing = np.zeros(4, dtype=bool)

    def update(self, theta_rad: np.ndarray, ground_rise_m: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
        """The foot-path raise (m, + = higher), (4,), for the coming control step, from the
        oscillator phases (4,); ``ground_rise_m(legs)`` gives, for the legs that lift off now,
        how far the ground along each one's path rises above the ground under its foot (m)."""
        phase = np.mod(np.asarray(theta_rad, dtype=float), 2 * np.pi)
        swing = phase < np.pi
        new = swing & ~self._was_swing
        if new.any():
            legs = np.flatnonzero(new)
            self._lift[legs] = np.clip(np.asarray(ground_rise_m(legs), dtype=float), 0.0, self.max_lift_m)
        self._was_swing = swing
        return np.where(swing, self._lift * np.sin(phase), 0.0)


def swing_path_points(feet_xy: np.ndarray, direction_xy: np.ndarray, lookahead_m: float, samples: int = 4) -> np.ndarray:
    """(4 · samples, 2) world points: for each foot (rows of ``feet_xy``, (4, 2)), ``samples``
    points evenly from the foot to ``lookahead_m`` ahead of it along the unit vector
    ``direction_xy`` (2,); all at the foot for a zero direction (nothing commanded ahead)."""
    feet_xy = np.asarray(feet_xy, dtype=float).reshape(4, 2)
    direction = np.asarray(direction_xy, dtype=float).reshape(2)
    reach = np.linspace(0.0, float(lookahead_m), int(samples))
    return (feet_xy[:, None, :] + reach[None, :, None] * direction[None, None, :]).reshape(-1, 2)


def swing_clearance_deficit(sole_z_m: np.ndarray, ground_m: np.ndarray, swinging: np.ndarray,
                            margin_m: float) -> np.ndarray:
    """Per foot (4,), how far (m, >= 0) its sole is below the highest of its path points' ground
    (``ground_m``, (4 · samples,) in :func:`swing_path_points`' order) plus ``margin_m``; 0 for
    a foot not swinging."""
    ahead = np.asarray(ground_m, dtype=float).reshape(4, -1).max(axis=1)
    deficit = np.maximum(ahead + float(margin_m) - np.asarray(sole_z_m, dtype=float), 0.0)
    return np.where(np.asarray(swinging, dtype=bool), deficit, 0.0)
