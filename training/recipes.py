"""Recipes: the ordered training stages that make a shipped policy, run by one command.

A recipe (``recipes/<name>.yaml``) is a list of stages; ``python run_sb3.py --recipe FILE
--out DIR`` trains each stage in its own run folder ``DIR/<NN>-<stage>/`` and copies the last
stage's output to ``DIR/final/``. The same command continues an interrupted recipe:
finished stages are skipped, the running one resumes from its newest checkpoint (or from
the model a Ctrl-C saved), a selection resumes with the candidates it has not scored; a
finished training stage whose ``steps`` were raised since trains on to them and is selected again.
``DIR/lineage.json`` records per stage the resolved config and its hash, the git commit,
where it started, its steps, wall time and steps/s per start, and the selection scores.

Recipe keys: ``name``, ``description``, ``shipped`` (the folder the recipe's policy was
shipped as: its last stage's output, unless an earlier stage names that folder as its own
``shipped``, so stages trained after the shipped one can follow it), ``after`` (another recipe whose stages come first, e.g. gaps after
stairs), ``stages``. Stage keys (:data:`STAGE_KEYS`):

- ``name``; ``config``: what the stage trains with before its own changes, one of
  - a config file, relative to the project root, or a list of them composed in order (each
    deep-merged over the ones before it, over the algorithm's defaults);
  - ``stage:<name>``, an earlier stage's config with its overrides and hp;
  - nothing, in a stage that starts from an earlier stage (``previous``, ``stage:<name>``): the
    config of the stage it starts from, so a stage writes only what it changes;
  a config taken from a stage leaves out that stage's ``training.critic_warmup_steps`` and
  ``training.randomization_ramp_steps`` (how that stage started, not what it trained);
- ``overrides`` (the stage's own changes, a mapping deep-merged over its config; ``!replace``
  replaces an inherited mapping), ``hp`` (hyperparameter changes), ``seed``, ``steps`` (env steps
  of this stage);
- ``start``: ``scratch``, ``previous`` (the stage before: its selected or final model),
  ``stage:<name>`` (an earlier stage's selected or final model, or its ``shipped`` folder when
  the run starts after it, so two stages can branch from one) or a run folder such as
  ``models/stairs``; ``resume: true`` continues the previous stage's
  training (its optimiser and step count, ``run_sb3.py --resume``) instead of starting a
  new run from its weights (``--init-from``); ``reset_log_std`` as ``--reset-log-std``: ``true``
  (every action at the stage's ``log_std_init``) or a mapping of CPG channels to their log std
  (``{clearance: -0.7}``);
- ``select``: score the stage's checkpoints and continue from the best
  (:class:`training.selection.SelectionConfig`: ``seed``, ``episodes``, ``metric``, ``task_options``,
  ``from_steps``, ``terrain_options``, ``commands``);
- ``distill``: instead of PPO, DAgger from teachers into a student that starts from
  ``start`` (:class:`training.distillation.DistillConfig`; ``steps`` caps the samples; a
  teacher may be ``stage:<name>``, that stage's output, or its ``shipped`` folder when the
  run starts after it);
- ``shipped``: the folder this stage's output was shipped as (``--from-stage`` takes it as
  the start of the stage after); ``note``: what the record cannot show (e.g. a stage that
  originally ran in two starts, so it does not reproduce bit for bit).
"""

from __future__ import annotations

import copy
import dataclasses
import hashlib
import inspect
import json
import math
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from env.actions import check_mode_options
from training.distillation import DistillConfig, distill
from training.run_config import NormalizeConfig, TrainingConfig
from training.selection import SelectionConfig, replayable_copy, select_checkpoint
from training.trainer import train
from training.warm_start import SpaceLayout, WarmStartError, entry_maps
from utils.config import (
    ROOT,
    RunFolderError,
    algorithm_class,
    check_model_files,
    check_run_folder,
    compose,
    deep_merge,
    for_its_mode,
    load_config,
    load_yaml,
    newest_checkpoint,
    plain,
    resolve_config_file,
    total_steps,
)
from utils.seeds import check_training_seed

STAGE_KEYS = ("name", "config", "overrides", "hp", "seed", "steps", "start", "resume", "reset_log_std", "select",
              "distill", "shipped", "note")
RECIPE_KEYS = ("name", "description", "shipped", "after", "stages")
IGNORED_IN_HASH = ("init_from", "timesteps")
STARTING_KEYS = ("critic_warmup_steps", "randomization_ramp_steps")  # how a stage started, not inherited
"""Training fields that say where a run started and how long it was asked to run, not what it trains."""


class RecipeError(ValueError):
    """A recipe that cannot run as written (named file, stage and reason)."""


@dataclass(frozen=True)
class Stage:
    """One training stage (see the module docstring for the keys)."""

    name: str
    config: tuple[str, ...]
    seed: int
    steps: int
    start: str = "previous"
    overrides: dict = field(default_factory=dict)
    hp: dict = field(default_factory=dict)
    resume: bool = False
    reset_log_std: bool | dict = False
    """True: every action's noise at ``log_std_init``; a mapping: those CPG channels' at their log std."""
    select: SelectionConfig | None = None
    distill: object = None
    shipped: str | None = None
    note: str = ""


@dataclass(frozen=True)
class Recipe:
    name: str
    path: Path
    stages: tuple[Stage, ...]
    description: str = ""
    shipped: str | None = None


def _path(value: str) -> Path:
    p = Path(value)
    return p if p.is_absolute() else ROOT / p


def load_recipe(path: Path, _chain: tuple = ()) -> Recipe:
    """Parse and check a recipe file (keys, types, names; files exist); RecipeError otherwise."""
    path = Path(path)
    if path.resolve() in _chain:
        raise RecipeError(f"recipe {path} comes after itself (after: cycle)")
    try:
        data = load_yaml(path)
    except ValueError as err:
        raise RecipeError(str(err)) from None
    unknown = set(data) - set(RECIPE_KEYS)
    if unknown:
        raise RecipeError(f"{path}: unknown recipe keys {sorted(unknown)}; known: {', '.join(RECIPE_KEYS)}")
    stages: list[Stage] = []
    if data.get("after"):
        before = load_recipe(_path(data["after"]), (*_chain, path.resolve()))
        stages += before.stages
        if before.shipped and stages and stages[-1].shipped is None:
            stages[-1] = dataclasses.replace(stages[-1], shipped=before.shipped)
    raw = data.get("stages")
    if not isinstance(raw, list) or not raw:
        raise RecipeError(f"{path}: a recipe needs a non-empty list of stages")
    for k, item in enumerate(raw):
        stages.append(_stage(path, k, item, first=not stages))
    names = [s.name for s in stages]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise RecipeError(f"{path}: stage names must be unique, repeated: {', '.join(duplicates)}")
    for k, stage in enumerate(stages):
        if stage.start.startswith("stage:") and stage.start[len("stage:"):] not in names[:k]:
            raise RecipeError(f"{path}: stage {stage.name!r} starts from {stage.start}, not an earlier stage")
    shipped = data.get("shipped")
    if shipped and stages[-1].shipped is None and all(s.shipped != shipped for s in stages):
        stages[-1] = dataclasses.replace(stages[-1], shipped=shipped)
    return Recipe(str(data.get("name") or path.stem), path, tuple(stages), str(data.get("description") or ""),
                  shipped)


def _stage(path: Path, k: int, item, first: bool) -> Stage:
    where = f"{path}: stage {k + 1}"
    if not isinstance(item, dict):
        raise RecipeError(f"{where} must be a mapping of stage keys")
    unknown = set(item) - set(STAGE_KEYS)
    if unknown:
        raise RecipeError(f"{where}: unknown stage keys {sorted(unknown)}; known: {', '.join(STAGE_KEYS)}")
    for key in ("name", "seed", "steps"):
        if key not in item:
            raise RecipeError(f"{where}: missing stage key {key!r}")
    name = str(item["name"])
    where = f"{path}: stage {name!r}"
    if not name or "/" in name:
        raise RecipeError(f"{where}: a stage name must be non-empty without '/'")
    config = _stage_config_files(where, item.get("config"))
    try:
        seed, steps = int(item["seed"]), int(item["steps"])
    except (TypeError, ValueError):
        raise RecipeError(f"{where}: seed and steps must be integers") from None
    if steps <= 0:
        raise RecipeError(f"{where}: steps must be positive, got {steps}")
    start = str(item.get("start", "scratch" if first else "previous"))
    if start == "previous" and first:
        raise RecipeError(f"{where}: the first stage has no previous stage to start from")
    if start.startswith("stage:"):
        if first:
            raise RecipeError(f"{where}: the first stage has no earlier stage to start from")
    elif start not in ("scratch", "previous"):
        try:
            check_run_folder(_path(start))
            check_model_files(_path(start) / "model.zip", _path(start) / "vecnormalize.pkl")
        except RunFolderError as err:
            raise RecipeError(f"{where}: start {start}: {err}") from None
    if not config and not (start == "previous" or start.startswith("stage:")):
        raise RecipeError(f"{where}: a stage that starts from {start} names its config (a file, a list of files "
                          "or stage:<name>)")
    resume = bool(item.get("resume", False))
    if resume and start != "previous":
        raise RecipeError(f"{where}: resume continues the previous stage's training: it needs start: previous")
    for key in ("overrides", "hp"):
        if not isinstance(item.get(key, {}), dict):
            raise RecipeError(f"{where}: {key} must be a mapping")
    select = None
    if item.get("select") is not None:
        if not isinstance(item["select"], dict):
            raise RecipeError(f"{where}: select must be a mapping")
        try:
            select = SelectionConfig.from_dict(item["select"])
        except (TypeError, ValueError) as err:
            raise RecipeError(f"{where}: {err}") from None
    distill = None
    if item.get("distill") is not None:
        if not isinstance(item["distill"], dict):
            raise RecipeError(f"{where}: distill must be a mapping")
        if start == "scratch" or resume or item.get("reset_log_std"):
            raise RecipeError(f"{where}: a distill stage starts its student from a model (start: previous or a "
                              "run folder) and neither resumes nor resets the action noise")
        try:
            distill = DistillConfig.from_dict(item["distill"])
        except (TypeError, ValueError) as err:
            raise RecipeError(f"{where}: {err}") from None
        for teacher in distill.teachers.values():
            if not str(teacher).startswith("stage:"):
                try:
                    check_run_folder(_path(teacher))
                except RunFolderError as err:
                    raise RecipeError(f"{where}: distill teacher {teacher}: {err}") from None
    return Stage(name, config, seed, steps, start, dict(item.get("overrides") or {}),
                 dict(item.get("hp") or {}), resume, _reset_log_std(where, item.get("reset_log_std", False)),
                 select, distill,
                 item.get("shipped"), str(item.get("note") or ""))


def _reset_log_std(where: str, value) -> bool | dict:
    """A stage's ``reset_log_std``: a bool, or a mapping of CPG channel names to finite log stds."""
    if isinstance(value, bool):
        return value
    if isinstance(value, dict) and value and all(
            isinstance(k, str) and isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
            for k, v in value.items()):
        return {k: float(v) for k, v in value.items()}
    raise RecipeError(f"{where}: reset_log_std must be true, false or a mapping of CPG channels to finite log stds "
                      f"({{clearance: -0.7}}), got {value!r}")


def _stage_config_files(where: str, value) -> tuple[str, ...]:
    """A stage's ``config`` as a tuple: files and other recipes' stages (``RECIPE:STAGE``, checked
    to exist), one ``stage:<name>``, or empty."""
    if value is None:
        return ()
    files = [value] if isinstance(value, str) else value
    if not isinstance(files, list) or not files or not all(isinstance(f, str) and f for f in files):
        raise RecipeError(f"{where}: config must be a file, a non-empty list of files or stage:<name>, got {value!r}")
    if any(f.startswith("stage:") for f in files):
        if len(files) > 1:
            raise RecipeError(f"{where}: config stage:<name> stands alone, not in a list of files")
        return tuple(files)
    for f in files:
        path = _path(f.rpartition(":")[0] if is_stage_spec(f) else f)
        if not path.is_file():
            raise RecipeError(f"{where}: config {f} does not exist")
    return tuple(files)


def _continued(config: dict) -> dict:
    """``config`` as another stage continues it: without how its own stage started (:data:`STARTING_KEYS`)."""
    for key in STARTING_KEYS:
        config["training"].pop(key, None)
    return config


def _config_of_files(stage: Stage, within: tuple[Path, ...]) -> dict:
    """The stage's config parts composed in order over the algorithm's defaults: files, and other
    recipes' stages (``recipes/omni.yaml:omni_yaw``, that stage's full config as it trained, less
    how it started). ``within``: the recipes being resolved, which a part may not name again."""
    parts = []
    for f in stage.config:
        if not is_stage_spec(f):
            parts.append(load_config(_path(f)))
            continue
        if _path(f.rpartition(":")[0]).resolve() in within:
            raise RecipeError(f"stage {stage.name!r}: config {f} names a recipe being resolved (a cycle; "
                              "within a recipe, name it stage:<name>)")
        parts.append(_continued(stage_config_of(f, within)))
    try:
        return compose(None, *parts)
    except ValueError as err:
        raise RecipeError(f"stage {stage.name!r}: {err}") from None


def stage_configs(stages: tuple[Stage, ...], budget_scale: float = 1.0, within: tuple[Path, ...] = ()) -> list[dict]:
    """The full config each stage trains with (without ``init_from``, which the runner fills in),
    in order: a stage's config is composed from its files, or taken from the stage it names or
    starts from (the module docstring), then its overrides, hp, seed and steps go over it.
    ``within``: the recipes these stages belong to (so a stage cannot name them as a config part)."""
    names = [s.name for s in stages]
    unscaled: list[dict] = []
    for k, stage in enumerate(stages):
        source = stage.config[0] if stage.config and stage.config[0].startswith("stage:") else None
        if source is None and not stage.config:
            source = f"stage:{names[k - 1]}" if stage.start == "previous" else stage.start
        if source is None:
            base = _config_of_files(stage, within)
        else:
            ref = source[len("stage:"):]
            if ref not in names[:k]:
                raise RecipeError(f"stage {stage.name!r}: its config names {source}, not an earlier stage")
            base = _continued(copy.deepcopy(unscaled[names.index(ref)]))
        config = deep_merge(base, stage.overrides)
        config = deep_merge(config, {"hyperparams": stage.hp,
                                     "training": {"seed": stage.seed, "timesteps": stage.steps}})
        unscaled.append(for_its_mode(plain(config)))
    out = []
    for stage, config in zip(stages, unscaled):
        config = copy.deepcopy(config)
        if budget_scale != 1.0:
            config["training"] = scaled_training(config, budget_scale)
        try:
            check_hyperparams(config["algo"], config["hyperparams"])
            check_mode_options(config["env"].get("motor_control_mode", "CPG"), config["env"].get("action_options"))
            TrainingConfig.from_dict(config["training"])
            NormalizeConfig.from_dict(config.get("normalize"))
            check_training_seed(config["training"])
        except ValueError as err:
            raise RecipeError(f"stage {stage.name!r}: {err}") from None
        out.append(config)
    return out


def is_stage_spec(spec) -> bool:
    """Whether ``spec`` names a recipe stage (``recipes/omni.yaml:omni_wide``) rather than a file."""
    head, sep, tail = str(spec).rpartition(":")
    return bool(sep and tail and head.endswith((".yaml", ".yml")))


def stage_config_of(spec, within: tuple[Path, ...] = ()) -> dict:
    """The full config of ``RECIPE:STAGE`` (``recipes/omni.yaml:omni_wide``), as that stage trains
    with it: what ``--config``, the benchmarks and other recipes' stages take in place of a config
    file. RecipeError naming the stages when the stage is not in the recipe."""
    path, _, name = str(spec).rpartition(":")
    recipe = load_recipe(Path(path) if Path(path).is_file() else _path(path))
    names = [s.name for s in recipe.stages]
    if name not in names:
        raise RecipeError(f"{path} has no stage {name!r}; stages: {', '.join(names)}")
    return stage_configs(recipe.stages, within=(*within, recipe.path.resolve()))[names.index(name)]


def resolved_config(spec) -> dict:
    """What a config file (over its algorithm's defaults) or a ``RECIPE:STAGE`` trains with."""
    return stage_config_of(spec) if is_stage_spec(spec) else resolve_config_file(Path(spec))


def load_run_config(spec) -> dict:
    """The config of a run folder (its ``config.yaml`` as saved), a config file or a ``RECIPE:STAGE``:
    what the benchmarks that build a run's training set-up take."""
    path = Path(spec)
    if path.is_dir():
        return load_config(path / "config.yaml")
    return resolved_config(spec)


def scaled_training(config: dict, factor: float) -> dict:
    """The training section with steps, checkpoint and evaluation intervals and evaluation
    episodes scaled by ``factor`` (``--budget-scale``; at least one PPO rollout each, and
    fewer envs when the stage is shorter than one rollout of all of them)."""
    t = dict(config["training"])
    hp = config["hyperparams"]
    t["timesteps"] = max(1, round(int(t["timesteps"]) * factor))
    if config["algo"] == "ppo":
        # A stage shorter than one rollout of all its envs trains fewer envs (at least 2), so
        # smoke tests stay short; the networks and statistics do not depend on the env count.
        n_steps = int(hp.get("n_steps", 2048))
        t["n_envs"] = min(int(t["n_envs"]), max(2, -(-t["timesteps"] // n_steps)))
        floor = t["n_envs"] * n_steps
    else:
        floor = 1000
    for key in ("checkpoint_freq", "eval_freq"):
        t[key] = max(floor, round(int(t[key]) * factor))
    t["eval_episodes"] = max(1, round(int(t["eval_episodes"]) * factor))
    return t


def check_hyperparams(algo: str, hyperparams: dict) -> None:
    """ValueError naming the keys the algorithm's constructor does not take."""
    cls = algorithm_class(algo)
    accepted = set(inspect.signature(cls.__init__).parameters) - {"self", "env"}
    unknown = sorted(set(hyperparams) - accepted)
    if unknown:
        raise ValueError(f"{cls.__name__} takes no hyperparameter {', '.join(unknown)}; it takes: "
                         f"{', '.join(sorted(accepted))}")


def config_hash(config: dict) -> str:
    """sha256 (first 16 hex digits) of a config without the fields that say where and how long a run went."""
    training = {k: v for k, v in config.get("training", {}).items() if k not in IGNORED_IN_HASH}
    canonical = json.dumps({**config, "training": training}, sort_keys=True, default=str)
    return hashlib.sha256(canonical.encode()).hexdigest()[:16]


@dataclass
class Plan:
    """A recipe resolved for one run: the stages to train, their configs, where each starts."""

    recipe: Recipe
    out: Path
    budget_scale: float
    first: int
    configs: list[dict]
    starts: list[str]

    def folder(self, k: int) -> Path:
        return self.out / f"{k + 1:02d}-{self.recipe.stages[k].name}"

    def describe(self) -> str:
        lines = [f"recipe {self.recipe.name} ({self.recipe.path}), {len(self.recipe.stages)} stages, "
                 f"budget scale {self.budget_scale:g}, out {self.out}"]
        for k, stage in enumerate(self.recipe.stages):
            if k < self.first:
                lines.append(f"  {k + 1:2d}. {stage.name}: skipped (--from-stage)")
                continue
            c = self.configs[k]
            how = "resume" if stage.resume else ("new run" if self.starts[k] == "scratch" else "init-from")
            if stage.distill is not None:
                how = "distill a student from"
            lines.append(f"  {k + 1:2d}. {stage.name}: {_config_label(stage)}, seed {stage.seed}, "
                         f"{c['training']['timesteps']:,} steps, {how} {self.starts[k]}, config {config_hash(c)}")
            for label, value in (("overrides", stage.overrides), ("hp", stage.hp)):
                if value:
                    lines.append(f"      {label}: {json.dumps(plain(value), default=str)}")
            if stage.distill is not None:
                d = stage.distill.scaled(self.budget_scale)
                lines.append(f"      teachers: {', '.join(f'{a}={b}' for a, b in d.teachers.items())}; {d.rounds} "
                             f"rounds ({d.teacher_rounds} driven by the teachers), {d.episodes_per_course} episodes "
                             f"on each of {len(d.courses)} courses, {d.epochs} epochs; at most "
                             f"{c['training']['timesteps']:,} samples"
                             + (f"; teacher lag {d.teacher_lag_m} m" if d.teacher_lag_m else ""))
            if stage.reset_log_std:
                lines.append(f"      reset_log_std to {_stage_log_std(stage, c)}")
            if stage.select:
                s = stage.select.scaled(self.budget_scale) if self.budget_scale != 1 else stage.select
                lines.append(f"      select by {s.metric} on seeds {s.seed}-{s.seed + s.episodes - 1} "
                             f"({s.episodes} episodes per checkpoint from {s.from_steps:,} steps"
                             + (", and the model it started from)" if s.include_start else ")")
                             + (f", terrain {s.terrain_options}" if s.terrain_options else "")
                             + (f", task {s.task_options}" if s.task_options else "")
                             + (f", {len(s.commands)} fixed commands in turn" if s.commands else ""))
            if stage.note:
                lines.append(f"      note: {stage.note}")
        shipped = self.recipe.shipped
        maker = next((st.name for st in self.recipe.stages if shipped and st.shipped == shipped), None)
        if shipped and maker != self.recipe.stages[-1].name:
            note = f" ({shipped} is the output of stage {maker}; the stages after it were trained after it shipped)"
        else:
            note = f" (shipped as {shipped})" if shipped else ""
        lines.append(f"  final: {self.out / 'final'}" + note)
        return "\n".join(lines)

    def resolved(self) -> list[dict]:
        """Every planned stage as it trains, in order, in one canonical form (``--resolved``):
        its full config, seed and steps inside it, where it starts, and its selection or distillation.
        ``tests/test_recipes.py`` compares this with a committed reference, so a change to configs or
        recipes that moves a stage is a change on purpose."""
        out = []
        for k in range(self.first, len(self.recipe.stages)):
            stage = self.recipe.stages[k]
            out.append(plain({
                "name": stage.name, "start": self.starts[k], "resume": stage.resume, "reset_log_std": stage.reset_log_std,
                "shipped": stage.shipped,
                "select": None if stage.select is None else dataclasses.asdict(stage.select),
                "distill": None if stage.distill is None else dataclasses.asdict(stage.distill),
                "config": self.configs[k]}))
        return out


def _config_label(stage: Stage) -> str:
    """Where a stage's config comes from, in words for the plan and the lineage."""
    if not stage.config:
        return f"the config of {stage.start if stage.start != 'previous' else 'the previous stage'}"
    return " + ".join(stage.config)


def _checked_shipped(stage, from_stage: str) -> str:
    """The shipped folder a skipped ``stage`` hands to ``--from-stage``, checked to be a run folder."""
    try:
        check_run_folder(_path(stage.shipped))
    except RunFolderError as err:
        raise RecipeError(f"--from-stage {from_stage}: {err}") from None
    return stage.shipped


def plan(recipe: Recipe, out: Path, budget_scale: float = 1.0, from_stage: str | None = None,
         check_spaces: bool = True) -> Plan:
    """Resolve every stage's config and start, and check that each stage's spaces fit its start
    (RecipeError before anything trains)."""
    if not budget_scale > 0:
        raise RecipeError(f"--budget-scale must be positive, got {budget_scale}")
    names = [s.name for s in recipe.stages]
    first = 0
    if from_stage is not None:
        if from_stage not in names:
            raise RecipeError(f"--from-stage {from_stage!r} is not a stage of {recipe.path}; stages: {', '.join(names)}")
        first = names.index(from_stage)
    configs, starts = stage_configs(recipe.stages, budget_scale, (recipe.path.resolve(),)), [None] * len(names)
    for k in range(first, len(names)):
        stage = recipe.stages[k]
        if stage.start == "previous" and k == first and k > 0:
            before = recipe.stages[k - 1]
            if not before.shipped:
                raise RecipeError(f"--from-stage {from_stage}: the stage before it ({before.name}) has no shipped "
                                  "model to start from; start at an earlier stage")
            if stage.resume:
                raise RecipeError(f"--from-stage {from_stage}: this stage resumes {before.name}'s training, which "
                                  "a shipped folder cannot continue; start at an earlier stage")
            starts[k] = _checked_shipped(before, from_stage)
        elif stage.start.startswith("stage:"):
            j = names.index(stage.start[len("stage:"):])
            if j < first:
                ref = recipe.stages[j]
                if not ref.shipped:
                    raise RecipeError(f"--from-stage {from_stage}: stage {stage.name!r} starts from {stage.start}, "
                                      "which is skipped and has no shipped model; start at an earlier stage")
                starts[k] = _checked_shipped(ref, from_stage)
            else:
                starts[k] = stage.start
        else:
            starts[k] = stage.start
        if stage.reset_log_std:
            if configs[k]["algo"] != "ppo" or starts[k] == "scratch":
                raise RecipeError(f"stage {stage.name!r}: reset_log_std needs a PPO stage that starts from a model")
            if stage.reset_log_std is True and \
                    configs[k]["hyperparams"].get("policy_kwargs", {}).get("log_std_init") is None:
                raise RecipeError(f"stage {stage.name!r}: reset_log_std needs hyperparams.policy_kwargs.log_std_init")
    for k in range(first, len(names)):
        stage = recipe.stages[k]
        if stage.distill is None:
            continue
        for key, teacher in stage.distill.teachers.items():
            if not str(teacher).startswith("stage:"):
                continue
            ref = str(teacher)[len("stage:"):]
            if ref not in names[:k]:
                raise RecipeError(f"stage {stage.name!r}: distill teacher {key} names {teacher}, not an earlier stage")
            j = names.index(ref)
            if j < first and not recipe.stages[j].shipped:
                raise RecipeError(f"stage {stage.name!r}: distill teacher {teacher} is skipped (--from-stage) and "
                                  "has no shipped folder")
    result = Plan(recipe, Path(out), float(budget_scale), first, configs, starts)
    if check_spaces:
        _check_spaces(result)
    return result


def _check_spaces(p: Plan) -> None:
    cache: dict[str, tuple] = {}

    def layout_of(config):
        key = config_hash(config)
        if key not in cache:
            cache[key] = SpaceLayout.of_config(config)
        return cache[key]

    def spaces_of(config):
        layout = layout_of(config)
        return np.zeros(len(layout.low)), np.zeros(layout.action_size)

    for k in range(p.first, len(p.recipe.stages)):
        stage, start = p.recipe.stages[k], p.starts[k]
        if start == "scratch":
            continue
        if start == "previous":
            source, label = p.configs[k - 1], f"stage {p.recipe.stages[k - 1].name!r}"
        elif start.startswith("stage:"):
            ref = start[len("stage:"):]
            source, label = p.configs[[s.name for s in p.recipe.stages].index(ref)], f"stage {ref!r}"
        else:
            source, label = load_yaml(_path(start) / "config.yaml"), start
        if source.get("algo") != p.configs[k]["algo"]:
            raise RecipeError(f"stage {stage.name!r} trains {p.configs[k]['algo']}, its start {label} is "
                              f"{source.get('algo')}")
        try:
            (src_obs, _), (obs, act) = spaces_of(source), spaces_of(p.configs[k])
        except (ValueError, TypeError) as err:
            raise RecipeError(f"stage {stage.name!r}: invalid env settings: {err}") from None
        try:
            added = not entry_maps(layout_of(source), layout_of(p.configs[k])).identity
        except WarmStartError as err:
            raise RecipeError(f"stage {stage.name!r}: its spaces do not grow from its start {label}'s: "
                              f"{err}") from None
        if added and stage.resume:
            raise RecipeError(f"stage {stage.name!r} resumes {label}, whose observations {src_obs.shape} differ "
                              f"from {obs.shape}")
        if stage.distill is not None:
            if added:
                raise RecipeError(f"stage {stage.name!r}: a distilled student needs its start's observations "
                                  f"{src_obs.shape} unchanged, its env gives {obs.shape}")
            names = [s.name for s in p.recipe.stages]
            for key, teacher in stage.distill.teachers.items():
                if str(teacher).startswith("stage:"):
                    j = names.index(str(teacher)[len("stage:"):])
                    t_config = p.configs[j] if j >= p.first else load_yaml(_path(p.recipe.stages[j].shipped) /
                                                                           "config.yaml")
                else:
                    t_config = load_yaml(_path(teacher) / "config.yaml")
                t_obs, t_act = spaces_of(t_config)
                if t_obs.shape != obs.shape or t_act.shape != act.shape:
                    raise RecipeError(f"stage {stage.name!r}: distill teacher {key} ({teacher}) acts on "
                                      f"{t_obs.shape} -> {t_act.shape}, the student on {obs.shape} -> {act.shape}")


def git_commit() -> str:
    """The project's commit (``+dirty`` with uncommitted changes), or ``unknown`` outside git."""
    try:
        sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return sha.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")


class Lineage:
    """``<out>/lineage.json``: what every stage of a recipe run did, written after each change."""

    def __init__(self, path: Path, recipe: Recipe, budget_scale: float):
        self.path = Path(path)
        self.data = json.loads(self.path.read_text()) if self.path.is_file() else {}
        if self.data and self.data.get("budget_scale") != budget_scale:
            raise RecipeError(f"{self.path} was run at --budget-scale {self.data.get('budget_scale')}, not "
                              f"{budget_scale}: continue it with the same command or use another --out")
        if self.data and self.data.get("recipe_name") != recipe.name:
            raise RecipeError(f"{self.path} belongs to recipe {self.data.get('recipe_name')!r}, not {recipe.name!r}")
        self.data.setdefault("recipe_name", recipe.name)
        self.data.setdefault("recipe", str(recipe.path))
        self.data["budget_scale"] = budget_scale
        self.data.setdefault("stages", {})

    def stage(self, name: str) -> dict:
        return self.data["stages"].setdefault(name, {"status": "pending", "starts": []})

    def save(self) -> None:
        tmp = self.path.with_suffix(".partial.json")
        tmp.write_text(json.dumps(self.data, indent=2, default=str))
        tmp.replace(self.path)


def run(p: Plan, command_line: str = "", progress: bool = False, log=print) -> Path:
    """Train every stage of the plan in order (see the module docstring); returns ``<out>/final``."""
    p.out.mkdir(parents=True, exist_ok=True)
    lineage = Lineage(p.out / "lineage.json", p.recipe, p.budget_scale)
    previous_output: Path | None = None
    for k in range(p.first, len(p.recipe.stages)):
        stage, config, folder = p.recipe.stages[k], p.configs[k], p.folder(k)
        record = lineage.stage(stage.name)
        start = p.starts[k]
        if start == "previous":
            source = previous_output
        elif start.startswith("stage:"):
            source = Path(lineage.stage(start[len("stage:"):])["output"])
        else:
            source = None if start == "scratch" else _path(start)
        raised = (stage.distill is None and record["status"] == "done"
                  and _trained(folder) - int(record.get("base_steps", 0)) < int(config["training"]["timesteps"]))
        if raised:
            log(f"stage {stage.name}: its steps were raised to {int(config['training']['timesteps']):,}; continuing it")
        if record["status"] == "done" and not raised and record.get("output") and Path(record["output"]).is_dir():
            log(f"stage {stage.name}: done earlier ({record['output']})")
            previous_output = Path(record["output"])
            continue
        record.update({"folder": str(folder), "config_file": _config_label(stage), "config_hash": config_hash(config),
                       "seed": stage.seed, "steps_planned": int(config["training"]["timesteps"]),
                       "start": str(source) if source else "scratch", "how": _how(stage, source)})
        record["git_commit"] = git_commit()
        if stage.note:
            record["note"] = stage.note
        lineage.save()
        if stage.distill is not None:
            _distill_stage(p, k, config, folder, source, record, lineage, command_line, log)
        else:
            _train_stage(stage, config, folder, source, record, lineage, command_line, progress, log, train)
        output = folder
        if stage.select is not None:
            selection = stage.select.scaled(p.budget_scale) if p.budget_scale != 1 else stage.select
            log(f"stage {stage.name}: selecting among its checkpoints ({selection.episodes} episodes each)")
            record["status"] = "selecting"
            lineage.save()
            table = select_checkpoint(folder, selection, folder / "selected", log=log)
            record["selection"] = {"seeds": [selection.seed, selection.seed + selection.episodes - 1],
                                   "episodes": selection.episodes, "metric": selection.metric,
                                   "terrain_options": selection.terrain_options,
                                   "include_start": selection.include_start,
                                   **({"commands": selection.commands} if selection.commands else {}),
                                   "scores": [{k2: r[k2] for k2 in ("steps", "successes", "episodes", "return_mean",
                                                                     "falls")} for r in table["candidates"]],
                                   "chosen_steps": table["chosen_steps"]}
            output = folder / "selected"
        record.update({"status": "done", "output": str(output)})
        _totals(record, folder)
        lineage.save()
        log(f"stage {stage.name}: done, {record['steps']:,} steps in {record['wall_minutes']:.1f} min -> {output}")
        previous_output = output
    final = replayable_copy(previous_output, previous_output / "model.zip", previous_output / "vecnormalize.pkl",
                            p.out / "final")
    shutil.copy2(p.out / "lineage.json", final / "lineage.json")
    lineage.data["final"] = str(final)
    lineage.save()
    shutil.copy2(p.out / "lineage.json", final / "lineage.json")
    return final


def _distill_stage(p: Plan, k: int, config, folder, source, record, lineage, command_line, log) -> None:
    """Distil the stage's teachers into a student from ``source`` (continuing a saved round)."""
    stage = p.recipe.stages[k]
    if (folder / "model.zip").is_file() and (folder / "distill_log.yaml").is_file() and \
            record.get("status") in ("selecting", "distilled"):
        return
    d = stage.distill.scaled(p.budget_scale)
    names = [s.name for s in p.recipe.stages]
    teachers = {}
    for key, teacher in d.teachers.items():
        if str(teacher).startswith("stage:"):
            j = names.index(str(teacher)[len("stage:"):])
            ref = lineage.stage(names[j])
            teachers[key] = Path(ref["output"]) if ref.get("output") else _path(p.recipe.stages[j].shipped)
        else:
            teachers[key] = _path(teacher)
    record["teachers"] = {key: str(v) for key, v in teachers.items()}
    record["status"] = "training"
    _close_killed_start(record, folder)
    record["starts"].append({"kind": "distillation" + (" (continued)" if (folder / "distill_state").is_dir() else ""),
                             "at_stage_steps": 0, "remaining": int(config["training"]["timesteps"]),
                             "git_commit": git_commit(), "started_at": time.time()})
    lineage.save()
    log(f"stage {stage.name}: distilling {', '.join(f'{a}={b}' for a, b in record['teachers'].items())} into a "
        f"student from {source}")
    entry = distill(config, d, source, folder, teachers, stage.seed, int(config["training"]["timesteps"]),
                    command_line, log)
    record["starts"][-1].update({"status": "finished", "steps": entry["steps"], "wall_minutes": entry["wall_minutes"],
                                 "steps_per_s": entry["steps_per_s"]})
    record["distillation_samples"] = entry["distillation_samples"]
    record["status"] = "distilled"
    lineage.save()


def _stage_log_std(stage: Stage, config: dict) -> float | dict:
    """What a stage's ``reset_log_std`` sets: the config's ``log_std_init``, or its channel mapping."""
    if isinstance(stage.reset_log_std, dict):
        return dict(stage.reset_log_std)
    return float(config["hyperparams"]["policy_kwargs"]["log_std_init"])


def _how(stage: Stage, source: Path | None) -> str:
    if stage.distill is not None:
        return "distill"
    if source is None:
        return "scratch"
    if stage.resume:
        return "resume"
    return "init_from" + (" with reset_log_std" if stage.reset_log_std else "")


def _train_stage(stage, config, folder, source, record, lineage, command_line, progress, log, train) -> None:
    """Train (or continue) one stage's run folder up to its planned steps."""
    planned = int(config["training"]["timesteps"])
    base = int(record.get("base_steps", 0))
    if not record["starts"] and (folder / "training_log.yaml").is_file() and not stage.resume:
        # A run folder trained before this recipe ran (copied into place): its logged starts count.
        for entry in yaml.safe_load((folder / "training_log.yaml").read_text()) or []:
            record["starts"].append({"kind": "trained before the recipe ran (its training_log.yaml)",
                                     "at_stage_steps": int(entry["total_steps"]) - int(entry["steps"]),
                                     "status": entry["status"], "steps": int(entry["steps"]),
                                     "wall_minutes": float(entry["wall_minutes"]),
                                     "steps_per_s": float(entry["steps_per_s"])})
        lineage.save()
    while True:
        done_steps = _trained(folder) - base
        if (folder / "model.zip").is_file() and done_steps >= planned:
            return
        checkpoint = newest_checkpoint(folder)
        model_steps = total_steps(folder) - base if (folder / "model.zip").is_file() else -1
        ckpt_steps = checkpoint[2] - base if checkpoint else -1
        run_config = deep_merge(config, {})
        if ckpt_steps > max(model_steps, 0) or (checkpoint and model_steps < 0):
            resuming, from_checkpoint, already = True, True, ckpt_steps
            kind = f"resumed from checkpoint at {ckpt_steps:,} stage steps"
        elif model_steps >= 0:
            resuming, from_checkpoint, already = True, False, model_steps
            kind = f"resumed from model.zip at {model_steps:,} stage steps"
        elif stage.resume:
            _copy_for_resume(source, folder)
            base = total_steps(folder)
            record["base_steps"] = base
            resuming, from_checkpoint, already = True, False, 0
            kind = f"resumed {source} at its {base:,} steps"
        else:
            if folder.exists():
                shutil.rmtree(folder)  # the recipe's own folder with no model or checkpoint yet: start it again
            resuming, from_checkpoint, already = False, False, 0
            kind = "new run" + (f" from {source}" if source else "")
        if source is not None and not stage.resume:
            # Also when a start resumes the stage's own folder: config.yaml keeps where the stage began.
            run_config["training"].setdefault("init_from", {"run": str(source),
                                                            "total_steps": total_steps(source) or None})
            if stage.reset_log_std:
                run_config["training"]["init_from"]["log_std_init"] = _stage_log_std(stage, config)
        remaining = planned - already
        run_config["training"]["timesteps"] = remaining
        record["status"] = "training"
        _close_killed_start(record, folder)
        record["starts"].append({"kind": kind, "at_stage_steps": already, "remaining": remaining,
                                 "git_commit": git_commit(), "started_at": time.time()})
        lineage.save()
        log(f"stage {stage.name}: {kind}, {remaining:,} steps to go in {folder}")
        result = train(run_config, folder, resuming, command_line=command_line, from_checkpoint=from_checkpoint,
                       progress=progress)
        record["starts"][-1].update({"status": result.status, "steps": result.steps,
                                     "wall_minutes": round(result.minutes, 2),
                                     "steps_per_s": round(result.steps_per_s, 1)})
        lineage.save()
        if result.status == "interrupted":
            raise KeyboardInterrupt(f"stage {stage.name} interrupted; the same command continues it")


def _close_killed_start(record: dict, folder: Path) -> None:
    """A start that never reported (the process was killed): its wall time up to its newest
    checkpoint, so the stage's total still counts it."""
    if not record["starts"] or "status" in record["starts"][-1]:
        return
    last = record["starts"][-1]
    checkpoint = newest_checkpoint(folder)
    last["status"] = "killed"
    if checkpoint is not None and "started_at" in last:
        last["wall_minutes"] = round(max(checkpoint[0].stat().st_mtime - last["started_at"], 0.0) / 60, 2)
        last["steps"] = max(checkpoint[2] - int(record.get("base_steps", 0)) - int(last["at_stage_steps"]), 0)


def _trained(folder: Path) -> int:
    return total_steps(folder) if (folder / "model.zip").is_file() else 0


def _copy_for_resume(source: Path, folder: Path) -> None:
    """A fresh run folder holding ``source``'s model, statistics, training log and curriculum
    levels, so the stage continues that training (``--resume``) without touching ``source``."""
    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir(parents=True)
    for name in ("model.zip", "vecnormalize.pkl", "training_log.yaml", "curriculum.yaml", "command.txt"):
        if (source / name).is_file():
            shutil.copy2(source / name, folder / name)
    if (source / "eval").is_dir():
        shutil.copytree(source / "eval", folder / "eval")


def _totals(record: dict, folder: Path) -> None:
    """Steps, wall time and steps/s of the stage from its run folder's training log."""
    base = int(record.get("base_steps", 0))
    steps = sum(int(s.get("steps", 0)) for s in record["starts"])
    minutes = sum(float(s.get("wall_minutes", 0.0)) for s in record["starts"])
    record.update({"steps": steps, "total_steps": total_steps(folder), "stage_steps": total_steps(folder) - base,
                   "wall_minutes": round(minutes, 2), "steps_per_s": round(steps / max(minutes * 60, 1e-9), 1)})
