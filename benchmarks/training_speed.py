"""PPO env steps/s of two training set-ups side by side in one run, each with its own process layout.

Each contender is a run folder or config (its env, ``training.n_envs``, ``training.vec`` and
``training.workers``);
``--set KEY=VALUE`` changes the second one (``env.time_step=0.002``, ``training.vec=subproc``, ...).
Both train with the first one's PPO hyperparameters, so the update's work is the same and only
the env, the physics settings, the layout and ``training.torch_threads`` (``update_threads``: torch's
threads during the update only) differ. After a warm-up iteration each, the
contenders alternate ``--rounds`` times, each round ``--iterations`` PPO iterations (rollouts of
``n_steps`` per env plus the update) timed by the wall clock (the layouts differ in how many cores
they use, so CPU time would not compare them); the ratio is the median over rounds of the second's
steps/s over the first's. Run it on a quiet machine::

    python benchmarks/training_speed.py models/terrain recipes/a1.yaml:a1_grid_robust --rounds 3 --iterations 1 \\
        --out results/training_speed.json
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import copy
import json
import time
from pathlib import Path

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import VecNormalize

from training.callbacks import UpdateThreads
from training.recipes import load_run_config
from training.run_config import NormalizeConfig, TrainingConfig
from training.trainer import vec_env
from utils.config import make_env_fn, parse_key_values


def load(spec: str) -> dict:
    config = load_run_config(spec)
    if config.get("algo", "ppo") != "ppo":
        raise ValueError(f"{spec}: the benchmark trains PPO, this config trains {config['algo']}")
    return config


def with_settings(config: dict, settings: dict) -> dict:
    """``config`` with ``section.key=value`` settings (dotted paths)."""
    out = copy.deepcopy(config)
    for dotted, value in settings.items():
        *parents, leaf = dotted.split(".")
        node = out
        for key in parents:
            node = node.setdefault(key, {})
        node[leaf] = value
    return out


def build(config: dict, hyperparams: dict, seed: int) -> PPO:
    t = TrainingConfig.from_dict(config["training"])
    venv = vec_env([make_env_fn(config, rank, seed, None) for rank in range(t.n_envs)], t)
    norm = NormalizeConfig.from_dict(config.get("normalize"))
    venv = VecNormalize(venv, norm_obs=norm.norm_obs, norm_reward=norm.norm_reward, clip_obs=norm.clip_obs,
                        gamma=hyperparams.get("gamma", 0.99))
    hp = dict(hyperparams)
    policy = hp.pop("policy", "MlpPolicy")
    model = PPO(policy, venv, seed=seed, device="cpu", verbose=0, **hp)
    model.set_logger(Logger(None, []))  # no SB3 log folder left in the temp dir
    return model


def timed_round(model: PPO, iterations: int, threads: int, update_threads: int = 0) -> float:
    """Env steps/s of ``iterations`` PPO iterations on ``threads`` torch threads (the update on
    ``update_threads`` if set)."""
    torch.set_num_threads(threads)
    callback = UpdateThreads(update_threads, threads) if update_threads and update_threads != threads else None
    steps = iterations * model.n_steps * model.n_envs
    start = time.perf_counter()
    model.learn(total_timesteps=steps, reset_num_timesteps=False, callback=callback)
    return steps / (time.perf_counter() - start)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reference", help="run folder, config or recipe stage: today's set-up")
    parser.add_argument("candidate",
                        help="run folder, config or recipe stage (recipes/a1.yaml:a1_grid): the faster set-up")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a dotted setting of the candidate's config, repeatable (env.time_step=0.002)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--iterations", type=int, default=1, help="PPO iterations per round and contender")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="write the table as JSON here")
    args = parser.parse_args(argv)
    if args.rounds < 1 or args.iterations < 1:
        parser.error("--rounds and --iterations must be positive")
    try:
        reference = load(args.reference)
        candidate = with_settings(load(args.candidate), parse_key_values(args.set, "--set"))
    except (OSError, ValueError) as err:
        parser.error(str(err))
    for config in (reference, candidate):
        dt = float(config["env"].get("time_step", 0.001)) * int(config["env"].get("action_repeat", 10))
        if abs(dt - 0.01) > 1e-9:
            parser.error(f"both contenders control at 100 Hz; one has a {dt * 1000:.0f} ms control step")
    hyperparams = reference["hyperparams"]
    models = {"reference": build(reference, hyperparams, args.seed),
              "candidate": build(candidate, hyperparams, args.seed)}
    settings = {"reference": TrainingConfig.from_dict(reference["training"]),
                "candidate": TrainingConfig.from_dict(candidate["training"])}
    threads = {name: t.torch_threads for name, t in settings.items()}
    update_threads = {name: t.update_threads or t.torch_threads for name, t in settings.items()}
    for name, model in models.items():
        timed_round(model, 1, threads[name], update_threads[name])  # warm-up: world builds, first resets, torch's first calls
    rates = {name: [] for name in models}
    for _ in range(args.rounds):
        for name, model in models.items():
            rates[name].append(timed_round(model, args.iterations, threads[name], update_threads[name]))
    ratio = float(np.median(np.array(rates["candidate"]) / np.array(rates["reference"])))
    layouts = {name: {"n_envs": model.n_envs, "vec": type(model.get_env().venv).__name__,
                      "torch_threads": threads[name], "update_threads": update_threads[name],
                      "processes": len(getattr(model.get_env().venv, "processes", [])) or 1}
               for name, model in models.items()}
    for name in models:
        print(f"{name:<10} {args.reference if name == 'reference' else args.candidate}: "
              f"{np.median(rates[name]):.0f} env steps/s (rounds: {', '.join(f'{r:.0f}' for r in rates[name])}), "
              f"{layouts[name]['n_envs']} envs in {layouts[name]['vec']} ({layouts[name]['processes']} processes), "
              f"{threads[name]} torch threads ({update_threads[name]} in the update)")
    print(f"candidate / reference: {ratio:.2f}x")
    for model in models.values():
        model.get_env().close()
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"reference": str(args.reference), "candidate": str(args.candidate),
                                        "settings": args.set, "rates": rates, "layouts": layouts, "ratio": ratio},
                                       indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
