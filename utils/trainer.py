"""One training of a run folder: the loop behind ``run_sb3.py`` and every trial of ``tune_sb3.py``.

:func:`train` builds the vectorised, normalised envs (with the curriculum if the config has
one), creates or loads the model (from ``model.zip`` or the newest checkpoint), trains with
checkpoints, periodic evaluation and the curriculum log, stops cleanly on SIGINT/SIGTERM or
when a callback asks to (a pruned trial), always saves the model and its statistics, and
appends the start to ``training_log.yaml``.
"""

from __future__ import annotations

import signal
import time
from dataclasses import dataclass
from pathlib import Path

import yaml

from utils.training import ROOT, algorithm_class, curriculum_config, deep_merge, make_env_fn, newest_checkpoint
from utils.warm_start import load_statistics, load_weights, reset_log_std, warm_start_maps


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


def train(config: dict, run: Path, resuming: bool, command_line: str = "", from_checkpoint: bool = False,
          progress: bool = True, extra_callbacks=()) -> TrainingResult:
    """Train ``config`` into the run folder ``run`` (see the module docstring)."""
    import torch
    from stable_baselines3.common.callbacks import CallbackList
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecNormalize

    from utils.callbacks import (
        AtomicCheckpoint,
        CriticWarmup,
        CurriculumLog,
        PeriodicEvaluation,
        ProgressBar,
        StopOnRequest,
        load_grid_rows,
        load_levels,
        save_model_and_statistics,
    )

    run = Path(run)
    t = config["training"]
    torch.set_num_threads(int(t.get("torch_threads", 1)))
    seed = int(t["seed"])
    run.mkdir(parents=True, exist_ok=True)
    starts = len((run / "command.txt").read_text().splitlines()) if (run / "command.txt").exists() else 0
    with open(run / "command.txt", "a") as f:
        f.write(command_line + "\n")
    (run / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))

    n_envs = int(t["n_envs"])
    vec_cls = SubprocVecEnv if t.get("vec", "dummy") == "subproc" else DummyVecEnv
    train_seed = seed + 1000 * starts
    curriculum = curriculum_config(config)
    levels = load_levels(run / "curriculum.yaml", n_envs) if resuming and curriculum else None
    if resuming and not curriculum and config["env"].get("terrain") == "grid":
        levels = load_grid_rows(run / "monitor", n_envs)  # the grid's own row curriculum picks up where it was
    venv = vec_cls([make_env_fn(config, i, train_seed, run / "monitor", prefix=f"start{starts}-", curriculum=True,
                                curriculum_level=None if levels is None else levels[i]) for i in range(n_envs)])
    # training.eval_env: env settings the periodic evaluation overrides (e.g. one fixed command).
    eval_config = deep_merge(config, {"env": t.get("eval_env") or {}})
    eval_env = make_env_fn(eval_config, 0, seed + 10_000, None)()
    algo_cls = algorithm_class(config["algo"])
    kickstart = None
    if t.get("kickstart"):  # PPO anchored to teachers (utils/kickstart.py), checked before anything trains
        from utils.kickstart import KickstartConfig, KickstartPPO, TeacherLabels
        from utils.training import RunFolderError

        try:
            kickstart = KickstartConfig.from_dict(t["kickstart"])
        except (TypeError, ValueError) as err:
            venv.close()
            eval_env.close()
            raise ValueError(f"training.kickstart: {err}") from None
        if config["algo"] != "ppo" or vec_cls is not DummyVecEnv:
            venv.close()
            eval_env.close()
            raise ValueError(f"training.kickstart is for PPO with vec: dummy, not {config['algo']} with "
                             f"vec: {t.get('vec', 'dummy')}")
        algo_cls = KickstartPPO
        teacher_labels = TeacherLabels(kickstart, ROOT)
        try:
            teacher_labels.load_teachers(eval_env)
        except RunFolderError as err:
            venv.close()
            eval_env.close()
            raise RunFolderError(f"training.kickstart: {err}") from None
    symmetry = mirrors = None
    if t.get("symmetry"):  # PPO with the mirror-symmetry term (utils/auxiliary_ppo.py), checked before anything trains
        from env.symmetry import env_mirrors
        from utils.auxiliary_ppo import AuxiliaryPPO, SymmetryConfig

        try:
            symmetry = SymmetryConfig.from_dict(t["symmetry"])
            if config["algo"] != "ppo":
                raise ValueError(f"it is for PPO, not {config['algo']}")
            mirrors = env_mirrors(eval_env)
            straight_index = None
            if symmetry.states == "straight":
                if not eval_env.unwrapped.config.task.planar:
                    raise ValueError("states: straight needs a planar velocity command")
                command = eval_env.unwrapped.observation_layout["command"]
                straight_index = (command.start + 1, command.start + 2)
        except (TypeError, ValueError) as err:
            venv.close()
            eval_env.close()
            raise ValueError(f"training.symmetry: {err}") from None
        if kickstart is None:
            algo_cls = AuxiliaryPPO
    norm = config.get("normalize", {})
    checkpoint_steps = None

    def refuse(message: str):
        """Close both envs and refuse a model or statistics file that does not fit the config."""
        venv.close()
        eval_env.close()
        raise SpaceMismatch(message)

    if resuming:
        model_path, stats_path = run / "model.zip", run / "vecnormalize.pkl"
        if from_checkpoint:
            model_path, stats_path, checkpoint_steps = newest_checkpoint(run)
            print(f"continuing {run} from its checkpoint at {checkpoint_steps} steps ({model_path})")
        venv = VecNormalize.load(str(stats_path), venv)
        venv.training = True
        model = algo_cls.load(str(model_path), env=venv, device=t.get("device", "cpu"),
                              tensorboard_log=str(run / "tb"))
        if model.observation_space.shape != venv.observation_space.shape or \
                model.action_space.shape != venv.action_space.shape:
            refuse(f"{model_path} does not match its config's spaces")
    else:
        init = t.get("init_from")
        maps = None
        if init:  # fine-tuning: the statistics and weights of another run, this config's hyperparameters
            try:
                maps = warm_start_maps(Path(init["run"]), config)
                venv = load_statistics(Path(init["run"]) / "vecnormalize.pkl", venv,
                                       config["hyperparams"].get("gamma", 0.99), maps)
            except (AssertionError, ValueError) as err:
                refuse(f"--init-from {init['run']}: its statistics do not match this config: {err}")
            venv.training = True
            if not maps.identity:
                print(f"--init-from {init['run']}: {maps.added_inputs} observation entries and {maps.added_actions} "
                      "actions are new, their weights start at 0")
        else:
            venv = VecNormalize(venv, norm_obs=norm.get("norm_obs", True), norm_reward=norm.get("norm_reward", True),
                                clip_obs=norm.get("clip_obs", 10.0), gamma=config["hyperparams"].get("gamma", 0.99))
        hp = dict(config["hyperparams"])
        policy = hp.pop("policy", "MlpPolicy")
        model = algo_cls(policy, venv, seed=seed, device=t.get("device", "cpu"), verbose=0,
                         tensorboard_log=str(run / "tb"), **hp)
        if init:
            try:
                load_weights(model, Path(init["run"]) / "model.zip", algo_cls, t.get("device", "cpu"), maps)
            except (RuntimeError, ValueError) as err:
                refuse(f"--init-from {init['run']}: its model does not match this config: {err}")
            if "log_std_init" in init:
                try:
                    reset_log_std(model, init["log_std_init"])
                except ValueError as err:
                    refuse(f"--reset-log-std: {err}")

    if symmetry is not None:
        model.set_symmetry(*mirrors, symmetry.weight, straight_index)
    every = max(1, int(t["checkpoint_freq"]) // n_envs)
    # The same evaluation seeds at every evaluation and every start, so the curve compares like with like.
    evaluation = PeriodicEvaluation(eval_env, run, max(1, int(t["eval_freq"]) // n_envs), int(t["eval_episodes"]),
                                    seed + 10_000, metric=t.get("eval_metric", "return"))
    if resuming:
        evaluation.restore(up_to_steps=checkpoint_steps)
    callbacks = [AtomicCheckpoint(run / "checkpoints", every), evaluation]
    curriculum_log = None
    if curriculum is not None:
        curriculum_log = CurriculumLog(run / "curriculum.yaml", curriculum.num_levels, curriculum.per_section)
        callbacks.append(curriculum_log)
    warmup = int(t.get("critic_warmup_steps", 0) or 0)
    if warmup:
        if config["algo"] != "ppo":
            refuse(f"training.critic_warmup_steps is for PPO, not {config['algo']}")
        callbacks.append(CriticWarmup(warmup))
    if kickstart is not None:
        callbacks.append(teacher_labels)
    callbacks += [c(evaluation) for c in extra_callbacks]
    if progress:
        callbacks.append(ProgressBar(int(t["timesteps"])))

    stop = StopOnRequest()
    callbacks.insert(0, stop)

    def on_signal(signum, frame):
        stop.requested = True

    # Both installed explicitly: a job started in the background (``nohup ... &``) inherits
    # an ignored SIGINT, and ``kill -INT`` must still stop it cleanly.
    previous = {sig: signal.signal(sig, on_signal) for sig in (signal.SIGINT, signal.SIGTERM)}
    started = time.time()
    steps_before = model.num_timesteps
    target = int(t["timesteps"]) + (steps_before if resuming else 0)
    status = "finished"
    try:
        try:
            model.learn(total_timesteps=int(t["timesteps"]), callback=CallbackList(callbacks),
                        reset_num_timesteps=not resuming, tb_log_name="run")
            if stop.requested:
                status = "interrupted"
            elif model.num_timesteps < target:
                status = "stopped"  # a callback asked to stop (e.g. a pruned trial)
        except KeyboardInterrupt:
            status = "interrupted"
        finally:
            # A second Ctrl-C (or kill) while the model, statistics and log are written must
            # not cut them short: ignored until the function returns.
            for sig in previous:
                signal.signal(sig, signal.SIG_IGN)
            save_model_and_statistics(model, run / "model.zip", run / "vecnormalize.pkl")
            venv.close()
            eval_env.close()
        elapsed = time.time() - started
        trained = model.num_timesteps - steps_before
        log_path = run / "training_log.yaml"
        history = yaml.safe_load(log_path.read_text()) if log_path.exists() else []
        entry = {"start": starts, "status": status, "steps": int(trained), "total_steps": int(model.num_timesteps),
                 "wall_minutes": round(elapsed / 60, 2), "steps_per_s": round(trained / max(elapsed, 1e-9), 1)}
        if curriculum_log is not None and curriculum_log.levels:
            from env.curriculum import level_histogram

            entry["curriculum_levels"] = level_histogram(curriculum_log.levels, curriculum.num_levels)
            if curriculum_log.section_levels:
                entry["curriculum_section_levels"] = {
                    kind: level_histogram([v[kind] for v in curriculum_log.section_levels], curriculum.num_levels)
                    for kind in curriculum.sections}
        history.append(entry)
        log_path.write_text(yaml.safe_dump(history, sort_keys=False))
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return TrainingResult(status, int(trained), int(model.num_timesteps), elapsed / 60, evaluation)
