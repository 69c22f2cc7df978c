"""Checkpoint selection: score every checkpoint of a run on named seeds, keep the best.

Adjacent checkpoints of one run swing by ±15 % on 20 episodes, so a choice needs many
episodes per candidate (80 or more) on seeds that are neither trained on nor held out for
the final figure. :func:`select_checkpoint` scores the candidates (the run's checkpoints
from ``from_steps`` on, and its final ``model.zip``), caches each score in
``<run>/selection.json`` (a restarted selection does not score a checkpoint twice), and
writes the best as a replayable run folder (:func:`replayable_copy`).
"""

from __future__ import annotations

import json
import math
import shutil
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import yaml

from evaluation.replay import LoadedPolicy, episode_outcomes, replay_config
from utils.config import (
    RunFolderError,
    check_model_files,
    check_run_folder,
    checkpoints,
    load_yaml,
    total_steps,
)
from utils.seeds import check_selection_seeds

METRICS = ("success", "return", "tracking", "tracking_max")
RUN_FILES_COPIED = ("command.txt", "training_log.yaml", "curriculum.yaml", "distill_log.yaml")


@dataclass(frozen=True)
class SelectionConfig:
    """How a stage's checkpoints are scored.

    seed: the first selection seed (episodes use ``seed … seed + episodes − 1``); keep it
        away from the held-out seeds a policy's final figure is measured on.
    episodes: episodes per candidate.
    metric: ``success`` (success rate, mean return breaking ties), ``return``, ``tracking``
        (velocity task: success rate, then the lower mean tracking error after the 1 s settle)
        or ``tracking_max`` (success rate, then the lower worst-episode tracking error, then the
        lower mean: for a target that every episode must meet, e.g. "within 0.15 m/s").
    from_steps: only checkpoints at or after this many steps of the run are candidates
        (the final model always is); a resumed stage counts from the start of the run it
        continues.
    terrain_options: terrain settings of the scored episodes over the run's replay settings.
    task_options: task settings of the scored episodes over the run's replay settings, e.g.
        ``{command_m_s: [0.5, 2.0]}`` to score on the commands a target names rather than the
        wider training range.
    include_start: the model the run started from (``--init-from``) is a candidate too, at 0
        steps, so a fine-tuning that made its start worse keeps the start.
    commands: velocity task: fixed commands to score on instead of the drawn ones, a forward
        speed (m/s) or a planar (vx, vy, ω) each; episode k plays seed + k at command
        k mod len(commands). Corners of a command box (a pure side-step, a turn on the spot)
        come up in a handful of 80 drawn episodes; a grid of them is scored on every one.
    """

    seed: int
    episodes: int = 80
    metric: str = "success"
    from_steps: int = 0
    terrain_options: dict = field(default_factory=dict)
    include_start: bool = False
    task_options: dict = field(default_factory=dict)
    commands: tuple = ()

    def __post_init__(self) -> None:
        if self.metric not in METRICS:
            raise ValueError(f"selection metric must be one of {', '.join(METRICS)}, got {self.metric!r}")
        if int(self.episodes) < 1:
            raise ValueError(f"selection episodes must be at least 1, got {self.episodes}")
        if int(self.from_steps) < 0:
            raise ValueError(f"selection from_steps must be >= 0, got {self.from_steps}")
        if not isinstance(self.terrain_options, dict):
            raise ValueError(f"selection terrain_options must be a mapping, got {self.terrain_options!r}")
        if not isinstance(self.task_options, dict):
            raise ValueError(f"selection task_options must be a mapping, got {self.task_options!r}")
        object.__setattr__(self, "commands", _commands(self.commands))
        check_selection_seeds(range(int(self.seed), int(self.seed) + int(self.episodes)), "selection")

    @classmethod
    def from_dict(cls, section: dict) -> "SelectionConfig":
        known = {"seed", "episodes", "metric", "from_steps", "terrain_options", "include_start", "task_options",
                 "commands"}
        unknown = set(section) - known
        if unknown:
            raise ValueError(f"unknown selection keys {sorted(unknown)}; known: {', '.join(sorted(known))}")
        if "seed" not in section:
            raise ValueError("a selection needs its seed (the first of the selection seeds)")
        return cls(**section)

    def scaled(self, factor: float) -> "SelectionConfig":
        """The same selection with ``episodes`` scaled (at least one) and ``from_steps`` scaled."""
        return replace(self, episodes=max(1, round(self.episodes * factor)), from_steps=int(self.from_steps * factor))

    def cache_key(self) -> str:
        """What a score depends on (seeds, episodes, metric, terrain and task settings), not which
        candidates are scored; without task settings the key is the one older caches used."""
        fields = {k: v for k, v in asdict(self).items() if k not in ("from_steps", "include_start")}
        for optional in ("task_options", "commands"):
            if not fields[optional]:
                del fields[optional]
        return json.dumps(fields, sort_keys=True)


def _commands(commands) -> tuple:
    """Selection commands as a tuple of floats or (vx, vy, ω) tuples; ValueError otherwise."""
    if commands is None:
        return ()
    if not isinstance(commands, (list, tuple)):
        raise ValueError(f"selection commands must be a list of speeds or [vx, vy, wz] triples, got {commands!r}")
    out = []
    for command in commands:
        try:
            value = float(command) if not isinstance(command, (list, tuple)) else tuple(float(v) for v in command)
        except (TypeError, ValueError):
            raise ValueError(f"selection command {command!r} is not a number or a [vx, vy, wz] triple") from None
        if isinstance(value, tuple) and len(value) != 3:
            raise ValueError(f"a planar selection command needs 3 numbers (vx, vy, wz), got {command!r}")
        if not all(math.isfinite(v) for v in (value if isinstance(value, tuple) else (value,))):
            raise ValueError(f"selection command {command!r} must be finite")
        out.append(value)
    return tuple(out)


def candidates(run: Path, from_steps: int = 0) -> list[tuple[int, Path, Path]]:
    """(steps, model, statistics) of the run's checkpoints at or after ``from_steps`` and of its
    final model, sorted by steps (the final model last when a checkpoint has its step count)."""
    run = Path(run)
    rows = [(steps, model, stats) for model, stats, steps in checkpoints(run) if steps >= from_steps]
    final_steps = total_steps(run)
    if (run / "model.zip").is_file() and (run / "vecnormalize.pkl").is_file() and \
            not any(steps == final_steps for steps, _, _ in rows):
        rows.append((final_steps, run / "model.zip", run / "vecnormalize.pkl"))
    return sorted(rows, key=lambda r: r[0])


def score(run: Path, model: Path, stats: Path, selection: SelectionConfig) -> dict:
    """One candidate on the selection seeds: successes, success rate, mean return, falls."""
    policy = LoadedPolicy(run, files=(model, stats))
    config = replay_config(policy.config, None, dict(selection.terrain_options))
    if selection.task_options:
        config["env"]["task_options"] = {**config["env"].get("task_options", {}), **selection.task_options}
    seeds = [selection.seed + k for k in range(int(selection.episodes))]
    if selection.commands and config["env"].get("task") != "velocity":
        raise ValueError("selection commands need a velocity-task run")
    commands = [selection.commands[k % len(selection.commands)] for k in range(len(seeds))] if selection.commands else None
    rows = episode_outcomes(policy, config, seeds, commands)
    successes = sum(r["success"] for r in rows)
    out = {"successes": int(successes), "episodes": len(rows), "success_rate": successes / len(rows),
           "return_mean": sum(r["return"] for r in rows) / len(rows), "falls": int(sum(r["fell"] for r in rows))}
    errors = [r["tracking_error_m_s"] for r in rows if math.isfinite(r["tracking_error_m_s"])]
    if errors:
        out["tracking_error_mean_m_s"] = sum(errors) / len(errors)
        out["tracking_error_max_m_s"] = max(errors)
    elif selection.metric in ("tracking", "tracking_max"):
        if config["env"].get("task") != "velocity":
            raise ValueError("selection metric tracking needs a velocity command (task velocity)")
        # Every episode fell within the 1 s settle: nothing tracked, the worst score there is.
        out["tracking_error_mean_m_s"] = out["tracking_error_max_m_s"] = None
    return out


def rank_key(row: dict, metric: str) -> tuple:
    """Sort key of a scored candidate (higher is better; later checkpoints win exact ties)."""
    if metric == "success":
        return row["success_rate"], row["return_mean"], row["steps"]
    if metric == "tracking":
        error = row["tracking_error_mean_m_s"]
        return row["success_rate"], -math.inf if error is None else -error, row["steps"]
    if metric == "tracking_max":
        worst, error = row["tracking_error_max_m_s"], row["tracking_error_mean_m_s"]
        return (row["success_rate"], -math.inf if worst is None else -worst,
                -math.inf if error is None else -error, row["steps"])
    return row["return_mean"], row["steps"]


def select_checkpoint(run: Path, selection: SelectionConfig, dest: Path | None = None, log=print) -> dict:
    """Score every candidate of ``run`` (cached in ``<run>/selection.json``), write the best as a
    replayable folder ``dest`` (default ``<run>/selected``) and return the table."""
    run = Path(run)
    if not (run / "config.yaml").is_file():
        check_run_folder(run)  # names what is missing (a folder that does not exist, or no config)
    cache_path = run / "selection.json"
    cache = json.loads(cache_path.read_text()) if cache_path.is_file() else {}
    key = selection.cache_key()
    scored = {int(k): v for k, v in cache.get(key, {}).items()}
    rows = []
    pool = candidates(run, int(selection.from_steps))
    if selection.include_start:
        start = start_of(run)
        if start is None:
            raise RunFolderError(f"{run}: include_start needs the run's training.init_from folder, which is gone")
        pool.insert(0, (0, start / "model.zip", start / "vecnormalize.pkl"))
    if not pool:
        raise RunFolderError(f"{run} has no checkpoint at or after {selection.from_steps} steps and no final model")
    for steps, model, stats in pool:
        check_model_files(model, stats)
        if steps not in scored:
            scored[steps] = {**score(run, model, stats, selection), "model": _name(model, run),
                             "statistics": _name(stats, run)}
            cache[key] = {str(k): v for k, v in sorted(scored.items())}
            cache_path.write_text(json.dumps(cache, indent=2))
        row = {"steps": steps, **scored[steps]}
        rows.append(row)
        error = row.get("tracking_error_mean_m_s")
        log(f"  {run.name} @ {steps:>9} steps: {row['successes']}/{row['episodes']} successes, "
            f"return {row['return_mean']:.1f}, falls {row['falls']}" +
            (f", tracking error {error:.3f} m/s" if error is not None else ""))
    best = max(rows, key=lambda r: rank_key(r, selection.metric))
    dest = Path(dest) if dest is not None else run / "selected"
    if selection.include_start and best["steps"] == 0:
        start = start_of(run)  # the fine-tuning did not beat its start: the start's own folder, as it was
        replayable_copy(start, start / "model.zip", start / "vecnormalize.pkl", dest)
    else:
        replayable_copy(run, run / best["model"], run / best["statistics"], dest)
    table = {"run": str(run), "selection": asdict(selection), "candidates": rows, "chosen_steps": best["steps"],
             "chosen_model": best["model"], "folder": str(dest)}
    (dest / "selection.json").write_text(json.dumps(table, indent=2))
    return table


def start_of(run: Path) -> Path | None:
    """The folder a run started from (``training.init_from.run``), if it still exists."""
    source = (load_yaml(Path(run) / "config.yaml").get("training", {}).get("init_from") or {}).get("run")
    return Path(source) if source and (Path(source) / "model.zip").is_file() else None


def _name(path: Path, run: Path) -> str:
    """A candidate's file relative to the run folder, or absolute when it lies outside (the start)."""
    try:
        return str(Path(path).relative_to(run))
    except ValueError:
        return str(Path(path).resolve())


def replayable_copy(run: Path, model: Path, stats: Path, dest: Path) -> Path:
    """A run folder at ``dest`` with ``run``'s config and the given model and statistics as its
    ``model.zip`` and ``vecnormalize.pkl`` (plus the training log, command lines and curriculum
    levels): what ``load_sb3.py`` replays and what ``--init-from`` starts from. ``dest`` is
    replaced if it already holds such a copy, refused if it holds anything else."""
    run, dest = Path(run), Path(dest)
    if dest.exists() and any(dest.iterdir()) and not (dest / "config.yaml").is_file():
        raise RunFolderError(f"{dest} exists and is not a run folder: nothing is overwritten")
    tmp = dest.with_name(dest.name + ".partial")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    config = load_yaml(run / "config.yaml")
    (tmp / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    shutil.copy2(model, tmp / "model.zip")
    shutil.copy2(stats, tmp / "vecnormalize.pkl")
    for name in RUN_FILES_COPIED:
        if (run / name).is_file():
            shutil.copy2(run / name, tmp / name)
    if dest.exists():
        shutil.rmtree(dest)
    tmp.rename(dest)
    return dest
