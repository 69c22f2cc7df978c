"""One training of a run folder: the loop behind ``run_sb3.py`` and every trial of ``tune_sb3.py``.

:func:`train` reads as its stages: record the start in the run folder, build the vectorised
envs (with the curriculum if the config has one, or the grid's rows where a resumed run left
them), choose the algorithm (PPO with the mirror-symmetry term if asked), create or load the
model (from ``model.zip``, the newest checkpoint, or another run's weights and statistics),
assemble the callbacks (checkpoints, periodic evaluation, curriculum log, critic warm-up), then
learn until done, SIGINT/SIGTERM, or a callback's stop (a pruned trial), always saving the
model and its statistics and appending the start to ``training_log.yaml``.
"""

from __future__ import annotations

import signal
import time
from dataclasses import dataclass
from pathlib import Path

import torch
import yaml
from stable_baselines3.common.callbacks import CallbackList
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize

from env.curriculum import CurriculumConfig, level_histogram
from env.terrain import GRID_NAME, terrain_config
from env.symmetry import env_mirrors
from training.auxiliary_ppo import AuxiliaryPPO, SymmetryConfig
from training.callbacks import (
    AtomicCheckpoint,
    CriticWarmup,
    CurriculumLog,
    GridRowLog,
    PeriodicEvaluation,
    ProgressBar,
    RandomizationRamp,
    StopOnRequest,
    UpdateThreads,
    load_grid_rows,
    load_kind_rows,
    load_levels,
    save_model_and_statistics,
)
from training.eval_pool import EvalPool
from training.run_config import NormalizeConfig, TrainingConfig, check_one_curriculum, group_env
from training.vec_envs import WorkerVecEnv
from training.warm_start import (
    action_channels,
    load_statistics,
    load_weights,
    reset_log_std,
    warm_start_maps,
)
from utils.config import (
    algorithm_class,
    curriculum_config,
    deep_merge,
    make_env_fn,
    newest_checkpoint,
)


class SpaceMismatch(ValueError):
    """A saved model whose spaces do not match its config's env."""


@dataclass
class TrainingResult:
    status: str
    steps: int
    total_steps: int
    minutes: float
    evaluation: object

    @property
    def steps_per_s(self) -> float:
        return self.steps / max(self.minutes * 60, 1e-9)


@dataclass
class _Symmetry:
    """The mirror-symmetry term's settings for :meth:`AuxiliaryPPO.set_symmetry`."""

    config: SymmetryConfig
    mirrors: tuple
    straight_index: tuple | None


def train(config: dict, run: Path, resuming: bool, command_line: str = "", from_checkpoint: bool = False,
          progress: bool = True, extra_callbacks=()) -> TrainingResult:
    """Train ``config`` into the run folder ``run`` (see the module docstring)."""
    run = Path(run)
    t = TrainingConfig.from_dict(config["training"])
    normalize = NormalizeConfig.from_dict(config.get("normalize"))
    torch.set_num_threads(t.torch_threads)
    check_one_curriculum(config, t)
    carried = carried_grid_rows(config, t, t.own_envs) if t.carry_grid_rows and not resuming else None
    starts = _record_start(run, config, command_line)
    curriculum = _run_curriculum(config, t)
    randomization = config["env"].get("randomization")
    if t.randomization_ramp_steps and not (randomization is True or (isinstance(randomization, dict)
                                                                      and randomization.get("enabled", True))):
        raise ValueError("training.randomization_ramp_steps needs env.randomization enabled")
    venv = _training_envs(config, t, run, resuming, starts, curriculum, carried)
    eval_env = make_env_fn(deep_merge(config, {"env": t.eval_env}), 0, t.seed + 10_000, None)()
    try:
        algo_cls, symmetry = _algorithm(config["algo"], t, eval_env)
        model, checkpoint_steps = _model(config, t, normalize, run, venv, algo_cls, resuming, from_checkpoint)
    except Exception:
        venv.close()
        eval_env.close()
        raise
    venv = model.get_env()
    if symmetry is not None:
        model.set_symmetry(*symmetry.mirrors, symmetry.config.weight, symmetry.straight_index)
    pool = EvalPool(make_env_fn(deep_merge(config, {"env": t.eval_env}), 0, t.seed + 10_000, None), t.eval_workers) \
        if t.eval_workers >= 2 and t.eval_freq else None
    evaluation, curriculum_log, callbacks = _callbacks(t, run, eval_env, resuming, checkpoint_steps, curriculum, pool,
                                                       t.curriculum_envs(config))
    grid_rows = GridRowLog(run / "grid_rows.yaml", t.own_envs) if _rows_per_kind(config) else None
    callbacks += [grid_rows] if grid_rows is not None else []
    callbacks += [c(evaluation) for c in extra_callbacks]
    if progress:
        callbacks.append(ProgressBar(t.timesteps))
    stop = callbacks[0]

    def on_signal(signum, frame):
        stop.requested = True

    # Both installed explicitly: a job started in the background (``nohup ... &``) inherits
    # an ignored SIGINT, and ``kill -INT`` must still stop it cleanly.
    previous = {sig: signal.signal(sig, on_signal) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        status, trained, elapsed = _learn(model, callbacks, t.timesteps, resuming, run,
                                          (venv, eval_env) + ((pool,) if pool is not None else ()))
        _log_start(run, starts, status, trained, model.num_timesteps, elapsed, curriculum, curriculum_log, grid_rows)
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return TrainingResult(status, int(trained), int(model.num_timesteps), elapsed / 60, evaluation)


def _record_start(run: Path, config: dict, command_line: str) -> int:
    """Append the command to ``command.txt`` and write ``config.yaml``; the number of earlier starts."""
    run.mkdir(parents=True, exist_ok=True)
    starts = len((run / "command.txt").read_text().splitlines()) if (run / "command.txt").exists() else 0
    with open(run / "command.txt", "a") as f:
        f.write(command_line + "\n")
    (run / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return starts


def _run_curriculum(config: dict, t: TrainingConfig):
    """The :class:`env.curriculum.CurriculumConfig` driving some of the run's envs (its own or an env
    group's: :func:`training.run_config.check_one_curriculum` allows one), or None."""
    own = curriculum_config(config)
    if own is not None:
        return own
    sections = [g["curriculum"] for g in t.env_groups if g["curriculum"] is not None]
    return CurriculumConfig.from_dict(sections[0]) if sections else None


def _training_envs(config: dict, t: TrainingConfig, run: Path, resuming: bool, starts: int, curriculum,
                   carried: list | None = None):
    """The ``n_envs`` monitored training envs under ``training.vec`` (and ``workers``), each resumed on the
    curriculum level (or grid row) it ended on, or started on the ``carried`` rows, seeded apart per start;
    the last ones on their ``env_groups`` settings (the grid's rows are the run's own envs')."""
    own, groups = t.own_envs, t.env_group_of()
    levels: list = [None] * t.n_envs
    driven = t.curriculum_envs(config)
    saved = load_levels(run / "curriculum.yaml", len(driven)) if resuming and curriculum and driven else None
    for k, i in enumerate(driven if saved else []):
        levels[i] = saved[k]
    rows = None
    if resuming and not config.get("curriculum") and config["env"].get("terrain") == "grid":
        # the grid's own row curriculum picks up where it was: every kind's row, or the last episode's
        rows = (load_kind_rows(run / "grid_rows.yaml", own) if _rows_per_kind(config) else None) \
            or load_grid_rows(run / "monitor", own)
    elif carried is not None:
        rows = carried
    for i in range(own if rows else 0):
        levels[i] = rows[i]
    seed = t.seed + 1000 * starts
    fns = [make_env_fn(group_env(config, group), i, seed, run / "monitor", prefix=f"start{starts}-", curriculum=True,
                       curriculum_level=levels[i]) for i, group in enumerate(groups)]
    venv = vec_env(fns, t)
    if t.env_groups:
        _check_group_spaces(venv, t)
    return venv


def _check_group_spaces(venv, t: TrainingConfig) -> None:
    """ValueError (the envs closed) when a group's envs observe or act in other spaces than the run's own."""
    for attr in ("observation_space", "action_space"):
        spaces = venv.get_attr(attr)
        for i in range(t.own_envs, t.n_envs):
            if spaces[i] != spaces[0]:
                venv.close()
                raise ValueError(f"training.env_groups: env {i}'s {attr} {spaces[i]} is not the run's own "
                                 f"{spaces[0]} (a group must keep the observation and the action mode)")


def carried_grid_rows(config: dict, t: TrainingConfig, n_envs: int) -> list[dict]:
    """``training.carry_grid_rows``: per env, the rows per kind where the ``init_from`` run's envs
    ended (cycled over ``n_envs``), each within this grid's rows; a kind the source did not train
    on starts on row 0. ValueError without a source run or its rows."""
    if t.init_from is None or not _rows_per_kind(config):
        raise ValueError("training.carry_grid_rows starts a fine-tuning (--init-from) on a grid with "
                         "terrain_options rows_per_kind: true where its source ended")
    source = Path(t.init_from["run"]) / "grid_rows.yaml"
    rows = load_kind_rows(source, n_envs)
    if rows is None:
        raise ValueError(f"training.carry_grid_rows: {source} does not exist (the source run kept no rows per kind)")
    grid = terrain_config(GRID_NAME, config["env"].get("terrain_options"))
    kinds = sorted(set(grid.column_kinds()))
    return [{kind: min(max(int(env_rows.get(kind, 0)), 0), grid.rows - 1) for kind in kinds} for env_rows in rows]


def _rows_per_kind(config: dict) -> bool:
    """Whether the run trains on a grid whose curriculum keeps a row per kind."""
    env_section = config["env"]
    return env_section.get("terrain") == "grid" and bool((env_section.get("terrain_options") or {}).get("rows_per_kind"))


def vec_env(fns: list, t: TrainingConfig):
    """The envs of ``fns`` under ``t``'s layout: one process (``vec: dummy``), one process each
    (``subproc``), or ``workers`` processes sharing them."""
    if t.vec != "subproc":
        return DummyVecEnv(fns)
    if t.workers and t.workers < len(fns):
        return WorkerVecEnv(fns, t.workers)
    return SubprocVecEnv(fns)


def _algorithm(algo: str, t: TrainingConfig, eval_env) -> tuple[type, _Symmetry | None]:
    """The algorithm class and, with ``training.symmetry``, PPO's mirror term (ValueError if it or
    the critic warm-up cannot apply)."""
    if t.critic_warmup_steps and algo != "ppo":
        raise SpaceMismatch(f"training.critic_warmup_steps is for PPO, not {algo}")
    if t.symmetry is None:
        return algorithm_class(algo), None
    try:
        if algo != "ppo":
            raise ValueError(f"it is for PPO, not {algo}")
        mirrors = env_mirrors(eval_env)
        straight_index = None
        if t.symmetry.states == "straight":
            if not eval_env.unwrapped.config.task.planar:
                raise ValueError("states: straight needs a planar velocity command")
            command = eval_env.unwrapped.observation_layout["command"]
            straight_index = (command.start + 1, command.start + 2)
    except (TypeError, ValueError) as err:
        raise ValueError(f"training.symmetry: {err}") from None
    return AuxiliaryPPO, _Symmetry(t.symmetry, mirrors, straight_index)


def _model(config: dict, t: TrainingConfig, normalize: NormalizeConfig, run: Path, venv, algo_cls: type,
           resuming: bool, from_checkpoint: bool):
    """(model on the normalised ``venv``, checkpoint steps or None): resumed from the run folder
    (its model or newest checkpoint), warm-started from ``training.init_from``, or new."""
    device = t.device
    if resuming:
        model_path, stats_path, checkpoint_steps = run / "model.zip", run / "vecnormalize.pkl", None
        if from_checkpoint:
            model_path, stats_path, checkpoint_steps = newest_checkpoint(run)
            print(f"continuing {run} from its checkpoint at {checkpoint_steps} steps ({model_path})")
        venv = VecNormalize.load(str(stats_path), venv)
        venv.training = True
        model = algo_cls.load(str(model_path), env=venv, device=device, tensorboard_log=str(run / "tb"))
        if model.observation_space.shape != venv.observation_space.shape or \
                model.action_space.shape != venv.action_space.shape:
            raise SpaceMismatch(f"{model_path} does not match its config's spaces")
        return model, checkpoint_steps
    gamma = config["hyperparams"].get("gamma", 0.99)
    init = t.init_from
    maps = None
    if init:  # fine-tuning: the statistics and weights of another run, this config's hyperparameters
        try:
            maps = warm_start_maps(Path(init["run"]), config)
            venv = load_statistics(Path(init["run"]) / "vecnormalize.pkl", venv, gamma, maps)
        except (AssertionError, ValueError) as err:
            raise SpaceMismatch(f"--init-from {init['run']}: its statistics do not match this config: {err}") from None
        venv.training = True
        if not maps.identity:
            print(f"--init-from {init['run']}: {maps.added_inputs} observation entries and {maps.added_actions} "
                  "actions are new, their weights start at 0")
        if maps.rescaled:
            print(f"--init-from {init['run']}: the channels {', '.join(maps.rescaled)} change range here; the policy's "
                  "outputs and statistics are rescaled to command what the source's did")
    else:
        venv = VecNormalize(venv, norm_obs=normalize.norm_obs, norm_reward=normalize.norm_reward,
                            clip_obs=normalize.clip_obs, gamma=gamma)
    hp = dict(config["hyperparams"])
    policy = hp.pop("policy", "MlpPolicy")
    model = algo_cls(policy, venv, seed=t.seed, device=device, verbose=0, tensorboard_log=str(run / "tb"),
                     **hp)
    if init:
        try:
            load_weights(model, Path(init["run"]) / "model.zip", algo_cls, device, maps)
        except (RuntimeError, ValueError) as err:
            raise SpaceMismatch(f"--init-from {init['run']}: its model does not match this config: {err}") from None
        if "log_std_init" in init:
            try:
                reset_log_std(model, init["log_std_init"], action_channels(venv))
            except ValueError as err:
                raise SpaceMismatch(f"--reset-log-std: {err}") from None
    return model, None


def _callbacks(t: TrainingConfig, run: Path, eval_env, resuming: bool, checkpoint_steps, curriculum, pool,
               curriculum_envs: list[int]):
    """(periodic evaluation, curriculum log or None, the callback list): the stop request first,
    then checkpoints, evaluation (the same seeds at every evaluation and start), the curriculum
    log (of the envs ``curriculum_envs``), the critic warm-up and the randomisation ramp."""
    every = max(1, t.eval_freq // t.n_envs) if t.eval_freq else 0
    evaluation = PeriodicEvaluation(eval_env, run, every, t.eval_episodes,
                                    t.seed + 10_000, metric=t.eval_metric, pool=pool)
    if resuming:
        evaluation.restore(up_to_steps=checkpoint_steps)
    callbacks = [StopOnRequest(), AtomicCheckpoint(run / "checkpoints", max(1, t.checkpoint_freq // t.n_envs)),
                 evaluation]
    curriculum_log = None
    if curriculum is not None:
        curriculum_log = CurriculumLog(run / "curriculum.yaml", curriculum.num_levels, curriculum.per_section,
                                       curriculum_envs)
        callbacks.append(curriculum_log)
    if t.critic_warmup_steps:
        callbacks.append(CriticWarmup(t.critic_warmup_steps))
    if t.randomization_ramp_steps:
        callbacks.append(RandomizationRamp(t.randomization_ramp_steps))
    if t.update_threads and t.update_threads != t.torch_threads:
        callbacks.append(UpdateThreads(t.update_threads, t.torch_threads))
    return evaluation, curriculum_log, callbacks


def _learn(model, callbacks: list, timesteps: int, resuming: bool, run: Path, envs) -> tuple[str, int, float]:
    """(status, env steps trained, seconds): ``model.learn`` until done, stopped by the first
    callback (SIGINT/SIGTERM) or by another (a pruned trial); the model and statistics are saved
    whatever happens, with further signals ignored from then on (the caller restores them)."""
    started = time.time()
    steps_before = model.num_timesteps
    target = timesteps + (steps_before if resuming else 0)
    status = "finished"
    try:
        model.learn(total_timesteps=timesteps, callback=CallbackList(callbacks), reset_num_timesteps=not resuming,
                    tb_log_name="run")
        if callbacks[0].requested:
            status = "interrupted"
        elif model.num_timesteps < target:
            status = "stopped"  # a callback asked to stop (e.g. a pruned trial)
    except KeyboardInterrupt:
        status = "interrupted"
    finally:
        # A second Ctrl-C (or kill) while the model, statistics and log are written must not cut them short.
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, signal.SIG_IGN)
        save_model_and_statistics(model, run / "model.zip", run / "vecnormalize.pkl")
        for env in envs:
            env.close()
    return status, model.num_timesteps - steps_before, time.time() - started


def _log_start(run: Path, starts: int, status: str, trained: int, total: int, elapsed: float, curriculum,
               curriculum_log, grid_rows: GridRowLog | None = None) -> None:
    """Append this start to ``training_log.yaml``, with the curriculum levels (or each grid
    kind's mean row) it ended on."""
    log_path = run / "training_log.yaml"
    history = yaml.safe_load(log_path.read_text()) if log_path.exists() else []
    entry = {"start": starts, "status": status, "steps": int(trained), "total_steps": int(total),
             "wall_minutes": round(elapsed / 60, 2), "steps_per_s": round(trained / max(elapsed, 1e-9), 1)}
    if curriculum_log is not None and curriculum_log.levels:
        entry["curriculum_levels"] = level_histogram(curriculum_log.levels, curriculum.num_levels)
        if curriculum_log.section_levels:
            entry["curriculum_section_levels"] = {
                kind: level_histogram([v[kind] for v in curriculum_log.section_levels], curriculum.num_levels)
                for kind in curriculum.sections}
    if grid_rows is not None and grid_rows.summary():
        entry["grid_kind_row_means"] = grid_rows.summary()
    history.append(entry)
    log_path.write_text(yaml.safe_dump(history, sort_keys=False))
