"""Hand-tuned gait presets for ``run_cpg.py``.

Each gait's name is also its default preset; ``trot-fast`` and ``trot-slow`` are
extra trots. ``heading_correction`` marks presets that are *not* open-loop: they
steer back to the start line with :class:`env.cpg_rollout.HeadingCorrection`
(stride length differences between the left and right legs). All others are
open-loop. The numbers were found by a seeded random search over the CPG
parameters, scored by falls, speed, drift and phase error over several seeds,
then verified with ``benchmarks/gait_table.py``.
"""

from __future__ import annotations

from dataclasses import dataclass

from cpg.hopf import CPGParams

TWO_PI = 6.283185307179586


@dataclass(frozen=True)
class GaitPreset:
    """A named set of CPG parameters and how it is run."""

    params: CPGParams
    heading_correction: bool = False
    description: str = ""


PRESETS: dict[str, GaitPreset] = {
    "walk": GaitPreset(CPGParams(gait="walk"), description="diagonal-sequence walk"),
    "trot": GaitPreset(CPGParams(gait="trot"), description="default trot"),
    "trot-slow": GaitPreset(CPGParams(gait="trot", d_step_m=0.03), description="slow trot"),
    "trot-fast": GaitPreset(
        CPGParams(gait="trot", omega_swing_rad_s=10 * TWO_PI, omega_stance_rad_s=5 * TWO_PI, d_step_m=0.1, h_m=0.26),
        heading_correction=True,
        description="fast trot",
    ),
    "pace": GaitPreset(CPGParams(gait="pace"), heading_correction=True, description="pace"),
    "bound": GaitPreset(CPGParams(gait="bound"), description="bound"),
    "gallop": GaitPreset(CPGParams(gait="gallop"), heading_correction=True, description="transverse gallop"),
    "pronk": GaitPreset(CPGParams(gait="pronk"), description="pronk"),
}
PRESET_NAMES: tuple[str, ...] = tuple(PRESETS)


def get_preset(name: str) -> GaitPreset:
    """The preset called ``name``; a clear error lists the known ones."""
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"unknown preset {name!r}; known presets: {', '.join(PRESET_NAMES)}") from None
