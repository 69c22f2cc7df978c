"""Optuna studies of ordinary run folders: the machinery behind ``tune_sb3.py``.

Every trial is a run folder ``<out>/<study>/trial-<number>/`` trained by
:func:`training.trainer.train` (the loop of ``run_sb3.py``), so ``load_sb3.py`` replays it as
it is. The objective is reported to Optuna at every periodic evaluation (a median pruner
stops weak trials early); the trial's value is its last evaluation. With a relational
storage (SQLite by default, PostgreSQL for several machines) Optuna's heartbeat marks a
trial whose worker died as failed and retries it; the retry continues the dead trial's run
folder from its newest checkpoint when it has one.

Search space YAML: a dotted path into the training config per parameter::

    hyperparams.learning_rate: {type: float, low: 1.0e-4, high: 1.0e-3, log: true}
    hyperparams.n_epochs: {type: int, low: 5, high: 15}
    hyperparams.batch_size: {type: categorical, choices: [512, 1024]}
    env.action_options.cpg.coupling_strength: {type: float, low: 0.0, high: 8.0}
"""

from __future__ import annotations

import copy
import inspect
import math
import time
import warnings
from pathlib import Path

import numpy as np
import optuna
import sqlalchemy.exc
import yaml
from stable_baselines3.common.callbacks import BaseCallback

from training.trainer import train
from utils.config import algorithm_class, deep_merge, make_env_fn, newest_checkpoint

SEED_PARAM = "seed"

#: Two-sided 95 % Student-t quantiles for 1..30 degrees of freedom (beyond: the normal 1.96).
_T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042)


def load_space(path: Path) -> dict:
    """The search space of a YAML file, checked: {dotted path: {type, low, high[, log] | choices}}."""
    space = yaml.safe_load(Path(path).read_text())
    if not isinstance(space, dict) or not space:
        raise ValueError(f"search space {path} must map parameter paths to distributions")
    for name, spec in space.items():
        if not isinstance(spec, dict) or spec.get("type") not in ("float", "int", "categorical"):
            raise ValueError(f"search space {name}: needs type float, int or categorical, got {spec!r}")
        if spec["type"] == "categorical":
            if not spec.get("choices"):
                raise ValueError(f"search space {name}: categorical needs choices")
        elif not ("low" in spec and "high" in spec and float(spec["low"]) < float(spec["high"])):
            raise ValueError(f"search space {name}: needs low < high, got {spec!r}")
        if len(name.split(".")) < 2 or name.split(".")[0] not in ("env", "hyperparams", "training", "normalize"):
            raise ValueError(f"search space {name}: a dotted path under env, hyperparams, training or normalize")
    return space


def check_space(config: dict, space: dict) -> None:
    """ValueError for a parameter the training would not accept, before any trial starts: a
    hyperparameter the algorithm does not take, a training key the config does not have, or
    an env option the env rejects (tried at the range's ends)."""

    accepted = set(inspect.signature(algorithm_class(config["algo"]).__init__).parameters) - {"self", "env"}
    for name, spec in space.items():
        section, key = name.split(".")[0], name.split(".")[1]
        if section == "hyperparams" and key not in accepted:
            raise ValueError(f"search space {name}: {config['algo']} has no hyperparameter {key!r}")
        if section in ("training", "normalize") and key not in config.get(section, {}):
            raise ValueError(f"search space {name}: the config's {section} section has no {key!r}")
        if section == "env":
            ends = spec["choices"] if spec["type"] == "categorical" else [spec["low"], spec["high"]]
            for value in ends:
                value = int(value) if spec["type"] == "int" else value
                try:
                    make_env_fn(apply_params(config, {name: value}), 0, 0, None)().close()
                except (ValueError, TypeError) as err:
                    raise ValueError(f"search space {name}={value}: {err}") from None


def suggest(trial, space: dict) -> dict:
    """One value per parameter from the trial."""
    values = {}
    for name, spec in space.items():
        if spec["type"] == "float":
            values[name] = trial.suggest_float(name, float(spec["low"]), float(spec["high"]), log=bool(spec.get("log")))
        elif spec["type"] == "int":
            values[name] = trial.suggest_int(name, int(spec["low"]), int(spec["high"]), log=bool(spec.get("log")))
        else:
            values[name] = trial.suggest_categorical(name, list(spec["choices"]))
    return values


def apply_params(config: dict, params: dict) -> dict:
    """``config`` with the trial's parameters set at their dotted paths (``seed`` is the training seed)."""
    out = copy.deepcopy(config)
    for name, value in params.items():
        path = ["training", "seed"] if name == SEED_PARAM else name.split(".")
        node = out
        for key in path[:-1]:
            node = node.setdefault(key, {})
            if not isinstance(node, dict):
                raise ValueError(f"parameter {name}: {key} is not a section of the config")
        node[path[-1]] = value
    return out


def default_objective(config: dict) -> str:
    """Success rate for terrain configs (a curriculum or non-flat terrain), mean return otherwise."""
    terrain = config.get("env", {}).get("terrain", "flat")
    return "success" if config.get("curriculum") or terrain not in (None, "flat") else "return"


def evaluation_value(evaluation, k: int, objective: str) -> float:
    """The objective of the k-th periodic evaluation."""
    if objective == "success":
        return float(np.mean(evaluation.evaluations_successes[k]))
    return float(np.mean(evaluation.evaluations_results[k]))


class OptunaReport:
    """A training callback that reports every new periodic evaluation to the trial and stops
    the training when the pruner says so (the trial is then marked pruned)."""

    def __init__(self, trial, objective: str):
        self.trial, self.objective = trial, objective
        self.pruned = False

    def __call__(self, evaluation):
        report = self

        class _Callback(BaseCallback):
            def __init__(self):
                super().__init__()
                self.seen = len(evaluation.evaluations_timesteps)

            def _on_step(self) -> bool:
                while self.seen < len(evaluation.evaluations_timesteps):
                    step = evaluation.evaluations_timesteps[self.seen]
                    report.trial.report(evaluation_value(evaluation, self.seen, report.objective), step)
                    self.seen += 1
                    if report.trial.should_prune():
                        report.pruned = True
                        return False
                return True

        return _Callback()


def _retry_class():
    """Optuna's callback that re-queues a trial whose heartbeat went stale (named so since 4.9)."""
    return getattr(optuna.storages, "RetryHeartbeatStaleTrialCallback", None) or optuna.storages.RetryFailedTrialCallback


def make_storage(url: str, heartbeat_s: int = 60):
    """Optuna's relational storage with a heartbeat: trials of dead workers fail and are retried."""

    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    # SQLite: wait for the other workers' writes instead of failing at once.
    engine = {"connect_args": {"timeout": 60}} if url.startswith("sqlite") else {}
    for attempt in range(5):
        try:
            return optuna.storages.RDBStorage(
                url, engine_kwargs=engine, heartbeat_interval=heartbeat_s, grace_period=2 * heartbeat_s,
                heartbeat_stale_trial_callback=_retry_class()(max_retry=2))
        except (sqlalchemy.exc.IntegrityError, sqlalchemy.exc.OperationalError, sqlalchemy.exc.ProgrammingError) as err:
            # Two workers starting together on a fresh database both create the tables: the loser sees a duplicate
            # key (SQLite, PostgreSQL's type catalogue), a lock (SQLite) or "relation already exists" (PostgreSQL)
            # and retries, finding the tables made. Any other programming error (permissions, a bad schema) is real.
            racing = not isinstance(err, sqlalchemy.exc.ProgrammingError) or "already exists" in str(err)
            if attempt == 4 or not racing:
                raise
            time.sleep(0.5 + attempt)


def trial_folder(out: Path, study: str, number: int) -> Path:
    return Path(out) / study / f"trial-{number}"


def run_trial(trial, base_config: dict, space: dict | None, out: Path, study: str, timesteps: int,
              objective: str, command_line: str) -> float:
    """Train one trial's run folder (or continue a dead one's from its newest checkpoint)."""

    params = suggest(trial, space) if space else {}
    if SEED_PARAM in trial.params:
        params[SEED_PARAM] = trial.params[SEED_PARAM]
    config = apply_params(deep_merge(base_config, {"training": {"timesteps": int(timesteps)}}), params)
    frozen = next(t for t in trial.study.get_trials(deepcopy=False) if t.number == trial.number)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        retried = _retry_class().retried_trial_number(frozen)
    run = trial_folder(out, study, trial.number if retried is None else retried)
    checkpoint = newest_checkpoint(run) if run.is_dir() else None
    resuming = checkpoint is not None
    if resuming:
        done = checkpoint[2]
        config = deep_merge(config, {"training": {"timesteps": max(int(timesteps) - done, 1)}})
    elif run.exists():
        run = trial_folder(out, study, trial.number)  # a dead trial without a checkpoint starts afresh
    trial.set_user_attr("run_folder", str(run))
    report = OptunaReport(trial, objective)
    result = train(config, run, resuming, command_line=command_line, from_checkpoint=resuming, progress=False,
                   extra_callbacks=[report])
    evaluation = result.evaluation
    trial.set_user_attr("steps", result.total_steps)
    trial.set_user_attr("minutes", round(result.minutes, 2))
    if evaluation.evaluations_speeds:
        trial.set_user_attr("final_speed_m_s", float(np.nanmean(evaluation.evaluations_speeds[-1])))
    if report.pruned:
        raise optuna.TrialPruned()
    if result.status == "interrupted":
        raise KeyboardInterrupt
    if not evaluation.evaluations_timesteps:
        raise RuntimeError(f"trial {trial.number} ended before its first evaluation: raise --timesteps above "
                           f"training.eval_freq ({base_config['training']['eval_freq']})")
    return evaluation_value(evaluation, len(evaluation.evaluations_timesteps) - 1, objective)


def mean_ci95(values) -> tuple[float, float]:
    """Mean and the half-width of its 95 % confidence interval (Student t)."""
    v = np.asarray([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if len(v) == 0:
        return float("nan"), float("nan")
    if len(v) == 1:
        return float(v[0]), float("nan")
    t = _T95[len(v) - 2] if len(v) - 1 <= len(_T95) else 1.96
    return float(v.mean()), float(t * v.std(ddof=1) / math.sqrt(len(v)))
