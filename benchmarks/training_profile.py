"""Where one PPO iteration's time goes: physics, PD loop, CPG planner, observations (heightmap rays),
rewards, state reads, policy forward, VecNormalize and the PPO update, as shares of one run.

A run folder's config (or a training config file) gives the env, ``training.n_envs`` and PPO's
hyperparameters; ``--terrain`` swaps the terrain (``grid`` for the tile world, its default
options). The script builds that ``DummyVecEnv`` of ``n_envs`` envs under ``VecNormalize``, runs
one unmeasured iteration, then ``--iterations`` measured ones (each ``n_steps × n_envs`` env
steps and one ``model.train()``), with timers wrapped around the pieces. Shares are of the
measured wall time; "other" is what no timer covers (SB3's rollout buffer, Gymnasium's wrappers,
the env's own bookkeeping). The timers cost about 1 µs a call, so the smallest shares are a
little high. Run::

    python benchmarks/training_profile.py --run models/terrain --iterations 2
    python benchmarks/training_profile.py --run models/terrain --terrain grid --iterations 2
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import time
from collections import defaultdict
from contextlib import contextmanager
from pathlib import Path

import pybullet as pb
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from env.mujoco_robot import MujocoQuadruped
from env.quadruped_gym_env import QuadrupedGymEnv
from env.robot import Quadruped
from env.tasks import Task
from training.recipes import load_run_config
from training.run_config import TrainingConfig
from utils.config import make_env_fn

try:
    import mujoco
except ImportError:  # the optional extra: PyBullet configs profile without it
    mujoco = None

PIECES = ("physics", "pd_loop", "cpg_planner", "state_read", "observation", "heightmap_rays", "rewards_task",
          "policy_forward", "vecnormalize", "ppo_update", "other")
"""The rows of the table, in order (``heightmap_rays`` is part of ``observation``; shown apart)."""


class Timers:
    """Accumulated wall time per piece; nested pieces are subtracted from the piece around them."""

    def __init__(self):
        self.total = defaultdict(float)
        self._stack: list[list] = []

    @contextmanager
    def time(self, name: str):
        start = time.perf_counter()
        self._stack.append([name, 0.0])
        try:
            yield
        finally:
            _, inner = self._stack.pop()
            spent = time.perf_counter() - start
            self.total[name] += spent - inner
            if self._stack:
                self._stack[-1][1] += spent

    def wrap(self, owner, attribute: str, name: str) -> None:
        original = getattr(owner, attribute)

        def timed(*args, **kwargs):
            with self.time(name):
                return original(*args, **kwargs)

        setattr(owner, attribute, timed)


def instrument(timers: Timers, model: PPO, venv: VecNormalize) -> None:
    """Timers around the engine's step, the PD loops, the planner, the state read, the observation and
    its ray casts, the task, the policy's forward pass, VecNormalize and the update (on the classes, so
    robots and tasks rebuilt with a new world are timed too)."""
    timers.wrap(pb, "stepSimulation", "physics")
    if mujoco is not None:
        timers.wrap(mujoco, "mj_step", "physics")
    for cls in (Quadruped, MujocoQuadruped):
        timers.wrap(cls, "run_joint_pd", "pd_loop")
        timers.wrap(cls, "run_cartesian_pd", "pd_loop")
        timers.wrap(cls, "read_state", "state_read")
    timers.wrap(QuadrupedGymEnv, "_plan", "cpg_planner")
    timers.wrap(QuadrupedGymEnv, "_observation", "observation")
    timers.wrap(QuadrupedGymEnv, "_ground_heights", "heightmap_rays")
    timers.wrap(QuadrupedGymEnv, "_task_inputs", "rewards_task")
    timers.wrap(Task, "step", "rewards_task")
    timers.wrap(model.policy, "forward", "policy_forward")
    timers.wrap(model.policy, "predict_values", "policy_forward")
    for attribute in ("normalize_obs", "normalize_reward", "_update_reward"):
        timers.wrap(venv, attribute, "vecnormalize")
    timers.wrap(venv.obs_rms, "update", "vecnormalize")
    timers.wrap(model, "train", "ppo_update")


def build(config: dict, seed: int) -> tuple[PPO, VecNormalize]:
    n_envs = TrainingConfig.from_dict(config["training"]).n_envs
    venv = DummyVecEnv([make_env_fn(config, rank, seed, None) for rank in range(n_envs)])
    norm = config.get("normalize", {})
    hp = dict(config["hyperparams"])
    venv = VecNormalize(venv, norm_obs=norm.get("norm_obs", True), norm_reward=norm.get("norm_reward", True),
                        clip_obs=norm.get("clip_obs", 10.0), gamma=hp.get("gamma", 0.99))
    policy = hp.pop("policy", "MlpPolicy")
    model = PPO(policy, venv, seed=seed, device="cpu", verbose=0, **hp)
    model.set_logger(Logger(None, []))  # no SB3 log folder left in the temp dir
    return model, venv


def iterate(model: PPO, iterations: int) -> None:
    """``iterations`` PPO iterations: one rollout of ``n_steps`` per env, then one update."""
    model.learn(total_timesteps=iterations * model.n_steps * model.n_envs, reset_num_timesteps=False)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--run", required=True,
                        help="a run folder (its config.yaml), a config file or a recipe stage "
                             "(recipes/a1.yaml:a1_grid)")
    parser.add_argument("--terrain", help="replace the terrain (e.g. grid), its options reset")
    parser.add_argument("--simulator", choices=["pybullet", "mujoco"], help="replace the physics engine")
    parser.add_argument("--iterations", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, help="write the table as JSON here")
    args = parser.parse_args(argv)
    if args.iterations < 1:
        parser.error("--iterations must be positive")
    try:
        config = load_run_config(args.run)
    except (OSError, ValueError) as err:
        parser.error(f"--run: {err}")
    if config.get("algo", "ppo") != "ppo":
        parser.error(f"--run: the profile is of PPO, this config trains {config['algo']}")
    if args.terrain:
        config["env"]["terrain"], config["env"]["terrain_options"] = args.terrain, {}
    if args.simulator:
        config["env"]["simulator"] = args.simulator
    torch.set_num_threads(TrainingConfig.from_dict(config["training"]).torch_threads)
    model, venv = build(config, args.seed)
    iterate(model, 1)  # warm-up: first resets, world builds, torch's first calls
    timers = Timers()
    instrument(timers, model, venv)
    start = time.perf_counter()
    with timers.time("other"):
        iterate(model, args.iterations)
    wall = time.perf_counter() - start
    steps = args.iterations * model.n_steps * model.n_envs
    shares = {piece: timers.total.get(piece, 0.0) / wall for piece in PIECES}
    print(f"{args.run} on {config['env'].get('terrain', 'flat')} ({config['env'].get('simulator', 'pybullet')}): {steps} env steps in {wall:.1f} s "
          f"({steps / wall:.0f} steps/s with the update), n_envs {model.n_envs}, n_steps {model.n_steps}")
    for piece in PIECES:
        print(f"  {piece:<16}{100 * shares[piece]:6.1f} %")
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"config": str(args.run), "terrain": config["env"].get("terrain"),
                                        "simulator": config["env"].get("simulator", "pybullet"), "steps": steps,
                                        "wall_s": wall, "shares": shares}, indent=2))
    venv.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
