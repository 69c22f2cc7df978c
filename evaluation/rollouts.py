"""Rollouts in the env's world: hand-tuned CPG gaits (``run_cpg.py``, the gait table, the
terrain sweep) and trained policies (``load_sb3.py``, the terrain sweep).

A hand-tuned gait runs through the env's CPG action mode with ``cpg_action="stride_scale"``
at one physics step per env step (1 kHz logs): the same robot, terrain builder, CPG
planner, controller and fall test as a policy. Its stride ramp and closed-loop heading
correction set the per-leg stride scales, the only input the gait takes.
"""

from __future__ import annotations

import dataclasses
from dataclasses import asdict, dataclass, field

import numpy as np

from analysis.gait_analysis import locomotion_metrics, yaw_from_quaternion
from cpg.gaits import gait_phases
from cpg.heading import HeadingCorrection
from cpg.hopf import CPGParams
from cpg.steering import leg_strides, nominal_speed_m_s
from env import a1, kinematics
from env.actions import stride_centres_m
from env.quadruped_gym_env import SIMULATORS, QuadrupedGymEnv
from env.terrain import TerrainConfig, TileTerrainConfig, is_terrain_config


@dataclass(frozen=True)
class RolloutConfig:
    """How a hand-tuned CPG gait is run.

    duration_s: simulated time (s); the rollout stops early at a fall.
    seed: perturbs the oscillators' initial phases (± ``phase_noise_rad``) and draws the
        ground friction from ``friction_range``.
    cartesian_pd: add Cartesian PD on the foot targets to the joint PD.
    ramp_s: the stride rises linearly from 0 to its full length over this time, so fast
        gaits start from a stand instead of a lurch.
    terrain: the env terrain the gait walks on (its friction is replaced by the drawn one).
    task: the env task (its fall test ends the rollout; on non-flat terrain it defines
        reaching the finish).
    randomization: the env's randomisation (a dict of ``RandomizationConfig`` fields, or
        False), e.g. a payload or pushes for the robustness benchmark.
    action_latency_steps: physics steps (1 ms each) the stride input takes effect late.
    initial_yaw_rad: the trunk starts turned by this yaw about the vertical (rad), e.g. to see
        the heading correction steer back.
    simulator: ``pybullet`` (the default) or ``mujoco`` (:mod:`env.mujoco_env`, the optional
        extra; every terrain, no window or video).
    lateral_m_s / turn_rate_rad_s: steer the gait (:mod:`cpg.steering`): the trunk moves
        sideways at this speed (m/s, + = left) and turns at this rate (rad/s, + = left) on
        top of walking ahead at the gait's nominal speed, through the CPG's step-direction
        channel; the heading correction (if on) then holds the yaw on turn_rate · t instead
        of steering back to the start line. Both 0 (default): the sagittal gait.
    """

    duration_s: float = 10.0
    seed: int = 0
    cartesian_pd: bool = False
    friction_range: tuple[float, float] = (0.8, 1.0)
    ramp_s: float = 0.5
    phase_noise_rad: float = 0.3
    heading: HeadingCorrection = field(default_factory=HeadingCorrection)
    terrain: TerrainConfig | TileTerrainConfig = field(default_factory=TerrainConfig)
    task: str = "forward"
    robot: a1.RobotConfig = field(default_factory=a1.RobotConfig)
    randomization: dict | bool = False
    action_latency_steps: int = 0
    initial_yaw_rad: float = 0.0
    simulator: str = "pybullet"
    lateral_m_s: float = 0.0
    turn_rate_rad_s: float = 0.0

    @property
    def steered(self) -> bool:
        return self.lateral_m_s != 0.0 or self.turn_rate_rad_s != 0.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.lateral_m_s) and abs(self.lateral_m_s) <= 1.0
                and np.isfinite(self.turn_rate_rad_s) and abs(self.turn_rate_rad_s) <= 3.0):
            raise ValueError(f"lateral_m_s must lie within +-1 m/s and turn_rate_rad_s within +-3 rad/s, got "
                             f"{self.lateral_m_s}, {self.turn_rate_rad_s}")
        if self.simulator not in SIMULATORS:
            raise ValueError(f"unknown simulator {self.simulator!r}; known: {', '.join(SIMULATORS)}")
        if not (np.isfinite(self.initial_yaw_rad) and abs(self.initial_yaw_rad) <= np.pi):
            raise ValueError(f"initial_yaw_rad must be within +-pi, got {self.initial_yaw_rad}")
        if not (np.isfinite(self.duration_s) and self.duration_s > 0):
            raise ValueError(f"duration must be positive, got {self.duration_s}")
        lo, hi = self.friction_range
        if not (0 < lo <= hi):
            raise ValueError(f"friction_range must satisfy 0 < low <= high, got {self.friction_range}")
        if not is_terrain_config(self.terrain):
            raise ValueError(f"terrain must be a terrain config, got {self.terrain!r}")


LOG_KEYS = (
    "t", "base_position", "base_orientation", "base_velocity", "base_angular_velocity",
    "joint_position", "joint_position_desired", "joint_velocity", "joint_torque",
    "foot_position", "foot_position_desired", "foot_position_world", "foot_contact",
    "foot_normal_force", "link_com_position", "cpg_r", "cpg_theta", "cpg_dr", "cpg_dtheta",
)


def cpg_gait_env(params: CPGParams, config: RolloutConfig, gui: bool = False) -> QuadrupedGymEnv:
    """The env a hand-tuned gait runs in: CPG mode, stride-scale actions, 1 ms steps."""
    friction = np.random.default_rng(config.seed).uniform(*config.friction_range)
    robot = {f.name: getattr(config.robot, f.name) for f in dataclasses.fields(config.robot) if f.name != "time_step_s"}
    return QuadrupedGymEnv(
        simulator=config.simulator, motor_control_mode="CPG", task=config.task, terrain=dataclasses.replace(config.terrain, friction=friction),
        render_mode="human" if gui else None, time_step=config.robot.time_step_s, action_repeat=1,
        action_options={"cpg": params, "cpg_action": "stride_scale", "initial_phase_noise_rad": config.phase_noise_rad,
                        "cpg_cartesian_pd": config.cartesian_pd, "cpg_steering": config.steered},
        robot_options=robot, initial_joint_noise_rad=0.0, randomization=config.randomization,
        action_latency_steps=config.action_latency_steps,
    )


def run_cpg_rollout(params: CPGParams, config: RolloutConfig, gui: bool = False, frame_callback=None) -> dict:
    """Simulate the gait; the log holds 1 kHz arrays keyed by :data:`LOG_KEYS` and the outcome.

    ``frame_callback(client, robot, t)`` is called after every physics step (for video).
    """
    env = cpg_gait_env(params, config, gui)
    try:
        return _simulate(env, config, frame_callback)
    finally:
        env.close()


def _simulate(env: QuadrupedGymEnv, config: RolloutConfig, frame_callback) -> dict:
    dt = env.config.control_dt
    _, reset_info = env.reset(seed=config.seed)
    if config.initial_yaw_rad:
        start = env.state
        env.robot.reset(joint_position=start.joint_position, base_position=start.base_position,
                        base_orientation=kinematics.yaw_quaternion_xyzw(config.initial_yaw_rad))
        env.sync_state()
    state = env.state
    yaw = yaw0 = state.base_rpy[2]
    log = {key: [] for key in LOG_KEYS}
    fell_at, info = None, {"reached_finish": False, "distance": 0.0}
    direction, stride = _steering(env, config)
    for i in range(int(round(config.duration_s / dt))):
        ramp = min(1.0, (i * dt) / config.ramp_s) if config.ramp_s > 0 else 1.0
        if config.steered:
            heading = config.heading.step_scale(0.0, yaw - yaw0 - config.turn_rate_rad_s * i * dt)
        else:
            heading = config.heading.step_scale(state.base_position[1], yaw)
        scale = np.clip(ramp * heading * stride - 1.0, -1.0, 1.0)
        action = scale if direction is None else np.concatenate([scale, direction])
        _, _, terminated, _, info = env.step(action)
        state = env.state
        yaw = yaw + float(np.angle(np.exp(1j * (state.base_rpy[2] - yaw))))
        _append(log, (i + 1) * dt, env)
        if frame_callback is not None:
            frame_callback(env.client_id, env.robot, (i + 1) * dt)
        if info["fell"]:
            fell_at = (i + 1) * dt
        if terminated:
            break
    out = {key: np.asarray(value) for key, value in log.items()}
    out["link_mass"] = env.robot.link_masses()
    out["friction"] = np.float64(reset_info["terrain"]["friction"])
    out["fell_at"] = np.float64(np.nan if fell_at is None else fell_at)
    out["reached_finish"] = np.bool_(info["reached_finish"])
    out["distance_m"] = np.float64(info["distance"])
    return out


def _fall_record(base, info: dict, t: float) -> dict | None:
    """Where and why an episode fell (its last step's ``info``), None if it did not."""
    if not info.get("fell", False):
        return None
    s = base.state
    return {"causes": list(info["fall_causes"]), "section": info.get("fall_section"),
            "position_m": [float(v) for v in s.base_position], "rpy_rad": [float(v) for v in s.base_rpy],
            "time_s": float(t)}


def _steering(env: QuadrupedGymEnv, config: RolloutConfig) -> tuple[np.ndarray | None, np.ndarray]:
    """The steering channel's actions (4,) and the stride scales (4,) of a steered gait
    (:func:`cpg.steering.leg_strides` at the gait's nominal speed), or (None, ones)."""
    if not config.steered:
        return None, np.ones(4)
    params = env.config.action.cpg
    nominal = nominal_speed_m_s(params)
    psi, stride = leg_strides(nominal, config.lateral_m_s, config.turn_rate_rad_s, nominal, stride_centres_m(params))
    return psi / env.config.action.cpg_steering_max_rad, stride


def _append(log: dict, t: float, env: QuadrupedGymEnv) -> None:
    state, targets, net = env.state, env.targets, env.cpg_network
    q = state.joint_position
    rot = kinematics.quaternion_xyzw_to_matrix(state.base_orientation)
    coms = kinematics.link_centres_of_mass(q, state.base_position, rot)
    log["t"].append(t)
    log["base_position"].append(state.base_position)
    log["base_orientation"].append(state.base_orientation)
    log["base_velocity"].append(state.base_linear_velocity)
    log["base_angular_velocity"].append(state.base_angular_velocity)
    log["joint_position"].append(q)
    log["joint_position_desired"].append(np.array(targets.joint_rows[-1]))
    log["joint_velocity"].append(state.joint_velocity)
    log["joint_torque"].append(state.joint_torque)
    log["foot_position"].append(kinematics.forward_kinematics(q.reshape(4, 3), kinematics.LEGS))
    log["foot_position_desired"].append(np.array(targets.feet[-1]))
    log["foot_position_world"].append(coms[kinematics.FOOT_COM_ROWS])
    log["foot_contact"].append(state.foot_contact)
    log["foot_normal_force"].append(state.foot_normal_force)
    log["link_com_position"].append(coms)
    log["cpg_r"].append(net.r)
    log["cpg_theta"].append(net.theta)
    log["cpg_dr"].append(net.dr)
    log["cpg_dtheta"].append(net.dtheta)


def rollout_metrics(params: CPGParams, config: RolloutConfig, log: dict, settle_s: float = 1.0) -> dict:
    """The metrics of a CPG rollout (see :func:`analysis.gait_analysis.locomotion_metrics`) and what was commanded."""
    metrics = locomotion_metrics(log, config.robot.time_step_s, settle_s=settle_s, table_phases=gait_phases(params.gait))
    metrics["distance_after_settle_m"] = metrics.pop("distance_m")
    fell_at = float(log["fell_at"])
    fell = bool(np.isfinite(fell_at))
    metrics.update(
        fell=fell,
        fell_at_s=fell_at if fell else None,
        terrain=config.terrain.name,
        terrain_options={k: v for k, v in asdict(config.terrain).items() if k != "name"},
        distance_m=float(log["distance_m"]),
        reached_finish=bool(log["reached_finish"]) and not fell,
        gait_table_phases=gait_phases(params.gait).tolist(),
        commanded_duty_factor=params.duty_factor,
        commanded_frequency_hz=params.frequency_hz,
        commanded=asdict(params),
        heading_correction=config.heading.enabled,
        commanded_lateral_m_s=config.lateral_m_s,
        commanded_turn_rate_rad_s=config.turn_rate_rad_s,
        **body_velocity_means(log, settle_s),
        cartesian_pd=config.cartesian_pd,
        seed=config.seed,
        ground_friction=float(log["friction"]),
        stability_margin_note=(
            "zmp_margin_mean_m: signed distance (m, + inside) from the ZMP of the multi-body formula "
            "(all link masses, link accelerations from smoothed finite differences) to the support polygon "
            "of the feet in contact, averaged over samples with at least one foot down; with one or two feet "
            "down the polygon is a point or segment and the margin is never positive. com_margin_mean_m: the "
            "same for the centre-of-mass projection (quasi-static)."
        ),
    )
    return metrics


def body_velocity_means(log: dict, settle_s: float = 1.0) -> dict:
    """Mean trunk velocity in the heading frame after ``settle_s`` (s): forward and lateral
    speed (m/s; + = left) from the world velocity turned by each sample's yaw, and the yaw
    rate (rad/s; + = left) from the unwrapped yaw's change over that time."""
    t = np.asarray(log["t"])
    keep = t >= settle_s
    if keep.sum() < 2:
        return {"body_forward_speed_m_s": float("nan"), "body_lateral_speed_m_s": float("nan"),
                "turn_rate_rad_s": float("nan")}
    yaw = yaw_from_quaternion(np.asarray(log["base_orientation"])[keep])
    v = np.asarray(log["base_velocity"])[keep]
    c, si = np.cos(yaw), np.sin(yaw)
    return {"body_forward_speed_m_s": float(np.mean(c * v[:, 0] + si * v[:, 1])),
            "body_lateral_speed_m_s": float(np.mean(-si * v[:, 0] + c * v[:, 1])),
            "turn_rate_rad_s": float((yaw[-1] - yaw[0]) / (t[keep][-1] - t[keep][0]))}


POLICY_LOG_KEYS = ("t", "base_position", "base_orientation", "base_velocity", "joint_position", "joint_velocity",
                   "joint_torque", "foot_contact", "foot_position", "foot_position_world", "link_com_position",
                   "energy_j")


def policy_episode(env, act, seed: int | None, command=None, frame_callback=None,
                   record: bool = True, settle_s: float = 1.0, schedule=None, step_callback=None) -> dict:
    """One episode of ``act(observation) -> action`` in ``env`` (a time-limited QuadrupedGymEnv).

    The one policy rollout of the project (``load_sb3.py``, the periodic evaluation of
    ``run_sb3.py``, the terrain sweep). With ``record`` the result holds control-rate arrays
    keyed by :data:`POLICY_LOG_KEYS` for the gait analysis; link positions come from the
    kinematic chain, not from extra PyBullet queries, so the episode is the env's own dynamics.
    Always: ``dt`` (control step, s), ``return``, ``length``, ``fell``, ``is_success``, ``reached_finish``, ``command``,
    ``distance_m``, ``settled_speed_m_s`` (forward base displacement / time after the first
    ``settle_s``, as :func:`analysis.gait_analysis.locomotion_metrics` measures it; NaN for an
    episode that ends sooner), the episode's ``terrain`` instance, the ``randomization`` drawn
    at its reset, its ``pushes`` (time s, Δv_x, Δv_y m/s) and its ``fall``: None, or at the fall
    the fall test's ``causes`` (:data:`env.tasks.FALL_CAUSES`), the ``section`` under the trunk (a
    course's section, a tile's kind), the trunk's ``position_m`` and ``rpy_rad`` and ``time_s``.

    With a planar command (``TaskConfig.planar``) ``command`` is (vx, vy, ω_z) and the result
    adds ``settled_velocity`` (the mean body-frame vx, vy and yaw rate after ``settle_s``) and,
    for a ``schedule`` (:class:`CommandSchedule`: the command changes at given times),
    ``segments``: per segment its command and the mean velocities after its first
    ``settle_s``. ``step_callback(env, t)``, called before every step, may change the
    command (teleop).
    """
    base = env.unwrapped
    planar = base.config.task.planar
    if schedule is not None and not planar:
        raise ValueError("a command schedule needs a planar-command policy (task command_vx_m_s / _vy_ / _yaw_)")
    first = schedule.command_at(0.0) if schedule is not None else command
    obs, reset_info = env.reset(seed=seed, options=None if first is None else {"command": first})
    log = {k: [] for k in POLICY_LOG_KEYS} if record else None
    total, steps, info, pushes = 0.0, 0, {}, []
    dt = base.config.control_dt
    settle_steps = int(round(settle_s / dt)) + 1
    settled_x = None
    body, commanded, drawn = [], [], []
    while True:
        t = steps * dt
        if schedule is not None:
            wanted = schedule.command_at(t)
            if not np.array_equal(wanted, base.command):
                base.set_command(wanted)
        if step_callback is not None:
            step_callback(env, t)
        obs, reward, terminated, truncated, info = env.step(act(obs))
        if planar:
            s = base.state
            body.append([s.base_linear_velocity_body[0], s.base_linear_velocity_body[1],
                         s.base_angular_velocity_body[2]])
            commanded.append(np.asarray(base.command_now(), dtype=float))
            drawn.append(np.asarray(base.command, dtype=float))
        total += reward
        steps += 1
        if steps == settle_steps:
            settled_x = float(base.state.base_position[0])
        if "push_velocity_m_s" in info:
            pushes.append([(steps - 1) * dt, *map(float, info["push_velocity_m_s"])])
        if record:
            _append_policy(log, steps * dt, base.state, info)
        if frame_callback is not None:
            frame_callback(base.client_id, base.robot, steps * dt)
        if terminated or truncated:
            break
    out = {k: np.asarray(v) for k, v in log.items()} if record else {}
    if record:
        out["link_mass"] = base.robot.link_masses()
    out.update({"return": total, "length": steps, "fell": bool(info.get("fell", False)),
                "is_success": bool(info.get("is_success", False)),
                "reached_finish": bool(info.get("reached_finish", False)),
                "command": _episode_command(base, info),
                "distance_m": float(info.get("distance", 0.0)),
                "settled_speed_m_s": float("nan") if settled_x is None or steps == settle_steps else
                (float(base.state.base_position[0]) - settled_x) / ((steps - settle_steps) * dt),
                "terrain": reset_info["terrain"], "dt": dt, "randomization": base.applied_randomization,
                "pushes": pushes, "fall": _fall_record(base, info, steps * dt)})
    if planar:
        out.update(_planar_tracking(np.array(body), settle_steps - 1, schedule, dt))
        if schedule is None and len(drawn) > 1 and not all(np.array_equal(d, drawn[0]) for d in drawn):
            out["segments"] = _resampled_segments(np.array(body), np.array(commanded), np.array(drawn),
                                                  settle_steps - 1, dt)
    return out


def _resampled_segments(body: np.ndarray, commanded: np.ndarray, drawn: np.ndarray, settle: int, dt: float) -> list:
    """Per run of one drawn command (``command_resample_s``): its mean body-frame (vx, vy, ω_z)
    after ``settle`` steps against the mean command in force over the same steps (the heading
    mode's yaw rate changes within a run), as a schedule's segments are measured."""
    nan3 = [float("nan")] * 3
    changes = [0, *[k for k in range(1, len(drawn)) if not np.array_equal(drawn[k], drawn[k - 1])], len(drawn)]
    segments = []
    for start, stop in zip(changes[:-1], changes[1:]):
        lo = start + settle
        if stop - lo < 2:
            continue  # drawn too late to settle (the episode ended first): nothing to measure
        velocity, command = body[lo:stop].mean(axis=0).tolist(), commanded[lo:stop].mean(axis=0).tolist()
        segments.append({"segment": len(segments), "t_start_s": start * dt, "t_stop_s": stop * dt, "command": command,
                         "velocity": velocity, "error": [abs(v - c) for v, c in zip(velocity, command)],
                         "steps_measured": stop - lo})
    if not segments:
        segments.append({"segment": 0, "t_start_s": 0.0, "t_stop_s": len(drawn) * dt, "command": drawn[0].tolist(),
                         "velocity": nan3, "error": nan3, "steps_measured": 0})
    return segments


def _episode_command(base, info: dict):
    """The episode's command: a forward speed (m/s), the planar (vx, vy, ω_z) as a list, or NaN."""
    if base.config.task.name != "velocity":
        return float("nan")
    command = info.get("command", np.nan)
    return [float(c) for c in command] if base.config.task.planar else float(command)


def _planar_tracking(body: np.ndarray, settle: int, schedule, dt: float) -> dict:
    """Mean body-frame (vx, vy, ω_z) after ``settle`` steps, over the episode and per schedule segment."""
    nan3 = [float("nan")] * 3
    out = {"settled_velocity": body[settle:].mean(axis=0).tolist() if len(body) > settle + 1 else nan3}
    if schedule is None:
        return out
    segments = []
    for k, (start, stop, command) in enumerate(schedule.segments()):
        lo, hi = int(round(start / dt)) + settle, min(int(round(stop / dt)), len(body))
        mean = body[lo:hi].mean(axis=0).tolist() if hi - lo >= 2 else nan3
        segments.append({"segment": k, "t_start_s": start, "t_stop_s": stop, "command": list(map(float, command)),
                         "velocity": mean, "error": [abs(m - c) for m, c in zip(mean, command)],
                         "steps_measured": max(hi - lo, 0)})
    out["segments"] = segments
    return out


@dataclass(frozen=True)
class CommandSchedule:
    """A scripted drive: rows ``t vx vy wz`` (s, m/s, m/s, rad/s), each command held from its
    time until the next row's; the last one until ``end_s``."""

    times_s: tuple[float, ...]
    commands: tuple[tuple[float, float, float], ...]
    end_s: float

    def __post_init__(self) -> None:
        t = np.asarray(self.times_s, dtype=float)
        if len(t) == 0 or len(t) != len(self.commands):
            raise ValueError("a command schedule needs at least one row of t vx vy wz")
        if t[0] != 0.0 or np.any(np.diff(t) <= 0) or not np.all(np.isfinite(t)):
            raise ValueError(f"schedule times must start at 0 and increase, got {t.tolist()}")
        c = np.asarray(self.commands, dtype=float)
        if c.shape != (len(t), 3) or not np.all(np.isfinite(c)):
            raise ValueError("every schedule row needs four finite numbers: t vx vy wz")
        if not (np.isfinite(self.end_s) and self.end_s > t[-1]):
            raise ValueError(f"the schedule must end after its last row ({t[-1]} s), got {self.end_s}")

    @classmethod
    def from_text(cls, text: str, end_s: float | None = None, name: str = "schedule") -> "CommandSchedule":
        """Rows ``t vx vy wz`` separated by spaces or commas; ``#`` starts a comment. Without
        ``end_s`` the last command is held as long as the gap before it (or 5 s)."""
        rows = []
        for number, line in enumerate(text.splitlines(), 1):
            line = line.split("#", 1)[0].replace(",", " ").strip()
            if not line:
                continue
            try:
                values = [float(v) for v in line.split()]
            except ValueError:
                raise ValueError(f"{name} line {number}: not numbers: {line!r}") from None
            if len(values) != 4:
                raise ValueError(f"{name} line {number}: expected 4 numbers (t vx vy wz), got {len(values)}")
            rows.append(values)
        if not rows:
            raise ValueError(f"{name}: no rows (t vx vy wz)")
        times = tuple(r[0] for r in rows)
        if end_s is None:
            end_s = times[-1] + (times[-1] - times[-2] if len(times) > 1 else 5.0)
        return cls(times, tuple(tuple(r[1:]) for r in rows), float(end_s))

    def command_at(self, t_s: float) -> np.ndarray:
        k = int(np.searchsorted(np.asarray(self.times_s), t_s + 1e-9, side="right")) - 1
        return np.array(self.commands[max(k, 0)], dtype=float)

    def path(self, dt_s: float = 0.01, start_xy_yaw=(0.0, 0.0, 0.0)) -> np.ndarray:
        """(N, 2) world x, y (m) of a trunk that tracks the schedule exactly from ``start_xy_yaw``:
        the commanded body velocity turned by the integrated yaw (the figure a drive should draw)."""
        x, y, yaw = (float(v) for v in start_xy_yaw)
        points = [(x, y)]
        for k in range(int(round(self.end_s / dt_s))):
            vx, vy, wz = self.command_at(k * dt_s)
            c, s = np.cos(yaw), np.sin(yaw)
            x, y = x + (c * vx - s * vy) * dt_s, y + (s * vx + c * vy) * dt_s
            yaw += wz * dt_s
            points.append((x, y))
        return np.array(points)

    def segments(self):
        """(start s, stop s, command) per row."""
        stops = list(self.times_s[1:]) + [self.end_s]
        return [(float(a), float(b), c) for a, b, c in zip(self.times_s, stops, self.commands)]


def _append_policy(log: dict, t: float, s, info: dict) -> None:
    rot = kinematics.quaternion_xyzw_to_matrix(s.base_orientation)
    coms = kinematics.link_centres_of_mass(s.joint_position, s.base_position, rot)
    log["t"].append(t)
    log["base_position"].append(s.base_position)
    log["base_orientation"].append(s.base_orientation)
    log["base_velocity"].append(s.base_linear_velocity)
    log["joint_position"].append(s.joint_position)
    log["joint_velocity"].append(s.joint_velocity)
    log["joint_torque"].append(s.joint_torque)
    log["foot_contact"].append(s.foot_contact)
    log["foot_position"].append(kinematics.forward_kinematics(s.joint_position.reshape(4, 3), kinematics.LEGS))
    log["foot_position_world"].append(coms[kinematics.FOOT_COM_ROWS])
    log["link_com_position"].append(coms)
    log["energy_j"].append(info["energy_j"])
