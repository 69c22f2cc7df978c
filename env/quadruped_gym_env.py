"""The A1 Gymnasium environment: composes robot, action mode, controller, terrain, observation and task.

    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain="flat")
    gymnasium.make("QuadrupedA1-v0", motor_control_mode="CPG", terrain="gaps")

Fast resets put the robot back into the existing world (well under 1 ms). PyBullet keeps
solver and broad-phase caches across such resets, so an episode matches another with the
same seed bit for bit only when both envs have the same history (e.g. both fresh);
``exact_reset=True`` rebuilds the world at every reset (about 5–8 ms) so that every
episode depends only on its seed and actions (``load_sb3.py`` evaluates that way).

One ``step`` is ``action_repeat`` physics steps of ``time_step`` s (default 10 × 1 ms,
a 100 Hz policy). The episode time limit comes from ``max_episode_steps`` (the
registered id uses 1000 steps = 10 s), never from ``step`` itself.
"""

from __future__ import annotations

import dataclasses
from collections import deque
from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np

from env import a1, kinematics
from env.action_terms import PlanInputs, action_terms
from env.actions import ActionConfig, ActionMapper, MotorControlMode, Targets, check_mode_options
from env.observations import CPGBounds, ObservationConfig, build_layout
from env.pybullet_physics import PyBulletPhysics
from env.robot import RobotState
from env.swing import swing_clearance_deficit, swing_path_points
from env.symmetry import env_mirrors, turns_right
from env.tasks import StepInfo, StepOutcome, Task, TaskConfig
from env.terrain import (GRID_NAME, BuiltTerrain, TerrainConfig, TileTerrainConfig, TileTerrainInstance,
                         is_terrain_config, next_row, terrain_config)

SIMULATORS = ("pybullet", "mujoco")
"""The physics back ends ``simulator=`` selects."""


def _physics(simulator: str, gui: bool):
    """The back end of ``simulator`` (MuJoCo is an optional extra, imported only when asked for)."""
    if simulator == "mujoco":
        from env.mujoco_physics import MujocoPhysics

        return MujocoPhysics(gui)
    return PyBulletPhysics(gui)


@dataclass(frozen=True)
class RandomizationConfig:
    """Optional domain randomisation, drawn at every reset when ``enabled``.

    friction_range: ground friction coefficient (None: the terrain's own friction).
    added_mass_kg_range: payload fixed to the trunk (kg); (0, 0) adds no payload.
    payload_offset_m_range: payload position offset along trunk x and y (m).
    motor_strength_range: scale on every motor torque (and its limit).
    push_interval_s: every this many seconds of an episode the trunk gets a random
        horizontal velocity change (0: no pushes), as legged_gym pushes its robots.
    push_velocity_m_s: the size of that change (m/s), drawn uniformly, in a uniformly
        drawn horizontal direction.
    latency_s_range: motor command latency (s), drawn per episode and rounded to whole physics
        steps: the motors track each physics step's targets that many steps late (holding the
        start pose at first), as a robot's joint commands arrive after its computer sent them.
        At most 0.1 s.
    """

    enabled: bool = False
    friction_range: tuple[float, float] | None = (0.5, 1.25)
    added_mass_kg_range: tuple[float, float] = (0.0, 3.0)
    payload_offset_m_range: tuple[float, float] = (-0.05, 0.05)
    motor_strength_range: tuple[float, float] = (0.85, 1.1)
    push_interval_s: float = 0.0
    push_velocity_m_s: tuple[float, float] = (0.0, 1.0)
    latency_s_range: tuple[float, float] = (0.0, 0.0)

    def __post_init__(self) -> None:
        for name in ("friction_range", "added_mass_kg_range", "payload_offset_m_range", "motor_strength_range",
                     "push_velocity_m_s", "latency_s_range"):
            value = getattr(self, name)
            if value is None and name == "friction_range":
                continue
            try:
                lo, hi = (float(v) for v in value)
            except (TypeError, ValueError):
                raise ValueError(f"{name} must be (low, high), got {value!r}") from None
            if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
                raise ValueError(f"{name} must be (low, high) with low <= high, got {(lo, hi)}")
            object.__setattr__(self, name, (lo, hi))
        if (self.friction_range is not None and self.friction_range[0] <= 0) or self.motor_strength_range[0] <= 0 \
                or self.added_mass_kg_range[0] < 0 or self.push_velocity_m_s[0] < 0:
            raise ValueError("friction and motor strength must be positive, added mass and push size non-negative")
        if not (0 <= self.latency_s_range[0] and self.latency_s_range[1] <= 0.1):
            raise ValueError(f"latency_s_range must lie in [0, 0.1] s, got {self.latency_s_range}")
        if not (np.isfinite(self.push_interval_s) and self.push_interval_s >= 0):
            raise ValueError(f"push_interval_s must be >= 0 (0: no pushes), got {self.push_interval_s}")

    def scaled(self, scale: float) -> "RandomizationConfig":
        """The ranges ``scale`` of the way from nominal to their full width, as a curriculum brings
        randomisation in (scale 1: this config; 0: the nominal value, or the end of the range nearest
        it: ground friction 1, no payload or offset, motor strength 1, no push size, no latency).
        The push interval stays."""
        if not (isinstance(scale, (int, float)) and 0.0 <= scale <= 1.0):
            raise ValueError(f"randomization scale must lie in [0, 1], got {scale!r}")
        if scale == 1.0:
            return self

        def toward(span, nominal):
            nominal = min(max(nominal, span[0]), span[1])
            return (nominal + scale * (span[0] - nominal), nominal + scale * (span[1] - nominal))

        friction = None if self.friction_range is None else toward(self.friction_range, 1.0)
        return dataclasses.replace(
            self, friction_range=friction, added_mass_kg_range=toward(self.added_mass_kg_range, 0.0),
            payload_offset_m_range=toward(self.payload_offset_m_range, 0.0),
            motor_strength_range=toward(self.motor_strength_range, 1.0),
            push_velocity_m_s=toward(self.push_velocity_m_s, 0.0), latency_s_range=toward(self.latency_s_range, 0.0))

    @classmethod
    def nominal(cls, **fixed) -> "RandomizationConfig":
        """Enabled, with every field nominal (terrain friction, no payload, motor strength 1,
        no pushes) except those given; a single number fixes a range field to that value."""
        base = {"enabled": True, "friction_range": None, "added_mass_kg_range": (0.0, 0.0),
                "payload_offset_m_range": (0.0, 0.0), "motor_strength_range": (1.0, 1.0), "push_interval_s": 0.0,
                "latency_s_range": (0.0, 0.0)}
        names = {f.name for f in dataclasses.fields(cls)} - {"enabled"}
        unknown = set(fixed) - names
        if unknown:
            raise ValueError(f"unknown randomization fields {sorted(unknown)}; known: {', '.join(sorted(names))}")
        for key, value in fixed.items():
            if key != "push_interval_s" and isinstance(value, (int, float)):
                value = (float(value), float(value))
            base[key] = value
        return cls(**base)


@dataclass(frozen=True)
class EnvConfig:
    """Everything that defines the MDP; the keyword arguments of the env fill it."""

    motor_control_mode: MotorControlMode = MotorControlMode.PD
    task: TaskConfig = field(default_factory=TaskConfig)
    observation: ObservationConfig = field(default_factory=ObservationConfig)
    terrain: TerrainConfig | TileTerrainConfig = field(default_factory=TerrainConfig)
    action: ActionConfig = field(default_factory=ActionConfig)
    randomization: RandomizationConfig = field(default_factory=RandomizationConfig)
    robot: a1.RobotConfig = field(default_factory=a1.RobotConfig)
    action_repeat: int = 10
    action_latency_steps: int = 0
    initial_joint_noise_rad: float = 0.02
    mirror_right_commands: bool = False
    """A planar-command policy acts in the mirror world whenever the command turns right (ω < 0,
    or ω = 0 and vy < 0): the env returns the mirrored observation and mirrors the action back
    (:mod:`env.symmetry`), so the policy only ever sees commands turning left, and what it does
    there it does to the right too, exactly (``docs/steering.md``)."""
    mirror_straight_share: float = 0.0
    """With ``mirror_right_commands``: the share of commands with vy = ω = 0 (their own mirror
    image, so never mirrored by the rule) that the policy walks in the mirror world instead,
    drawn per command from the env's generator. It does not make the straight walk symmetric:
    robot, ground and start states being their own mirror images, a mirrored straight episode is
    the same problem to the policy as a plain one (measured: the seventh omni stage still turns to
    its own right walking straight, in either world). ``training.symmetry: {states: straight}``
    is what ties the straight walk to its mirror (``docs/steering.md``)."""
    render_width: int = 480
    render_height: int = 320

    def __post_init__(self) -> None:
        if not (isinstance(self.action_repeat, (int, np.integer)) and self.action_repeat >= 1):
            raise ValueError(f"action_repeat must be a positive integer, got {self.action_repeat}")
        if not (isinstance(self.action_latency_steps, (int, np.integer)) and self.action_latency_steps >= 0):
            raise ValueError(f"action_latency_steps must be a non-negative integer, got {self.action_latency_steps}")
        if not (np.isfinite(self.initial_joint_noise_rad) and 0 <= self.initial_joint_noise_rad <= 0.3):
            raise ValueError(f"initial_joint_noise_rad must lie in [0, 0.3], got {self.initial_joint_noise_rad}")
        if not (np.isfinite(self.mirror_straight_share) and 0 <= self.mirror_straight_share <= 1):
            raise ValueError(f"mirror_straight_share must lie in [0, 1], got {self.mirror_straight_share}")
        if self.mirror_straight_share > 0 and not self.mirror_right_commands:
            raise ValueError("mirror_straight_share mirrors straight commands for mirror_right_commands: it needs it on")

    @property
    def control_dt(self) -> float:
        return self.robot.time_step_s * self.action_repeat


def _terrain(value, options):
    """The terrain config of the env's ``terrain`` and ``terrain_options`` arguments."""
    if isinstance(value, str):
        return terrain_config(value, options)
    if value is None:
        return terrain_config("flat", options)
    if not is_terrain_config(value):
        raise ValueError(f"terrain must be a terrain name or a terrain config, got {value!r}")
    return dataclasses.replace(value, **options) if options else value


def _with_options(cls, value, options, what: str):
    if isinstance(value, cls):
        base = value
    elif isinstance(value, str):
        base = cls(**{"preset" if cls is ObservationConfig else "name": value})
    elif value is None:
        base = cls()
    else:
        raise ValueError(f"{what} must be a name or a {cls.__name__}, got {value!r}")
    if options:
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = set(options) - names
        if unknown:
            raise ValueError(f"unknown {what} options {sorted(unknown)}; known: {', '.join(sorted(names))}")
        base = dataclasses.replace(base, **options)
    return base


class QuadrupedGymEnv(gym.Env):
    """Unitree A1 in PyBullet with PD, Cartesian PD or CPG actions (see the README for the MDP)."""

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 100}

    def __init__(
        self,
        motor_control_mode: str | MotorControlMode = "PD",
        task: str | TaskConfig = "forward",
        observation: str | ObservationConfig = "default",
        terrain: str | TerrainConfig = "flat",
        render_mode: str | None = None,
        time_step: float = 0.001,
        action_repeat: int = 10,
        terrain_options: dict | None = None,
        task_options: dict | None = None,
        observation_options: dict | None = None,
        action_options: dict | None = None,
        randomization: bool | RandomizationConfig | dict = False,
        action_latency_steps: int = 0,
        robot_options: dict | None = None,
        exact_reset: bool = False,
        initial_joint_noise_rad: float = 0.02,
        mirror_right_commands: bool = False,
        mirror_straight_share: float = 0.0,
        simulator: str = "pybullet",
    ):
        if render_mode not in (None, "human", "rgb_array"):
            raise ValueError(f"render_mode must be None, 'human' or 'rgb_array', got {render_mode!r}")
        if simulator not in SIMULATORS:
            raise ValueError(f"simulator must be one of {', '.join(SIMULATORS)}, got {simulator!r}")
        if simulator == "mujoco" and render_mode is not None:
            raise ValueError("the MuJoCo back end renders nothing (render_mode must be None)")
        if isinstance(randomization, bool):
            randomization = RandomizationConfig(enabled=randomization)
        elif isinstance(randomization, dict):
            randomization = RandomizationConfig(**{"enabled": True, **randomization})
        # A window or rendered frames show Unitree's meshes (visual only) unless told otherwise.
        robot = a1.RobotConfig(time_step_s=time_step,
                               **{"visual_meshes": render_mode is not None, **(robot_options or {})})
        if robot.pd_in_engine and simulator != "mujoco":
            raise ValueError("robot_options pd_in_engine puts the joint PD in MuJoCo's actuators: it needs "
                             "simulator: mujoco")
        if robot.pd_in_engine and MotorControlMode.parse(motor_control_mode) == MotorControlMode.CARTESIAN_PD:
            raise ValueError("robot_options pd_in_engine is the joint PD law; CARTESIAN_PD runs in Python")
        check_mode_options(motor_control_mode, action_options)
        self.config = EnvConfig(
            motor_control_mode=MotorControlMode.parse(motor_control_mode),
            task=_with_options(TaskConfig, task, task_options, "task"),
            observation=_with_options(ObservationConfig, observation, observation_options, "observation"),
            terrain=_terrain(terrain, terrain_options),
            action=_with_options(ActionConfig, None, action_options, "action"),
            randomization=randomization,
            robot=robot,
            action_repeat=action_repeat,
            action_latency_steps=action_latency_steps,
            initial_joint_noise_rad=initial_joint_noise_rad,
            mirror_right_commands=bool(mirror_right_commands),
            mirror_straight_share=float(mirror_straight_share),
        )
        self.render_mode = render_mode
        self._exact_reset = bool(exact_reset)
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.config.control_dt))}
        cfg = self.config
        self.simulator = simulator
        self._physics = _physics(simulator, render_mode == "human")
        self.robot = None
        self._mapper = ActionMapper(cfg.motor_control_mode, cfg.action, cfg.action_repeat, cfg.robot.time_step_s)
        self._task = Task(cfg.task)
        self._use_command = cfg.task.name == "velocity"
        self._planar = cfg.task.planar
        command_bounds = cfg.task.planar_limits() if self._planar else cfg.task.command_limit_m_s
        self._layout = build_layout(cfg.observation, self._mapper.size, self._cpg_bounds(),
                                    command_bounds if self._use_command else None)
        self.observation_space = gym.spaces.Box(self._layout.low.astype(np.float32),
                                                self._layout.high.astype(np.float32), dtype=np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(self._mapper.size,), dtype=np.float32)
        self._mirror = None  # (observation mirror, action mirror) with mirror_right_commands
        if cfg.mirror_right_commands:
            if not self._planar:
                raise ValueError("mirror_right_commands needs a planar velocity command (task velocity with "
                                 "command_vx_m_s / command_vy_m_s / command_yaw_rad_s)")
            self._mirror = env_mirrors(self)
        self._mirrored = False  # whether the last observation returned was mirrored
        self._straight_mirrored = False  # mirror_straight_share's draw for the current command
        self._terrain: BuiltTerrain | None = None
        self._spawn: tuple[int, int] | None = None
        self._heading_target: float | None = None
        self._row: int | None = None
        self._kind_rows: dict[str, int] = {}
        self._start_xy = np.zeros(2)
        self._commanded_xy = np.zeros(2)
        self._fell = False
        self._steps = 0
        self._layout_seed = 0
        self._motor_strength = 1.0
        self._randomization_scale = 1.0
        self._command = cfg.task.planar_ranges()[:, 0] if self._planar else cfg.task.command_range()[0]
        self._next_resample_s = np.inf
        self._heights_now = None  # this control step's ground heights, read at once (_prefetch_heights)
        self._needs_foot_velocity = "foot_slip" in self._task.weights
        self._needs_foot_edges = "foot_edge" in self._task.weights
        self._needs_clearance = "foot_clearance" in self._task.weights
        self._needs_foot_z = self.config.task.fall_foot_depth_m is not None
        self._needs_section = bool(self.config.task.overspeed_free_terrains)
        self._grid = cfg.observation.grid_points if cfg.observation.preset == "heightmap" else None
        self._foot_pattern = cfg.observation.foot_pattern if cfg.observation.foot_heights_rings_m else None
        self._landing_pattern = cfg.observation.landing_pattern if cfg.observation.landing_heights else None
        self._targets: Targets | None = None
        self._randomization: dict = {}
        self._drawn_randomization = self.config.randomization
        self._latency_physics_steps = 0
        self._late_queue: deque = deque()
        self._next_push_s = np.inf
        self._feet_step, self._feet_now = -1, np.zeros((4, 3))
        self.raw_observation = np.zeros(self._layout.size)
        self._action_terms = action_terms(cfg.motor_control_mode, cfg.action, self._planar)
        self._rpy_mask = np.array([1.0, 1.0, 0.0]) if cfg.observation.heading_free else None

    def _cpg_bounds(self) -> CPGBounds | None:
        cfg = self.config.action
        if self.config.motor_control_mode is not MotorControlMode.CPG:
            return None
        modulated = cfg.cpg_action == "modulate"
        mu_max = cfg.mu_range[1] if modulated else cfg.cpg.mu
        omega_max = cfg.omega_range_rad_s[1] if modulated else max(cfg.cpg.omega_swing_rad_s, cfg.cpg.omega_stance_rad_s)
        return CPGBounds.from_ranges(cfg.cpg.alpha, mu_max, omega_max, cfg.cpg.coupling_strength)

    # ----------------------------------------------------------------- episode
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        rng = self.np_random
        if seed is not None or self._terrain is None:
            self._layout_seed = int(rng.integers(2**31))
        instance = self.config.terrain.sample(rng)
        redraw_layout = instance.redraws_layout and seed is not None
        if self._terrain is None or self._terrain.instance != instance or redraw_layout or self._exact_reset:
            self._rebuild_world(instance)
        self._spawn_on_tile(rng)
        self._apply_randomization(rng)
        noise = rng.normal(0.0, self.config.initial_joint_noise_rad, 12) if self.config.initial_joint_noise_rad else 0.0
        self._mapper.reset(rng)
        for term in self._action_terms:
            term.reset()
        pose = self._mapper.start_pose()
        if pose is None and self._spawn is None:
            self.robot.reset(joint_position=a1.NOMINAL_Q_RAD + noise)
        else:
            q, lowering = pose if pose is not None else (a1.NOMINAL_Q_RAD, 0.0)
            start = self._trunk_start() - np.array([0.0, 0.0, lowering])
            self.robot.reset(joint_position=q + noise, base_position=start)
        task = self.config.task
        if self._planar:
            self._command = task.sample_planar(rng)
            self._draw_heading(rng)
            self._next_resample_s = task.command_resample_s or np.inf
        else:
            lo, hi = task.command_range()
            self._command = float(rng.uniform(lo, hi)) if hi > lo else lo
        if options and "command" in options:
            self.set_command(options["command"])
        self._draw_straight_mirror()
        self._previous_action = np.zeros(self._mapper.size)
        self._latency = deque([np.zeros(self._mapper.size)] * self.config.action_latency_steps)
        self._late_queue = deque()
        # Contacts of the new pose, not the stale ones of the previous episode's last step.
        self._physics.refresh_contacts()
        self._state = self.robot.read_state()
        self._start_x = float(self._state.base_position[0])
        self._start_xy = self._state.base_position[:2].copy()
        self._commanded_xy = np.zeros(2)
        self._fell = False
        self._task.reset(instance.course_finish_x)
        self._targets = None
        self._steps = 0
        self._feet_step = -1
        obs = self._observation()
        return obs, self._reset_info()

    def set_terrain(self, terrain: TerrainConfig | TileTerrainConfig) -> None:
        """Use a new terrain config from the next reset on (e.g. from a curriculum)."""
        if not is_terrain_config(terrain):
            raise ValueError(f"set_terrain needs a terrain config, got {terrain!r}")
        self.config = dataclasses.replace(self.config, terrain=terrain)

    # ------------------------------------------------------------ tile worlds
    def _spawn_on_tile(self, rng: np.random.Generator) -> None:
        """On a tile world: the tile this episode starts on (a fill's centre tile; on a grid the
        env's row, moved by the curriculum after the last episode, and a column drawn by the
        proportions; with ``rows_per_kind`` the row kept for that column's kind); None on a
        course, whose start is the origin."""
        instance = self._terrain.instance
        if not isinstance(instance, TileTerrainInstance):
            self._spawn = None
            return
        config = instance.config
        if config.name != GRID_NAME:
            row, column = instance.start_tile()
        else:
            kinds = config.column_kinds()
            if self._row is None:
                top = config.rows // 2 - 1 if config.start_row_max is None else config.start_row_max
                self._row = int(rng.integers(max(top, 0) + 1)) if config.curriculum else 0
                if config.rows_per_kind:
                    self._kind_rows = {k: int(rng.integers(max(top, 0) + 1)) for k in sorted(set(kinds))}
            elif config.curriculum and self._steps > 0:
                walked = float(np.linalg.norm(self._state.base_position[:2] - self._start_xy))
                commanded = float(np.linalg.norm(self._commanded_xy))
                self._row = next_row(self._row, walked, commanded, self._fell, config, rng)
                if config.rows_per_kind and self._spawn is not None and self._spawn[1] < len(kinds):
                    self._kind_rows[kinds[self._spawn[1]]] = self._row
            column = int(rng.integers(config.shape[1]))
            if config.rows_per_kind:
                self._row = self._kind_rows.setdefault(kinds[column], self._row)
            row = self._row
        self._spawn = (row, column)

    def _trunk_start(self) -> np.ndarray:
        """Where the trunk starts (m): above the origin on a course, above the spawn tile's centre on tiles."""
        height = self.config.robot.start_height_m
        if self._spawn is None:
            return np.array([0.0, 0.0, height])
        xy, ground = self._terrain.instance.spawn(*self._spawn)
        return np.array([xy[0], xy[1], ground + height])

    @property
    def terrain_level(self) -> int | None:
        """On a grid: the row (difficulty level) this env's episodes start on; None elsewhere."""
        return self._row

    @property
    def kind_rows(self) -> dict[str, int]:
        """With ``rows_per_kind``: the row this env keeps for each kind (empty otherwise)."""
        return dict(self._kind_rows)

    def set_terrain_level(self, row: int) -> None:
        """On a grid: start the next episodes on ``row`` (the curriculum moves it from there)."""
        config = self.config.terrain
        if not (isinstance(config, TileTerrainConfig) and config.name == GRID_NAME):
            raise ValueError("terrain levels are rows of a grid (terrain='grid')")
        if not (isinstance(row, (int, np.integer)) and 0 <= row < config.rows):
            raise ValueError(f"the grid's rows are 0 … {config.rows - 1}, got {row!r}")
        self._row = int(row)
        if config.rows_per_kind:
            self._kind_rows = {k: int(row) for k in sorted(set(config.column_kinds()))}

    def set_kind_rows(self, rows: dict) -> None:
        """With ``rows_per_kind``: start each kind's next episode on ``rows[kind]`` (every kind of
        the grid, each a row of it; the curriculum moves them from there)."""
        config = self.config.terrain
        if not (isinstance(config, TileTerrainConfig) and config.name == GRID_NAME and config.rows_per_kind):
            raise ValueError("rows per kind need a grid with rows_per_kind: true")
        kinds = sorted(set(config.column_kinds()))
        if sorted(rows) != kinds:
            raise ValueError(f"rows per kind must name the grid's kinds {kinds}, got {sorted(rows)}")
        bad = {k: v for k, v in rows.items() if not (isinstance(v, (int, np.integer)) and 0 <= v < config.rows)}
        if bad:
            raise ValueError(f"the grid's rows are 0 … {config.rows - 1}, got {bad}")
        self._kind_rows = {k: int(rows[k]) for k in kinds}
        self._row = self._kind_rows[kinds[0]]

    @property
    def spawn_tile(self) -> tuple[int, int] | None:
        """(row, column) of the tile this episode started on; None on a course."""
        return self._spawn

    def set_command(self, command) -> None:
        """Set the velocity task's command from now on: a forward speed (m/s), or with a planar
        command (``TaskConfig.planar``) also (vx m/s, vy m/s, ω_z rad/s); a number there means
        (number, 0, 0). Held until the next reset: a command set by hand (``--command``, a
        reset's ``options["command"]``, teleop, a scripted drive) is not resampled at
        ``command_resample_s``, which draws the commands of training and of random drives."""
        values = np.atleast_1d(np.asarray(command, dtype=float))
        task = self.config.task
        if values.shape not in ((1,), (3,)):
            raise ValueError(f"a command is a forward speed or (vx, vy, yaw_rate), got {command!r}")
        if values.size == 3 and not self._planar:
            raise ValueError("this env tracks a forward speed only (its task sets no command_vx_m_s / command_vy_m_s "
                             f"/ command_yaw_rad_s); got the planar command {command!r}")
        limits = task.planar_limits() if self._planar else np.array([task.command_limit_m_s])
        if not (np.all(np.isfinite(values)) and np.all(np.abs(values) <= limits[:values.size])):
            raise ValueError(f"command must be finite and within ±{limits[:values.size].tolist()} (task "
                             f"command_limit_m_s / command_yaw_limit_rad_s), got {command!r}")
        if self._planar:
            self._command = np.concatenate([values, np.zeros(3 - values.size)])
            self._heading_target = None  # a command set by hand is exactly that command
            self._next_resample_s = np.inf
        else:
            self._command = float(values[0])

    @property
    def command(self):
        """The episode's command as drawn or set (before the start ramp): a forward speed (m/s)
        or the planar (vx, vy, ω_z)."""
        return self._command.copy() if self._planar else self._command

    def _rebuild_world(self, instance) -> None:
        """The simulator rebuilt with the robot and the new terrain (only when the terrain changes)."""
        world = instance.world(np.random.default_rng(self._layout_seed))
        self.robot = self._physics.rebuild(instance, world, self.config.robot)
        self._terrain = self._physics.terrain
        for term in self._action_terms:
            term.on_world(instance)

    def set_randomization_scale(self, scale: float) -> None:
        """Draw the randomisation ``scale`` of the way from nominal to the config's ranges from
        the next reset on (:meth:`RandomizationConfig.scaled`; a training's ramp sets it)."""
        self.config.randomization.scaled(scale)
        self._randomization_scale = float(scale)

    def _apply_randomization(self, rng: np.random.Generator) -> None:
        configured = self.config.randomization
        self._next_push_s = configured.push_interval_s if configured.enabled and configured.push_interval_s > 0 \
            else np.inf
        self._latency_physics_steps = 0
        if not configured.enabled:
            self._randomization = {}
            return
        rand = self._drawn_randomization = configured.scaled(self._randomization_scale)
        friction = None
        if rand.friction_range is not None:
            friction = float(rng.uniform(*rand.friction_range))
            self._physics.set_ground_friction(friction)
        self._motor_strength = float(rng.uniform(*rand.motor_strength_range))
        mass = float(rng.uniform(*rand.added_mass_kg_range))
        offset = rng.uniform(*rand.payload_offset_m_range, size=2)
        if configured.added_mass_kg_range != (0.0, 0.0):
            self._physics.set_payload(mass, offset, self._trunk_start())
        self._randomization = {"friction": self._terrain.instance.friction if friction is None else friction,
                               "added_mass_kg": mass, "payload_offset_m": offset.tolist(),
                               "motor_strength": self._motor_strength}
        if self._randomization_scale < 1.0:
            self._randomization["scale"] = self._randomization_scale
        if configured.latency_s_range != (0.0, 0.0):
            latency = float(rng.uniform(*rand.latency_s_range))
            self._latency_physics_steps = int(round(latency / self.config.robot.time_step_s))
            self._randomization["latency_s"] = self._latency_physics_steps * self.config.robot.time_step_s

    def _push_if_due(self) -> np.ndarray | None:
        """At every ``push_interval_s`` of the episode: a random horizontal velocity change of
        the trunk (m/s, drawn from the env's seeded generator), applied now; else None."""
        if self._steps * self.config.control_dt + 1e-9 < self._next_push_s:
            return None
        self._next_push_s += self.config.randomization.push_interval_s
        size = self.np_random.uniform(*self._drawn_randomization.push_velocity_m_s)
        heading = self.np_random.uniform(0.0, 2 * np.pi)
        push = size * np.array([np.cos(heading), np.sin(heading)])
        self.robot.add_base_velocity(np.array([push[0], push[1], 0.0]))
        return push

    # -------------------------------------------------------------------- step
    def step(self, action):
        action = self._accepted(action)
        self._targets = targets = self._plan(self._delayed(action))
        push = self._push_if_due()
        energy, torque_sq = self._run_controller(targets)
        previous, self._state = self._state, self.robot.read_state()
        self._steps += 1
        outcome = self._task.step(self._task_inputs(previous, action, energy, torque_sq))
        self._fell = bool(outcome.fell)
        self._previous_action = action
        self._resample_if_due()
        obs = self._observation()
        info = self._step_info(outcome, energy)
        if push is not None:
            info["push_velocity_m_s"] = push
        if self.render_mode == "human":
            self.render()
        return obs, float(outcome.reward), bool(outcome.terminated), False, info

    def _accepted(self, action) -> np.ndarray:
        """The policy's action, checked (shape, finite, in bounds) and mirrored back if it acted in
        the mirror world of its last observation."""
        action = self._mapper.validate(action)
        return self._mirror[1](action) if self._mirrored else action

    def _plan(self, applied: np.ndarray) -> Targets:
        """The control step's targets: the action terms (:mod:`env.action_terms`) in order, then the planner."""
        plan = PlanInputs(applied)
        for term in self._action_terms:
            term.apply(self, plan)
        attitude = self._state.base_rpy[:2] if self.config.action.cpg_attitude_compensation > 0 else None
        return self._mapper.targets(applied, plan.x_shift_m, plan.step_factor, plan.direction_offset_rad,
                                    plan.y_shift_m, plan.lift_m, attitude)

    def _task_inputs(self, previous: RobotState, action: np.ndarray, energy: float, torque_sq: float) -> StepInfo:
        """What the task's reward terms and fall test read after the physics step."""
        state = self._state
        command = self.command_now()
        if self._row is not None:  # only the grid curriculum reads it
            self._commanded_xy += self._commanded_step_xy(command)
        return StepInfo(
            dt=self.config.control_dt,
            base_position=state.base_position,
            previous_base_position=previous.base_position,
            base_rpy=state.base_rpy,
            base_velocity=state.base_linear_velocity,
            base_velocity_body=state.base_linear_velocity_body,
            base_angular_velocity_body=state.base_angular_velocity_body,
            energy_j=energy,
            torque_sq_mean=torque_sq,
            action=action,
            previous_action=self._previous_action,
            foot_contact=state.foot_contact,
            foot_velocity_xy=self._foot_velocity_xy() if self._needs_foot_velocity else np.zeros((4, 2)),
            command_m_s=float(command[0]) if self._planar else command,
            command=command if self._planar else None,
            terrain_height_m=self._terrain_height(state.base_position),
            trunk_contact=state.trunk_contact,
            foot_normal_force=state.foot_normal_force,
            foot_normal_force_xy=state.foot_normal_force_xy,
            foot_edge_distance_m=self._foot_edge_distance() if self._needs_foot_edges else None,
            swing_clearance_deficit_m=self._swing_clearance_deficit(command) if self._needs_clearance else None,
            lowest_foot_z_m=float(self.feet_world()[:, 2].min()) if self._needs_foot_z else 0.0,
            rear_foot_x_m=float(self.feet_world()[:, 0].min()) if self._task.rear_foot else 0.0,
            terrain_pitch_rad=self._level_pitch(state),
            ground_top_m=self._ground_top(),
            terrain_section=self.section_under_trunk() if self._needs_section else None,
        )

    def _delayed(self, action: np.ndarray) -> np.ndarray:
        """The action that takes effect now, ``action_latency_steps`` control steps late."""
        if not self.config.action_latency_steps:
            return action
        self._latency.append(action)
        return self._latency.popleft()

    def _run_controller(self, targets: Targets) -> tuple[float, float]:
        """Joint PD (plus Cartesian PD on the foot targets) over the control step's substeps."""
        gains = self.config.robot.joint_gains
        rows = targets.joint_rows
        feet = targets.feet.tolist() if targets.cartesian_pd else None
        if self._latency_physics_steps:
            rows, feet = self._late_rows(rows, feet)
        if targets.cartesian_pd:
            return self.robot.run_cartesian_pd(rows, feet, gains, self.config.robot.cartesian_gains,
                                               self._motor_strength)
        return self.robot.run_joint_pd(rows, gains.kp_nm_per_rad, gains.kd_nm_s_per_rad, self._motor_strength)

    def _late_rows(self, rows: list, feet: list | None) -> tuple[list, list | None]:
        """The substep targets the motors track with ``latency_s_range``'s latency: this step's
        rows queued behind the last ``_latency_physics_steps`` ones (the start pose, held by the
        joint PD alone, before the first)."""
        queue = self._late_queue
        if not queue:
            hold = self._state.joint_position.tolist()
            queue.extend([(hold, None)] * self._latency_physics_steps)
        queue.extend(zip(rows, feet if feet is not None else [None] * len(rows)))
        due = [queue.popleft() for _ in rows]
        late_rows = [row for row, _ in due]
        if feet is None:
            return late_rows, None
        # Foot targets from before the first control step: none sent yet, so the leg's own position.
        current = kinematics.forward_kinematics(self._state.joint_position.reshape(4, 3), np.arange(4)).tolist()
        return late_rows, [foot if foot is not None else current for _, foot in due]

    def _step_info(self, outcome: StepOutcome, energy: float) -> dict:
        state = self._state
        return {
            "reward_terms": outcome.terms,
            "reward_weights": dict(self._task.weights),
            "fell": outcome.fell,
            "fall_causes": list(outcome.fall_causes),
            **({"fall_section": self.section_under_trunk()} if outcome.fell else {}),
            "is_success": outcome.success,
            "reached_finish": outcome.reached_finish,
            "base_position": state.base_position.copy(),
            "base_velocity": state.base_linear_velocity.copy(),
            "distance": float(state.base_position[0] - self._start_x),
            "command": self._command_info(),
            "energy_j": energy,
            "foot_contact": state.foot_contact.copy(),
            **({"terrain_level": self._row} if self._row is not None else {}),
        }

    def command_now(self):
        """The command at this step: the episode's command after the optional start ramp (a
        forward speed in m/s, or the planar (vx, vy, ω_z))."""
        t = self._steps * self.config.control_dt
        if self._planar:
            command = self.config.task.planar_at(self._command, t)
            if self._heading_target is not None:
                command[2] = self.config.task.heading_yaw_rate(self._heading_target, self._state.base_rpy[2])
            return command
        return self.config.task.command_at(self._command, t)

    def _commanded_step_xy(self, command) -> np.ndarray:
        """Where the command asks the trunk to go this control step (m, world frame): its planar
        velocity (or forward speed) turned by the trunk's own heading, times the control step.
        Summed over an episode it is the grid curriculum's measure of how far the episode should
        have gone: a circle commanded by a turn asks for little displacement, a straight walk for
        its whole length."""
        if not self._use_command:
            return np.zeros(2)
        yaw = float(self._state.base_rpy[2])
        vx, vy = (float(command[0]), float(command[1])) if self._planar else (float(command), 0.0)
        c, s = np.cos(yaw), np.sin(yaw)
        return np.array([c * vx - s * vy, s * vx + c * vy]) * self.config.control_dt

    def _swing_clearance_deficit(self, command) -> np.ndarray:
        """Per foot, how far (m) its sole is below the true ground on its way ahead plus the
        margin while it swings (the ``foot_clearance`` term): the way ahead is the commanded
        travel's direction in the world (the trunk's heading without a command; none for a
        command to turn or stand), the swing the oscillator's swing half (no contact without
        oscillators)."""
        ground = self._prefetched("clearance")
        if ground is None:
            ground = self._terrain.world.height_at(self._clearance_points(command))
        net = self._mapper.network
        swinging = np.sin(net.theta) > 0 if net is not None else ~self._state.foot_contact
        feet = self.feet_world()
        return swing_clearance_deficit(feet[:, 2] - a1.FOOT_RADIUS_M, ground, swinging,
                                       self.config.task.clearance_margin_m)

    def _clearance_points(self, command) -> np.ndarray:
        """The ``foot_clearance`` term's ground samples: from each foot to the lookahead along the
        commanded travel (:func:`env.swing.swing_path_points`)."""
        if self._use_command:
            step = self._commanded_step_xy(command)
            length = float(np.linalg.norm(step))
            direction = step / length if length > 1e-9 else np.zeros(2)
        else:
            yaw = float(self._state.base_rpy[2])
            direction = np.array([np.cos(yaw), np.sin(yaw)])
        return swing_path_points(self.feet_world()[:, :2], direction, self.config.task.clearance_lookahead_m)

    def _command_info(self):
        return self._command.tolist() if self._planar else self._command

    def _resample_if_due(self) -> None:
        """Planar command with ``command_resample_s``: a new command when its time has come."""
        if self._steps * self.config.control_dt + 1e-9 < self._next_resample_s:
            return
        self._next_resample_s += self.config.task.command_resample_s
        self._command = self.config.task.sample_planar(self.np_random)
        self._draw_heading(self.np_random)
        self._draw_straight_mirror()

    def _draw_heading(self, rng: np.random.Generator) -> None:
        """Heading mode (``command_heading_rad``): the target heading of the command just drawn."""
        self._heading_target = self.config.task.sample_heading(rng) if self.config.task.heading_mode else None

    @property
    def heading_target(self) -> float | None:
        """Heading mode: the command's target heading (world yaw, rad); None otherwise."""
        return self._heading_target

    def _draw_straight_mirror(self) -> None:
        """``mirror_straight_share``: whether the current command, if straight, is walked mirrored."""
        if self.config.mirror_straight_share > 0:
            self._straight_mirrored = bool(self.np_random.random() < self.config.mirror_straight_share)

    def ground_rise_m(self, legs: np.ndarray, samples: int = 8, margin_m: float = 0.04) -> np.ndarray:
        """For the legs ``legs``: the highest terrain between the foot and its predicted touchdown
        (plus ``margin_m``) above the terrain under the foot (m), by ray casts along the heading."""
        feet = self.robot.foot_positions_world()[legs]
        x_td, _ = self._mapper.touchdowns()
        x_now = self._targets.feet[-1, legs, 0] if self._targets is not None and self._targets.feet is not None \
            else np.zeros(len(legs))
        reach = np.clip(np.asarray(x_td)[legs] - x_now + margin_m, margin_m, 0.4)
        yaw = self._state.base_rpy[2]
        heading = np.array([np.cos(yaw), np.sin(yaw)])
        ahead = np.linspace(0.0, 1.0, samples)[None, :, None] * reach[:, None, None] * heading
        xy = (feet[:, None, :2] + ahead).reshape(-1, 2)
        heights = self._ground_heights(xy, float(self._state.base_position[2]) + 1.0).reshape(len(legs), samples)
        # The ground under a foot at lift-off is where its sphere's bottom is: a ray at its centre
        # misses a tread whose edge the foot stands on.
        ground = feet[:, 2] - a1.FOOT_RADIUS_M
        return heights.max(axis=1) - ground

    def _terrain_height(self, position: np.ndarray) -> float:
        if self.config.terrain.name == "flat":
            return 0.0
        return self._physics.terrain_height(position)

    def section_under_trunk(self) -> str | None:
        """The kind of terrain under the trunk (a course's section, a tile's kind)."""
        return self._terrain.instance.section_at_xy(self._state.base_position, self._terrain.world)

    def _level_pitch(self, state: RobotState) -> float:
        """The pitch of a trunk level with the ground's mean slope under it, along its heading."""
        heights = self._prefetched("pitch")
        if heights is not None:
            return self._terrain.instance.level_pitch_from(heights, self._terrain.world.floor_z_m)
        return self._terrain.instance.level_pitch_rad(state.base_position, state.base_rpy[2], self._terrain.world)

    def _ground_top(self) -> float:
        """The highest ground (m) at the level pitch's probes on a tile world; 0 (a course's
        platforms) elsewhere."""
        heights = self._prefetched("pitch")
        return 0.0 if heights is None else float(heights.max())

    def _prefetch_heights(self) -> None:
        """On a tile world, this control step's ground queries from the world description in one
        :meth:`World.height_at` call (its cost is mostly per call): the level pitch's probes, the
        ``foot_clearance`` term's samples and, with ``heightmap_source: world``, the heightmap's and
        the feet's samples; each consumer
        then reads its part (:meth:`_prefetched`), the heights exactly its own query's."""
        state = self._state
        self._heights_now = (state, {})
        if not isinstance(self._terrain.instance, TileTerrainInstance):
            return
        parts = {"pitch": TileTerrainInstance.level_pitch_points(state.base_position, state.base_rpy[2])}
        if self.config.observation.heightmap_source == "world":
            if self._grid is not None:
                parts["heightmap"] = self._heightmap_points()
            if self._foot_pattern is not None:
                parts["feet"] = self._foot_points()
            if self._landing_pattern is not None:
                parts["landing"] = self._landing_height_points()
        if self._needs_clearance:
            parts["clearance"] = self._clearance_points(self.command_now())
        heights = self._terrain.world.height_at(np.concatenate(list(parts.values())))
        bounds = np.cumsum([0] + [len(p) for p in parts.values()])
        self._heights_now = (state, {name: heights[a:b].copy()
                                     for name, a, b in zip(parts, bounds[:-1], bounds[1:], strict=True)})

    def _prefetched(self, name: str) -> np.ndarray | None:
        """The heights :meth:`_prefetch_heights` read for ``name`` for the current state, read at the
        first query of each state (after the task's foot velocities: the engine's link reads keep
        their order) and again once the state is read anew (a step, the robot moved by hand);
        None off a tile world or for a sample the heightmap's rays read instead."""
        now = self._heights_now
        if now is None or now[0] is not self._state:
            self._prefetch_heights()
            now = self._heights_now
        return None if now is None else now[1].get(name)

    def _foot_edge_distance(self) -> np.ndarray:
        """Per foot, the distance (m) to the terrain's nearest edge, for the ``foot_edge`` term (inf:
        none, or farther than its margin, the only distances it asks about; no feet read without edges)."""
        if not len(self._terrain.world.edges_xy):
            return np.full(4, np.inf)
        return self._terrain.instance.foot_edge_distance(self.feet_world(), self._terrain.world,
                                                         self.config.task.edge_margin_m)

    def _landing_points(self) -> np.ndarray:
        """The feet's predicted touchdown points, (4, 2) world m (a course needs their x alone)."""
        if isinstance(self._terrain.instance, TileTerrainInstance):
            return self.predicted_touchdown_xy()
        return np.column_stack([self.predicted_touchdown_x(), np.zeros(4)])

    def _edges_ahead_behind(self, points: np.ndarray) -> np.ndarray:
        """The ``foot_edges`` / ``landing_edges`` observation of the points (world m, rows)."""
        return self._terrain.instance.edges_ahead_behind(points, self._state.base_rpy[2],
                                                         self.config.observation.edge_range_m, self._terrain.world)

    def feet_world(self) -> np.ndarray:
        """World positions (m), (4, 3), of the feet, read from PyBullet once per control step."""
        if self._feet_step != self._steps:
            self._feet_now = self.robot.foot_positions_world()
            self._feet_step = self._steps
        return self._feet_now

    def predicted_touchdown_x(self, action: np.ndarray | None = None, step_factor: np.ndarray | None = None,
                              direction_offset_rad: np.ndarray | None = None) -> np.ndarray:
        """CPG mode: world x (m) where each foot is predicted to touch down next (see
        :mod:`env.observations`, ``landing_edges``): hip x + forward speed · time to touchdown
        + the foot's x at touchdown in its leg frame, along the trunk's heading; with the last
        control step's channels, or ``action``'s (with the heading assist's ``step_factor`` and the
        steering prior's ``direction_offset_rad``, without foothold adaptation)."""
        s = self._state
        x_leg, t_td = self._mapper.touchdowns(action, step_factor, direction_offset_rad)
        yaw = s.base_rpy[2]
        c, si = np.cos(yaw), np.sin(yaw)
        hip_x = s.base_position[0] + c * a1.HIP_OFFSETS_M[:, 0] - si * a1.HIP_OFFSETS_M[:, 1]
        return hip_x + s.base_linear_velocity[0] * t_td + c * x_leg

    def predicted_touchdown_xy(self, action: np.ndarray | None = None, step_factor: np.ndarray | None = None,
                               direction_offset_rad: np.ndarray | None = None) -> np.ndarray:
        """CPG mode: world (x, y) (m), (4, 2), where each foot is predicted to touch down next, as
        :meth:`predicted_touchdown_x` in both ground axes: the hip, plus the trunk's planar velocity
        times the time to touchdown, plus the foot's leg-frame (x, y) at touchdown (its stride along
        its step direction, its lateral offset from the hip) turned with the trunk's heading."""
        s = self._state
        leg_xy, t_td = self._mapper.touchdowns_xy(action, step_factor, direction_offset_rad)
        yaw = s.base_rpy[2]
        c, si = np.cos(yaw), np.sin(yaw)
        turn = np.array([[c, si], [-si, c]])
        hip = s.base_position[:2] + a1.HIP_OFFSETS_M[:, :2] @ turn
        return hip + s.base_linear_velocity[:2] * np.asarray(t_td)[:, None] + leg_xy @ turn

    def _foot_velocity_xy(self) -> np.ndarray:
        return self._physics.foot_velocities_xy()

    # ------------------------------------------------------------- observation
    def _observation(self) -> np.ndarray:
        s = self._state
        values = {
            "joint_position": s.joint_position, "joint_velocity": s.joint_velocity,
            "base_rpy": (s.base_rpy * self._rpy_mask) if self._rpy_mask is not None else s.base_rpy,
            "base_linear_velocity": s.base_linear_velocity_body, "base_angular_velocity": s.base_angular_velocity_body,
            "foot_contact": s.foot_contact, "previous_action": self._previous_action,
        }
        net = self._mapper.network
        if net is not None:
            values.update(cpg_r=net.r, cpg_theta=net.theta, cpg_dr=net.dr, cpg_dtheta=net.dtheta)
        if self._use_command:
            values["command"] = self.command_now()
        if self._grid is not None:
            values["heightmap"] = self._perceived(self.heightmap())
        if self._foot_pattern is not None:
            values["foot_heights"] = self._perceived(self.foot_heights())
        if self._landing_pattern is not None:
            values["landing_heights"] = self._perceived(self.landing_heights())
        if self.config.observation.foot_edges:
            values["foot_edges"] = self._edges_ahead_behind(self.feet_world())
        if self.config.observation.landing_edges:
            values["landing_edges"] = self._edges_ahead_behind(self._landing_points())
        obs = self._layout.build(values)
        if self._mirror is not None:
            command = values["command"]  # the command the observation shows
            self._mirrored = turns_right(command) or (self._straight_mirrored and command[1] == 0 and command[2] == 0)
            if self._mirrored:
                obs = self._mirror[0](obs)
        self.raw_observation = obs
        if self.config.observation.noise_std > 0:
            noise = self.np_random.normal(0.0, 1.0, obs.shape) * self._layout.noise_scale
            obs = obs + noise * self.config.observation.noise_std
        return np.clip(obs, self._layout.low, self._layout.high).astype(np.float32)

    def _ground_heights(self, xy: np.ndarray, top_z: float) -> np.ndarray:
        """Terrain heights (m) at the world points ``xy`` (n, 2), vertical ray casts from ``top_z``
        down to −2 m (−2 where a ray meets no terrain)."""
        return self._physics.ground_heights(xy, top_z)

    def _sensed_heights(self, xy: np.ndarray, top_z: float) -> np.ndarray:
        """Terrain heights (m) at the world points ``xy`` from the heightmap's source: the world
        description, or the engine's rays cast down from ``top_z``."""
        if self.config.observation.heightmap_source == "world":
            return self._terrain.world.height_at(xy)
        return self._ground_heights(xy, top_z)

    def _perceived(self, heights: np.ndarray) -> np.ndarray:
        """Height samples with the configured ``heightmap_noise_m`` (from the env's generator)."""
        noise = self.config.observation.heightmap_noise_m
        return heights + self.np_random.normal(0.0, noise, len(heights)) if noise > 0 else heights

    def heightmap(self) -> np.ndarray:
        """Terrain heights (m) relative to the trunk at the grid points, yaw-aligned."""
        pos = self._state.base_position
        heights = self._prefetched("heightmap")
        if heights is None:
            heights = self._sensed_heights(self._heightmap_points(), pos[2] + 1.0)
        clip = self.config.observation.heightmap_clip_m
        return np.minimum(np.maximum(heights - pos[2], -clip), clip)  # np.clip without its call overhead

    def _heightmap_points(self) -> np.ndarray:
        """The heightmap's grid points in the world (n, 2), turned with the trunk's yaw."""
        pos, yaw = self._state.base_position, self._state.base_rpy[2]
        c, s = np.cos(yaw), np.sin(yaw)
        return pos[:2] + self._grid @ np.array([[c, s], [-s, c]])

    def foot_heights(self) -> np.ndarray:
        """Per foot (leg-major, 4 × P), the terrain heights (m) relative to the foot at its
        sample pattern (``ObservationConfig.foot_pattern``), yaw-aligned."""
        return self._heights_around_feet("feet", self._foot_points)

    def _heights_around_feet(self, part: str, points) -> np.ndarray:
        """The prefetched ``part`` (or the heights sensed at ``points()``) relative to each foot's
        height, clipped to the heightmap's clip: (4 P,) leg-major."""
        feet = self.feet_world()
        heights = self._prefetched(part)
        if heights is None:
            heights = self._sensed_heights(points(), float(feet[:, 2].max()) + 1.0)
        clip = self.config.observation.heightmap_clip_m
        relative = heights.reshape(4, -1) - feet[:, 2:3]
        return np.minimum(np.maximum(relative, -clip), clip).reshape(-1)

    def _foot_points(self) -> np.ndarray:
        """The feet's sample points in the world (4 P, 2), leg-major, the pattern turned with the trunk's yaw."""
        return self._pattern_points(self.feet_world()[:, :2], self._foot_pattern)

    def _pattern_points(self, centres_xy: np.ndarray, pattern: np.ndarray) -> np.ndarray:
        """``pattern`` (P, 2; yaw frame) turned with the trunk's yaw around each of the 4 ``centres_xy``:
        (4 P, 2) world points, leg-major."""
        yaw = self._state.base_rpy[2]
        c, s = np.cos(yaw), np.sin(yaw)
        offsets = pattern @ np.array([[c, s], [-s, c]])
        return (centres_xy[:, None, :] + offsets[None]).reshape(-1, 2)

    def landing_heights(self) -> np.ndarray:
        """Per foot (leg-major, 4 × P), the terrain heights (m) relative to the foot at the
        ``landing_pattern`` around its predicted next touchdown point, yaw-aligned."""
        return self._heights_around_feet("landing", self._landing_height_points)

    def _landing_height_points(self) -> np.ndarray:
        """The ``landing_heights`` sample points in the world (4 P, 2), leg-major: the pattern
        around each foot's predicted touchdown (both ground axes, whatever the terrain)."""
        return self._pattern_points(self.predicted_touchdown_xy(), self._landing_pattern)

    def _reset_info(self) -> dict:
        inst = self._terrain.instance
        return {"terrain": inst.as_dict(), "finish_x": inst.finish_x, "command": self._command_info()}

    # ------------------------------------------------------------------ render
    def render(self):
        if self.render_mode == "rgb_array":
            return self._physics.render_frame(self._state.base_position, self.config.render_width,
                                              self.config.render_height)
        if self.render_mode == "human":
            self._physics.update_view(self._state.base_position, self._steps * self.config.control_dt)
        return None

    def close(self):
        self._physics.close()

    # ------------------------------------------------------ public read-only
    @property
    def terrain(self) -> BuiltTerrain | None:
        return self._terrain

    @property
    def client_id(self) -> int:
        """The PyBullet physics client id (PyBullet back end only; see :meth:`sim_handle`)."""
        if self.simulator != "pybullet":
            raise ValueError(f"client_id is PyBullet's; this env simulates with {self.simulator} (use sim_handle())")
        return self._physics.client_id

    def sim_handle(self):
        """The engine's own handle, for sensors of your own: the PyBullet client id, or MuJoCo's
        ``(model, data)`` pair."""
        return self._physics.handle()

    @property
    def dt(self) -> float:
        """The control period (s), as in Gymnasium's MuJoCo envs."""
        return self.config.control_dt

    @property
    def state(self) -> RobotState:
        """The robot state after the last reset or step (do not modify)."""
        return self._state

    @property
    def targets(self) -> Targets | None:
        """The targets of the last control step (None right after a reset)."""
        return self._targets

    @property
    def cpg_network(self):
        """CPG mode's Hopf network (read its r, θ, ṙ, θ̇); None in the other modes."""
        return self._mapper.network

    @property
    def mirrored(self) -> bool:
        """With ``mirror_right_commands``: the last observation is of the mirror world (the
        command turns right) and the next action is mirrored back before it acts."""
        return self._mirrored

    @property
    def applied_action(self) -> np.ndarray:
        """The last step's action as the env took it: checked, and mirrored back to the real
        world when the policy acted in the mirror world (before any action latency)."""
        return self._previous_action.copy()

    def action_term(self, name: str):
        """The action term ``name`` (:mod:`env.action_terms`) this env runs."""
        for term in self._action_terms:
            if term.name == name:
                return term
        raise KeyError(f"no action term {name!r} in this env; it runs: {[t.name for t in self._action_terms]}")

    @property
    def geometry_helpers(self) -> tuple[str, ...]:
        """What in this env's control path reads the true geometry, helpers no robot has: action terms
        (heading assist, footholds, terrain swing, terrain cadence) and the observation's exact edge
        distances (``foot_edges``, ``landing_edges``). Empty for a policy meant for a robot."""
        terms = tuple(t.name for t in self._action_terms if t.reads_true_geometry)
        obs = self.config.observation
        return terms + tuple(name for name in ("foot_edges", "landing_edges") if getattr(obs, name))

    @property
    def action_term_names(self) -> tuple[str, ...]:
        """The action terms this env runs, in order."""
        return tuple(t.name for t in self._action_terms)

    @property
    def observation_layout(self) -> dict[str, slice]:
        """Observation group name → its slice of the observation vector."""
        return dict(self._layout.slices)

    @property
    def action_mapper(self) -> ActionMapper:
        """How actions become targets (for benchmarks that replay the targets)."""
        return self._mapper

    @property
    def episode_steps(self) -> int:
        return self._steps

    @property
    def applied_randomization(self) -> dict:
        """What the randomisation drew at the last reset (friction, added_mass_kg,
        payload_offset_m, motor_strength, latency_s when drawn, scale when below 1); empty when it is off."""
        return dict(self._randomization)

    def sync_state(self) -> RobotState:
        """Re-read the robot state after the robot was moved directly (tests, scripted set-ups)."""
        self._physics.refresh_contacts()
        self._state = self.robot.read_state()
        self._feet_step = -1
        return self._state
