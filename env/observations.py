"""Observation presets, their real bounds, noise, and the heightmap grid.

``default`` (proprioceptive), in this order:
joint angles (12, rad), joint velocities (12, rad/s), base roll-pitch-yaw (3, rad),
base linear velocity in the body frame (3, m/s), base angular velocity in the body
frame (3, rad/s), foot contacts (4, 0/1), the previous action (n), then in CPG mode
the oscillator states r, θ, ṙ, θ̇ (16), and for the ``velocity`` task the commanded
forward speed (1, m/s).

``heightmap`` appends terrain heights relative to the trunk (m) on a grid in the
trunk's yaw-aligned frame: x from ``grid_x_m`` (ahead and behind), y from ``grid_y_m``,
measured with one batched PyBullet ray cast per control step.

``foot_heights_rings_m`` (an option of either preset) appends, per foot, the terrain heights
relative to that foot (m) under it and on rings of these radii around it, ``foot_heights_ring_points``
points each, the first straight ahead, in the trunk's yaw frame: the ground a foot is about
to step on, finer than the trunk's grid (the height samples around each foot of ANYmal's
perceptive policy, Miki et al., Science Robotics 2022). They come from the same source and
carry the same noise as the heightmap.

``landing_heights`` (CPG mode) appends, per foot, the heights of the same source relative to the
foot at where it is predicted to touch down next (``landing_edges``' point, in both ground axes on
a tile world) and on rings of ``landing_heights_rings_m`` around it: whether the next foothold is a
step up, a step down or a gap, read from the perceived terrain at a point the robot's own state
and CPG give (no edge or label of the true geometry).

``foot_edges`` (an option of either preset) appends, per foot, the distance along the
course (x, m) to the next edge ahead and from the last edge behind (a gap's rims, a
step's nosing; clipped to ``edge_range_m``): the exact version of what the heightmap
shows at its grid spacing, the input DeepTransition found most informative for gaps. It
comes from the terrain's definition, not from a sensor (simulation only).
``landing_edges`` (CPG mode) appends the same 8 distances for where each foot is predicted
to touch down next: its hip's world x, plus the trunk's forward velocity times the time
until the oscillator reaches touchdown (θ = π), plus the foot's x at touchdown in the leg
frame (d_step · scale · r + offsets, from the last action). Whether a foot will land in a
gap is then one input rather than something the policy must compose from θ, r and speed.

:func:`build_layout` declares this order once, as a table of named groups (size,
bounds, noise scale): it builds both the vector and the ``Box``, and
``env.unwrapped.observation_layout`` maps each group to its slice.

Values are clipped to the bounds after noise (the bounds are physical: joint limits
with margin, motor speed limits with margin); a test checks raw observations of
random rollouts stay inside them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from env import a1
from env.terrain.edges import edge_distances  # noqa: F401  (re-exported: the edge observations' distances)

OBSERVATION_PRESETS = ("default", "heightmap")
HEIGHTMAP_SOURCES = ("rays", "world")


@dataclass(frozen=True)
class ObservationConfig:
    """Which observation preset, its noise, and the heightmap grid.

    noise_std: standard deviation of Gaussian noise added to every entry, scaled per
        group by its typical magnitude (0 = off).
    grid_x_m / grid_y_m: heightmap sample coordinates (m) in the yaw-aligned trunk frame.
    heightmap_clip_m: heights relative to the trunk are clipped to ± this (m; a gap's pit is 1 m deep).
    foot_edges: append the per-foot distances to the course's edges ahead and behind.
    landing_edges: append those distances for the feet's predicted next touchdown points (CPG mode).
    edge_range_m: those distances are clipped to [0, this] (m; also the value with no edge).
    linear_velocity_limit_m_s / angular_velocity_limit_rad_s: bounds of the base velocities.
    heading_free: ``base_rpy`` reports a yaw of 0: a policy steered by a yaw-rate command has
        no use for the heading it happens to face, which also wraps at ±π as it turns.
    heightmap_source: ``rays``, the engine's own ray casts (PyBullet's, MuJoCo's), or ``world``,
        the world description's heights (:meth:`env.terrain.World.height_at`, the same surface
        within 5 mm away from edges, several times cheaper than MuJoCo's ray casts).
    heightmap_noise_m: standard deviation (m) of Gaussian noise on every heightmap sample at every
        step, from the env's seeded generator (a perceived heightmap, not the true one).
    foot_heights_rings_m / foot_heights_ring_points: the rings (radii, m; empty: off) of the
        height samples around each foot and the points on each ring (module docstring).
    landing_heights / landing_heights_rings_m: the height samples at each foot's predicted
        touchdown point and on these rings around it (``foot_heights_ring_points`` each; CPG mode).
    """

    preset: str = "default"
    noise_std: float = 0.0
    heightmap_clip_m: float = 3.0
    linear_velocity_limit_m_s: float = 10.0
    angular_velocity_limit_rad_s: float = 40.0
    grid_x_m: tuple[float, ...] = (-0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9)
    grid_y_m: tuple[float, ...] = (-0.2, -0.1, 0.0, 0.1, 0.2)
    foot_edges: bool = False
    landing_edges: bool = False
    edge_range_m: float = 1.0
    heading_free: bool = False
    heightmap_source: str = "rays"
    heightmap_noise_m: float = 0.0
    foot_heights_rings_m: tuple[float, ...] = ()
    foot_heights_ring_points: int = 8
    landing_heights: bool = False
    landing_heights_rings_m: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        for name in ("foot_heights_rings_m", "landing_heights_rings_m"):
            rings = tuple(float(r) for r in getattr(self, name))
            if not all(np.isfinite(r) and 0 < r <= 0.5 for r in rings):
                raise ValueError(f"{name} must be radii in (0, 0.5] m, got {getattr(self, name)}")
            object.__setattr__(self, name, rings)
        if self.landing_heights_rings_m and not self.landing_heights:
            raise ValueError("landing_heights_rings_m needs landing_heights: true")
        n = self.foot_heights_ring_points
        if not (isinstance(n, (int, np.integer)) and 1 <= n <= 32):
            raise ValueError(f"foot_heights_ring_points must be an integer in 1 … 32, got {n!r}")
        if not (np.isfinite(self.heightmap_noise_m) and self.heightmap_noise_m >= 0):
            raise ValueError(f"heightmap_noise_m must be >= 0 (m), got {self.heightmap_noise_m}")
        if self.heightmap_source not in HEIGHTMAP_SOURCES:
            raise ValueError(f"heightmap_source must be one of {', '.join(HEIGHTMAP_SOURCES)}, got "
                             f"{self.heightmap_source!r}")
        if self.preset not in OBSERVATION_PRESETS:
            raise ValueError(f"unknown observation preset {self.preset!r}; known: {', '.join(OBSERVATION_PRESETS)}")
        if not (np.isfinite(self.edge_range_m) and self.edge_range_m > 0):
            raise ValueError(f"edge_range_m must be positive, got {self.edge_range_m}")
        if not (np.isfinite(self.noise_std) and self.noise_std >= 0):
            raise ValueError(f"noise_std must be non-negative, got {self.noise_std}")

    def _pattern(self, rings: tuple[float, ...]) -> np.ndarray:
        """(P, 2) offsets (m, yaw frame): the centre, then each ring's points counter-clockwise from straight ahead."""
        angles = 2 * np.pi * np.arange(self.foot_heights_ring_points) / self.foot_heights_ring_points
        ring = np.stack([np.cos(angles), np.sin(angles)], axis=1)
        return np.concatenate([np.zeros((1, 2))] + [r * ring for r in rings])

    @property
    def foot_pattern(self) -> np.ndarray:
        """(P, 2) offsets (m, yaw frame) of the height samples around one foot: the foot's own
        point, then each ring's points counter-clockwise from straight ahead (empty when off)."""
        return self._pattern(self.foot_heights_rings_m) if self.foot_heights_rings_m else np.zeros((0, 2))

    @property
    def landing_pattern(self) -> np.ndarray:
        """(P, 2) offsets (m, yaw frame) of the height samples around one foot's predicted
        touchdown point (empty when ``landing_heights`` is off)."""
        return self._pattern(self.landing_heights_rings_m) if self.landing_heights else np.zeros((0, 2))

    @property
    def grid_points(self) -> np.ndarray:
        """(N, 2) heightmap sample points in the yaw-aligned trunk frame."""
        gx, gy = np.meshgrid(self.grid_x_m, self.grid_y_m, indexing="ij")
        return np.stack([gx.ravel(), gy.ravel()], axis=1)


@dataclass(frozen=True)
class ObservationGroup:
    """One named block of the observation vector: its bounds and noise scale per entry."""

    name: str
    low: np.ndarray
    high: np.ndarray
    noise_scale: float = 0.0

    @property
    def size(self) -> int:
        return len(self.low)


def _group(name: str, size: int, bound, noise: float = 0.0, low=None) -> ObservationGroup:
    high = np.broadcast_to(np.asarray(bound, dtype=float), (size,)).copy()
    low = -high if low is None else np.broadcast_to(np.asarray(low, dtype=float), (size,)).copy()
    return ObservationGroup(name, low, high, noise)


class ObservationLayout:
    """The ordered table of observation groups: it builds the vector and the bounds of its ``Box``.

    ``slices`` maps each group name to its ``slice`` in the observation, so no caller
    hard-codes a position.
    """

    def __init__(self, groups: list[ObservationGroup]):
        self.groups = tuple(groups)
        self.slices: dict[str, slice] = {}
        start = 0
        for g in self.groups:
            self.slices[g.name] = slice(start, start + g.size)
            start += g.size
        self.size = start
        self.low = np.concatenate([g.low for g in self.groups])
        self.high = np.concatenate([g.high for g in self.groups])
        self.noise_scale = np.concatenate([np.full(g.size, g.noise_scale) for g in self.groups])
        self.names = tuple(g.name for g in self.groups)

    def build(self, values: dict) -> np.ndarray:
        """The observation vector from a value per group name (in layout order)."""
        return np.concatenate([np.asarray(values[name], dtype=float).reshape(-1) for name in self.names])


def build_layout(config: ObservationConfig, action_size: int, cpg=None, command_limit_m_s: float | None = None
                 ) -> ObservationLayout:
    """The layout for an observation config, an action size, the CPG mode's bounds (a
    :class:`CPGBounds`, None outside CPG mode) and, for the velocity task, the command limit
    (a number: the forward-speed command; 3 bounds: the planar command vx, vy, ω_z)."""
    lower, upper = a1.limits_for_all_joints()
    groups = [
        ObservationGroup("joint_position", lower - 0.2, upper + 0.2, 0.01),
        _group("joint_velocity", 12, 3 * a1.VELOCITY_LIMIT_RAD_S, 0.2),
        _group("base_rpy", 3, np.pi, 0.01),
        _group("base_linear_velocity", 3, config.linear_velocity_limit_m_s, 0.05),
        _group("base_angular_velocity", 3, config.angular_velocity_limit_rad_s, 0.05),
        _group("foot_contact", 4, 1.0, low=0.0),
        _group("previous_action", action_size, 1.0),
    ]
    if cpg is not None:
        groups += [
            _group("cpg_r", 4, cpg.r_max, low=0.0),
            _group("cpg_theta", 4, 2 * np.pi, low=0.0),
            _group("cpg_dr", 4, cpg.dr_max),
            _group("cpg_dtheta", 4, cpg.dtheta_max),
        ]
    if command_limit_m_s is not None:
        bounds = np.atleast_1d(np.asarray(command_limit_m_s, dtype=float))
        groups.append(_group("command", bounds.size, bounds))
    if config.preset == "heightmap":
        groups.append(_group("heightmap", len(config.grid_points), config.heightmap_clip_m, 0.01))
    if config.foot_heights_rings_m:
        groups.append(_group("foot_heights", 4 * len(config.foot_pattern), config.heightmap_clip_m, 0.01))
    if config.landing_heights:
        if cpg is None:
            raise ValueError("the landing_heights observation needs motor_control_mode CPG")
        groups.append(_group("landing_heights", 4 * len(config.landing_pattern), config.heightmap_clip_m, 0.01))
    if config.foot_edges:
        groups.append(_group("foot_edges", 8, config.edge_range_m, 0.01, low=0.0))
    if config.landing_edges:
        if cpg is None:
            raise ValueError("the landing_edges observation needs motor_control_mode CPG")
        groups.append(_group("landing_edges", 8, config.edge_range_m, 0.01, low=0.0))
    return ObservationLayout(groups)


@dataclass(frozen=True)
class CPGBounds:
    """Bounds of the oscillator states from the CPG's configuration.

    r never exceeds max(r₀, √μ_max) (r² is logistic); the margins cover the start state.
    |ṙ| = α|μ − r²|r ≤ α (μ_max + r_max²) r_max; |θ̇| ≤ ω_max + Σ_j w r_max (three coupled neighbours).
    """

    r_max: float
    dr_max: float
    dtheta_max: float

    @classmethod
    def from_ranges(cls, alpha: float, mu_max: float, omega_max_rad_s: float, coupling_strength: float):
        r_max = np.sqrt(mu_max) * 1.5 + 0.5
        return cls(r_max, alpha * (mu_max + r_max**2) * r_max, omega_max_rad_s + 3 * coupling_strength * r_max + 1.0)
