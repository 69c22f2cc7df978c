"""Tasks: reward terms as small named functions, combined by weights, plus success and termination.

Each term takes a :class:`StepInfo` and returns a float; a task's reward is
Σ weight_k · term_k, and every term's raw value is reported in
``info["reward_terms"]`` (weights in ``info["reward_weights"]``).

- ``forward``: the course's forward locomotion: forward progress minus energy.
- ``velocity``: track a commanded forward speed, seed note 001:
  exp(−‖v − v_cmd‖²/σ) + alive − energy − torque − action-rate − orientation − height − foot slip.
- ``traverse``: progress along the terrain course; success on reaching the finish platform.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

TASK_NAMES = ("forward", "velocity", "traverse")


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
    torque_sq_sum: float
    action: np.ndarray
    previous_action: np.ndarray
    foot_contact: np.ndarray
    foot_velocity_xy: np.ndarray
    command_m_s: float
    terrain_height_m: float
    base_height_target_m: float
    progress_clip_m_s: float = np.inf


def reward_forward_progress(s: StepInfo) -> float:
    """Forward base displacement over the step, as a speed (m/s)."""
    return float((s.base_position[0] - s.previous_base_position[0]) / s.dt)


def reward_progress_clipped(s: StepInfo) -> float:
    """Forward speed over the step (m/s), clipped at ``progress_clip_m_s``: rushing earns nothing."""
    return min(reward_forward_progress(s), s.progress_clip_m_s)


def reward_velocity_tracking(s: StepInfo, sigma: float = 0.25) -> float:
    """exp(−‖v − v_cmd‖²/σ) on the planar body velocity, command along body x (σ in m²/s²)."""
    err = (s.base_velocity_body[0] - s.command_m_s) ** 2 + s.base_velocity_body[1] ** 2
    return float(np.exp(-err / sigma))


def reward_alive(s: StepInfo) -> float:
    return 1.0


def penalty_energy(s: StepInfo) -> float:
    """Σ|τ·q̇| over the control step (J)."""
    return -float(s.energy_j)


def penalty_torque(s: StepInfo) -> float:
    """Mean Σ τ² over the step's substeps (N²·m²)."""
    return -float(s.torque_sq_sum)


def penalty_action_rate(s: StepInfo) -> float:
    """Σ|a_t − a_{t−1}|."""
    return -float(np.sum(np.abs(s.action - s.previous_action)))


def penalty_orientation(s: StepInfo) -> float:
    """roll² + pitch² (rad²)."""
    return -float(s.base_rpy[0] ** 2 + s.base_rpy[1] ** 2)


def penalty_yaw_rate(s: StepInfo) -> float:
    """Yaw rate² (rad²/s²) in the body frame."""
    return -float(s.base_angular_velocity_body[2] ** 2)


def penalty_lateral_velocity(s: StepInfo) -> float:
    """Sideways body velocity² (m²/s²)."""
    return -float(s.base_velocity_body[1] ** 2)


def penalty_height(s: StepInfo) -> float:
    """(z_body − z_terrain − z_target)² (m²)."""
    return -float((s.base_position[2] - s.terrain_height_m - s.base_height_target_m) ** 2)


def penalty_foot_slip(s: StepInfo) -> float:
    """Σ‖v_foot,xy‖ over feet in contact (m/s)."""
    return -float(np.sum(np.linalg.norm(s.foot_velocity_xy, axis=1) * s.foot_contact))


REWARD_TERMS = {
    "forward_progress": reward_forward_progress,
    "progress_clipped": reward_progress_clipped,
    "velocity_tracking": reward_velocity_tracking,
    "alive": reward_alive,
    "energy": penalty_energy,
    "torque": penalty_torque,
    "action_rate": penalty_action_rate,
    "orientation": penalty_orientation,
    "yaw_rate": penalty_yaw_rate,
    "lateral_velocity": penalty_lateral_velocity,
    "height": penalty_height,
    "foot_slip": penalty_foot_slip,
}

DEFAULT_WEIGHTS = {
    "forward": {"forward_progress": 1.0, "energy": 0.008, "orientation": 0.5, "yaw_rate": 0.05, "lateral_velocity": 0.5},
    "velocity": {
        "velocity_tracking": 1.0, "alive": 0.1, "energy": 0.002, "torque": 1e-5, "action_rate": 0.01,
        "orientation": 0.5, "yaw_rate": 0.1, "height": 2.0, "foot_slip": 0.02,
    },
    "traverse": {"forward_progress": 1.0, "alive": 0.05, "energy": 0.004, "orientation": 0.5, "yaw_rate": 0.05,
                 "lateral_velocity": 0.5},
}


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
    base_height_target_m: desired trunk height above the terrain (m).
    fall_height_m: terminate when the trunk is closer than this to the terrain (m).
    fall_tilt_rad: terminate when |roll| or |pitch| exceeds this (rad).
    success_bonus: reward added once when the traverse task succeeds.
    finish_margin_m: on non-flat terrain an episode succeeds when the trunk origin is this
        far past the finish platform's start (m; 0.2 m puts the hind feet across too)
        without a fall; the traverse task then ends the episode.
    progress_clip_m_s: the ``progress_clipped`` term's ceiling on the forward speed (m/s).
    """

    name: str = "forward"
    weights: dict | None = None
    command_m_s: float | tuple[float, float] = 1.0
    command_ramp_s: float = 0.0
    command_ramp_start_m_s: float = 0.5
    base_height_target_m: float = 0.28
    fall_height_m: float = 0.12
    fall_tilt_rad: float = 0.8
    success_bonus: float = 10.0
    finish_margin_m: float = 0.2
    progress_clip_m_s: float = 1.5
    extra_weights: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.name not in TASK_NAMES:
            raise ValueError(f"unknown task {self.name!r}; known tasks: {', '.join(TASK_NAMES)}")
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
        if not (np.isfinite(self.finish_margin_m) and self.finish_margin_m >= 0 and self.progress_clip_m_s > 0):
            raise ValueError(f"finish_margin_m must be finite and >= 0 and progress_clip_m_s positive, got "
                             f"{self.finish_margin_m}, {self.progress_clip_m_s}")

    def resolved_weights(self) -> dict:
        weights = dict(DEFAULT_WEIGHTS[self.name] if self.weights is None else self.weights)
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


def compute_reward(weights: dict, s: StepInfo) -> tuple[float, dict]:
    """Weighted sum of the named terms, and each term's raw value."""
    terms = {name: REWARD_TERMS[name](s) for name in weights}
    return float(sum(weights[name] * value for name, value in terms.items())), terms
