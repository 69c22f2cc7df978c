"""Stumbling corrective reflex: a swinging foot blocked by a riser or a gap wall is lifted over it.

A CPG swing follows a fixed height profile, so a foot whose path meets the face of a step
(or the far wall of a gap) presses against it until the next touchdown, and a trunk whose
front feet do that every cycle stalls in front of the riser. Walking animals and legged
robots with central pattern generators answer such a stumble with a reflex that lifts the
leg higher and lets the swing carry on over the obstacle (the stumbling corrective reflex).

Here a stumble is a foot in contact with the terrain during swing (θ in [0, π)) whose contact
normal is closer to horizontal than ``normal_max_z`` (|n_z| below it: a face, not a tread; a
30° ramp has |n_z| = 0.87). At once the leg's whole foot path is raised by ``lift_m`` for the
rest of that swing. A CPG swing is short (50 ms on the terrain policies' trot) and a foot mostly
meets a riser late in it, already descending and pressed on the face, so the leg's next swing is
raised too: by ``lift_m`` · min(1, 2θ/π), rising from the ground over the first half of the swing
and held to touchdown, so the foot comes down ``lift_m`` higher, where the tread behind the riser
is. After a raised swing the raise fades linearly over the stance (θ from π to 2π), so the leg
extends back to its normal length as it pushes. Pure numpy; the env adds the raise to the
policy's own foot-height shift.
"""

from __future__ import annotations

import numpy as np


class StumbleReflex:
    """Per-leg state of the reflex: which legs are raised, and which will be in their next swing."""

    def __init__(self, lift_m: float, normal_max_z: float):
        if not (np.isfinite(lift_m) and lift_m > 0):
            raise ValueError(f"the stumble reflex's lift must be positive (m), got {lift_m}")
        if not (np.isfinite(normal_max_z) and 0 < normal_max_z < 1):
            raise ValueError(f"stumble_normal_max_z must lie in (0, 1), got {normal_max_z}")
        self.lift_m = float(lift_m)
        self.normal_max_z = float(normal_max_z)
        self.reset()

    def reset(self) -> None:
        self._raised = np.zeros(4, dtype=bool)
        self._pending = np.zeros(4, dtype=bool)
        self._ramped = np.zeros(4, dtype=bool)
        self._was_swing = np.zeros(4, dtype=bool)
        self.stumbles = 0

    def update(self, theta_rad: np.ndarray, contact_normal_z: np.ndarray) -> np.ndarray:
        """The foot-path raise (m, + = higher), (4,), for the coming control step, from the
        oscillator phases ``theta_rad`` (4,) and each foot's least |n_z| of its contact normals
        ``contact_normal_z`` (4,; 1 for a foot without contact) at the end of the last step."""
        phase = np.mod(np.asarray(theta_rad, dtype=float), 2 * np.pi)
        swing = phase < np.pi
        new_swing = swing & ~self._was_swing
        # A new swing is raised (ramping in from the ground) if the last one stumbled.
        self._raised = np.where(new_swing, self._pending, self._raised)
        self._ramped = np.where(new_swing, self._pending, self._ramped)
        self._pending &= ~new_swing
        stumble = swing & (np.asarray(contact_normal_z, dtype=float) < self.normal_max_z)
        self.stumbles += int(np.count_nonzero(stumble & ~self._pending))
        self._pending |= stumble
        self._ramped &= ~(stumble & ~self._raised)  # raised from mid-swing: at once, no ramp
        self._raised |= stumble
        self._was_swing = swing
        shape = np.where(swing, np.where(self._ramped, np.minimum(1.0, 2.0 * phase / np.pi), 1.0),
                         (2 * np.pi - phase) / np.pi)
        return np.where(self._raised, self.lift_m * shape, 0.0)
