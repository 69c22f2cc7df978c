"""Evaluating a trained policy from its run folder: the code behind ``load_sb3.py`` and the
terrain sweep (one place, so both report the same numbers).

- :func:`replay_config`: the run's config with its ``replay`` section (unless as trained),
  an optional terrain, and exact resets, so every episode depends only on its seed.
- :class:`LoadedPolicy`: model + VecNormalize statistics (``training=False``), deterministic by default.
- :func:`evaluate_episodes`: seeded episodes through :func:`evaluation.rollouts.policy_episode`,
  one row each with the gait metrics, the outcome and the terrain instance.
- :func:`summarise`: the ``eval.json`` summary of such rows.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from analysis.gait_analysis import locomotion_metrics
from cpg.gaits import gait_phases
from env.tasks import PLANAR_FIELDS
from evaluation.actor import actor_module
from evaluation.rollouts import policy_episode
from utils.config import (
    RunFolderError,
    algorithm_class,
    check_model_files,
    check_run_folder,
    deep_merge,
    for_its_mode,
    load_yaml,
    make_env_fn,
)

START_NOISES = ("training", "mild")
MILD_START_NOISE = {"initial_joint_noise_rad": 0.02, "initial_phase_noise_rad": 0.1}
"""The env's standard start states: milder than every shipped policy's training."""
SUCCESS_RULE_DEFAULT = "rear_foot"


def replay_config(config: dict, terrain: str | None = None, terrain_options: dict | None = None,
                  as_trained: bool = False, episode_seconds: float | None = None, start_noise: str = "training",
                  success_rule: str | None = SUCCESS_RULE_DEFAULT) -> dict:
    """The env settings replay uses (see the module docstring); ``terrain`` resets the options;
    ``episode_seconds`` replaces the time limit (e.g. a 10 s policy on a longer mixed course).

    ``start_noise``: ``training`` (default) starts every episode as noisy as training did (the
    replay section's start noise dropped); ``mild`` from the env's standard start states
    (:data:`MILD_START_NOISE`), as the tables before the strict protocol were measured.
    ``success_rule``: the course success rule (``rear_foot``, the strict default: the rear-most
    foot past the last obstacle, then time on the platform without a fall; ``trunk``: the trunk
    past the finish line); None keeps the training config's."""
    if start_noise not in START_NOISES:
        raise ValueError(f"start_noise must be one of {', '.join(START_NOISES)}, got {start_noise!r}")
    overrides = {} if as_trained else deep_merge({}, config.get("replay", {}).get("env", {}))
    overrides.pop("initial_joint_noise_rad", None)
    (overrides.get("action_options") or {}).pop("initial_phase_noise_rad", None)
    if start_noise == "mild":
        overrides["initial_joint_noise_rad"] = MILD_START_NOISE["initial_joint_noise_rad"]
        if config["env"].get("motor_control_mode", "CPG") == "CPG":  # the other modes have no phases
            overrides.setdefault("action_options", {})["initial_phase_noise_rad"] = \
                MILD_START_NOISE["initial_phase_noise_rad"]
    if success_rule is not None:
        overrides.setdefault("task_options", {})["success_rule"] = success_rule
    if terrain:
        overrides["terrain"] = terrain
        overrides["terrain_options"] = {}
    if terrain_options:
        overrides.setdefault("terrain_options", {}).update(terrain_options)
    overrides["exact_reset"] = True
    out = for_its_mode(deep_merge(config, {"env": overrides}))  # a PD run saved before keeps replaying
    out["evaluation"] = {"start_noise": start_noise, "as_trained": bool(as_trained)}
    if terrain:
        out["env"]["terrain_options"] = overrides.get("terrain_options", {})
    if episode_seconds is not None:
        if not (np.isfinite(episode_seconds) and episode_seconds > 0):
            raise ValueError(f"episode seconds must be positive, got {episode_seconds}")
        control_dt = float(out["env"].get("time_step", 0.001)) * int(out["env"].get("action_repeat", 10))
        out["env"]["max_episode_steps"] = int(round(episode_seconds / control_dt))
    return out


def planar_policy(config: dict) -> bool:
    """Whether a run's config tracks a planar command (vx, vy, ω) rather than a forward speed."""
    options = config["env"].get("task_options") or {}
    return config["env"].get("task") == "velocity" and any(options.get(name) is not None for name in PLANAR_FIELDS)


def heading_command(config: dict, vx_m_s: float, heading_rad: float = 0.0) -> dict:
    """``config`` (a replay config of a planar-command policy) driven along a course: the fixed
    command (vx, 0) held for the whole episode, its yaw rate the heading mode's (the command
    turns the trunk back to ``heading_rad``, as a driver holding a heading would; the env does
    not steer)."""
    if not planar_policy(config):
        raise ValueError("a heading command drives a planar-command policy; this one tracks a forward speed")
    if not np.isfinite(vx_m_s):
        raise ValueError(f"the course command must be finite, got {vx_m_s}")
    options = {"command_vx_m_s": float(vx_m_s), "command_vy_m_s": 0.0, "command_heading_rad": float(heading_rad),
               "command_resample_s": None, "zero_command_share": 0.0}
    yaw = (config["env"].get("task_options") or {}).get("command_yaw_rad_s")
    if yaw is None or isinstance(yaw, (int, float)):
        options["command_yaw_rad_s"] = [-1.0, 1.0]  # the heading mode's yaw-rate limit
    return deep_merge(config, {"env": {"task_options": options}})


def parse_command(text: str, planar: bool):
    """``V`` (a forward speed; for a planar policy (V, 0, 0)) or ``VX,VY,WZ`` (planar only)."""
    try:
        values = [float(v) for v in str(text).split(",")]
    except ValueError:
        raise ValueError(f"{text!r} is not a number or VX,VY,WZ") from None
    if len(values) not in (1, 3) or not all(np.isfinite(values)):
        raise ValueError(f"{text!r}: a command is one finite number or three (VX,VY,WZ)")
    if len(values) == 3 and not planar:
        raise ValueError(f"{text!r}: this policy tracks a forward speed only (give one number)")
    if planar:
        return values + [0.0, 0.0] if len(values) == 1 else values
    return values[0]


class LoadedPolicy:
    """A run folder's model and statistics, ready to act on raw observations."""

    def __init__(self, run: Path, best: bool = False, deterministic: bool = True,
                 files: tuple[Path, Path] | None = None):
        """``files``: (model, statistics) to load instead of the folder's own, e.g. a checkpoint."""
        self.run = check_run_folder(run) if files is None else Path(run)
        if files is not None and not (self.run / "config.yaml").is_file():
            raise RunFolderError(f"{self.run} has no config.yaml")
        self.model_path = self.run / ("best/best_model.zip" if best else "model.zip")
        self.stats_path = self.run / ("best/vecnormalize.pkl" if best else "vecnormalize.pkl")
        if files is not None:
            self.model_path, self.stats_path = Path(files[0]), Path(files[1])
        for path in (self.model_path, self.stats_path):
            if not path.is_file():
                raise RunFolderError(f"{path} is missing")
        self.config = load_yaml(self.run / "config.yaml")
        self.deterministic = deterministic
        check_model_files(self.model_path, self.stats_path)
        try:
            self.model = algorithm_class(self.config["algo"]).load(str(self.model_path), device="cpu")
        except Exception as err:  # a truncated or foreign zip fails in many ways inside SB3
            raise RunFolderError(f"cannot load {self.model_path}: {type(err).__name__}: {err}") from None
        # The statistics load against the run's own env (its spaces), closed once loaded: a grid
        # world left open is a gigabyte, and a benchmark loads a policy for each of its rows.
        spaces = DummyVecEnv([make_env_fn(self.config, 0, 0, None)])
        try:
            self.vecnorm = VecNormalize.load(str(self.stats_path), spaces)
        except Exception as err:
            raise RunFolderError(f"cannot load {self.stats_path}: {type(err).__name__}: {err}") from None
        finally:
            spaces.close()
        self.vecnorm.training = False
        self.vecnorm.norm_reward = False
        self._mean, self._squashed = None, False
        if deterministic:
            try:
                self._mean, self._squashed = actor_module(self.model)
            except ValueError:  # e.g. state-dependent exploration: SB3's predict handles it
                pass

    def check_spaces(self, env) -> None:
        """RunFolderError unless the model fits the env's observation and action spaces."""
        m = self.model
        if m.observation_space.shape != env.observation_space.shape or m.action_space.shape != env.action_space.shape:
            raise RunFolderError(
                f"{self.model_path} expects observations {m.observation_space.shape} and actions "
                f"{m.action_space.shape}, the env gives {env.observation_space.shape} / {env.action_space.shape}")

    def act(self, obs: np.ndarray) -> np.ndarray:
        """The action for one raw observation: ``model.predict`` on the normalised observation;
        deterministic actions skip SB3's per-call checks and distribution (the same float32
        network, the same numbers to the bit; ``benchmarks/policy_inference.py`` measures the gain)."""
        normalised = self.vecnorm.normalize_obs(obs[None, :])
        if self._mean is None:
            return self.model.predict(normalised[0], deterministic=self.deterministic)[0]

        with torch.no_grad():
            action = self._mean(torch.as_tensor(normalised, dtype=torch.float32)).numpy()[0]
        if self._squashed:
            return self.model.policy.unscale_action(action)
        return np.clip(action, self.model.action_space.low, self.model.action_space.high)


def evaluate_episodes(policy: LoadedPolicy, config: dict, seeds: list[int], commands: list | None = None,
                      settle_s: float = 1.0, camera=None, gui: bool = False, schedule=None,
                      step_callback=None) -> tuple[list[dict], dict]:
    """Seeded episodes (every seed at every command) in ``config``'s env; the rows and the first
    episode's log. A command is a forward speed or, for a planar-command policy, (vx, vy, ω_z);
    ``schedule`` (:class:`evaluation.rollouts.CommandSchedule`) drives every episode instead;
    ``step_callback`` goes to :func:`evaluation.rollouts.policy_episode` (teleop)."""
    env = make_env_fn(config, 0, seeds[0], None, overrides={"render_mode": "human"} if gui else None)()
    try:
        policy.check_spaces(env)
        dt = env.unwrapped.config.control_dt
        rows, first = [], None
        jobs = [(command, seed) for command in (commands or [None]) for seed in seeds]
        for k, (command, seed) in enumerate(jobs):
            log = policy_episode(env, policy.act, seed, command, camera if k == 0 else None, settle_s=settle_s,
                                 schedule=schedule, step_callback=step_callback)
            metrics = locomotion_metrics(log, dt, settle_s=settle_s, table_phases=gait_phases("trot"))
            metrics["distance_after_settle_m"] = metrics.pop("distance_m")
            # The largest torque the controller sent (the last physics substep of each control step).
            metrics["peak_joint_torque_nm"] = float(np.max(np.abs(log["joint_torque"])))
            rows.append({
                "episode": k, "seed": seed, "return": float(log["return"]), "length": int(log["length"]),
                "fell": log["fell"], "success": log["is_success"], "reached_finish": log["reached_finish"],
                "command": log["command"], "distance_m": log["distance_m"], "terrain_instance": log["terrain"],
                "randomization": log["randomization"], "pushes": log["pushes"], "fall": log["fall"], **metrics,
                **planar_errors(log),
            })
            first = first or log
    finally:
        env.close()
    return rows, first


def fall_summary(rows: list[dict]) -> dict:
    """The falls of episode rows (their ``fall`` records) counted by the fall test's cause and by
    the section under the trunk: ``{"causes": {cause: n}, "sections": {section: n}}``, a fall
    counted once under every cause that held at it."""
    causes, sections = {}, {}
    for fall in (r["fall"] for r in rows if r.get("fall")):
        for cause in fall["causes"]:
            causes[cause] = causes.get(cause, 0) + 1
        section = str(fall["section"])
        sections[section] = sections.get(section, 0) + 1
    return {"causes": dict(sorted(causes.items())), "sections": dict(sorted(sections.items()))}


def falls_text(falls: int, by: dict) -> str:
    """``7 falls (pitch 5, roll 3)``: a count of falls and the fall test's causes that held at them
    (:func:`fall_summary`), the most frequent first."""
    causes = ", ".join(f"{name} {n}" for name, n in sorted(by["causes"].items(), key=lambda kv: (-kv[1], kv[0])))
    return f"{falls} falls" + (f" ({causes})" if causes else "")


def episode_outcomes(policy: LoadedPolicy, config: dict, seeds: list[int], commands: list | None = None) -> list[dict]:
    """Seeded episodes without the gait log (checkpoint selection): success, fall, return,
    distance, length, command and tracking error (``|settled speed − command|``, NaN without a
    velocity command; a planar command: :func:`planar_score` of its per-axis errors) per seed, in
    ``config``'s env with exact resets; ``commands`` (one per seed) fixes each episode's command
    instead of the env's draw."""
    env = make_env_fn(config, 0, seeds[0], None)()
    try:
        policy.check_spaces(env)
        rows = []
        for k, seed in enumerate(seeds):
            log = policy_episode(env, policy.act, seed, None if commands is None else commands[k], record=False)
            planar = planar_errors(log)
            tracking = planar_score(planar["planar_error"]) if planar else abs(log["settled_speed_m_s"] - log["command"])
            rows.append({"seed": seed, "success": log["is_success"], "fell": log["fell"], "return": float(log["return"]),
                         "distance_m": log["distance_m"], "length": int(log["length"]), "command": log["command"],
                         "tracking_error_m_s": tracking, "fall": log["fall"], **planar})
    finally:
        env.close()
    return rows


def planar_errors(log: dict) -> dict:
    """A planar-command episode's settled velocity and its per-axis error |v − c| (vx m/s, vy
    m/s, ω_z rad/s); {} for other episodes."""
    if "settled_velocity" not in log:
        return {}
    velocity = [float(v) for v in log["settled_velocity"]]
    if "segments" in log:  # a scripted drive: the error is the segments' mean, each against its own command
        errors = np.array([seg["error"] for seg in log["segments"]], dtype=float)
        error = np.nanmean(errors, axis=0).tolist() if np.any(np.isfinite(errors)) else [float("nan")] * 3
        return {"settled_velocity": velocity, "planar_error": error, "segments": log["segments"]}
    return {"settled_velocity": velocity, "planar_error": [abs(v - c) for v, c in zip(velocity, log["command"])]}


YAW_ERROR_WEIGHT_M_PER_RAD = 0.75
"""How a yaw-rate error counts against a velocity error in one planar tracking score: the ratio of
the tracking bands 0.15 m/s and 0.2 rad/s."""


def planar_score(error) -> float:
    """One planar tracking error (m/s) for checkpoint selection: the largest of |e_vx|, |e_vy| and
    ``YAW_ERROR_WEIGHT_M_PER_RAD`` · |e_ω|."""
    return float(max(error[0], error[1], YAW_ERROR_WEIGHT_M_PER_RAD * error[2]))


PLANAR_AXES = ("vx_m_s", "vy_m_s", "yaw_rate_rad_s")


def planar_summary(episodes: list[dict]) -> dict:
    """Per axis, the mean and max settled error of planar-command episodes (NaN episodes, which
    ended before the settle, count as failures through ``falls``)."""
    errors = np.array([e["planar_error"] for e in episodes], dtype=float)
    out = {}
    for k, axis in enumerate(PLANAR_AXES):
        col = errors[:, k][np.isfinite(errors[:, k])]
        out[f"tracking_error_mean_{axis}"] = float(col.mean()) if col.size else float("nan")
        out[f"tracking_error_max_{axis}"] = float(col.max()) if col.size else float("nan")
    return out


def summarise(episodes: list[dict], config: dict, run: Path, model_path: Path, deterministic: bool) -> dict:
    """The ``eval.json`` summary of evaluation rows."""
    if episodes and "planar_error" in episodes[0]:
        return _summarise_planar(episodes, config, run, model_path, deterministic)
    def mean(key):
        values = np.array([e[key] for e in episodes], dtype=float)
        return float(np.nanmean(values)) if np.any(np.isfinite(values)) else float("nan")

    speeds = np.array([e["forward_speed_m_s"] for e in episodes])
    commands = np.array([e["command"] for e in episodes])
    summary = {
        "run": str(run),
        "model": str(model_path),
        "episodes": len(episodes),
        "deterministic": deterministic,
        "terrain": config["env"].get("terrain"),
        "terrain_options": config["env"].get("terrain_options", {}),
        "command": float(commands[0]) if np.all(commands == commands[0]) and np.isfinite(commands[0]) else (
            commands.tolist() if np.any(np.isfinite(commands)) else None),
        "return_mean": mean("return"),
        "return_std": float(np.std([e["return"] for e in episodes])),
        "episode_length_mean": mean("length"),
        "forward_speed_mean": float(np.mean(speeds)),
        "forward_speed_std": float(np.std(speeds)),
        "distance_mean": mean("distance_m"),
        "falls": int(sum(e["fell"] for e in episodes)),
        "falls_by": fall_summary(episodes),
        "success_rate": float(np.mean([e["success"] for e in episodes])),
        "success_definition": ("non-flat terrain: the trunk passed the finish line (finish_margin_m beyond the "
                               "finish platform's start) without a fall in the episode; flat: no fall"),
        "cost_of_transport_mean": mean("cost_of_transport"),
        "lateral_drift_ratio_mean": mean("lateral_drift_ratio"),
        "yaw_drift_rad_mean": mean("yaw_drift_rad"),
        "duty_factor_mean": _column_means([e["duty_factor"] for e in episodes]),
        "stance_duration_mean_s": mean("stance_duration_mean_s"),
        "swing_duration_mean_s": mean("swing_duration_mean_s"),
        "touchdown_phase_offsets_mean": _column_means([e["touchdown_phase_offsets"] for e in episodes]),
        "zmp_margin_mean_m": mean("zmp_margin_mean_m"),
        "com_margin_mean_m": mean("com_margin_mean_m"),
        **provenance(episodes, config),
        "per_episode": episodes,
    }
    task = config["env"].get("task_options") or {}
    if task.get("success_rule") == "rear_foot":
        summary["success_definition"] = (
            f"non-flat terrain: the rear-most foot {task.get('rear_foot_margin_m', 0.05)} m past the last obstacle "
            f"(the finish platform's start), then {task.get('finish_hold_s', 0.5)} s on the platform, without a fall "
            "in the episode; flat: no fall")
    summary["success_rule"] = task.get("success_rule", "trunk")
    if np.all(np.isfinite(commands)):
        summary["tracking_error_mean_m_s"] = float(np.mean(np.abs(speeds - commands)))
        summary["tracking_error_max_m_s"] = float(np.max(np.abs(speeds - commands)))
    return summary


def _summarise_planar(episodes: list[dict], config: dict, run: Path, model_path: Path, deterministic: bool) -> dict:
    """:func:`summarise` for planar commands: the command per episode as (vx, vy, ω_z) and the
    per-axis tracking errors in place of the forward-speed ones."""
    forward = [{**{k: v for k, v in e.items() if k != "planar_error"}, "command": float("nan")} for e in episodes]
    summary = summarise(forward, config, run, model_path, deterministic)
    commands = [e["command"] for e in episodes]
    summary["command"] = commands[0] if all(c == commands[0] for c in commands) else commands
    summary["commands"] = _distinct(commands)
    summary["per_episode"] = episodes
    summary.update(planar_summary(episodes))
    return summary


def provenance(episodes: list[dict], config: dict) -> dict:
    """What an ``eval.json`` was measured on, under the names outside tools read: the ``seeds``
    (sorted integers), the distinct ``commands``, the ``start_noise`` of the replay env, and the
    ``git_commit`` of the code (``git_dirty`` when the working tree had changes)."""
    env = config["env"]
    action = env.get("action_options") or {}
    commit, dirty = _git_state()
    noise = {"initial_joint_noise_rad": float(env.get("initial_joint_noise_rad", 0.02)),
             "initial_phase_noise_rad": float(action.get("initial_phase_noise_rad", 0.1))}
    return {"seeds": sorted({int(e["seed"]) for e in episodes}),
            "commands": _distinct([e["command"] for e in episodes]),
            "start_noise": {**noise, "setting": config.get("evaluation", {}).get("start_noise", "training")},
            "git_commit": commit, "git_dirty": dirty}


def _distinct(commands: list) -> list | None:
    out = []
    for c in commands:
        c = c if isinstance(c, list) else (None if c is None or c != c else float(c))
        if c is not None and c not in out:
            out.append(c)
    return out or None


def _git_state() -> tuple[str | None, bool | None]:
    """(HEAD's commit, whether tracked files differ from it) of this checkout; (None, None) outside git."""
    root = Path(__file__).resolve().parent.parent
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10)
        diff = subprocess.run(["git", "diff", "--quiet", "HEAD"], cwd=root, capture_output=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None, None
    if head.returncode != 0:
        return None, None
    return head.stdout.strip(), diff.returncode != 0


def _column_means(rows) -> list:
    """Per-leg means over episodes, ignoring NaN (None where a leg has no value at all)."""
    arr = np.array(rows, dtype=float)
    return [float(np.mean(col[np.isfinite(col)])) if np.any(np.isfinite(col)) else None for col in arr.T]


def jsonable(value):
    """``json.dumps(default=...)`` for numpy scalars and arrays."""
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.bool_):
        return bool(value)
    raise TypeError(f"not JSON serialisable: {type(value)}")
