"""Action modes: how a policy's action in [−1, 1]ⁿ becomes the targets of one control step.

- ``PD`` (12): joint targets q_d = q_nominal + a · ``joint_range_rad`` (per joint
  hip, thigh, calf; default ±0.3, ±0.8, ±0.8 rad), then clipped to the joint limits.
- ``CARTESIAN_PD`` (12): foot targets p_d = p_nominal + a · ``foot_box_m`` in each leg
  frame (default ±0.10 m in x, ±0.05 m in y, ±0.08 m in z); torques are Cartesian PD
  on p_d plus joint PD on IK(p_d) (IK clamped to the workspace).
- ``CPG`` (8): per leg μ_i = mu_range mapped from a[i] (default 1 … 4, amplitude
  r → √μ) and ω_i from a[4 + i] (default 0 … 12π rad/s, i.e. 0 … 6 Hz, the same in
  swing and stance, as in CPG-RL). The oscillators are evaluated at every physics
  step (r in closed form, θ linear within a control step), their foot targets go
  through IK into joint PD. They are uncoupled by default (the policy coordinates
  them, as in CPG-RL); ``cpg.coupling_strength`` > 0 adds the Hopf coupling to the
  trot table, evaluated once per control step and held over its substeps. They start
  on the trot table ± ``initial_phase_noise_rad``. Top speed ≈ 2 · d_step · √μ_max · ω_max / π ≈ 2.4 m/s.
  Optional extra CPG channels (off by default, so the action stays 8-D), 4 each, in
  this order after μ and ω: ``cpg_foot_x_offset_m`` > 0 adds a per-leg shift of the
  stride centre a · that (m, DeepTransition's foot-placement channel), so a policy can
  choose where a foot lands; ``cpg_clearance_range_m`` adds a per-leg swing height
  g_c mapped onto that range (m), so a policy can lift a foot over a riser;
  ``cpg_foot_z_offset_m`` > 0 adds a per-leg shift a · that (m, + = foot higher, leg
  shorter) of the whole foot path, so a policy can keep the trunk level with its front
  and hind feet on different steps; ``cpg_steering`` adds a per-leg step direction
  ψ = a · ``cpg_steering_max_rad`` (0: straight ahead, ±π: backwards) that turns the stride
  about the vertical (:func:`cpg.hopf.foot_xyz`), so a gait can side-step, turn and back up;
  ``cpg_steering_prior`` makes those actions residuals on the directions a planar velocity
  command asks for (:func:`cpg.steering.leg_strides`), whose per-leg stride ratios also scale
  the strides, so a policy steers from its first step and learns corrections.
  ``cpg_action="stride_scale"`` replaces μ and ω by 4 per-leg stride scales s = 1 + a
  ∈ [0, 2] on d_step: the oscillators run the gait's own μ, ω_swing and ω_stance and
  start at amplitude 0.1 (the hand-tuned gaits of ``run_cpg.py`` run this way, their
  ramp and heading correction setting s). With it, ``cpg_frequency_scale_max`` > 0 adds a
  per-leg frequency scale k = 1 + a · that on both ω_swing and ω_stance (the gait's rhythm:
  a slower trot takes longer steps at the same speed), appended after the other channels;
  ``cpg_cadence_stride_exponent`` > 0 slows the cadence as the mean stride scale grows past 1
  (no action channel), so longer strides are longer steps rather than a faster trot.
  ``cpg_cartesian_pd`` adds Cartesian PD on the CPG's foot targets to the joint PD on their IK.

Actions outside [−1, 1] are rejected with ``ValueError`` (never silently clipped).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field, fields, replace

import numpy as np

from cpg.hopf import CPGParams, foot_y
from cpg.planner import CPGPlanner
from cpg.steering import leg_strides, placement_feedback
from env import a1, kinematics


class MotorControlMode(str, enum.Enum):
    PD = "PD"
    CARTESIAN_PD = "CARTESIAN_PD"
    CPG = "CPG"

    @classmethod
    def parse(cls, value) -> "MotorControlMode":
        if isinstance(value, cls):
            return value
        try:
            return cls(str(value).upper())
        except ValueError:
            raise ValueError(
                f"unknown motor_control_mode {value!r}; known modes: {', '.join(m.value for m in cls)}"
            ) from None


CPG_ACTIONS = ("modulate", "stride_scale")

DEFAULT_CPG = CPGParams(gait="trot", coupling_strength=0.0, d_step_m=0.06, h_m=0.26, g_c_m=0.07, g_p_m=0.01)
"""CPG-mode oscillators and foot trajectory: uncoupled, as in CPG-RL (CPGParams is frozen)."""


@dataclass(frozen=True)
class ActionConfig:
    """Ranges of the three action modes (see the module docstring).

    cpg: the CPG-mode oscillator and foot-trajectory parameters (a ``CPGParams`` or a dict
        of its fields overriding these defaults, e.g. ``{"coupling_strength": 4.0}``).
    initial_phase_noise_rad: CPG phases start on the trot table ± this, uniform per leg (rad).
    cpg_foot_x_offset_m / cpg_clearance_range_m / cpg_foot_z_offset_m: optional per-leg
        foot-placement (± m), swing-height (m range) and foot-height (± m) channels
        (module docstring).
    cpg_action: ``modulate`` (μ and ω per leg, CPG-RL) or ``stride_scale`` (the gait's own
        frequencies, per-leg stride scales; the hand-tuned gaits).
    cpg_cartesian_pd: CPG mode adds Cartesian PD on the foot targets to the joint PD.
    cpg_start_pose: CPG mode: episodes start in the pose the oscillators command at t = 0
        (IK of their foot targets, trunk lowered until the lowest foot touches the ground)
        instead of the nominal stance, so the first control step does not jerk the legs.
    foothold_margin_m: CPG mode, > 0 turns on foothold adaptation (:mod:`env.footholds`): a
        swinging foot predicted to touch down in a gap, or within this distance (m) of a rim
        or a step nosing, is moved to the nearer safe border, by at most
        ``foothold_max_shift_m`` (m), on top of the policy's own stride shift; a foot that
        would advance less than ``foothold_min_step_m`` (m) by stopping short goes across
        instead. 0: off.
    cpg_steering: CPG mode: add the per-leg step-direction channel (module docstring).
    cpg_steering_max_rad: the step direction at a = ±1 (rad, in (0, π]); with the prior, the
        largest correction on top of it.
    cpg_steering_prior: CPG mode with ``cpg_steering`` and a planar velocity command: the env
        maps the command in effect (vx, vy, ω) through :func:`cpg.steering.leg_strides` to each
        leg's step direction ψ_c and stride ratio ‖v_i‖ / mean ‖v_j‖ (1 for every leg walking
        straight or sideways, longer outside a turn); the leg steps along ψ_c + a · max and its
        stride is scaled by that ratio. The policy still sets the gait's amplitude and
        frequency, so the command's speed stays its job. Off: ψ = a · max.
    cpg_steering_slow_m_s: with the steering prior, > 0 also lets it say how fast below this
        speed (m/s): the stride ratios become ‖v_i‖ / max(mean ‖v_j‖, this), so a command slower
        than this at the feet (a turn on the spot at 1 rad/s moves them ~0.25 m/s) shortens every
        stride in proportion and a command of zero steps in place, while the policy keeps the
        amplitude and frequency of a gait at about this speed. 0: off (the ratios' mean is 1).
    cpg_duty_factor: ``modulate`` only: the share D of each cycle a leg spends in stance. The
        action's ω is then the cycle rate 2π / T, split as the Hopf CPG's two speeds
        ω_stance = ω / (2D) and ω_swing = ω / (2(1 − D)) by the leg's current phase, so the period
        is unchanged and the feet stay down longer (a trot at D ≈ 0.7 side-steps and walks
        backwards where one at 0.5 rolls over, docs/steering.md). None: ω drives swing and stance
        alike (CPG-RL; the same as 0.5).
    cpg_velocity_feedback_s: CPG mode with ``cpg_steering`` and a planar velocity command, > 0
        turns on Raibert's foot placement (:func:`cpg.steering.placement_feedback`): every
        control step each leg's stride centre moves by this gain (s) times the error of the
        measured trunk velocity at that leg against the command's, so a trunk drifting or
        turning faster than commanded puts its feet down on that side and is braked, one too
        slow is pushed. With constant actions and the steering prior, 0.1 makes the wide trot
        stand in 63 of 63 side-step, back-up and turn-on-the-spot cells where 0 stands in 37
        (docs/steering.md). 0: off.
    cpg_velocity_feedback_max_m: the largest shift of that feedback per axis (m).
    cpg_frequency_scale_max: ``stride_scale`` only, > 0 adds the per-leg frequency channel
        (module docstring): ω_swing and ω_stance times 1 + a · this, in (0, 0.9]. 0: off.
    cpg_cadence_stride_exponent: ``stride_scale`` only, γ > 0 couples the gait's cadence to its
        stride: with s̄ the mean stride scale of the four legs, ω_swing and ω_stance run at
        max(s̄^−γ, ``cpg_cadence_min``) times their speed once s̄ > 1 (unchanged below). At γ = 1 a
        longer stride is a longer step at the unit stride's trunk speed (about 0.9 m/s on the
        terrain trot), not a faster run: a 20 cm gap needs 1.3-1.6 m/s at the fixed 6.4 Hz
        cadence, and the slower swing is one the PD-driven leg follows. In [0, 2]; 0: off.
    cpg_cadence_min: the lowest cadence factor of that coupling, in (0, 1].
    cpg_attitude_compensation: CPG mode, the share k in [0, 1] of the trunk's measured roll and
        pitch (the state's, as an IMU gives them) that the foot targets are turned back by: each
        foot's target from its hip is taken in a frame tilted by k · (roll, pitch) from the trunk's
        (:func:`env.kinematics.levelled_feet`), so a trunk pitched up on a riser does not lift its
        front feet with it and push its rear feet forward under its centre of mass. 0: the trunk
        frame (off); 1: level with gravity. Proprioception only: no terrain is read.
    swing_terrain_lift_max_m: CPG mode, > 0 raises each swing over the ground ahead
        (:mod:`env.swing`): at lift-off, by the rise of the terrain between the foot and its
        predicted touchdown above the terrain under it, at most this (m). 0: off.
    heading_assist_gain_per_rad: CPG mode, > 0 turns on the hand-tuned gaits' closed-loop
        straightening (:class:`cpg.heading.HeadingCorrection` with this yaw gain): the env
        multiplies the stride scales of the left legs by 1 + k and of the right legs by
        1 − k to steer back to the course line y = 0, on top of the policy's. 0: off.
    """

    joint_range_rad: tuple[float, float, float] = (0.3, 0.8, 0.8)
    foot_box_m: tuple[float, float, float] = (0.10, 0.05, 0.08)
    mu_range: tuple[float, float] = (1.0, 4.0)
    omega_range_rad_s: tuple[float, float] = (0.0, 12 * np.pi)
    cpg: CPGParams = field(default_factory=lambda: DEFAULT_CPG)
    initial_phase_noise_rad: float = 0.1
    cpg_start_pose: bool = False
    cpg_foot_x_offset_m: float = 0.0
    cpg_clearance_range_m: tuple[float, float] | None = None
    cpg_foot_z_offset_m: float = 0.0
    cpg_action: str = "modulate"
    cpg_cartesian_pd: bool = False
    foothold_margin_m: float = 0.0
    foothold_max_shift_m: float = 0.10
    foothold_min_step_m: float = 0.08
    heading_assist_gain_per_rad: float = 0.0
    cpg_steering: bool = False
    cpg_steering_max_rad: float = float(np.pi)
    cpg_steering_prior: bool = False
    cpg_steering_slow_m_s: float = 0.0
    cpg_duty_factor: float | None = None
    cpg_velocity_feedback_s: float = 0.0
    cpg_velocity_feedback_max_m: float = 0.08
    cpg_frequency_scale_max: float = 0.0
    cpg_cadence_stride_exponent: float = 0.0
    cpg_cadence_min: float = 0.5
    swing_terrain_lift_max_m: float = 0.0
    cpg_attitude_compensation: float = 0.0

    def __post_init__(self) -> None:
        if isinstance(self.cpg, dict):
            # From YAML / keyword options: overrides of the default CPG parameters.
            base = DEFAULT_CPG
            known = {f.name for f in fields(CPGParams)}
            unknown = set(self.cpg) - known
            if unknown:
                raise ValueError(f"unknown CPG options {sorted(unknown)}; known: {', '.join(sorted(known))}")
            object.__setattr__(self, "cpg", replace(base, **self.cpg))
        if not isinstance(self.cpg, CPGParams):
            raise ValueError(f"cpg must be CPGParams or a dict of its fields, got {self.cpg!r}")
        if not (np.isfinite(self.initial_phase_noise_rad) and 0 <= self.initial_phase_noise_rad <= np.pi):
            raise ValueError(f"initial_phase_noise_rad must lie in [0, pi], got {self.initial_phase_noise_rad}")
        lo, hi = self.mu_range
        if not (0 < lo <= hi):
            raise ValueError(f"mu_range must satisfy 0 < low <= high, got {self.mu_range}")
        lo, hi = self.omega_range_rad_s
        if not (0 <= lo <= hi):
            raise ValueError(f"omega_range_rad_s must satisfy 0 <= low <= high, got {self.omega_range_rad_s}")
        if self.cpg_action not in CPG_ACTIONS:
            raise ValueError(f"unknown cpg_action {self.cpg_action!r}; known: {', '.join(CPG_ACTIONS)}")
        if not (np.isfinite(self.cpg_foot_x_offset_m) and 0 <= self.cpg_foot_x_offset_m <= 0.15):
            raise ValueError(f"cpg_foot_x_offset_m must lie in [0, 0.15] m, got {self.cpg_foot_x_offset_m}")
        if not (np.isfinite(self.cpg_foot_z_offset_m) and 0 <= self.cpg_foot_z_offset_m <= 0.12):
            raise ValueError(f"cpg_foot_z_offset_m must lie in [0, 0.12] m, got {self.cpg_foot_z_offset_m}")
        if not (np.isfinite(self.foothold_margin_m) and 0 <= self.foothold_margin_m <= 0.2):
            raise ValueError(f"foothold_margin_m must lie in [0, 0.2] m (0: off), got {self.foothold_margin_m}")
        if not (np.isfinite(self.foothold_max_shift_m) and 0 < self.foothold_max_shift_m <= 0.2):
            raise ValueError(f"foothold_max_shift_m must lie in (0, 0.2] m, got {self.foothold_max_shift_m}")
        if not (np.isfinite(self.heading_assist_gain_per_rad) and 0 <= self.heading_assist_gain_per_rad <= 10):
            raise ValueError(f"heading_assist_gain_per_rad must lie in [0, 10] (0: off), "
                             f"got {self.heading_assist_gain_per_rad}")
        if not (np.isfinite(self.foothold_min_step_m) and 0 <= self.foothold_min_step_m <= 0.3):
            raise ValueError(f"foothold_min_step_m must lie in [0, 0.3] m, got {self.foothold_min_step_m}")
        if not (np.isfinite(self.cpg_steering_max_rad) and 0 < self.cpg_steering_max_rad <= np.pi + 1e-9):
            raise ValueError(f"cpg_steering_max_rad must lie in (0, pi], got {self.cpg_steering_max_rad}")
        if self.cpg_duty_factor is not None:
            if self.cpg_action != "modulate":
                raise ValueError("cpg_duty_factor splits the modulate action's omega: it needs cpg_action: modulate")
            if not (np.isfinite(self.cpg_duty_factor) and 0.2 <= self.cpg_duty_factor <= 0.8):
                raise ValueError(f"cpg_duty_factor must lie in [0.2, 0.8], got {self.cpg_duty_factor}")
        if not (np.isfinite(self.cpg_velocity_feedback_s) and 0 <= self.cpg_velocity_feedback_s <= 0.5):
            raise ValueError(f"cpg_velocity_feedback_s must lie in [0, 0.5] s (0: off), got {self.cpg_velocity_feedback_s}")
        if not (np.isfinite(self.cpg_velocity_feedback_max_m) and 0 < self.cpg_velocity_feedback_max_m <= 0.2):
            raise ValueError(f"cpg_velocity_feedback_max_m must lie in (0, 0.2] m, got {self.cpg_velocity_feedback_max_m}")
        if self.cpg_velocity_feedback_s > 0 and not self.cpg_steering:
            raise ValueError("cpg_velocity_feedback_s moves the feet sideways too: it needs cpg_steering: true")
        if not (np.isfinite(self.cpg_steering_slow_m_s) and 0 <= self.cpg_steering_slow_m_s <= 3.0):
            raise ValueError(f"cpg_steering_slow_m_s must lie in [0, 3] m/s (0: off), got {self.cpg_steering_slow_m_s}")
        if self.cpg_steering_slow_m_s > 0 and not self.cpg_steering_prior:
            raise ValueError("cpg_steering_slow_m_s scales the steering prior's strides: it needs cpg_steering_prior: true")
        if self.cpg_steering_prior and not self.cpg_steering:
            raise ValueError("cpg_steering_prior adds to the step-direction channel: it needs cpg_steering: true")
        if not (np.isfinite(self.cpg_frequency_scale_max) and 0 <= self.cpg_frequency_scale_max <= 0.9):
            raise ValueError(f"cpg_frequency_scale_max must lie in [0, 0.9] (0: off), got {self.cpg_frequency_scale_max}")
        if not (np.isfinite(self.cpg_cadence_stride_exponent) and 0 <= self.cpg_cadence_stride_exponent <= 2):
            raise ValueError(f"cpg_cadence_stride_exponent must lie in [0, 2] (0: off), got {self.cpg_cadence_stride_exponent}")
        if not (np.isfinite(self.cpg_cadence_min) and 0 < self.cpg_cadence_min <= 1):
            raise ValueError(f"cpg_cadence_min must lie in (0, 1], got {self.cpg_cadence_min}")
        if self.cpg_cadence_stride_exponent > 0 and self.cpg_action != "stride_scale":
            raise ValueError("cpg_cadence_stride_exponent couples the cadence to the stride scale: it needs "
                             f"cpg_action: stride_scale, got {self.cpg_action!r}")
        if self.cpg_frequency_scale_max > 0 and self.cpg_action != "stride_scale":
            raise ValueError("cpg_frequency_scale_max scales the gait's own frequencies: it needs cpg_action: stride_scale "
                             "(modulate sets omega itself)")
        if not (np.isfinite(self.swing_terrain_lift_max_m) and 0 <= self.swing_terrain_lift_max_m <= 0.2):
            raise ValueError(f"swing_terrain_lift_max_m must lie in [0, 0.2] m (0: off), got {self.swing_terrain_lift_max_m}")
        if not (np.isfinite(self.cpg_attitude_compensation) and 0 <= self.cpg_attitude_compensation <= 1):
            raise ValueError(f"cpg_attitude_compensation must lie in [0, 1] (0: the trunk frame, 1: level), "
                             f"got {self.cpg_attitude_compensation}")
        if self.cpg_clearance_range_m is not None:
            lo, hi = (float(v) for v in self.cpg_clearance_range_m)
            if not (0 <= lo <= hi <= 0.2):
                raise ValueError(f"cpg_clearance_range_m must satisfy 0 <= low <= high <= 0.2 m, "
                                 f"got {self.cpg_clearance_range_m}")
            object.__setattr__(self, "cpg_clearance_range_m", (lo, hi))

    def cpg_channels(self) -> tuple[str, ...]:
        """Names of the CPG action groups of 4 (one per leg), in action order."""
        extra = (("foot_x_offset",) * (self.cpg_foot_x_offset_m > 0)
                 + ("clearance",) * (self.cpg_clearance_range_m is not None)
                 + ("foot_z_offset",) * (self.cpg_foot_z_offset_m > 0)
                 + ("step_direction",) * bool(self.cpg_steering)
                 + ("frequency",) * (self.cpg_frequency_scale_max > 0))
        return (("mu", "omega") if self.cpg_action == "modulate" else ("stride_scale",)) + extra

    def channel_scales(self) -> dict[str, tuple[float, float]]:
        """The CPG channels whose value is an affine map of the action, as ``name -> (offset,
        gain)``: value = offset + gain · a, in the channel's unit (m, rad); what carries a policy
        over to a config with another range (:mod:`training.warm_start`)."""
        scales = {}
        if self.cpg_clearance_range_m is not None:
            lo, hi = self.cpg_clearance_range_m
            scales["clearance"] = (0.5 * (lo + hi), 0.5 * (hi - lo))
        if self.cpg_foot_x_offset_m > 0:
            scales["foot_x_offset"] = (0.0, float(self.cpg_foot_x_offset_m))
        if self.cpg_foot_z_offset_m > 0:
            scales["foot_z_offset"] = (0.0, float(self.cpg_foot_z_offset_m))
        if self.cpg_steering:
            scales["step_direction"] = (0.0, float(self.cpg_steering_max_rad))
        return scales

    def action_size(self, mode: "MotorControlMode") -> int:
        return 4 * len(self.cpg_channels()) if mode is MotorControlMode.CPG else ACTION_SIZES[mode]


ACTION_SIZES = {MotorControlMode.PD: 12, MotorControlMode.CARTESIAN_PD: 12, MotorControlMode.CPG: 8}


def mode_options(mode) -> frozenset[str]:
    """The :class:`ActionConfig` options ``mode`` reads: PD its joint range, Cartesian PD its foot
    box, CPG everything else (the oscillators, their channels and the planner's terms)."""
    mode = MotorControlMode.parse(mode)
    own = {MotorControlMode.PD: {"joint_range_rad"}, MotorControlMode.CARTESIAN_PD: {"foot_box_m"}}
    if mode in own:
        return frozenset(own[mode])
    return frozenset(f.name for f in fields(ActionConfig)) - {"joint_range_rad", "foot_box_m"}


def check_mode_options(mode, options) -> None:
    """ValueError naming the action options another mode reads, given to ``mode`` (where they
    would be silently ignored), and the ones ``mode`` takes."""
    mode = MotorControlMode.parse(mode)
    foreign = sorted(set(options or {}) & {f.name for f in fields(ActionConfig)} - mode_options(mode))
    if foreign:
        raise ValueError(f"action options {foreign} are not read in motor_control_mode {mode.value}; it takes: "
                         f"{', '.join(sorted(mode_options(mode)))}")

NOMINAL_FEET_M = kinematics.forward_kinematics(a1.NOMINAL_Q_RAD.reshape(4, 3), kinematics.LEGS)
_LOWER, _UPPER = a1.limits_for_all_joints()


def stride_centres_m(params: CPGParams) -> np.ndarray:
    """The CPG feet's stride centres (4, 2) in the trunk frame (m): hip offset plus the
    gait's x offset and lateral foot position."""
    return a1.HIP_OFFSETS_M[:, :2] + np.column_stack([np.full(4, params.x_offset_m), foot_y(params)])


def cadence_factor(step_scale, exponent: float, minimum: float) -> float:
    """The cadence factor max(s̄^−γ, minimum) for the mean stride scale s̄ of the legs once s̄ > 1,
    else 1 (``ActionConfig.cpg_cadence_stride_exponent``); 1 when γ = 0."""
    if exponent <= 0:
        return 1.0
    mean = max(float(np.mean(step_scale)), 1.0)
    return max(mean ** -exponent, minimum)


def _group(channels: tuple[str, ...], name: str) -> slice | None:
    """The slice of a 4-wide CPG action group, or None if the group is off."""
    if name not in channels:
        return None
    k = channels.index(name)
    return slice(4 * k, 4 * k + 4)


class Targets:
    """What the controller tracks over one control step.

    joint_rows: per-substep joint targets, ``substeps`` rows of 12 floats (rad).
    feet: per-substep foot targets (m) in the leg frames, (substeps, 4, 3), or None (joint
        PD mode); in CPG mode built on first use from the planner's x, z and y.
    cartesian_pd: add Cartesian PD on ``feet`` to the joint PD.
    """

    __slots__ = ("joint_rows", "cartesian_pd", "_feet", "_xz", "_y")

    def __init__(self, joint_rows: list, feet: np.ndarray | None = None, cartesian_pd: bool = False,
                 xz: tuple[np.ndarray, np.ndarray] | None = None, y: np.ndarray | None = None):
        self.joint_rows, self.cartesian_pd = joint_rows, cartesian_pd
        self._feet, self._xz, self._y = feet, xz, y

    @property
    def feet(self) -> np.ndarray | None:
        if self._feet is None and self._xz is not None:
            x, z = self._xz
            self._feet = np.stack([x, np.broadcast_to(self._y, x.shape), z], axis=-1)
        return self._feet


class ActionMapper:
    """Turns actions into the :class:`Targets` of one control step."""

    def __init__(self, mode: MotorControlMode, config: ActionConfig, substeps: int, dt: float):
        self.mode = mode
        self.config = config
        self.substeps = substeps
        self.dt = dt
        self.size = config.action_size(mode)
        self.planner = CPGPlanner(config.cpg, substeps, dt) if mode is MotorControlMode.CPG else None
        self._joint_range = np.tile(np.asarray(config.joint_range_rad), 4)
        self._foot_box = np.asarray(config.foot_box_m)
        self._sides = np.tile(a1.LEG_SIDE_SIGN, substeps)
        # a in [−1, 1] maps linearly onto [low, high]: value = offset + a · gain.
        (mu_lo, mu_hi), (om_lo, om_hi) = config.mu_range, config.omega_range_rad_s
        self._mu_offset, self._mu_gain = 0.5 * (mu_lo + mu_hi), 0.5 * (mu_hi - mu_lo)
        self._omega_offset, self._omega_gain = 0.5 * (om_lo + om_hi), 0.5 * (om_hi - om_lo)
        channels = config.cpg_channels()
        self._mu_slice, self._omega_slice = _group(channels, "mu"), _group(channels, "omega")
        self._stride_slice = _group(channels, "stride_scale")
        self._x_slice = _group(channels, "foot_x_offset")
        self._clearance_slice = _group(channels, "clearance")
        self._z_slice = _group(channels, "foot_z_offset")
        self._direction_slice = _group(channels, "step_direction")
        self._frequency_slice = _group(channels, "frequency")
        if config.cpg_clearance_range_m is not None:
            self._clearance_offset, self._clearance_gain = config.channel_scales()["clearance"]
        self._planar = config.cpg.y_offset_m == 0.0 and self._direction_slice is None
        self._stride_centres = stride_centres_m(config.cpg)
        self._steering_cache = None  # (command, its steering prior)
        # stride scale, x shift, ω, ψ and frequency scale of the last control step
        self._last_channels = (1.0, 0.0, None, 0.0, 1.0)

    @property
    def network(self):
        """The CPG mode's Hopf network (None in the other modes)."""
        return None if self.planner is None else self.planner.network

    def validate(self, action) -> np.ndarray:
        """The action as a float array, or ``ValueError`` for a wrong shape, NaN/inf or out of [−1, 1]."""
        arr = np.asarray(action, dtype=np.float64)
        if arr.shape != (self.size,):
            raise ValueError(f"{self.mode.value} actions have shape ({self.size},), got {arr.shape}")
        largest = np.abs(arr).max()
        if not largest <= 1.0 + 1e-6:
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"action contains NaN or inf: {arr}")
            raise ValueError(f"actions must lie in [-1, 1], got min {arr.min():.3f}, max {arr.max():.3f}")
        return arr

    def reset(self, rng: np.random.Generator | None) -> None:
        """CPG mode: phases start on the configured gait's table (± ``initial_phase_noise_rad``
        uniform per leg); amplitude √μ_min (``modulate``) or 0.1 (``stride_scale``)."""
        if self.planner is not None:
            amplitude = np.sqrt(self.config.mu_range[0]) if self._stride_slice is None else None
            self.planner.reset(rng, self.config.initial_phase_noise_rad, amplitude)
            self._last_channels = (1.0, 0.0, None if self._stride_slice is not None else np.full(4, self._omega_offset),
                                   0.0, 1.0)

    def start_pose(self) -> tuple[np.ndarray, float] | None:
        """With ``cpg_start_pose`` (CPG mode, after :meth:`reset`): the joint angles (12,) the
        oscillators command now, and how much lower (m) the trunk must start than in the
        nominal stance for the lowest foot to touch the ground; otherwise None."""
        if self.planner is None or not self.config.cpg_start_pose:
            return None
        q = kinematics.inverse_kinematics(self.planner.current_feet(), kinematics.LEGS, clamp=True).reshape(12)
        feet_base = kinematics.forward_kinematics(q.reshape(4, 3), kinematics.LEGS)
        lowering = float(feet_base[:, 2].min() - NOMINAL_FEET_M[:, 2].min())
        return q, lowering

    def command_steering(self, command) -> tuple[np.ndarray, np.ndarray]:
        """The steering prior of a planar command (vx m/s, vy m/s, ω rad/s): per leg (4,),
        the step direction ψ_c (rad) and the stride ratio ‖v_i‖ / mean ‖v_j‖ (all 1 for a
        command of zero), or with ``cpg_steering_slow_m_s`` = v_s ‖v_i‖ / max(mean ‖v_j‖, v_s)
        (all 0 for a command of zero)."""
        key = tuple(float(v) for v in command)
        if self._steering_cache is not None and self._steering_cache[0] == key:
            return self._steering_cache[1]  # a command holds for seconds: the same prior, read-only
        vx, vy, wz = key
        psi, scale = leg_strides(vx, vy, wz, 1.0, self._stride_centres, max_scale=np.inf)
        mean, slow = float(scale.mean()), self.config.cpg_steering_slow_m_s
        ratio = scale / max(mean, slow) if slow > 0 else (scale / mean if mean > 1e-9 else np.ones(4))
        psi.setflags(write=False)
        ratio.setflags(write=False)
        self._steering_cache = (key, (psi, ratio))
        return psi, ratio

    def placement_shift(self, velocity_xy_m_s, yaw_rate_rad_s: float, command) -> np.ndarray:
        """``cpg_velocity_feedback_s``'s stride-centre shifts (4, 2) (m) for the measured trunk
        velocity (body frame) and yaw rate against the planar command (vx, vy, ω)."""
        return placement_feedback(velocity_xy_m_s, yaw_rate_rad_s, command, self._stride_centres,
                                  self.config.cpg_velocity_feedback_s, self.config.cpg_velocity_feedback_max_m)

    def targets(self, action: np.ndarray, extra_x_shift_m: np.ndarray | None = None,
                step_factor: np.ndarray | None = None, direction_offset_rad: np.ndarray | None = None,
                extra_y_shift_m: np.ndarray | None = None, extra_z_shift_m: np.ndarray | None = None,
                attitude_rp_rad=None) -> Targets:
        """The targets of one control step for a validated action; CPG mode adds
        ``extra_x_shift_m`` (4,) per leg to the stride-centre shift (foothold adaptation,
        foot-placement feedback), ``extra_y_shift_m`` (4,) sideways (foot-placement feedback; it
        needs the step-direction channel), ``extra_z_shift_m`` (4,) to the foot height (the terrain swing),
        multiplies the stride scales by ``step_factor`` (4,) (heading assist, the steering
        prior's stride ratios) and adds ``direction_offset_rad`` (4,) to the step directions
        (the steering prior's ψ_c); with ``cpg_attitude_compensation`` its share of the trunk's
        ``attitude_rp_rad`` (roll, pitch) turns the foot targets back toward level."""
        if self.mode is MotorControlMode.PD:
            q = np.clip(a1.NOMINAL_Q_RAD + action * self._joint_range, _LOWER, _UPPER)
            return Targets([q.tolist()] * self.substeps)
        if self.mode is MotorControlMode.CARTESIAN_PD:
            p = NOMINAL_FEET_M + action.reshape(4, 3) * self._foot_box
            q = kinematics.inverse_kinematics_unchecked(p, a1.LEG_SIDE_SIGN, clamp=True).reshape(12)
            return Targets([q.tolist()] * self.substeps, np.broadcast_to(p, (self.substeps, 4, 3)), True)
        x, z, y = self._cpg_feet(action, extra_x_shift_m, step_factor, direction_offset_rad, extra_y_shift_m,
                                 extra_z_shift_m)
        share = self.config.cpg_attitude_compensation
        if share > 0:
            if attitude_rp_rad is None:
                raise ValueError("cpg_attitude_compensation turns the foot targets by the trunk's attitude: "
                                 "pass attitude_rp_rad (roll, pitch)")
            roll, pitch = (share * float(a) for a in attitude_rp_rad)
            feet = kinematics.levelled_feet(np.stack([x, np.broadcast_to(y, x.shape), z], axis=-1), roll, pitch)
            x, y, z = feet[..., 0], feet[..., 1], feet[..., 2]
            q = kinematics.inverse_kinematics_unchecked(feet.reshape(-1, 3), self._sides, clamp=True)
        elif self._planar:
            # Feet stay in their hips' sagittal planes: the closed-form planar IK is exact.
            q = kinematics.sagittal_inverse_kinematics(x, z)
        else:
            feet = np.stack([x, np.broadcast_to(y, x.shape), z], axis=-1)
            q = kinematics.inverse_kinematics_unchecked(feet.reshape(-1, 3), self._sides, clamp=True)
        return Targets(q.reshape(self.substeps, 12).tolist(), cartesian_pd=self.config.cpg_cartesian_pd, xz=(x, z), y=y)

    def touchdowns(self, action: np.ndarray | None = None, step_factor: np.ndarray | None = None,
                   direction_offset_rad: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """CPG mode: per leg, the foot's x (m, leg frame) at its next touchdown (θ = π) and the
        time (s) until then, from the network's state and the last control step's channels,
        or those of ``action`` with its stride scales times ``step_factor`` (the frequencies
        as commanded, without the coupling's pull; a prediction)."""
        xy, t_td = self.touchdowns_xy(action, step_factor, direction_offset_rad)
        return xy[:, 0], t_td

    def touchdowns_xy(self, action: np.ndarray | None = None, step_factor: np.ndarray | None = None,
                      direction_offset_rad: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`touchdowns` with the foot's y too: (4, 2) leg-frame (x, y) (m) at the next
        touchdown, the stride along its step direction about the stride centre (the hip's lateral
        foot position), and the time (s) until then."""
        net, p = self.planner.network, self.config.cpg
        if action is None:
            step_scale, x_shift, omega, direction, frequency = self._last_channels
        else:
            _, omega, step_scale, x_shift, _, _, direction = self._channels(action, direction_offset_rad)
            direction = 0.0 if direction is None else direction
            if step_factor is not None:
                step_scale = np.asarray(step_scale) * np.asarray(step_factor)
            frequency = self._frequency_scale(action) * self._cadence(step_scale)
        stride = p.d_step_m * np.asarray(step_scale) * net.r
        x_td = stride * np.cos(direction) + p.x_offset_m + np.asarray(x_shift)
        y_td = stride * np.sin(direction) + self.planner.foot_y
        if omega is None:
            w_swing = p.omega_swing_rad_s * np.broadcast_to(frequency, (4,))
            w_stance = p.omega_stance_rad_s * np.broadcast_to(frequency, (4,))
        else:
            w_swing, w_stance = self._swing_stance(np.maximum(np.asarray(omega), 1e-3))
        theta = np.mod(net.theta, 2 * np.pi)
        in_swing = theta < np.pi
        t_td = np.where(in_swing, (np.pi - theta) / w_swing, (2 * np.pi - theta) / w_stance + np.pi / w_swing)
        return np.column_stack([np.broadcast_to(x_td, (4,)), np.broadcast_to(y_td, (4,))]), t_td

    def _cpg_feet(self, action: np.ndarray, extra_x_shift_m=None, step_factor=None, direction_offset_rad=None,
                  extra_y_shift_m=None, extra_z_shift_m=None) -> tuple:
        """x, z and y (m) of the control step's foot targets in the leg frames."""
        mu, omega, step_scale, x_shift, clearance, z_shift, direction = self._channels(action, direction_offset_rad)
        if extra_x_shift_m is not None:
            x_shift = x_shift + np.asarray(extra_x_shift_m)
        if extra_z_shift_m is not None:
            z_shift = z_shift + np.asarray(extra_z_shift_m, dtype=float)
        if step_factor is not None:
            step_scale = np.asarray(step_scale) * np.asarray(step_factor)
        frequency = self._frequency_scale(action) * self._cadence(step_scale)
        self._last_channels = (step_scale, x_shift, omega, 0.0 if direction is None else direction, frequency)
        if self._frequency_slice is not None or self.config.cpg_cadence_stride_exponent > 0:
            self.planner.network.frequency_scale = frequency  # the gait's own swing and stance speeds, scaled
        if omega is not None and self.config.cpg_duty_factor is not None:
            w_swing, w_stance = self._swing_stance(omega)
            omega = np.where(np.sin(self.planner.network.theta) > 0, w_swing, w_stance)
        if direction is None:
            if extra_y_shift_m is not None:
                raise ValueError("a sideways stride-centre shift needs the step-direction channel (cpg_steering)")
            x, z = self.planner.plan(mu, omega, step_scale, x_shift, clearance, z_shift)
            return x, z, self.planner.foot_y
        return self.planner.plan(mu, omega, step_scale, x_shift, clearance, z_shift, direction,
                                 0.0 if extra_y_shift_m is None else extra_y_shift_m)

    def _frequency_scale(self, action: np.ndarray):
        """The per-leg frequency scales (4,) of the frequency channel, or 1.0 without it."""
        if self._frequency_slice is None:
            return 1.0
        return 1.0 + action[self._frequency_slice] * self.config.cpg_frequency_scale_max

    def _cadence(self, step_scale) -> float:
        """The stride-cadence coupling's factor on the gait's phase speeds (1.0 when off)."""
        return cadence_factor(step_scale, self.config.cpg_cadence_stride_exponent, self.config.cpg_cadence_min)

    def _swing_stance(self, omega) -> tuple:
        """Swing and stance phase speeds (rad/s) for the cycle rate ``omega`` (``cpg_duty_factor``)."""
        duty = self.config.cpg_duty_factor
        if duty is None:
            return omega, omega
        return omega / (2.0 * (1.0 - duty)), omega / (2.0 * duty)

    def _channels(self, action: np.ndarray, direction_offset_rad=None):
        """μ, ω, stride scale, x shift (m), swing height (m), foot height shift (m) and step
        direction (rad, plus ``direction_offset_rad``) of a CPG action (None / scalars where a channel is off)."""
        mu = omega = None
        step_scale = 1.0
        if self._stride_slice is None:
            mu = self._mu_offset + action[self._mu_slice] * self._mu_gain
            omega = self._omega_offset + action[self._omega_slice] * self._omega_gain
        else:
            step_scale = 1.0 + action[self._stride_slice]
        x_shift = 0.0 if self._x_slice is None else action[self._x_slice] * self.config.cpg_foot_x_offset_m
        clearance = None if self._clearance_slice is None else (
            self._clearance_offset + action[self._clearance_slice] * self._clearance_gain)
        z_shift = 0.0 if self._z_slice is None else action[self._z_slice] * self.config.cpg_foot_z_offset_m
        direction = None if self._direction_slice is None else (
            action[self._direction_slice] * self.config.cpg_steering_max_rad)
        if direction_offset_rad is not None:  # the steering prior's ψ_c
            direction = (0.0 if direction is None else direction) + np.asarray(direction_offset_rad)
        return mu, omega, step_scale, x_shift, clearance, z_shift, direction
