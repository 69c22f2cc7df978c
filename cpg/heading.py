"""Closed-loop heading correction of the hand-tuned gaits: steer by stride-length differences. Pure numpy."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
