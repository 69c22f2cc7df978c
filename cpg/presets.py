"""Hand-tuned gait presets for ``run_cpg.py``.

Each gait's name is also its default preset; ``trot-fast`` and ``trot-slow`` are
extra trots. ``heading_correction=True`` marks presets that are *not* open-loop:
they steer back to the start line with :class:`cpg.heading.HeadingCorrection`
(stride-length differences between the left and right legs, from the measured yaw
and lateral offset). Open-loop, those gaits drift sideways by up to 13 % of the
distance walked (pace, trot) because small left/right asymmetries of the contacts
accumulate; ``run_cpg.py --no-heading-correction`` runs them open-loop. ``pronk``
is open-loop. The numbers come from a seeded random search over the CPG
parameters (falls, speed, drift and phase error over two or three seeds), then
checked over more seeds with ``benchmarks/gait_table.py``.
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
    "walk": GaitPreset(
        CPGParams(gait="walk", omega_swing_rad_s=72.45, omega_stance_rad_s=21.84, d_step_m=0.055, h_m=0.229,
                  g_c_m=0.074, coupling_strength=1.0, x_offset_m=-0.019),
        heading_correction=True, description="diagonal-sequence walk",
    ),
    "trot": GaitPreset(
        CPGParams(gait="trot", omega_swing_rad_s=30.22, omega_stance_rad_s=13.43, d_step_m=0.054, h_m=0.274,
                  g_c_m=0.081, coupling_strength=1.0, x_offset_m=0.022),
        heading_correction=True, description="trot",
    ),
    "trot-slow": GaitPreset(
        CPGParams(gait="trot", omega_swing_rad_s=40.62, omega_stance_rad_s=16.73, d_step_m=0.038, h_m=0.284,
                  g_c_m=0.041, coupling_strength=2.0, x_offset_m=-0.021),
        heading_correction=True, description="slow trot, short steps",
    ),
    "trot-fast": GaitPreset(
        CPGParams(gait="trot", omega_swing_rad_s=79.07, omega_stance_rad_s=40.50, d_step_m=0.089, h_m=0.226,
                  g_c_m=0.087, coupling_strength=2.0, x_offset_m=0.02),
        heading_correction=True, description="fast trot with a flight phase",
    ),
    "pace": GaitPreset(
        CPGParams(gait="pace", omega_swing_rad_s=79.07, omega_stance_rad_s=26.98, d_step_m=0.032, h_m=0.268,
                  g_c_m=0.076, coupling_strength=2.0, x_offset_m=-0.025),
        heading_correction=True, description="pace (lateral pairs)",
    ),
    "bound": GaitPreset(
        CPGParams(gait="bound", omega_swing_rad_s=8 * TWO_PI, omega_stance_rad_s=3 * TWO_PI, d_step_m=0.05, h_m=0.25,
                  g_c_m=0.09, coupling_strength=1.0),
        heading_correction=True, description="bound (front pair, then hind pair)",
    ),
    "gallop": GaitPreset(
        CPGParams(gait="gallop", omega_swing_rad_s=8 * TWO_PI, omega_stance_rad_s=2 * TWO_PI, d_step_m=0.05, h_m=0.25,
                  g_c_m=0.09, coupling_strength=1.0),
        heading_correction=True, description="transverse gallop",
    ),
    "pronk": GaitPreset(
        CPGParams(gait="pronk", omega_swing_rad_s=68.06, omega_stance_rad_s=32.02, d_step_m=0.059, h_m=0.244,
                  g_c_m=0.064, coupling_strength=4.0, x_offset_m=0.004),
        description="pronk (all four together), open-loop",
    ),
}
PRESET_NAMES: tuple[str, ...] = tuple(PRESETS)


def get_preset(name: str) -> GaitPreset:
    """The preset called ``name``; a clear error lists the known ones."""
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"unknown preset {name!r}; known presets: {', '.join(PRESET_NAMES)}") from None
