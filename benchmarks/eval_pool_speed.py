"""The periodic evaluation's wall time in the main process against an evaluation pool, side by side.

    python benchmarks/eval_pool_speed.py --run runs/a1_grid_feet --workers 2 --rounds 3 --out results/eval_pool.json

Plays a run's periodic evaluation (its ``eval_episodes`` seeds from ``training.seed + 10000``,
deterministic actions, the run's statistics) alternately in this process, as
:class:`training.callbacks.PeriodicEvaluation` does by default, and split over an
:class:`training.eval_pool.EvalPool` of ``--workers`` processes (``training.eval_workers``),
and prints the wall times and their ratio (median over rounds). Run it on a quiet machine.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from evaluation.rollouts import policy_episode
from training.eval_pool import EvalPool, observation_statistics
from training.run_config import TrainingConfig
from utils.config import (
    RunFolderError,
    check_run_folder,
    deep_merge,
    load_yaml,
    make_env_fn,
)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--run", type=Path, required=True, help="a PPO run folder (model, statistics, config)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--out", type=Path, help="write the times as JSON here")
    args = p.parse_args(argv)
    if args.workers < 2 or args.rounds < 1:
        p.error("--workers must be 2 or more and --rounds positive")
    try:
        check_run_folder(args.run)
    except RunFolderError as err:
        p.error(str(err))
    config = load_yaml(args.run / "config.yaml")
    t = TrainingConfig.from_dict(config["training"])
    torch.set_num_threads(1)
    factory = make_env_fn(deep_merge(config, {"env": t.eval_env}), 0, t.seed + 10_000, None)
    env, model = factory(), PPO.load(str(args.run / "model.zip"), device="cpu")
    norm = VecNormalize.load(str(args.run / "vecnormalize.pkl"), DummyVecEnv([factory]))
    seeds = [t.seed + 10_000 + k for k in range(t.eval_episodes)]
    pool = EvalPool(factory, args.workers)
    try:
        def act(obs):
            return model.predict(norm.normalize_obs(obs[None, :])[0], deterministic=True)[0]

        pool.episodes(model.policy, observation_statistics(norm), seeds[:args.workers])  # the workers' first calls
        times = {"main_process": [], "pool": []}
        steps = {"main_process": [], "pool": []}
        for _ in range(args.rounds):
            start = time.perf_counter()
            alone = [policy_episode(env, act, seed, record=False) for seed in seeds]
            times["main_process"].append(time.perf_counter() - start)
            start = time.perf_counter()
            pooled = pool.episodes(model.policy, observation_statistics(norm), seeds)
            times["pool"].append(time.perf_counter() - start)
            steps["main_process"].append(int(sum(o["length"] for o in alone)))
            steps["pool"].append(int(sum(o["length"] for o in pooled)))
    finally:
        pool.close()
        env.close()
        norm.close()
    # Episodes end at different steps (falls), so compare the time per env step.
    rates = {k: [s / w for s, w in zip(steps[k], times[k], strict=True)] for k in times}
    ratio = float(np.median(np.array(rates["pool"]) / np.array(rates["main_process"])))
    print(f"{len(seeds)} episodes: main process {np.median(times['main_process']):.1f} s "
          f"({', '.join(f'{v:.0f}' for v in rates['main_process'])} env steps/s), pool of {args.workers} "
          f"{np.median(times['pool']):.1f} s ({', '.join(f'{v:.0f}' for v in rates['pool'])} env steps/s): {ratio:.2f}x")
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"run": str(args.run), "workers": args.workers, "seeds": seeds,
                                        "seconds": times, "env_steps": steps, "env_steps_per_s": rates,
                                        "ratio": ratio}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
