"""Tasks: reward terms as small named functions combined by weights, termination and success.

Each term takes a :class:`StepInfo` and the :class:`TaskConfig` and returns a float; a
task's reward is Σ weight_k · term_k, and every term's raw value is reported in
``info["reward_terms"]`` (weights in ``info["reward_weights"]``). :class:`Task` owns the
rest of the MDP's bookkeeping: the project's one fall test, when an episode ends, and
what counts as success.

- ``forward``: the course's forward locomotion: forward progress minus energy.
- ``velocity``: track a commanded forward speed, seed note 001:
  exp(−‖v − v_cmd‖²/σ) + alive − energy − torque − action-rate − orientation − height − foot slip;
  or, with any of ``command_vx_m_s`` / ``command_vy_m_s`` / ``command_yaw_rad_s`` set, a planar
  command (vx, vy, ω_z) in legged_gym's form: exp(−‖v_xy − c_xy‖²/σ) + ½·exp(−(ω_z − c_ω)²/σ_ω)
  + the same penalties (but the yaw-rate one).
- ``traverse``: progress along the terrain course; a bonus and the end of the episode on
  reaching the finish.

Success, for every task: on non-flat terrain the trunk origin passes ``finish_margin_m``
beyond the start of the finish platform and the robot has not fallen in the episode; on
flat ground (no finish) the robot has not fallen. ``success_rule: rear_foot`` is stricter: the
rear-most foot must get ``rear_foot_margin_m`` past the last obstacle (the finish platform's
start), and the robot must then stand ``finish_hold_s`` on the platform without a fall.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from env.terrain import SECTION_NAMES

TASK_NAMES = ("forward", "velocity", "traverse")
FALL_BELOW_GROUND_M = 0.3
"""A trunk this far below the highest ground beside it (:attr:`StepInfo.ground_top_m`) has fallen,
whatever lies under it (a gap's pit floor a metre down)."""
FALL_CAUSES = ("low", "below_ground", "roll", "pitch", "trunk_contact", "foot_in_gap")
"""The fall test's conditions by name (:meth:`Task.fall_causes`), as an episode's fall reports them."""


@dataclass
class StepInfo:
    """What reward terms may read after one control step (world frame unless noted)."""

    dt: float
    base_position: np.ndarray
    previous_base_position: np.ndarray
    base_rpy: np.ndarray
    base_velocity: np.ndarray
    base_velocity_body: np.ndarray
    base_angular_velocity_body: np.ndarray
    energy_j: float
    torque_sq_mean: float
    action: np.ndarray
    previous_action: np.ndarray
    foot_contact: np.ndarray
    foot_velocity_xy: np.ndarray
    command_m_s: float
    terrain_height_m: float
    command: np.ndarray | None = None
    """The planar command (vx m/s, vy m/s, ω_z rad/s) in effect; None: (command_m_s, 0, 0)."""
    trunk_contact: bool = False
    foot_normal_force: np.ndarray | None = None
    """Per foot, its contact normal force (N) and that force's horizontal part (N)
    (:class:`env.robot.RobotState`); None: no contact read."""
    foot_normal_force_xy: np.ndarray | None = None
    swing_clearance_deficit_m: np.ndarray | None = None
    """Per foot, how far (m) its sole is below the highest ground on its way ahead plus
    ``clearance_margin_m`` while it swings (:func:`env.swing.swing_clearance_deficit`); filled
    only when a task weighs ``foot_clearance``."""
    foot_edge_distance_m: np.ndarray | None = None
    """Per foot, its distance along x (m) to the nearest edge of the course
    (:meth:`env.terrain.TerrainInstance.edges_x`); filled only when a task weighs ``foot_edge``."""
    lowest_foot_z_m: float = 0.0
    rear_foot_x_m: float = 0.0
    """The rear-most foot's world x (m); filled only with ``success_rule: rear_foot``."""
    """The lowest foot's world z (m); filled only when the task sets ``fall_foot_depth_m``."""
    ground_top_m: float = 0.0
    """The highest ground (m) at the level pitch's probes (±0.3 m along the heading through the
    trunk) on a tile world; 0 on a course, the level of its platforms: a trunk more than
    :data:`FALL_BELOW_GROUND_M` below it is down a gap or off a stone, while one in an inverted
    pyramid's pit, with the ground below it, stands."""
    terrain_pitch_rad: float = 0.0
    """The trunk pitch (rad, PyBullet's convention: nose up is negative) of a robot standing
    level on the ground under it, from the terrain's mean slope along the heading."""
    terrain_section: str | None = None
    """The kind of terrain under the trunk (:meth:`env.terrain.TerrainInstance.section_at`: a
    mixed course's section, or the one ahead on a join; a single terrain's name; None on flat);
    filled only when the task sets ``overspeed_free_terrains``."""
    fell: bool = False
    """This step ended in a fall (:meth:`Task.fallen`); set by the task before the reward."""


def reward_forward_progress(s: StepInfo, c: TaskConfig) -> float:
    """Forward base displacement over the step, as a speed (m/s)."""
    return float((s.base_position[0] - s.previous_base_position[0]) / s.dt)


def reward_progress_clipped(s: StepInfo, c: TaskConfig) -> float:
    """Forward speed over the step (m/s), clipped at ``progress_clip_m_s``: rushing earns nothing."""
    return min(reward_forward_progress(s, c), c.progress_clip_m_s)


def penalty_overspeed(s: StepInfo, c: TaskConfig) -> float:
    """(v − ``progress_clip_m_s``)² for a forward speed over the step above the clip (m²/s²),
    0 below it: ``progress_clipped`` pays nothing for rushing, this makes it cost (a trot that
    runs down a flight of stairs at 1.8 m/s rolls over at its foot)."""
    if s.terrain_section in c.overspeed_free_terrains:
        return 0.0
    excess = max(reward_forward_progress(s, c) - c.progress_clip_m_s, 0.0)
    return -excess * excess


def reward_progress_tracking(s: StepInfo, c: TaskConfig) -> float:
    """exp(−(v − v_target)²/σ) on the forward speed over the step (v_target =
    ``progress_target_m_s``, σ = ``tracking_sigma_m2_s2``): like ``progress_clipped`` it rewards
    moving along the course, and unlike it, rushing past the target speed costs."""
    err = reward_forward_progress(s, c) - c.progress_target_m_s
    return float(np.exp(-err * err / c.tracking_sigma_m2_s2))


def reward_velocity_tracking(s: StepInfo, c: TaskConfig) -> float:
    """exp(−‖v − v_cmd‖²/σ) on the planar body velocity, command along body x (σ =
    ``tracking_sigma_m2_s2``)."""
    err = (s.base_velocity_body[0] - s.command_m_s) ** 2 + s.base_velocity_body[1] ** 2
    return float(np.exp(-err / c.tracking_sigma_m2_s2))


def _planar_command(s: StepInfo) -> np.ndarray:
    return np.array([s.command_m_s, 0.0, 0.0]) if s.command is None else np.asarray(s.command, dtype=float)


def reward_lin_vel_tracking(s: StepInfo, c: TaskConfig) -> float:
    """exp(−‖v_xy − c_xy‖²/σ) on the body-frame planar velocity against the planar command
    (σ = ``tracking_sigma_m2_s2``; legged_gym's ``tracking_lin_vel``)."""
    cmd = _planar_command(s)
    err = (s.base_velocity_body[0] - cmd[0]) ** 2 + (s.base_velocity_body[1] - cmd[1]) ** 2
    return float(np.exp(-err / c.tracking_sigma_m2_s2))


def reward_yaw_tracking(s: StepInfo, c: TaskConfig) -> float:
    """exp(−(ω_z − c_ω)²/σ_ω) on the body-frame yaw rate (σ_ω = ``tracking_yaw_sigma_rad2_s2``;
    legged_gym's ``tracking_ang_vel``)."""
    err = s.base_angular_velocity_body[2] - _planar_command(s)[2]
    return float(np.exp(-err * err / c.tracking_yaw_sigma_rad2_s2))


def reward_alive(s: StepInfo, c: TaskConfig) -> float:
    return 1.0


def penalty_energy(s: StepInfo, c: TaskConfig) -> float:
    """Σ|τ·q̇| over the control step (J)."""
    return -float(s.energy_j)


def penalty_torque(s: StepInfo, c: TaskConfig) -> float:
    """Mean Σ τ² over the step's substeps (N²·m²)."""
    return -float(s.torque_sq_mean)


def penalty_action_rate(s: StepInfo, c: TaskConfig) -> float:
    """Σ|a_t − a_{t−1}|."""
    return -float(np.sum(np.abs(s.action - s.previous_action)))


def penalty_orientation(s: StepInfo, c: TaskConfig) -> float:
    """roll² + pitch² (rad²)."""
    return -float(s.base_rpy[0] ** 2 + s.base_rpy[1] ** 2)


def penalty_terrain_orientation(s: StepInfo, c: TaskConfig) -> float:
    """roll² + (pitch − the ground's pitch along the heading)² (rad²): a trunk level with a slope
    or a flight of stairs it climbs is not tilted, as ``orientation`` counts it."""
    return -float(s.base_rpy[0] ** 2 + (s.base_rpy[1] - s.terrain_pitch_rad) ** 2)


def penalty_yaw_rate(s: StepInfo, c: TaskConfig) -> float:
    """Yaw rate² (rad²/s²) in the body frame."""
    return -float(s.base_angular_velocity_body[2] ** 2)


def penalty_heading(s: StepInfo, c: TaskConfig) -> float:
    """yaw² (rad², wrapped to ±π): the courses run along +x, and a gap or a step taken at an angle is harder."""
    yaw = (s.base_rpy[2] + np.pi) % (2 * np.pi) - np.pi
    return -float(yaw * yaw)


def penalty_lateral_velocity(s: StepInfo, c: TaskConfig) -> float:
    """Sideways body velocity² (m²/s²)."""
    return -float(s.base_velocity_body[1] ** 2)


def penalty_height(s: StepInfo, c: TaskConfig) -> float:
    """(z_body − z_terrain − z_target)² (m²), the terrain height under the trunk."""
    return -float((s.base_position[2] - s.terrain_height_m - c.base_height_target_m) ** 2)


def penalty_foot_slip(s: StepInfo, c: TaskConfig) -> float:
    """Σ‖v_foot,xy‖ over feet in contact (m/s)."""
    return -float(np.sum(np.linalg.norm(s.foot_velocity_xy, axis=1) * s.foot_contact))


def penalty_foot_edge(s: StepInfo, c: TaskConfig) -> float:
    """Feet in contact closer than ``edge_margin_m`` along x to a gap rim or a step's nosing
    (count): footholds half on nothing, the first thing to go wrong over gaps and stairs."""
    if s.foot_edge_distance_m is None:
        return 0.0
    return -float(np.count_nonzero(s.foot_contact & (s.foot_edge_distance_m < c.edge_margin_m)))


def penalty_foot_stumble(s: StepInfo, c: TaskConfig) -> float:
    """Feet pushing more sideways than down (count): a contact of at least
    ``stumble_min_force_n`` whose normal force leans more than ``stumble_normal_tilt_rad`` from
    vertical, a toe against a riser or a box's side (legged_gym's ``feet_stumble``). A swing
    that clears the edge costs nothing; level ground and ramps up to that tilt cost nothing."""
    if s.foot_normal_force is None:
        return 0.0
    leaning = s.foot_normal_force_xy > np.sin(c.stumble_normal_tilt_rad) * s.foot_normal_force
    return -float(np.count_nonzero(leaning & (s.foot_normal_force >= c.stumble_min_force_n)))


def penalty_foot_clearance(s: StepInfo, c: TaskConfig) -> float:
    """Σ over the swinging feet of how far (m) each sole is below the highest ground within
    ``clearance_lookahead_m`` ahead of it along the commanded travel, plus ``clearance_margin_m``:
    a riser ahead costs from the moment the foot lifts off below its top, while a higher swing
    still can help, rather than only once the toe hits it (``foot_stumble``). It reads the true
    ground, for the reward only."""
    if s.swing_clearance_deficit_m is None:
        return 0.0
    return -float(np.sum(s.swing_clearance_deficit_m))


def penalty_termination(s: StepInfo, c: TaskConfig) -> float:
    """−1 on the step that ends in a fall, 0 otherwise (legged_gym's ``termination``): with
    γ = 0.99 at 100 Hz a fall otherwise costs only the ~1 s of reward the discount still sees."""
    return -1.0 if s.fell else 0.0


REWARD_TERMS = {
    "forward_progress": reward_forward_progress,
    "progress_clipped": reward_progress_clipped,
    "progress_tracking": reward_progress_tracking,
    "overspeed": penalty_overspeed,
    "velocity_tracking": reward_velocity_tracking,
    "lin_vel_tracking": reward_lin_vel_tracking,
    "yaw_tracking": reward_yaw_tracking,
    "alive": reward_alive,
    "energy": penalty_energy,
    "torque": penalty_torque,
    "action_rate": penalty_action_rate,
    "orientation": penalty_orientation,
    "terrain_orientation": penalty_terrain_orientation,
    "yaw_rate": penalty_yaw_rate,
    "heading": penalty_heading,
    "lateral_velocity": penalty_lateral_velocity,
    "height": penalty_height,
    "foot_slip": penalty_foot_slip,
    "foot_edge": penalty_foot_edge,
    "foot_stumble": penalty_foot_stumble,
    "foot_clearance": penalty_foot_clearance,
    "termination": penalty_termination,
}

DEFAULT_WEIGHTS = {
    "forward": {"forward_progress": 1.0, "energy": 0.008, "orientation": 0.5, "yaw_rate": 0.05, "lateral_velocity": 0.5},
    "velocity": {
        "velocity_tracking": 1.0, "alive": 0.1, "energy": 0.002, "torque": 1e-5, "action_rate": 0.01,
        "orientation": 0.5, "yaw_rate": 0.1, "height": 2.0, "foot_slip": 0.02,
    },
    "traverse": {"forward_progress": 1.0, "alive": 0.05, "energy": 0.004, "orientation": 0.5, "yaw_rate": 0.05,
                 "lateral_velocity": 0.5},
    "velocity_planar": {
        "lin_vel_tracking": 1.0, "yaw_tracking": 0.5, "alive": 0.1, "energy": 0.002, "torque": 1e-5,
        "action_rate": 0.01, "orientation": 0.5, "height": 2.0, "foot_slip": 0.02,
    },
}
"""Default weights per task; ``velocity_planar``: the velocity task with a planar command."""

PLANAR_FIELDS = ("command_vx_m_s", "command_vy_m_s", "command_yaw_rad_s")
PLANAR_OPTIONS = ("zero_command_share", "single_axis_share", "edge_share", "walk_turn_share", "command_resample_s",
                  "tracking_yaw_sigma_rad2_s2", "command_yaw_limit_rad_s", "command_heading_rad", "heading_gain_per_s")
"""Options only the planar command reads: given to a task without one, they are refused."""
SUCCESS_RULES = ("trunk", "rear_foot")


@dataclass(frozen=True)
class TaskConfig:
    """Which task, its reward weights, its commanded speed, and when an episode is over.

    weights: term name -> weight (default: :data:`DEFAULT_WEIGHTS` of the task).
    command_m_s: commanded forward speed (m/s) for ``velocity``; a (low, high) range is
        sampled per episode.
    command_ramp_s: velocity task: over the first this many seconds the observed and
        rewarded command rises linearly from ``command_ramp_start_m_s`` (or the episode's
        command, if lower) to the episode's command, so a policy starts from standing
        at a moderate speed (0: the full command from the first step).
    command_ramp_start_m_s: where that ramp starts (m/s).
    command_limit_m_s: the largest |command| (m/s) the env accepts; also the command's
        observation bound.
    tracking_sigma_m2_s2: kernel width σ of the velocity-tracking term (m²/s²).
    base_height_target_m: desired trunk height above the terrain (m).
    fall_height_m: terminate when the trunk is closer than this to the terrain (m).
    fall_tilt_rad: terminate when |roll| or |pitch| exceeds this (rad).
    fall_foot_depth_m: also a fall when a foot is this far below z = 0, the level of the
        courses' lowest platforms (m; only a gap's pit is lower): a robot wedged in a gap
        with its legs in it and its trunk on the rim. None (default): not tested.
    success_bonus: reward added once when the traverse task succeeds.
    finish_margin_m: on non-flat terrain an episode succeeds when the trunk origin is this
        far past the finish platform's start (m; 0.2 m puts the hind feet across too)
        without a fall; the traverse task then ends the episode.
    success_rule: ``trunk`` (the trunk ``finish_margin_m`` past the finish platform's start) or
        ``rear_foot`` (the rear-most foot ``rear_foot_margin_m`` past it, then ``finish_hold_s``
        on the platform without a fall); the traverse task ends the episode when it is met.
    rear_foot_margin_m: the ``rear_foot`` rule's margin past the last obstacle (m).
    finish_hold_s: the ``rear_foot`` rule's time on the finish platform without a fall (s).
    progress_clip_m_s: the ``progress_clipped`` term's ceiling on the forward speed (m/s).
    progress_target_m_s: the forward speed (m/s) the ``progress_tracking`` term peaks at.
    overspeed_free_terrains: the kinds of terrain (``gaps``, ``stairs``, ``slopes``, ``random``)
        over which the ``overspeed`` term costs nothing: the trunk's section of a mixed course
        (the next one while on a join, so the run-up counts) or the single terrain. At the
        terrain trot's fixed cadence a foot lands 0.12-0.24 m after its last footfall at ~1 m/s;
        a 30 cm gap needs a 0.34 m step, a ~2 m/s run, which the penalty makes a loss.
        Empty (default): the term applies everywhere.
    edge_margin_m: the ``foot_edge`` term counts feet in contact this close (m, along x) to an edge.
    stumble_normal_tilt_rad / stumble_min_force_n: the ``foot_stumble`` term counts feet whose
        contact normal force (at least this many N) leans more than this from vertical (rad; the
        default 45°: steeper than any ramp of the grid or the courses).
    clearance_margin_m / clearance_lookahead_m: the ``foot_clearance`` term wants a swinging
        foot's sole this far (m) above the highest ground from under it to this far (m) ahead of
        it along the commanded travel (the trunk's heading without a command). A foot swings
        while its oscillator is in its swing half (CPG mode) or, without oscillators, while it
        has no contact.
    command_vx_m_s / command_vy_m_s / command_yaw_rad_s: velocity task: a planar command
        (forward m/s, sideways m/s + = left, yaw rate rad/s + = left), each a number or a
        (low, high) range sampled per episode; setting any of them turns the planar command
        on (the unset ones are 0), the observation carries all three and ``command_m_s`` is
        unused. None (default): the forward-speed command of ``command_m_s``.
    zero_command_share: planar command: the share of samples that command standing still.
    single_axis_share: planar command: the share of samples (of those not standing still) that
        command one axis alone, drawn uniformly among the axes with a range, the others 0: walking
        straight back, side-stepping and turning on the spot are corners of the command box that
        independent uniform draws almost never reach (under 1 % of draws near each).
    edge_share: planar command: the share of the remaining samples (neither standing still nor
        one axis alone) with every axis drawn from the outer quarter of its range, at either end
        at random: the box's corners, where the axes' speeds add up (backing up diagonally at
        0.7 m/s), which uniform draws reach about once in a hundred.
    walk_turn_share: planar command: the share of the remaining samples (neither standing still
        nor one axis alone) with no sideways part (vy = 0): walking while turning, a remote's
        usual drive, is a plane of the command box that uniform draws never land on.
    command_resample_s: planar command: draw a new command every this many seconds within
        an episode (None: one per episode).
    tracking_yaw_sigma_rad2_s2: kernel width σ_ω of the ``yaw_tracking`` term (rad²/s²).
    command_yaw_limit_rad_s: the largest |ω_z| command (rad/s); its observation bound.
    command_heading_rad: planar command, heading mode (legged_gym's): with every command drawn, a
        target heading (world yaw, rad, a number or a (low, high) range) is drawn too, and the yaw
        rate the command holds at every step is ``heading_gain_per_s`` × the heading error (wrapped
        to ±π), clipped to the largest |ω_z| of ``command_yaw_rad_s``'s range (±1 rad/s without
        one). A fixed ``command_yaw_rad_s`` (a number) overrides it. None: off.
    heading_gain_per_s: the heading mode's gain (1/s).
    """

    name: str = "forward"
    weights: dict | None = None
    command_m_s: float | tuple[float, float] = 1.0
    command_ramp_s: float = 0.0
    command_ramp_start_m_s: float = 0.5
    command_limit_m_s: float = 5.0
    tracking_sigma_m2_s2: float = 0.25
    base_height_target_m: float = 0.28
    fall_height_m: float = 0.12
    fall_tilt_rad: float = 0.8
    fall_foot_depth_m: float | None = None
    success_bonus: float = 10.0
    finish_margin_m: float = 0.2
    success_rule: str = "trunk"
    rear_foot_margin_m: float = 0.05
    finish_hold_s: float = 0.5
    progress_clip_m_s: float = 1.5
    progress_target_m_s: float = 0.8
    overspeed_free_terrains: tuple = ()
    edge_margin_m: float = 0.04
    stumble_normal_tilt_rad: float = 0.7853981633974483
    stumble_min_force_n: float = 1.0
    clearance_margin_m: float = 0.03
    clearance_lookahead_m: float = 0.1
    extra_weights: dict = field(default_factory=dict)
    command_vx_m_s: float | tuple[float, float] | None = None
    command_vy_m_s: float | tuple[float, float] | None = None
    command_yaw_rad_s: float | tuple[float, float] | None = None
    zero_command_share: float = 0.0
    single_axis_share: float = 0.0
    edge_share: float = 0.0
    walk_turn_share: float = 0.0
    command_resample_s: float | None = None
    tracking_yaw_sigma_rad2_s2: float = 0.25
    command_yaw_limit_rad_s: float = 3.0
    command_heading_rad: float | tuple[float, float] | None = None
    heading_gain_per_s: float = 0.5

    def __post_init__(self) -> None:
        if self.name not in TASK_NAMES:
            raise ValueError(f"unknown task {self.name!r}; known tasks: {', '.join(TASK_NAMES)}")
        self._check_planar()
        unknown = set(self.resolved_weights()) - set(REWARD_TERMS)
        if unknown:
            raise ValueError(f"unknown reward terms {sorted(unknown)}; known: {', '.join(REWARD_TERMS)}")
        for name, w in self.resolved_weights().items():
            if not np.isfinite(w):
                raise ValueError(f"reward weight {name} must be finite, got {w}")
        lo, hi = self.command_range()
        if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
            raise ValueError(f"command_m_s must be a number or (low, high), got {self.command_m_s}")
        if not (np.isfinite(self.command_ramp_s) and self.command_ramp_s >= 0
                and np.isfinite(self.command_ramp_start_m_s)):
            raise ValueError(f"command_ramp_s must be finite and >= 0 and command_ramp_start_m_s finite, got "
                             f"{self.command_ramp_s}, {self.command_ramp_start_m_s}")
        if not (0 < self.fall_tilt_rad < np.pi and self.fall_height_m > 0):
            raise ValueError("fall_tilt_rad must be in (0, π) and fall_height_m positive")
        if self.fall_foot_depth_m is not None and not (np.isfinite(self.fall_foot_depth_m)
                                                       and self.fall_foot_depth_m > 0):
            raise ValueError(f"fall_foot_depth_m must be positive and finite (or None), got {self.fall_foot_depth_m}")
        if not (self.tracking_sigma_m2_s2 > 0 and self.command_limit_m_s > 0
                and max(abs(lo), abs(hi)) <= self.command_limit_m_s):
            raise ValueError(f"tracking_sigma_m2_s2 and command_limit_m_s must be positive and the command range "
                             f"within ±command_limit_m_s, got {self.tracking_sigma_m2_s2}, {self.command_limit_m_s}")
        object.__setattr__(self, "overspeed_free_terrains", tuple(self.overspeed_free_terrains))
        unknown = [k for k in self.overspeed_free_terrains if k not in SECTION_NAMES]
        if unknown:
            raise ValueError(f"overspeed_free_terrains: unknown terrain kinds {unknown}; known: "
                             f"{', '.join(SECTION_NAMES)}")
        if not (np.isfinite(self.edge_margin_m) and self.edge_margin_m > 0):
            raise ValueError(f"edge_margin_m must be positive and finite, got {self.edge_margin_m}")
        if not (0 < self.stumble_normal_tilt_rad < np.pi / 2 and np.isfinite(self.stumble_min_force_n)
                and self.stumble_min_force_n >= 0):
            raise ValueError(f"stumble_normal_tilt_rad must lie in (0, π/2) and stumble_min_force_n be >= 0, got "
                             f"{self.stumble_normal_tilt_rad}, {self.stumble_min_force_n}")
        if not (np.isfinite(self.clearance_margin_m) and 0 <= self.clearance_margin_m <= 0.2
                and np.isfinite(self.clearance_lookahead_m) and 0 <= self.clearance_lookahead_m <= 1.0):
            raise ValueError(f"clearance_margin_m must lie in [0, 0.2] m and clearance_lookahead_m in [0, 1] m, got "
                             f"{self.clearance_margin_m}, {self.clearance_lookahead_m}")
        if not (np.isfinite(self.progress_target_m_s) and abs(self.progress_target_m_s) <= self.command_limit_m_s):
            raise ValueError(f"progress_target_m_s must be finite and within ±command_limit_m_s, got "
                             f"{self.progress_target_m_s}")
        if self.success_rule not in SUCCESS_RULES:
            raise ValueError(f"success_rule must be one of {', '.join(SUCCESS_RULES)}, got {self.success_rule!r}")
        if not (np.isfinite(self.rear_foot_margin_m) and self.rear_foot_margin_m >= 0
                and np.isfinite(self.finish_hold_s) and self.finish_hold_s >= 0):
            raise ValueError(f"rear_foot_margin_m and finish_hold_s must be >= 0, got {self.rear_foot_margin_m}, "
                             f"{self.finish_hold_s}")
        if not (np.isfinite(self.finish_margin_m) and self.finish_margin_m >= 0 and self.progress_clip_m_s > 0):
            raise ValueError(f"finish_margin_m must be finite and >= 0 and progress_clip_m_s positive, got "
                             f"{self.finish_margin_m}, {self.progress_clip_m_s}")

    @property
    def planar(self) -> bool:
        """True when the velocity task tracks a planar command (vx, vy, ω_z)."""
        return any(getattr(self, name) is not None for name in PLANAR_FIELDS)

    @property
    def heading_mode(self) -> bool:
        """The yaw rate follows a drawn heading (``command_heading_rad``), unless a fixed yaw rate is given."""
        return self.command_heading_rad is not None and not isinstance(self.command_yaw_rad_s, (int, float))

    def heading_yaw_rate(self, target_rad: float, yaw_rad: float) -> float:
        """The heading mode's yaw-rate command (rad/s) for a target heading and the trunk's yaw."""
        error = float(np.angle(np.exp(1j * (target_rad - yaw_rad))))
        limit = float(np.abs(self.planar_ranges()[2]).max()) if self.command_yaw_rad_s is not None else 1.0
        return float(np.clip(self.heading_gain_per_s * error, -limit, limit))

    def sample_heading(self, rng: np.random.Generator) -> float:
        """A target heading (rad) from ``command_heading_rad``."""
        value = self.command_heading_rad
        if isinstance(value, (tuple, list)):
            return float(rng.uniform(float(value[0]), float(value[1])))
        return float(value)

    def planar_ranges(self) -> np.ndarray:
        """(3, 2): low and high of vx (m/s), vy (m/s) and ω_z (rad/s); an unset axis is (0, 0)."""
        rows = []
        for name in PLANAR_FIELDS:
            value = getattr(self, name)
            if value is None:
                value = 0.0
            rows.append((float(value[0]), float(value[1])) if isinstance(value, (tuple, list)) else
                        (float(value), float(value)))
        return np.array(rows)

    def planar_limits(self) -> np.ndarray:
        """The observation bounds (3,) of the planar command."""
        return np.array([self.command_limit_m_s, self.command_limit_m_s, self.command_yaw_limit_rad_s])

    def sample_planar(self, rng: np.random.Generator) -> np.ndarray:
        """One planar command. An axis given as a number is exactly that number in every sample;
        the shares act on the axes given as ranges only: all of them zero with probability
        ``zero_command_share``, one alone with probability ``single_axis_share`` of the rest (the
        other ranged axes 0), else uniform per axis (or in the outer quarter of each with
        probability ``edge_share``; then vy = 0, if vy is a range, with probability
        ``walk_turn_share``)."""
        ranges = self.planar_ranges()
        ranged = ranges[:, 1] > ranges[:, 0]
        fixed = np.where(ranged, 0.0, ranges[:, 0])
        if self.zero_command_share > 0 and rng.uniform() < self.zero_command_share:
            return fixed
        command = rng.uniform(ranges[:, 0], ranges[:, 1])
        if self.single_axis_share > 0 and rng.uniform() < self.single_axis_share:
            axes = np.flatnonzero(ranged)
            if axes.size:
                keep = rng.choice(axes)
                return np.where(np.arange(3) == keep, command, fixed)
        if self.edge_share > 0 and rng.uniform() < self.edge_share:
            outer = rng.uniform(0.75, 1.0, size=3)
            fraction = np.where(rng.uniform(size=3) < 0.5, 1 - outer, outer)
            command = ranges[:, 0] + fraction * np.ptp(ranges, axis=1)
        if self.walk_turn_share > 0 and rng.uniform() < self.walk_turn_share and ranged[1]:
            command[1] = 0.0
        return np.where(ranged, command, fixed)

    def _check_planar(self) -> None:
        if not self.planar:
            defaults = {f.name: f.default for f in fields(self) if f.name in PLANAR_OPTIONS}
            set_here = sorted(name for name, default in defaults.items() if getattr(self, name) != default)
            if set_here:
                raise ValueError(f"task options {set_here} are for the planar command, which this task has not "
                                 f"(set one of {', '.join(PLANAR_FIELDS)} in the velocity task)")
            return
        if self.name != "velocity":
            raise ValueError(f"the planar command ({', '.join(PLANAR_FIELDS)}) needs the velocity task, "
                             f"not {self.name!r}")
        for name in PLANAR_FIELDS:
            value = getattr(self, name)
            if isinstance(value, (tuple, list)) and len(value) != 2:
                raise ValueError(f"{name} must be a number or (low, high), got {value}")
        ranges = self.planar_ranges()
        limits = self.planar_limits()
        if not (np.all(np.isfinite(ranges)) and np.all(ranges[:, 0] <= ranges[:, 1])
                and np.all(np.abs(ranges).max(axis=1) <= limits) and self.command_yaw_limit_rad_s > 0):
            raise ValueError(f"{', '.join(PLANAR_FIELDS)} must be numbers or (low, high) ranges within "
                             f"±command_limit_m_s and ±command_yaw_limit_rad_s, got {ranges.tolist()}")
        if not (np.isfinite(self.zero_command_share) and 0 <= self.zero_command_share <= 1):
            raise ValueError(f"zero_command_share must lie in [0, 1], got {self.zero_command_share}")
        if not (np.isfinite(self.single_axis_share) and 0 <= self.single_axis_share <= 1):
            raise ValueError(f"single_axis_share must lie in [0, 1], got {self.single_axis_share}")
        if not (np.isfinite(self.edge_share) and 0 <= self.edge_share <= 1):
            raise ValueError(f"edge_share must lie in [0, 1], got {self.edge_share}")
        if not (np.isfinite(self.walk_turn_share) and 0 <= self.walk_turn_share <= 1):
            raise ValueError(f"walk_turn_share must lie in [0, 1], got {self.walk_turn_share}")
        heading = self.command_heading_rad
        if heading is not None:
            values = list(heading) if isinstance(heading, (tuple, list)) else [heading]
            if len(values) not in (1, 2) or not all(isinstance(v, (int, float)) and np.isfinite(v) for v in values) \
                    or (len(values) == 2 and values[0] > values[1]):
                raise ValueError(f"command_heading_rad must be a heading (rad) or a (low, high) range, got {heading!r}")
        if not (np.isfinite(self.heading_gain_per_s) and self.heading_gain_per_s > 0):
            raise ValueError(f"heading_gain_per_s must be positive, got {self.heading_gain_per_s}")
        if self.command_resample_s is not None and not (np.isfinite(self.command_resample_s)
                                                         and self.command_resample_s > 0):
            raise ValueError(f"command_resample_s must be positive (or None), got {self.command_resample_s}")
        if not (np.isfinite(self.tracking_yaw_sigma_rad2_s2) and self.tracking_yaw_sigma_rad2_s2 > 0):
            raise ValueError(f"tracking_yaw_sigma_rad2_s2 must be positive, got {self.tracking_yaw_sigma_rad2_s2}")

    def planar_at(self, command: np.ndarray, t_s: float) -> np.ndarray:
        """The planar command in effect t_s seconds after it was drawn: the forward part
        ramps as :meth:`command_at`; sideways and yaw apply at once."""
        out = np.array(command, dtype=float)
        out[0] = self.command_at(float(out[0]), t_s)
        return out

    def resolved_weights(self) -> dict:
        default = DEFAULT_WEIGHTS["velocity_planar" if self.planar else self.name]
        weights = dict(default if self.weights is None else self.weights)
        weights.update(self.extra_weights)
        return weights

    def command_at(self, command_m_s: float, t_s: float) -> float:
        """The command in effect t_s seconds into an episode whose command is command_m_s."""
        if self.command_ramp_s <= 0 or t_s >= self.command_ramp_s:
            return command_m_s
        start = min(self.command_ramp_start_m_s, command_m_s)
        return start + (command_m_s - start) * t_s / self.command_ramp_s

    def command_range(self) -> tuple[float, float]:
        c = self.command_m_s
        if isinstance(c, (tuple, list)):
            return float(c[0]), float(c[1])
        return float(c), float(c)


def compute_reward(weights: dict, s: StepInfo, config: TaskConfig) -> tuple[float, dict]:
    """Weighted sum of the named terms, and each term's raw value."""
    terms = {name: REWARD_TERMS[name](s, config) for name in weights}
    return float(sum(weights[name] * value for name, value in terms.items())), terms


@dataclass(frozen=True)
class StepOutcome:
    """What the task makes of one control step (``fall_causes``: the fall test's conditions that
    hold, :meth:`Task.fall_causes`)."""

    reward: float
    terms: dict
    fell: bool
    reached_finish: bool
    success: bool
    terminated: bool
    fall_causes: tuple = ()


class Task:
    """One task's reward, termination and success over the episodes of an env."""

    def __init__(self, config: TaskConfig):
        self.config = config
        self.weights = config.resolved_weights()
        self._finish_x = None
        self._reached = self._fell = False
        self._elapsed_s, self._crossed_at_s = 0.0, None

    def reset(self, finish_x: float | None) -> None:
        """A new episode on a course whose finish platform starts at ``finish_x`` (None: flat, no finish)."""
        margin = self.config.rear_foot_margin_m if self.rear_foot else self.config.finish_margin_m
        self._finish_x = None if finish_x is None else finish_x + margin
        self._reached = self._fell = False
        self._elapsed_s, self._crossed_at_s = 0.0, None

    @property
    def rear_foot(self) -> bool:
        """The strict ``rear_foot`` success rule is in force."""
        return self.config.success_rule == "rear_foot"

    def _reached_now(self, s: StepInfo, fell: bool) -> bool:
        """Whether the finish counts as reached at this step (before the fall of this step is kept)."""
        if self._finish_x is None or fell:
            return False
        if not self.rear_foot:
            return s.base_position[0] >= self._finish_x
        if self._crossed_at_s is None and s.rear_foot_x_m >= self._finish_x:
            self._crossed_at_s = self._elapsed_s
        return self._crossed_at_s is not None and self._elapsed_s - self._crossed_at_s >= self.config.finish_hold_s - 1e-9

    def fallen(self, s: StepInfo) -> bool:
        """The one fall test: any of :meth:`fall_causes`."""
        return bool(self.fall_causes(s))

    def fall_causes(self, s: StepInfo) -> tuple[str, ...]:
        """Which conditions of the fall test hold (:data:`FALL_CAUSES`, in that order; empty when
        standing): trunk too close to the terrain under it (``low``) or more than
        :data:`FALL_BELOW_GROUND_M` below the highest ground beside it (``below_ground``), tilted
        beyond ``fall_tilt_rad`` in roll (``roll``) or in pitch against the ground's mean slope, a
        ramp or a flight of stairs (``pitch``), touching anything (``trunk_contact``), or
        (``fall_foot_depth_m``) with a foot down a gap (``foot_in_gap``)."""
        c = self.config
        roll, pitch = s.base_rpy[0], s.base_rpy[1]
        held = (
            s.base_position[2] - s.terrain_height_m < c.fall_height_m,
            s.base_position[2] < s.ground_top_m - FALL_BELOW_GROUND_M,
            abs(roll) > c.fall_tilt_rad,
            abs(pitch - s.terrain_pitch_rad) > c.fall_tilt_rad,
            bool(s.trunk_contact),
            c.fall_foot_depth_m is not None and s.lowest_foot_z_m < -c.fall_foot_depth_m,
        )
        return tuple(name for name, h in zip(FALL_CAUSES, held) if h)

    def step(self, s: StepInfo) -> StepOutcome:
        causes = self.fall_causes(s)
        fell = bool(causes)
        s.fell = fell
        reward, terms = compute_reward(self.weights, s, self.config)
        self._fell = self._fell or fell
        self._elapsed_s += s.dt
        reached = self._reached_now(s, fell)
        first_arrival = reached and not self._reached
        self._reached = self._reached or reached
        traverse = self.config.name == "traverse"
        if first_arrival and traverse:
            reward += self.config.success_bonus
        return StepOutcome(reward, terms, fell, self._reached, self.success, fell or (reached and traverse), causes)

    @property
    def success(self) -> bool:
        """See the module docstring: reached the finish without a fall (flat: no fall)."""
        return not self._fell if self._finish_x is None else self._reached and not self._fell
