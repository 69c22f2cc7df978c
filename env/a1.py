"""Unitree A1 constants and the typed configs of the low-level controllers.

Everything here is plain numpy so that kinematics, controllers and the CPG can be
tested without a simulator. Leg order is FR, FL, RR, RL; joint order per leg is
hip, thigh, calf. Units are SI unless a name says otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

LEG_NAMES: tuple[str, ...] = ("FR", "FL", "RR", "RL")
JOINT_NAMES_PER_LEG: tuple[str, ...] = ("hip", "thigh", "calf")
JOINT_NAMES: tuple[str, ...] = tuple(
    f"{leg}_{joint}_joint" for leg in LEG_NAMES for joint in JOINT_NAMES_PER_LEG
)
FOOT_NAMES: tuple[str, ...] = tuple(f"{leg}_foot" for leg in LEG_NAMES)
NUM_LEGS = 4
NUM_JOINTS = 12

URDF_PATH = Path(__file__).resolve().parent.parent / "a1_description" / "a1.urdf"
MESH_URDF_PATH = URDF_PATH.with_name("a1_meshes.urdf")
"""The same robot with Unitree's meshes as visual geometry (``RobotConfig.visual_meshes``)."""

#: +1 for left legs (hip-to-thigh offset along +y), -1 for right legs.
LEG_SIDE_SIGN = np.array([-1.0, 1.0, -1.0, 1.0])

#: Hip joint positions in the trunk frame (m), rows FR, FL, RR, RL.
HIP_OFFSETS_M = np.array(
    [
        [0.183, -0.047, 0.0],
        [0.183, 0.047, 0.0],
        [-0.183, -0.047, 0.0],
        [-0.183, 0.047, 0.0],
    ]
)

HIP_TO_THIGH_M = 0.0838
"""Lateral offset from the hip joint to the thigh joint (Unitree a1_description)."""
THIGH_LENGTH_M = 0.2
CALF_LENGTH_M = 0.2
FOOT_RADIUS_M = 0.02

TORQUE_LIMIT_NM = 33.5
VELOCITY_LIMIT_RAD_S = 21.0

#: Joint limits of the real robot (rad), per joint of one leg: hip, thigh, calf.
JOINT_LOWER_RAD = np.array([-0.803, -1.047, -2.697])
JOINT_UPPER_RAD = np.array([0.803, 4.189, -0.916])

#: Nominal standing pose of one leg (rad): hip 0, thigh pi/4, calf -pi/2.
NOMINAL_LEG_Q_RAD = np.array([0.0, np.pi / 4, -np.pi / 2])
NOMINAL_Q_RAD = np.tile(NOMINAL_LEG_Q_RAD, NUM_LEGS)

#: Link masses (kg) of the published A1 description.
TRUNK_MASS_KG = 4.713
HIP_MASS_KG = 0.696
THIGH_MASS_KG = 1.013
CALF_MASS_KG = 0.166
FOOT_MASS_KG = 0.06
TOTAL_MASS_KG = TRUNK_MASS_KG + NUM_LEGS * (HIP_MASS_KG + THIGH_MASS_KG + CALF_MASS_KG + FOOT_MASS_KG)

TRUNK_SIZE_M = (0.267, 0.194, 0.114)

#: Inertial data of Unitree's a1_description, FR leg (mirrored for the others:
#: x for rear legs, y for left legs) (centre of mass in m, inertia ixx, ixy, ixz, iyy, iyz, izz in kg·m²).
TRUNK_COM_M = (0.012731, 0.002186, 0.000515)
TRUNK_INERTIA = (0.01683993, 8.3902e-05, 0.000597679, 0.056579028, 2.5134e-05, 0.064713601)
HIP_COM_FR_M = (-0.003311, -0.000635, 3.1e-05)
HIP_INERTIA_FR = (0.000469246, 9.409e-06, -3.42e-07, 0.00080749, 4.66e-07, 0.000552929)
THIGH_COM_FR_M = (-0.003237, 0.022327, -0.027326)
THIGH_INERTIA_FR = (0.005529065, -4.825e-06, 0.000343869, 0.005139339, -2.2448e-05, 0.001367788)
CALF_COM_M = (0.006435, 0.0, -0.107388)
CALF_INERTIA = (0.002997972, 0.0, -0.000141163, 0.003014022, 0.0, 3.2426e-05)


def link_com_offsets_m(leg: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hip, thigh and calf centres of mass (m) in their own link frames for ``leg`` (0..3)."""
    rear, left = leg >= 2, LEG_SIDE_SIGN[leg] > 0
    hip = np.array(HIP_COM_FR_M) * [-1.0 if rear else 1.0, -1.0 if left else 1.0, 1.0]
    thigh = np.array(THIGH_COM_FR_M) * [1.0, -1.0 if left else 1.0, 1.0]
    return hip, thigh, np.array(CALF_COM_M)
GRAVITY_M_S2 = 9.81


def limits_for_all_joints() -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper limits (rad) of the 12 joints in FR, FL, RR, RL order."""
    return np.tile(JOINT_LOWER_RAD, NUM_LEGS), np.tile(JOINT_UPPER_RAD, NUM_LEGS)


def checked_array(name: str, value, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` as a float array of ``shape``, or a ValueError naming ``name`` (wrong shape, NaN, inf)."""
    arr = np.asarray(value, dtype=float)
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (no NaN or inf), got {arr}")
    return arr


def _positive_finite(name: str, value: np.ndarray) -> None:
    value = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(value)):
        raise ValueError(f"{name} must be finite, got {value}")
    if np.any(value < 0):
        raise ValueError(f"{name} must be non-negative, got {value}")


@dataclass(frozen=True)
class JointPDGains:
    """Joint-space PD gains, the same for all 12 joints (course defaults).

    kp_nm_per_rad: stiffness Kp in N·m/rad.
    kd_nm_s_per_rad: damping Kd in N·m·s/rad.
    """

    kp_nm_per_rad: float = 100.0
    kd_nm_s_per_rad: float = 2.0

    def __post_init__(self) -> None:
        _positive_finite("kp_nm_per_rad", self.kp_nm_per_rad)
        _positive_finite("kd_nm_s_per_rad", self.kd_nm_s_per_rad)


@dataclass(frozen=True)
class CartesianPDGains:
    """Diagonal Cartesian PD gains on the foot position in the leg frame.

    kp_n_per_m: stiffness per axis (x, y, z) in N/m.
    kd_n_s_per_m: damping per axis in N·s/m.
    """

    kp_n_per_m: tuple[float, float, float] = (1000.0, 1000.0, 1000.0)
    kd_n_s_per_m: tuple[float, float, float] = (20.0, 20.0, 20.0)

    def __post_init__(self) -> None:
        for name in ("kp_n_per_m", "kd_n_s_per_m"):
            value = np.asarray(getattr(self, name), dtype=float)
            if value.shape != (3,):
                raise ValueError(f"{name} needs 3 values (x, y, z), got shape {value.shape}")
            _positive_finite(name, value)


VALIDATED_TIME_STEP_S = 0.002
"""The coarsest physics step the fidelity table validated (``benchmarks/physics_fidelity.py``)."""


@dataclass(frozen=True)
class RobotConfig:
    """How the A1 is put into a PyBullet world.

    time_step_s: physics step (s); 1 ms as in the course. Up to :data:`VALIDATED_TIME_STEP_S`
        (2 ms: every CPG preset and the flat policy within 2 % of 1 ms, ``docs/performance.md``);
        a coarser step (5 ms breaks the joint PD at these gains) only with
        ``allow_unvalidated_time_step``, as the fidelity benchmark runs it to show it breaks.
    start_height_m: base height (m) at reset; feet touch the ground at the nominal pose.
    on_rack: fix the base in the air (for controller tuning).
    rack_height_m: base height (m) when on the rack.
    torque_limit_nm: motor torque clip (N·m).
    foot_lateral_friction: Coulomb friction coefficient of the foot spheres.
    visual_meshes: load :data:`MESH_URDF_PATH` (Unitree's A1 meshes from ``pybullet_data``
        as visual geometry; collision shapes and masses unchanged) instead of the primitive
        visuals: for the GUI and videos (~80 ms more per world build, so not for training).
    pd_in_engine: MuJoCo only: the joint PD law (the same gains and torque clip) in MuJoCo's
        position actuators, its damping integrated implicitly (``implicitfast``), instead of
        torques Python computes at every physics step: no Python per physics step, and a
        physics step the explicit law cannot take (``docs/performance.md``).
    """

    time_step_s: float = 0.001
    start_height_m: float = 0.305
    on_rack: bool = False
    rack_height_m: float = 0.6
    torque_limit_nm: float = TORQUE_LIMIT_NM
    foot_lateral_friction: float = 1.0
    joint_gains: JointPDGains = field(default_factory=JointPDGains)
    cartesian_gains: CartesianPDGains = field(default_factory=CartesianPDGains)
    visual_meshes: bool = False
    allow_unvalidated_time_step: bool = False
    pd_in_engine: bool = False

    def __post_init__(self) -> None:
        if not (np.isfinite(self.time_step_s) and 0 < self.time_step_s <= 0.01):
            raise ValueError(f"time_step_s must be in (0, 0.01] s, got {self.time_step_s}")
        if self.time_step_s > VALIDATED_TIME_STEP_S + 1e-12 and not self.allow_unvalidated_time_step:
            raise ValueError(f"time_step_s {self.time_step_s} s is coarser than the validated {VALIDATED_TIME_STEP_S} s "
                             "(docs/performance.md: 5 ms breaks the joint PD); robot_options "
                             "allow_unvalidated_time_step: true runs it anyway")
        if not (np.isfinite(self.torque_limit_nm) and self.torque_limit_nm > 0):
            raise ValueError(f"torque_limit_nm must be positive, got {self.torque_limit_nm}")
