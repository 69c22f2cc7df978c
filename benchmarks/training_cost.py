"""How training cost grows with the action space and the algorithm: steps and minutes to walk at 0.8 m/s.

For each mode, ``--algo`` (PPO, SAC, TQC or CrossQ with the defaults of configs/<algo>.yaml,
``--config`` merged over them) trains on flat ground with a fixed 1.0 m/s command
(no ramp); every --eval-every steps the deterministic policy runs --eval-episodes 10 s
episodes and the first evaluation with mean speed >= 0.8 m/s and no fall is the goal. Writes
<out>/<mode>.json (the evaluation curve, steps and minutes to the goal) and
<out>/learning_curves.png with all modes measured so far. The final tracking error is the
goal evaluation's ``abs(speed - 1.0)``::

    python benchmarks/training_cost.py --modes CPG PD CARTESIAN_PD --budget 1000000
    python benchmarks/training_cost.py --modes CPG --config my_env.yaml --label variant
    python benchmarks/training_cost.py --algo sac --modes CPG --seed 0 --eval-every 10000 --label sac

Each trains in its config's process layout (``training.n_envs``, ``vec``, ``workers``,
``torch_threads``, ``update_threads``), so ``--config configs/robot/fast_training.yaml`` times
``models/a1``'s settings (2 ms physics, two workers, the update on both cores) on the same goal.
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch
from matplotlib.figure import Figure
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import VecNormalize

from training.callbacks import UpdateThreads
from training.run_config import TrainingConfig
from training.trainer import vec_env
from utils.config import (
    ALGOS,
    OFF_POLICY,
    algorithm_class,
    compose,
    load_config,
    make_env_fn,
)

GOAL_SPEED_M_S = 0.8
COMMAND_M_S = 1.0


class GoalEvaluation(BaseCallback):
    """Evaluate the policy every ``every`` steps; stop training once the goal is met."""

    def __init__(self, config: dict, every: int, episodes: int, seed: int):
        super().__init__()
        self.config, self.every, self.episodes, self.seed = config, every, episodes, seed
        self.curve: list[dict] = []
        self.goal: dict | None = None
        self._next = every
        self._start = time.time()
        self._env = make_env_fn(config, 0, seed, None)()

    def _on_step(self) -> bool:
        if self.num_timesteps < self._next:
            return True
        self._next += self.every
        speeds, falls = [], 0
        norm = self.model.get_vec_normalize_env()
        for k in range(self.episodes):
            obs, _ = self._env.reset(seed=self.seed + 100 + k)
            x0 = self._env.unwrapped.state.base_position[0]
            steps, info = 0, {}
            while True:
                action, _ = self.model.predict(norm.normalize_obs(obs[None])[0], deterministic=True)
                obs, _, terminated, truncated, info = self._env.step(action)
                steps += 1
                if terminated or truncated:
                    break
            falls += int(info.get("fell", False))
            speeds.append((info["base_position"][0] - x0) / (steps * self._env.unwrapped.config.control_dt))
        point = {"steps": int(self.num_timesteps), "minutes": (time.time() - self._start) / 60,
                 "speed_m_s": float(np.mean(speeds)), "falls": falls,
                 "tracking_error_m_s": float(abs(np.mean(speeds) - COMMAND_M_S))}
        self.curve.append(point)
        print(point, flush=True)
        if point["speed_m_s"] >= GOAL_SPEED_M_S and falls == 0:
            self.goal = point
            return False
        return True


def train(mode: str, budget: int, every: int, episodes: int, seed: int, n_envs: int | None, extra: dict,
          algo: str = "ppo") -> dict:
    config = compose(algo, extra, {
        "env": {"motor_control_mode": mode, "task_options": {"command_m_s": COMMAND_M_S, "command_ramp_s": 0.0}},
    })
    if n_envs:
        config["training"]["n_envs"] = int(n_envs)
    t = TrainingConfig.from_dict(config["training"])
    norm = config.get("normalize", {})
    venv = VecNormalize(vec_env([make_env_fn(config, i, seed, None) for i in range(t.n_envs)], t),
                        norm_obs=norm.get("norm_obs", True), norm_reward=norm.get("norm_reward", True),
                        gamma=config["hyperparams"]["gamma"])
    hp = dict(config["hyperparams"])
    hp.pop("policy")
    torch.set_num_threads(t.torch_threads)
    model = algorithm_class(algo)("MlpPolicy", venv, seed=seed, device="cpu", **hp)
    model.set_logger(Logger(None, []))  # no SB3 log folder left in the temp dir
    callback = GoalEvaluation(config, every, episodes, seed)
    callbacks = [callback]
    if t.update_threads and t.update_threads != t.torch_threads:
        callbacks.append(UpdateThreads(t.update_threads, t.torch_threads))
    start = time.time()
    try:
        model.learn(budget, callback=CallbackList(callbacks))
    finally:
        venv.close()
    layout = {"n_envs": t.n_envs, "vec": type(venv.venv).__name__, "workers": t.workers,
              "torch_threads": t.torch_threads, "update_threads": t.update_threads or t.torch_threads}
    return {"mode": mode, "algo": algo, "env": config["env"], "hyperparams": config["hyperparams"],
            "budget_steps": budget, "goal": callback.goal, "curve": callback.curve,
            "wall_minutes": (time.time() - start) / 60, "seed": seed, "n_envs": t.n_envs, "layout": layout}


def plot(out: Path) -> None:
    fig = Figure(figsize=(8, 4.5))
    ax = fig.add_subplot(1, 1, 1)
    for path in sorted(out.glob("*.json")):
        result = json.loads(path.read_text())
        curve = result["curve"]
        steps = np.array([p["steps"] for p in curve])
        speed = np.array([p["speed_m_s"] for p in curve])
        clean = np.array([p["falls"] == 0 for p in curve], dtype=bool)
        line = ax.plot(steps, speed, label=result.get("label", result["mode"]))[0]
        ax.plot(steps[clean], speed[clean], "o", color=line.get_color())
        ax.plot(steps[~clean], speed[~clean], "o", mfc="none", color=line.get_color())
    ax.axhline(GOAL_SPEED_M_S, color="k", ls="--", label="goal 0.8 m/s")
    ax.set_xlabel("env steps")
    ax.set_ylabel("evaluated forward speed (m/s), command 1.0")
    ax.set_title("filled: no fall in the evaluation episodes; hollow: at least one fall")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "learning_curves.png", dpi=110)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--modes", nargs="+", default=["CPG", "PD", "CARTESIAN_PD"],
                        choices=["CPG", "PD", "CARTESIAN_PD"])
    parser.add_argument("--budget", type=int, default=1_000_000, help="max env steps per mode")
    parser.add_argument("--eval-every", type=int, default=25_000)
    parser.add_argument("--eval-episodes", type=int, default=2)
    parser.add_argument("--algo", choices=ALGOS, default="ppo", help=f"off-policy: {', '.join(OFF_POLICY)}")
    parser.add_argument("--n-envs", type=int, help="default: the algorithm config's training.n_envs")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--config", type=Path, help="YAML merged over configs/<algo>.yaml (e.g. other env options)")
    parser.add_argument("--label", default="", help="variant name appended to the mode in results, e.g. coupled")
    parser.add_argument("--out", type=Path, default=Path("results/training_cost"))
    args = parser.parse_args()
    try:
        extra = load_config(args.config) if args.config else {}
    except ValueError as err:
        parser.error(str(err))
    if extra.get("algo", args.algo) != args.algo:
        parser.error(f"--config {args.config} is for {extra['algo']}, not --algo {args.algo}")
    args.out.mkdir(parents=True, exist_ok=True)
    for mode in args.modes:
        result = train(mode, args.budget, args.eval_every, args.eval_episodes, args.seed, args.n_envs, extra, args.algo)
        result["label"] = f"{mode}-{args.label}" if args.label else mode
        (args.out / f"{result['label']}.json").write_text(json.dumps(result, indent=2))
        goal = result["goal"]
        print(f"{result['label']}: " + (f"goal after {goal['steps']} steps, {goal['minutes']:.1f} min" if goal else
                             f"no goal within {args.budget} steps ({result['wall_minutes']:.1f} min)"), flush=True)
        plot(args.out)


if __name__ == "__main__":
    main()
