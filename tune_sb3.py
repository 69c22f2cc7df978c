"""Seed studies and hyperparameter searches of run_sb3.py trainings with Optuna.

    python tune_sb3.py --config configs/ppo.yaml --seeds 0 1 2 3 4 --study flat-seeds --timesteps 300000
    python tune_sb3.py --config configs/ppo.yaml --space space.yaml --study flat-lr --n-trials 20 --timesteps 300000
    python tune_sb3.py --report --study flat-lr

Every trial is an ordinary run folder ``--out/<study>/trial-<number>/`` trained by the same
code as ``run_sb3.py``; ``load_sb3.py`` replays it. The storage defaults to an SQLite file
in ``--out`` (nothing to start); start the same command on several machines with one
``--storage postgresql://...`` URL to share a study. ``--report`` prints the trials table,
writes the best trial's config (``best_config.yaml``, for ``run_sb3.py --config``), a PNG
of the objective against each searched parameter, and for a seed study the mean and 95 %
confidence interval of the objective and of the final evaluation speed.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import shlex
import sys
from pathlib import Path

import optuna
import yaml
from matplotlib.figure import Figure

from training import tuning
from training.recipes import check_hyperparams
from utils.config import compose, default_config, load_config
from utils.seeds import check_training_seed


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", type=Path, help="base training config (as run_sb3.py --config takes it)")
    p.add_argument("--algo", choices=("ppo", "sac"), default="ppo", help="defaults the config merges over")
    p.add_argument("--space", type=Path, help="YAML search space (see training/tuning.py)")
    p.add_argument("--seeds", type=int, nargs="+", help="instead of a search: the same config over these seeds")
    p.add_argument("--study", required=True, help="study name")
    p.add_argument("--storage", help="Optuna storage URL (default sqlite:///<out>/optuna.db)")
    p.add_argument("--n-trials", type=int, help="trials this worker runs (default: one per seed, or 10)")
    p.add_argument("--timesteps", type=int, default=300_000, help="env steps per trial")
    p.add_argument("--objective", choices=("return", "success"),
                   help="default: success rate for terrain configs, mean evaluation return otherwise")
    p.add_argument("--out", type=Path, default=Path("runs/tune"))
    p.add_argument("--report", action="store_true", help="print and write the study's results instead of training")
    p.add_argument("--heartbeat", type=int, default=60, help="seconds between a worker's heartbeats")
    p.add_argument("--sampler-seed", type=int,
                   help="seed of the TPE sampler (default none: several workers then suggest different trials)")
    return p


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)

    storage_url = args.storage or f"sqlite:///{(args.out / 'optuna.db').resolve()}"
    if args.report:
        return report(args, storage_url, parser)
    if (args.space is None) == (args.seeds is None):
        parser.error("give --space (a search) or --seeds (a seed study), one of them")
    if args.timesteps <= 0:
        parser.error("--timesteps must be positive")
    try:
        config = compose(None, default_config(args.algo), load_config(args.config) if args.config else {})
        config["training"].setdefault("seed", 0)
        space = tuning.load_space(args.space) if args.space else None
        if space:
            tuning.check_space(config, space)
        check_hyperparams(config["algo"], config["hyperparams"])
        for seed in args.seeds or [config["training"]["seed"]]:  # a trial's evaluations select: never on held-out seeds
            check_training_seed({**config["training"], "seed": seed})
    except ValueError as err:
        parser.error(str(err))
    eval_freq = int(config["training"]["eval_freq"])
    if args.timesteps < eval_freq:
        parser.error(f"--timesteps {args.timesteps} is below the evaluation interval training.eval_freq={eval_freq}: "
                     "no trial would be evaluated (train longer, or lower eval_freq in --config)")
    objective = args.objective or tuning.default_objective(config)
    args.out.mkdir(parents=True, exist_ok=True)
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    try:
        storage = tuning.make_storage(storage_url, args.heartbeat)
    except Exception as err:  # a bad URL, a missing driver or an unreachable server fail in many ways
        parser.error(f"cannot open the storage {storage_url}: {type(err).__name__}: {str(err).splitlines()[0]}")
    pruner = optuna.pruners.MedianPruner(n_startup_trials=3, n_warmup_steps=0)
    sampler = optuna.samplers.TPESampler(seed=args.sampler_seed)
    study = optuna.create_study(study_name=args.study, storage=storage, load_if_exists=True, direction="maximize",
                                pruner=pruner, sampler=sampler)
    study.set_user_attr("objective", objective)
    study.set_user_attr("pruner", "MedianPruner(n_startup_trials=3, n_warmup_steps=0), reported every evaluation")
    study.set_user_attr("timesteps_per_trial", args.timesteps)
    study.set_user_attr("kind", "seeds" if args.seeds else "search")
    study.set_user_attr("base_config", config)
    if args.seeds:
        done = {t.params.get(tuning.SEED_PARAM) for t in study.trials}
        for seed in args.seeds:
            if seed not in done:
                study.enqueue_trial({tuning.SEED_PARAM: seed})
    n_trials = args.n_trials or (len(args.seeds) if args.seeds else 10)
    command = shlex.join([sys.executable, *sys.argv])

    def objective_fn(trial):
        if args.seeds:
            trial.suggest_categorical(tuning.SEED_PARAM, args.seeds)
        return tuning.run_trial(trial, config, space, args.out, args.study, args.timesteps, objective, command)

    try:
        study.optimize(objective_fn, n_trials=n_trials, catch=(RuntimeError,))
    except KeyboardInterrupt:
        print("interrupted: the running trial saved its run folder", file=sys.stderr)
        return 130
    print(f"study {args.study}: {len(study.trials)} trials in {storage_url}")
    states = [t.state for t in study.trials]
    if states and all(s == optuna.trial.TrialState.FAIL for s in states):
        print(f"error: every trial of study {args.study} failed (see its run folders under {args.out})", file=sys.stderr)
        return 1
    return 0


def report(args, storage_url: str, parser) -> int:
    try:
        study = optuna.load_study(study_name=args.study, storage=tuning.make_storage(storage_url, args.heartbeat))
    except KeyError:
        parser.error(f"no study {args.study!r} in {storage_url}")
    except Exception as err:
        parser.error(f"cannot open the storage {storage_url}: {type(err).__name__}: {str(err).splitlines()[0]}")
    objective = study.user_attrs.get("objective", "return")
    print(f"study {args.study} ({study.user_attrs.get('kind', 'search')}, objective: {objective}, "
          f"pruner: {study.user_attrs.get('pruner', '?')})")
    print("| trial | state | value | parameters | steps | minutes | run folder |\n|---|---|---|---|---|---|---|")
    for t in study.trials:
        value = "" if t.value is None else f"{t.value:.3f}"
        params = ", ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in t.params.items())
        print(f"| {t.number} | {t.state.name} | {value} | {params} | {t.user_attrs.get('steps', '')} "
              f"| {t.user_attrs.get('minutes', '')} | {t.user_attrs.get('run_folder', '')} |")
    complete = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if not complete:
        print("no complete trial yet")
        return 0
    folder = args.out / args.study
    folder.mkdir(parents=True, exist_ok=True)
    best = max(complete, key=lambda t: t.value)
    best_config = tuning.apply_params(study.user_attrs.get("base_config", {}), best.params)
    (folder / "best_config.yaml").write_text(yaml.safe_dump(best_config, sort_keys=False))
    print(f"best: trial {best.number}, value {best.value:.3f}; wrote {folder}/best_config.yaml")
    if study.user_attrs.get("kind") == "seeds":
        mean, half = tuning.mean_ci95([t.value for t in complete])
        speed, speed_half = tuning.mean_ci95([t.user_attrs.get("final_speed_m_s") for t in complete])
        print(f"over {len(complete)} seeds: objective {mean:.3f} ± {half:.3f}, final evaluation speed "
              f"{speed:.3f} ± {speed_half:.3f} m/s (95 % confidence intervals)")
    searched = sorted({k for t in complete for k in t.params if k != tuning.SEED_PARAM})
    if searched:
        pruned = [t for t in study.trials if t.state == optuna.trial.TrialState.PRUNED and t.value is not None]
        plot_params(complete, searched, objective, folder / "objective.png", pruned)
        print(f"wrote {folder}/objective.png")
    return 0


def plot_params(trials, names, objective: str, path: Path, pruned=()) -> None:
    """The objective against each searched parameter: complete trials filled, pruned ones
    hollow at their last reported value."""
    fig = Figure(figsize=(4 * len(names), 3.4))
    for k, name in enumerate(names):
        ax = fig.add_subplot(1, len(names), k + 1)
        pts = [(t.params[name], t.value) for t in trials if name in t.params]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], label="complete")
        cut = [(t.params[name], t.value) for t in pruned if name in t.params]
        if cut:
            ax.scatter([p[0] for p in cut], [p[1] for p in cut], facecolors="none", edgecolors="tab:gray",
                       label="pruned (last value)")
        if any(getattr(t.distributions.get(name), "log", False) for t in trials):
            ax.set_xscale("log")  # searched on a log scale (e.g. a learning rate)
        ax.set_xlabel(name)
        if k == 0 and cut:
            ax.legend(fontsize=8)
        if k == 0:
            ax.set_ylabel(f"objective ({objective})")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


if __name__ == "__main__":
    sys.exit(main())
