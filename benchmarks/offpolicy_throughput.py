"""What an off-policy update costs on this machine: env steps/s and gradient steps/s per variant.

SAC, TQC and CrossQ on the flat velocity task of ``configs/<algo>.yaml``; each variant fills
its replay buffer for ``learning_starts`` steps, then trains ``--steps`` more env steps, and
only that part is timed. The variants differ in envs, ``train_freq``, ``gradient_steps``,
batch, network widths and torch threads; the update-to-data ratio (UTD, gradient steps per
env step) is what makes them cost different. Variants run one after another in one process,
so the ratios between them are measured on the same machine state. Writes
``<out>/offpolicy_throughput.json``::

    python benchmarks/offpolicy_throughput.py --steps 3000 --out results/offpolicy
    python benchmarks/offpolicy_throughput.py --only sac-4env-utd0.25 crossq-1env-utd1
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import time
from pathlib import Path

import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from utils.config import algorithm_class, compose, make_env_fn

# name -> (algo, n_envs, hyperparameters over configs/<algo>.yaml, torch threads)
VARIANTS = {
    "sac-4env-utd0.25": ("sac", 4, {"train_freq": 4, "gradient_steps": 4}, 1),
    "sac-4env-utd0.25-2threads": ("sac", 4, {"train_freq": 4, "gradient_steps": 4}, 2),
    "sac-1env-utd1": ("sac", 1, {"train_freq": 1, "gradient_steps": 1}, 1),
    "sac-4env-utd1": ("sac", 4, {"train_freq": 1, "gradient_steps": 4}, 1),
    "sac-8env-utd0.25-b512": ("sac", 8, {"train_freq": 1, "gradient_steps": 2, "batch_size": 512}, 1),
    "sac-4env-utd0.5-128": ("sac", 4, {"train_freq": 2, "gradient_steps": 4,
                                        "policy_kwargs": {"net_arch": [128, 128]}}, 1),
    "tqc-4env-utd0.25": ("tqc", 4, {"train_freq": 4, "gradient_steps": 4}, 1),
    "crossq-4env-utd0.25": ("crossq", 4, {"train_freq": 4, "gradient_steps": 4}, 1),
    "crossq-4env-utd1-512": ("crossq", 4, {"train_freq": 1, "gradient_steps": 4,
                                           "policy_kwargs": {"net_arch": {"pi": [256, 256], "qf": [512, 512]}}}, 1),
    "crossq-1env-utd1": ("crossq", 1, {"train_freq": 1, "gradient_steps": 1}, 1),
}


class _Timer(BaseCallback):
    """Wall time and gradient steps from the first step after ``learning_starts``."""

    def __init__(self, learning_starts: int):
        super().__init__()
        self.learning_starts = learning_starts
        self.t0 = None
        self.steps0 = 0
        self.updates0 = 0

    def _on_step(self) -> bool:
        if self.t0 is None and self.num_timesteps >= self.learning_starts:
            self.t0 = time.perf_counter()
            self.steps0 = self.num_timesteps
            self.updates0 = self.model._n_updates
        return True


def measure(name: str, steps: int, learning_starts: int, seed: int) -> dict:
    algo, n_envs, hp_over, threads = VARIANTS[name]
    config = compose(algo, {"hyperparams": {**hp_over, "learning_starts": learning_starts}})
    torch.set_num_threads(threads)
    venv = VecNormalize(DummyVecEnv([make_env_fn(config, i, seed, None) for i in range(n_envs)]),
                        norm_reward=False)
    hp = dict(config["hyperparams"])
    hp.pop("policy")
    model = algorithm_class(algo)("MlpPolicy", venv, seed=seed, device="cpu", **hp)
    model.set_logger(Logger(None, []))  # no SB3 log folder left in the temp dir
    timer = _Timer(learning_starts)
    model.learn(learning_starts + steps, callback=timer)
    elapsed = time.perf_counter() - timer.t0
    env_steps = model.num_timesteps - timer.steps0
    updates = model._n_updates - timer.updates0
    venv.close()
    return {"variant": name, "algo": algo, "n_envs": n_envs, "hyperparams": hp_over, "torch_threads": threads,
            "env_steps": int(env_steps), "gradient_steps": int(updates), "seconds": round(elapsed, 2),
            "env_steps_per_s": round(env_steps / elapsed, 1), "gradient_steps_per_s": round(updates / elapsed, 1),
            "utd": round(updates / max(env_steps, 1), 3)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=3000, help="timed env steps per variant")
    parser.add_argument("--learning-starts", type=int, default=1000)
    parser.add_argument("--only", nargs="+", choices=sorted(VARIANTS), help="measure these variants only")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("results/offpolicy"))
    args = parser.parse_args()
    if args.steps < 1 or args.learning_starts < 1:
        parser.error("--steps and --learning-starts must be at least 1")
    rows = []
    for name in args.only or VARIANTS:
        row = measure(name, args.steps, args.learning_starts, args.seed)
        rows.append(row)
        print(f"{name:28s} {row['env_steps_per_s']:7.1f} env steps/s {row['gradient_steps_per_s']:7.1f} "
              f"gradient steps/s (UTD {row['utd']})", flush=True)
    base = rows[0]["env_steps_per_s"]
    for row in rows:
        row["env_steps_per_s_vs_first"] = round(row["env_steps_per_s"] / base, 3)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "offpolicy_throughput.json").write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
