"""Shared pieces of run_sb3.py and load_sb3.py: configs, env factories, run folders.

A run folder holds everything replay needs::

    config.yaml        the full resolved config (algo, env, training, normalize, hyperparams)
    command.txt        the command lines that trained it (one per start or resume)
    model.zip          the latest model          vecnormalize.pkl   its VecNormalize statistics
    checkpoints/       model_<steps>_steps.zip + vecnormalize_<steps>_steps.pkl
    best/              best_model.zip + vecnormalize.pkl (periodic evaluation on a separate env)
    monitor/           Monitor CSVs (one per env and start)      tb/   TensorBoard logs
"""

from __future__ import annotations

import argparse
import copy
import functools
import json
import pickle
import re
import sys
import zipfile
from pathlib import Path

import gymnasium as gym
import numpy as np
import yaml
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.monitor import Monitor

import env
from env.actions import MotorControlMode, mode_options
from env.curriculum import CurriculumConfig, CurriculumWrapper

ALGOS = ("ppo", "sac", "tqc", "crossq")
# Off-policy actor-critics with a replay buffer (TQC and CrossQ come from sb3-contrib).
OFF_POLICY = ("sac", "tqc", "crossq")
ROOT = Path(__file__).resolve().parent.parent
"""The project's root folder: recipes name their configs and start folders relative to it."""
CONFIG_DIR = ROOT / "configs"
REQUIRED_RUN_FILES = ("config.yaml", "model.zip", "vecnormalize.pkl")


class RunFolderError(ValueError):
    """A run folder that is missing, incomplete or does not match what was asked for."""


class Replace(dict):
    """A mapping that replaces the inherited one instead of merging into it (``!replace`` in a
    config file: ``terrain_options: !replace {gap_width: 0.2}`` drops the parent's stair fields)."""


class _ConfigLoader(yaml.SafeLoader):
    """YAML's safe loader plus the ``!replace`` tag."""


_ConfigLoader.add_constructor("!replace", lambda loader, node: Replace(loader.construct_mapping(node, deep=True)))


def deep_merge(base: dict, override: dict) -> dict:
    """Recursively merge ``override`` into a copy of ``base``: mappings merge key by key, lists
    and scalars replace, and a :class:`Replace` mapping replaces the whole inherited mapping."""
    out = copy.deepcopy(base)
    for key, value in (override or {}).items():
        if isinstance(value, dict) and not isinstance(value, Replace) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = plain(value)
    return out


def plain(value):
    """``value`` with every :class:`Replace` turned back into a plain dict (what run folders store)."""
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return copy.deepcopy(value)


def algorithm_class(name: str):
    """The Stable-Baselines3 class of an algorithm name (the project's one algorithm table)."""
    if name not in ALGOS:
        raise ValueError(f"unknown algorithm {name!r}; known: {', '.join(ALGOS)}")
    if name in ("tqc", "crossq"):
        try:
            import sb3_contrib
        except ImportError:
            raise ValueError(f"algorithm {name!r} needs sb3-contrib: pip install -e \".[contrib]\"") from None
        return {"tqc": sb3_contrib.TQC, "crossq": sb3_contrib.CrossQ}[name]
    return {"ppo": PPO, "sac": SAC}[name]


def default_config(algo: str) -> dict:
    """A fresh copy of the algorithm's defaults (``configs/<algo>.yaml``, read once per process)."""
    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}; known: {', '.join(ALGOS)}")
    return copy.deepcopy(_defaults_file(algo))


@functools.cache
def _defaults_file(algo: str) -> dict:
    return plain(load_config(CONFIG_DIR / f"{algo}.yaml"))


def for_its_mode(config: dict) -> dict:
    """``config`` without the action options its motor control mode does not read where they are
    the algorithm's defaults (``configs/ppo.yaml`` sets the CPG's coupling and start phases; a PD
    run does not inherit them), in ``env`` and ``replay.env``. An option of another mode set to
    anything else stays, and :func:`env.actions.check_mode_options` refuses it."""
    out = copy.deepcopy(config)
    mode = out.get("env", {}).get("motor_control_mode", "CPG")
    if MotorControlMode.parse(mode) is MotorControlMode.CPG:
        return out  # the defaults set CPG options only
    defaults = default_config(out.get("algo", "ppo"))
    for section, base in ((out.get("env"), defaults["env"]),
                          ((out.get("replay") or {}).get("env"), (defaults.get("replay") or {}).get("env", {}))):
        options = (section or {}).get("action_options")
        if not options:
            continue
        default = base.get("action_options") or {}
        for key in sorted(set(options) - mode_options(mode)):
            if key in default and options[key] == default[key]:
                del options[key]
    return out


def load_yaml(path: Path) -> dict:
    """One YAML mapping as written (``!replace`` mappings kept as :class:`Replace`, ``extends`` not followed)."""
    try:
        data = yaml.load(Path(path).read_text(), Loader=_ConfigLoader)
    except (OSError, yaml.YAMLError) as err:
        raise ValueError(f"cannot read config {path}: {err}") from None
    if not isinstance(data, dict):
        raise ValueError(f"config {path} must hold a mapping at the top level")
    return data


def load_config(path: Path, _chain: tuple = ()) -> dict:
    """A config file with its ``extends:`` chain resolved (not yet merged over the algorithm's
    defaults): ``extends: <path>`` (relative to the file that names it) is loaded first and this
    file deep-merged over it (:func:`deep_merge`: lists replace, ``!replace`` mappings replace).
    Chains are followed to the end; a cycle or a missing parent is a ValueError naming the chain."""
    path = Path(path)
    key = path.resolve()
    if key in _chain:
        names = " -> ".join(str(p) for p in (*_chain, key))
        raise ValueError(f"config extends itself in a cycle: {names}")
    if not path.is_file():
        if _chain:
            raise ValueError(f"{_chain[-1]} extends {path}, which does not exist")
        raise ValueError(f"config {path} does not exist")
    data = load_yaml(path)
    parent = data.pop("extends", None)
    if parent is None:
        return data
    if not isinstance(parent, str) or not parent:
        raise ValueError(f"{path}: extends must name one config file, got {parent!r}")
    return deep_merge(load_config(path.parent / parent, (*_chain, key)), data)


def compose(algo: str | None, *parts: dict) -> dict:
    """The one config resolver: the algorithm's defaults (``configs/<algo>.yaml``; the algorithm
    the parts name, else ``algo``, else ppo) with each part deep-merged over them in order, and
    the defaults' action options its mode does not read dropped (:func:`for_its_mode`).
    ValueError when the parts name different algorithms, or one other than ``algo``."""
    named = sorted({part["algo"] for part in parts if part.get("algo")})
    if len(named) > 1:
        raise ValueError(f"the config's parts name different algorithms: {', '.join(named)}")
    name = named[0] if named else (algo or "ppo")
    if algo is not None and name != algo:
        raise ValueError(f"is for {name}, not {algo}")
    config = default_config(name)
    for part in parts:
        config = deep_merge(config, part)
    return for_its_mode(plain({**config, "algo": name}))


def resolve_config_file(path: Path | None, algo: str | None = None) -> dict:
    """What a config file trains with: :func:`compose` of the file's extends chain (ValueError
    naming the file when it is for another algorithm than ``algo``)."""
    data = load_config(path) if path is not None else {}
    try:
        return compose(algo, data)
    except ValueError as err:
        raise ValueError(f"config {path} {err}") from None


class CommandArgumentParser(argparse.ArgumentParser):
    """argparse, except that a negative planar command (``--command -0.4,0,0.5``) is a value:
    argparse takes only plain negative numbers for values, anything else starting with ``-``
    for an option."""

    NEGATIVE_COMMAND = re.compile(r"^-\d*\.?\d+(e-?\d+)?,")

    def parse_known_args(self, args=None, namespace=None):
        args = sys.argv[1:] if args is None else list(args)
        return super().parse_known_args([" " + a if self.NEGATIVE_COMMAND.match(a) else a for a in args], namespace)


_EXPONENT_NUMBER = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)[eE][+-]?\d+\s*$")


def _value(text: str):
    """One YAML value, where ``2e-4`` is the number it looks like (YAML 1.1 reads it as a string)."""
    return float(text) if _EXPONENT_NUMBER.match(text) else yaml.safe_load(text)


def parse_key_values(items: list[str], what: str) -> dict:
    """``KEY=VALUE`` strings to a dict; values are YAML (``2e-4`` a number), ``a,b`` becomes the
    range tuple (a, b)."""
    out = {}
    for item in items:
        if "=" not in item:
            raise ValueError(f"{what} must be KEY=VALUE, got {item!r}")
        key, value = item.split("=", 1)
        parsed = _value(value)
        if isinstance(parsed, str) and "," in parsed:
            parsed = [_value(v) for v in parsed.split(",")]
        out[key.strip()] = tuple(parsed) if isinstance(parsed, list) else parsed
    return out


def env_kwargs(config: dict) -> dict:
    """Keyword arguments of ``QuadrupedGymEnv`` from the ``env`` section (without the time limit)."""
    env = dict(config["env"])
    env.pop("max_episode_steps", None)
    return {k: v for k, v in env.items() if v is not None and v != {}}


def make_env_fn(config: dict, rank: int, seed: int, monitor_dir: Path | None, overrides: dict | None = None,
                prefix: str = "", curriculum: bool = False, curriculum_level: int | dict | None = None):
    """A picklable factory of one monitored, time-limited env (for Dummy/SubprocVecEnv).

    Monitor files are ``<monitor_dir>/<prefix>env<rank>.monitor.csv``; a new prefix per
    training start keeps resumed runs' CSVs apart (each with its own start time). With
    ``curriculum`` and a ``curriculum:`` section in the config, the env is wrapped in
    :class:`env.curriculum.CurriculumWrapper` (starting at ``curriculum_level`` if given); on a
    grid with its own row curriculum, ``curriculum_level`` is the env's row, or with
    ``rows_per_kind`` its row per kind (a dict).
    """
    return _EnvFactory(config, rank, seed, None if monitor_dir is None else str(monitor_dir), overrides or {}, prefix,
                       curriculum and bool(config.get("curriculum")), curriculum_level)


def curriculum_config(config: dict):
    """The run's :class:`env.curriculum.CurriculumConfig`, or None without a ``curriculum:`` section."""
    section = config.get("curriculum")
    return CurriculumConfig.from_dict(section) if section else None


class _EnvFactory:
    def __init__(self, config, rank, seed, monitor_dir, overrides, prefix, curriculum, curriculum_level):
        self.config, self.rank, self.seed, self.monitor_dir, self.overrides = config, rank, seed, monitor_dir, overrides
        self.prefix = prefix
        self.curriculum, self.curriculum_level = curriculum, curriculum_level

    def __call__(self):
        kwargs = deep_merge(env_kwargs(self.config), self.overrides)
        steps = int(self.config["env"].get("max_episode_steps", 1000))
        e = gym.make(env.ENV_ID, max_episode_steps=steps, **kwargs)
        grid = kwargs.get("terrain") == "grid" and (kwargs.get("terrain_options") or {}).get("curriculum", True)
        if grid and self.curriculum_level is not None and curriculum_config(self.config) is None:
            if isinstance(self.curriculum_level, dict):
                e.unwrapped.set_kind_rows(self.curriculum_level)  # a resumed run's rows, one per kind
            else:
                e.unwrapped.set_terrain_level(int(self.curriculum_level))  # a resumed run's row
        if self.curriculum:
            e = CurriculumWrapper(e, curriculum_config(self.config), steps * e.unwrapped.config.control_dt,
                                  seed=self.seed + self.rank, level=self.curriculum_level)
        filename = None
        if self.monitor_dir is not None:
            Path(self.monitor_dir).mkdir(parents=True, exist_ok=True)
            filename = str(Path(self.monitor_dir) / f"{self.prefix}env{self.rank}")
        keywords = ("is_success",)
        if grid:
            keywords = ("is_success", "terrain_level")  # the grid's row, the env's own curriculum
        if self.curriculum:
            keywords = ("is_success", "terrain_level")
        e = Monitor(e, filename, info_keywords=keywords)
        e.reset(seed=self.seed + self.rank)
        e.action_space.seed(self.seed + self.rank)
        return e


def checkpoints(run: Path) -> list[tuple[Path, Path, int]]:
    """(model, statistics, steps) of every complete checkpoint of a run folder, oldest first."""
    rows = []
    for model in Path(run, "checkpoints").glob("model_*_steps.zip"):
        try:
            steps = int(model.stem.split("_")[1])
        except (IndexError, ValueError):
            continue
        stats = model.with_name(f"model_vecnormalize_{steps}_steps.pkl")
        if stats.is_file():
            rows.append((model, stats, steps))
    return sorted(rows, key=lambda r: r[2])


def newest_checkpoint(run: Path) -> tuple[Path, Path, int] | None:
    """(model, statistics, steps) of a run folder's newest complete checkpoint, or None."""
    rows = checkpoints(run)
    return rows[-1] if rows else None


def total_steps(run: Path) -> int:
    """The run's total env steps after its last start (``training_log.yaml``), 0 if unknown."""
    path = Path(run) / "training_log.yaml"
    history = (yaml.safe_load(path.read_text()) or []) if path.is_file() else []
    return int(history[-1]["total_steps"]) if history else 0


def check_model_files(model_path: Path, stats_path: Path) -> None:
    """RunFolderError naming the file when a model zip or its statistics pickle is truncated or
    not what SB3 writes (checked without loading the model or building an env)."""
    try:
        with zipfile.ZipFile(model_path) as archive:
            if "data" not in archive.namelist() or archive.testzip() is not None:
                raise zipfile.BadZipFile("no SB3 'data' member or a damaged member")
    except (OSError, zipfile.BadZipFile) as err:
        raise RunFolderError(f"{model_path} is not a readable SB3 model (truncated or foreign?): {err}") from None
    try:
        with open(stats_path, "rb") as f:
            stats = pickle.load(f)
    except Exception as err:  # unpickling a damaged file fails in many ways
        raise RunFolderError(f"{stats_path} is not readable VecNormalize statistics (truncated or foreign?): "
                             f"{type(err).__name__}: {err}") from None
    if not hasattr(stats, "obs_rms"):
        raise RunFolderError(f"{stats_path} holds a {type(stats).__name__}, not VecNormalize statistics")


def check_run_folder(path: Path) -> Path:
    """The run folder if it holds a config, a model and its statistics; else RunFolderError
    (naming the newest checkpoint to continue from when a killed run left only checkpoints)."""
    path = Path(path)
    if not path.is_dir():
        raise RunFolderError(f"run folder {path} does not exist")
    missing = [name for name in REQUIRED_RUN_FILES if not (path / name).is_file()]
    if missing:
        message = f"run folder {path} is incomplete: missing {', '.join(missing)}"
        checkpoint = newest_checkpoint(path) if (path / "config.yaml").is_file() else None
        if checkpoint is not None:
            message += (f" (was the training killed?); its newest checkpoint is {checkpoint[0]} at {checkpoint[2]} "
                        f"steps: continue from it with run_sb3.py --resume {path} --from-checkpoint --timesteps N")
        elif (path / "config.yaml").is_file():
            message += " and it has no checkpoint to continue from: start a new run"
        raise RunFolderError(message)
    return path


def check_run_folders(runs) -> None:
    """:func:`check_run_folder` for each of several run folders (a benchmark's ``--policy``)."""
    for run in runs:
        check_run_folder(Path(run))


def latest_run(root: Path = Path("runs")) -> Path:
    """The most recently modified complete run folder under ``root``."""
    candidates = [p for p in Path(root).glob("*") if p.is_dir() and all((p / n).is_file() for n in REQUIRED_RUN_FILES)]
    if not candidates:
        raise RunFolderError(f"no complete run folder under {root}/")
    return max(candidates, key=lambda p: (p / "model.zip").stat().st_mtime)


def read_monitor_curves(monitor_dir: Path):
    """Episodes of all Monitor CSVs sorted by wall time: (cumulative env steps, returns, lengths)."""
    rows = []
    for csv in sorted(Path(monitor_dir).glob("*.monitor.csv")):
        lines = csv.read_text().splitlines()
        if len(lines) < 2 or not lines[0].startswith("#"):
            continue
        t_start = json.loads(lines[0][1:]).get("t_start", 0.0)
        header = lines[1].split(",")
        i_r, i_l, i_t = header.index("r"), header.index("l"), header.index("t")
        for line in lines[2:]:
            parts = line.split(",")
            rows.append((t_start + float(parts[i_t]), float(parts[i_r]), int(parts[i_l])))
    rows.sort()
    if not rows:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    _, returns, lengths = map(np.array, zip(*rows))
    return np.cumsum(lengths), returns, lengths
