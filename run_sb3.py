"""Train PPO or SAC on the A1 env; every run folder holds what replay needs.

    python run_sb3.py --algo ppo --mode CPG --task velocity --timesteps 1000000 --seed 0
    python run_sb3.py --resume runs/20261213-170000-ppo-CPG --timesteps 500000 [--command 0.3 2.3]
    python run_sb3.py --recipe recipes/gaps.yaml --out runs/gaps [--from-stage gaps_stairs] [--dry-run]

Defaults come from configs/<algo>.yaml, then --config FILE, then the flags. Ctrl-C or
SIGTERM stops training and saves the model and its VecNormalize statistics first.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import datetime
import math
import shlex
import signal
import sys
from pathlib import Path

import yaml

from env.actions import MotorControlMode, check_mode_options
from env.observations import OBSERVATION_PRESETS
from env.tasks import TASK_NAMES
from env.terrain import TERRAIN_NAMES
from training import recipes
from training.recipes import check_hyperparams
from training.run_config import NormalizeConfig, TrainingConfig
from training.trainer import SpaceMismatch, carried_grid_rows, train
from utils.config import (
    ALGOS,
    RunFolderError,
    check_model_files,
    check_run_folder,
    compose,
    deep_merge,
    load_config,
    load_yaml,
    make_env_fn,
    newest_checkpoint,
    parse_key_values,
)
from utils.seeds import check_training_seed


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--algo", choices=ALGOS, help="default ppo (a resumed run keeps its own)")
    p.add_argument("--mode", type=str.upper, choices=[m.value for m in MotorControlMode], help="motor control mode")
    p.add_argument("--task", choices=TASK_NAMES)
    p.add_argument("--terrain", choices=TERRAIN_NAMES)
    p.add_argument("--terrain-option", action="append", default=[], metavar="KEY=VALUE",
                   help="terrain config field, e.g. gap_width=0.2 or gap_width=0.1,0.3 for a range")
    p.add_argument("--task-option", action="append", default=[], metavar="KEY=VALUE",
                   help="task config field, e.g. command_ramp_s=1.0 (also when resuming)")
    p.add_argument("--observation", choices=OBSERVATION_PRESETS)
    p.add_argument("--command", type=float, nargs="+", metavar="V",
                   help="velocity task: commanded speed (m/s), one value or LOW HIGH")
    p.add_argument("--timesteps", type=int, help="env steps to train (more steps when resuming)")
    p.add_argument("--n-envs", type=int, help="parallel envs")
    p.add_argument("--vec", choices=("dummy", "subproc"), help="dummy: all envs in this process")
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--out", type=Path, help="run folder (default runs/<time>-<algo>-<mode>)")
    p.add_argument("--resume", type=Path, help="continue training this run folder")
    p.add_argument("--from-checkpoint", action="store_true",
                   help="with --resume: continue from the run's newest checkpoint (e.g. after the training was "
                        "killed before it saved model.zip)")
    p.add_argument("--init-from", type=Path, metavar="RUN",
                   help="a new run that starts from RUN's model and statistics (fine-tuning, e.g. with "
                        "randomisation); its observation and action spaces must match")
    p.add_argument("--reset-log-std", nargs="*", metavar="CHANNEL=LOG_STD",
                   help="with --init-from (PPO): the action noise restarts at this config's "
                        "policy_kwargs.log_std_init instead of the source's learnt one, to explore again; "
                        "with CHANNEL=LOG_STD (clearance=-0.7) only on those CPG channels, at that log std")
    p.add_argument("--config", type=Path, help="YAML with any of: env, training, normalize, hyperparams; or "
                                               "RECIPE:STAGE (recipes/omni.yaml:omni_wide), the config that stage trains with")
    p.add_argument("--hp", action="append", default=[], metavar="KEY=VALUE", help="hyperparameter override (YAML value)")
    p.add_argument("--device", help="torch device (default cpu)")
    p.add_argument("--torch-threads", type=int, help="torch threads (default 1: fastest here)")
    p.add_argument("--update-threads", type=int,
                   help="torch threads during the update only (the envs' workers wait then; 2 on two cores)")
    p.add_argument("--eval-workers", type=int,
                   help="processes the periodic evaluation's episodes are split over (2 on two cores; 0: this one)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    r = p.add_argument_group("recipes (every stage of a shipped policy, resumable: the same command continues)")
    r.add_argument("--recipe", type=Path, help="recipes/<name>.yaml: train its stages in order into --out")
    r.add_argument("--dry-run", action="store_true",
                   help="with --recipe: print the resolved stages, each stage's spaces checked against its start's, and exit")
    r.add_argument("--resolved", nargs="?", const="all", metavar="STAGE",
                   help="with --recipe: print the full config every stage (or STAGE) trains with, as YAML, and exit "
                        "(no env is built: --dry-run checks the spaces)")
    r.add_argument("--budget-scale", type=float, default=1.0, metavar="F",
                   help="with --recipe: multiply every stage's steps (and its selection episodes) by F, e.g. "
                        "0.001 for a smoke test")
    r.add_argument("--from-stage", metavar="NAME",
                   help="with --recipe: start at this stage, from the shipped model of the stage before it")
    return p


RECIPE_EXCLUSIVE = ("algo", "mode", "task", "terrain", "observation", "command", "timesteps", "n_envs", "vec",
                    "seed", "resume", "init_from", "config", "device", "torch_threads", "update_threads",
                    "eval_workers")


def run_recipe(args, parser) -> int:
    """``--recipe``: resolve and check every stage (exit 2 on bad input), then train them."""
    given = [f"--{k.replace('_', '-')}" for k in RECIPE_EXCLUSIVE if getattr(args, k) not in (None, False)]
    given += [f"--{k.replace('_', '-')}" for k in ("terrain_option", "task_option", "hp") if getattr(args, k)]
    if given or args.from_checkpoint or args.reset_log_std is not None:
        parser.error(f"--recipe sets every stage itself; {', '.join(given) or '--from-checkpoint/--reset-log-std'} "
                     "cannot be combined with it (edit the recipe, or run the stage's config directly)")
    if args.out is None and not args.dry_run and args.resolved is None:
        parser.error("--recipe needs --out DIR (the same DIR continues an interrupted recipe)")
    try:
        plan = recipes.plan(recipes.load_recipe(args.recipe), args.out or Path("runs") / args.recipe.stem,
                            args.budget_scale, args.from_stage, check_spaces=args.resolved is None)
    except (recipes.RecipeError, ValueError, TypeError) as err:
        parser.error(str(err))
    if args.resolved is not None:
        stages = plan.resolved()
        if args.resolved != "all":
            names = [stage["name"] for stage in stages]
            if args.resolved not in names:
                parser.error(f"--resolved {args.resolved!r} is not a planned stage; stages: {', '.join(names)}")
            stages = [stages[names.index(args.resolved)]]
        print(yaml.safe_dump(stages, sort_keys=True, default_flow_style=False), end="")
        return 0
    print(plan.describe())
    if args.dry_run:
        return 0
    # Ctrl-C, kill -INT and kill -TERM stop a recipe between trainings too (in a selection or a
    # distillation): a job started with ``nohup ... &`` inherits an ignored SIGINT, and the
    # trainer hands back whatever handler it found when a training ends.
    previous = {sig: signal.signal(sig, _interrupt) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        final = recipes.run(plan, command_line=shlex.join([sys.executable, *sys.argv]), progress=not args.no_progress)
    except KeyboardInterrupt as err:
        print(f"interrupted: {err or 'the same command continues the recipe'}", file=sys.stderr)
        return 130
    except recipes.RecipeError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    print(f"recipe {plan.recipe.name} finished: {final} (lineage in {plan.out / 'lineage.json'})")
    return 0


def _interrupt(signum, frame):
    raise KeyboardInterrupt(f"recipe stopped by signal {signal.Signals(signum).name}; the same command continues it")


def key_values(items: list[str], what: str, parser) -> dict:
    try:
        return parse_key_values(items, what)
    except ValueError as err:
        parser.error(str(err))


def cli_overrides(args, parser) -> dict:
    env, training = {}, {}
    if args.mode:
        env["motor_control_mode"] = args.mode
    for key in ("task", "terrain", "observation"):
        if getattr(args, key):
            env[key] = getattr(args, key)
    if args.terrain_option:
        env["terrain_options"] = key_values(args.terrain_option, "--terrain-option", parser)
    if args.task_option:
        env["task_options"] = key_values(args.task_option, "--task-option", parser)
    if args.command:
        if len(args.command) > 2:
            parser.error("--command takes one speed or LOW HIGH")
        env.setdefault("task_options", {})["command_m_s"] = (
            args.command[0] if len(args.command) == 1 else list(args.command))
    for key, name in (("timesteps", "timesteps"), ("n_envs", "n_envs"), ("vec", "vec"), ("seed", "seed"),
                      ("device", "device"), ("torch_threads", "torch_threads"), ("update_threads", "update_threads"),
                      ("eval_workers", "eval_workers")):
        if getattr(args, key) is not None:
            training[name] = getattr(args, key)
    out = {"env": env, "training": training}
    if args.hp:
        out["hyperparams"] = key_values(args.hp, "--hp", parser)
    return out


def resolve(args, parser) -> tuple[dict, Path, bool]:
    """(config, run folder, resuming) or exit 2 with a clear message, before anything is written."""
    overrides = cli_overrides(args, parser)
    if args.from_checkpoint and not args.resume:
        parser.error("--from-checkpoint goes with --resume RUN")
    if args.init_from and args.resume:
        parser.error("--init-from starts a new run; --resume continues one: use one of them")
    if args.resume:
        run = args.resume
        try:
            if args.from_checkpoint:
                checkpoint = newest_checkpoint(run) if (run / "config.yaml").is_file() else None
                if checkpoint is None:
                    raise RunFolderError(f"--from-checkpoint: {run} needs a config.yaml and a checkpoint (model + "
                                         "statistics) in checkpoints/")
                files = checkpoint[:2]
            else:
                check_run_folder(run)
                files = (run / "model.zip", run / "vecnormalize.pkl")
        except RunFolderError as err:
            parser.error(str(err))
        saved = load_yaml(run / "config.yaml")
        if args.algo and args.algo != saved["algo"]:
            parser.error(f"--resume {run} was trained with {saved['algo']}, not {args.algo}")
        for key in ("motor_control_mode", "observation", "task", "terrain"):
            wanted = overrides["env"].get(key)
            if wanted is not None and str(wanted) != str(saved["env"].get(key)):
                parser.error(
                    f"--resume {run} was trained with {key}={saved['env'].get(key)}, not {wanted}: "
                    "its observation/action space would not match"
                )
        # The spaces stay; the command range and terrain options may change (e.g. to widen a curriculum).
        env_changes = {k: v for k, v in overrides["env"].items() if k in ("task_options", "terrain_options")}
        config = deep_merge(saved, {"env": env_changes, "training": overrides["training"],
                                    "hyperparams": overrides.get("hyperparams", {})})
        if "timesteps" not in overrides["training"]:
            parser.error("--resume needs --timesteps (how many more env steps to train)")
        try:
            check_hyperparams(config["algo"], config["hyperparams"])
        except ValueError as err:
            parser.error(f"invalid --hp: {err}")
        try:
            check_model_files(*files)
        except RunFolderError as err:
            parser.error(str(err))
        _validate(config, parser)  # what this start changes (--n-envs, --update-threads, --eval-workers, options)
        return config, run, True
    algo = args.algo or "ppo"
    given = {}
    if args.config:
        try:
            given = (recipes.stage_config_of(args.config) if recipes.is_stage_spec(args.config)
                     else load_config(args.config))
        except ValueError as err:
            parser.error(str(err))
    try:
        config = compose(algo, given, overrides)
    except ValueError as err:
        parser.error(f"--config {args.config} {err}")
    config["training"].setdefault("seed", 0)
    resetting = args.reset_log_std is not None
    if resetting and not args.init_from:
        parser.error("--reset-log-std goes with --init-from")
    if resetting and algo != "ppo":
        parser.error("--reset-log-std: only PPO has a state-independent action noise to reset")
    if args.init_from:
        config["training"]["init_from"] = _init_source(args.init_from, algo, parser)
        if args.reset_log_std:
            config["training"]["init_from"]["log_std_init"] = _channel_log_stds(args.reset_log_std, parser)
        elif resetting:
            log_std = config["hyperparams"].get("policy_kwargs", {}).get("log_std_init")
            if log_std is None:
                parser.error("--reset-log-std needs hyperparams.policy_kwargs.log_std_init in the config")
            config["training"]["init_from"]["log_std_init"] = float(log_std)
    if args.out:
        out = args.out
        if out.exists() and any(out.iterdir()):
            parser.error(f"--out {out} exists and is not empty: nothing is overwritten (use --resume to continue)")
    else:
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        out = Path("runs") / f"{stamp}-{algo}-{config['env']['motor_control_mode']}"
    _validate(config, parser)
    if config["training"].get("carry_grid_rows"):
        try:
            carried_grid_rows(config, TrainingConfig.from_dict(config["training"]), 1)
        except ValueError as err:
            parser.error(str(err))
    return config, out, False


def _channel_log_stds(items: list[str], parser) -> dict:
    """``--reset-log-std CHANNEL=LOG_STD ...`` as {channel: log std} (exit 2 on a malformed item)."""
    try:
        values = parse_key_values(items, "--reset-log-std")
    except ValueError as err:
        parser.error(str(err))
    for name, value in values.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            parser.error(f"--reset-log-std {name}={value!r}: the log std must be a finite number")
    return {name: float(value) for name, value in values.items()}


def _init_source(run: Path, algo: str, parser) -> dict:
    """What ``--init-from RUN`` starts from: its files and how many steps made them."""
    try:
        check_run_folder(run)
        check_model_files(run / "model.zip", run / "vecnormalize.pkl")
    except RunFolderError as err:
        parser.error(f"--init-from: {err}")
    saved = load_yaml(run / "config.yaml")
    if saved.get("algo") != algo:
        parser.error(f"--init-from {run} was trained with {saved.get('algo')}, not {algo}")
    log_path = run / "training_log.yaml"
    history = (yaml.safe_load(log_path.read_text()) or []) if log_path.is_file() else []
    steps = int(history[-1]["total_steps"]) if history else None
    return {"run": str(run), "total_steps": steps}


def _validate(config: dict, parser) -> None:
    """Check the config's sections, then build one env from it, so bad settings fail before
    training starts."""
    try:
        check_mode_options(config["env"].get("motor_control_mode", "CPG"), config["env"].get("action_options"))
        TrainingConfig.from_dict(config["training"])
        NormalizeConfig.from_dict(config.get("normalize"))
        check_training_seed(config["training"])
    except ValueError as err:
        parser.error(str(err))
    try:
        check_hyperparams(config["algo"], config["hyperparams"])
    except ValueError as err:
        parser.error(f"invalid --hp or hyperparams: {err}")
    try:
        make_env_fn(config, 0, 0, None, curriculum=True)().close()
    except (ValueError, TypeError) as err:
        parser.error(f"invalid env or curriculum settings: {err}")


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.recipe is not None:
        return run_recipe(args, parser)
    if args.dry_run or args.resolved or args.from_stage or args.budget_scale != 1.0:
        parser.error("--dry-run, --resolved, --from-stage and --budget-scale go with --recipe")
    config, run, resuming = resolve(args, parser)

    try:
        result = train(config, run, resuming, command_line=shlex.join([sys.executable, *sys.argv]),
                       from_checkpoint=args.from_checkpoint, progress=not args.no_progress)
    except SpaceMismatch as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if result.status == "interrupted":
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # more Ctrl-Cs while it exits: nothing left to stop
    print(f"{result.status}: {result.steps} steps in {result.minutes:.1f} min ({result.steps_per_s:.0f} steps/s), "
          f"total {result.total_steps}; saved {run}/model.zip and vecnormalize.pkl")
    return 0


if __name__ == "__main__":
    sys.exit(main())
