"""Gait phase tables and the coupling phase matrix they build.

Each gait is the swing-onset time of each leg as a fraction of the gait cycle, in
FR, FL, RR, RL order (a leg with offset 0.25 starts its swing a quarter cycle
after a leg with offset 0). Sources:

- trot, walk: the quadruped overview note (seed 001), given there in LF, RF, LH, RH
  order as trot [0, 0.5, 0.5, 0] and walk [0, 0.5, 0.75, 0.25]; converted to
  FR, FL, RR, RL (RF=FR, LF=FL, RH=RR, LH=RL) that is trot [0.5, 0, 0, 0.5] and
  walk [0.5, 0, 0.25, 0.75] (a diagonal-sequence walk: LF, RH, RF, LH).
- pace (ipsilateral pairs in phase), bound (front pair, then hind pair) and pronk
  (all four together): the course slides' footfall classification.
- gallop: a *transverse* gallop after Hildebrand's footfall classification: the hind
  pair lands LH then RH a tenth of a cycle apart, the fore pair LF then RF likewise,
  half a cycle later (the lead changes side in the same direction for both pairs).
"""

from __future__ import annotations

import numpy as np

GAIT_PHASES: dict[str, tuple[float, float, float, float]] = {
    "walk": (0.5, 0.0, 0.25, 0.75),
    "trot": (0.5, 0.0, 0.0, 0.5),
    "pace": (0.5, 0.0, 0.5, 0.0),
    "bound": (0.0, 0.0, 0.5, 0.5),
    "gallop": (0.6, 0.5, 0.1, 0.0),
    "pronk": (0.0, 0.0, 0.0, 0.0),
}
GAIT_NAMES: tuple[str, ...] = tuple(GAIT_PHASES)


def gait_phases(gait: str) -> np.ndarray:
    """Swing-onset phase of each leg (fraction of a cycle), (4,), for a named gait."""
    try:
        return np.array(GAIT_PHASES[gait], dtype=float)
    except KeyError:
        raise ValueError(f"unknown gait {gait!r}; known gaits: {', '.join(GAIT_NAMES)}") from None


def coupling_phase_matrix(gait: str) -> np.ndarray:
    """φ_ij (rad), (4, 4): the locked state has θ_j − θ_i = φ_ij for every pair.

    A leg that starts its swing later lags in phase: θ_i = θ_ref − 2π φ_i, so
    φ_ij = 2π (φ_i − φ_j).
    """
    phases = gait_phases(gait)
    return 2 * np.pi * (phases[:, None] - phases[None, :])


def wrap_to_pi(angle):
    """Wrap angles (rad) to [−π, π)."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi
