"""The 2-D world's costs in both engines, as ratios to the mixed course measured in the same run.

For each engine and world (the ``mixed`` course as the reference, the default ``grid`` and
fills of ``rough`` and ``stepping_stones``): the time to build the world (the env's first
reset), the fast reset (a teleport into the built world, no rebuild) and CPG env steps/s with
the heightmap observation, zero actions. Rounds alternate between the worlds so machine noise
hits them alike; times are this process's CPU time (``time.process_time``); each row's ratio
is its steps/s over the PyBullet mixed course's in the same round (median over rounds). Run::

    python benchmarks/world_throughput.py --steps 1000 --rounds 3 --out results/world_throughput.json
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import time
from pathlib import Path

import numpy as np

from env.quadruped_gym_env import QuadrupedGymEnv

WORLDS = ("mixed", "grid", "rough", "stepping_stones")
REFERENCE = ("pybullet", "mixed")


def make_env(simulator: str, terrain: str) -> QuadrupedGymEnv:
    return QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", terrain=terrain, observation="heightmap",
                           simulator=simulator)


def build_s(env: QuadrupedGymEnv) -> float:
    start = time.process_time()
    env.reset(seed=0)
    return time.process_time() - start


def reset_ms(env: QuadrupedGymEnv, n: int) -> float:
    start = time.process_time()
    for _ in range(n):
        env.reset()
    return (time.process_time() - start) / n * 1000


def steps_per_s(env: QuadrupedGymEnv, steps: int, reset_every: int = 500) -> float:
    action = np.zeros(env.action_space.shape)
    start = time.process_time()
    for i in range(steps):
        if i % reset_every == 0:
            env.reset()
        env.step(action)
    return steps / (time.process_time() - start)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=1000, help="control steps per round and world")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--resets", type=int, default=50, help="fast resets timed per world")
    parser.add_argument("--simulators", nargs="+", default=["pybullet", "mujoco"], choices=["pybullet", "mujoco"])
    parser.add_argument("--out", type=Path, help="write the table as JSON here")
    args = parser.parse_args(argv)
    if args.steps < 1 or args.rounds < 1 or args.resets < 1:
        parser.error("--steps, --rounds and --resets must be positive")
    cases = [(sim, world) for sim in args.simulators for world in WORLDS]
    if REFERENCE not in cases:
        cases.insert(0, REFERENCE)
    envs = {case: make_env(*case) for case in cases}
    builds = {case: build_s(env) for case, env in envs.items()}
    resets = {case: reset_ms(env, args.resets) for case, env in envs.items()}
    rates = {case: [] for case in cases}
    for _ in range(args.rounds):
        for case, env in envs.items():
            rates[case].append(steps_per_s(env, args.steps))
    reference = np.array(rates[REFERENCE])
    rows = []
    print(f"{'engine':<10}{'world':<17}{'build s':>9}{'reset ms':>10}{'steps/s':>9}{'ratio':>7}")
    for case in cases:
        rate = np.array(rates[case])
        row = {"simulator": case[0], "terrain": case[1], "build_s": builds[case], "reset_ms": resets[case],
               "steps_per_s": float(np.median(rate)), "ratio_to_pybullet_mixed": float(np.median(rate / reference))}
        rows.append(row)
        print(f"{case[0]:<10}{case[1]:<17}{row['build_s']:>9.2f}{row['reset_ms']:>10.2f}{row['steps_per_s']:>9.0f}"
              f"{row['ratio_to_pybullet_mixed']:>7.2f}")
    for env in envs.values():
        env.close()
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"steps": args.steps, "rounds": args.rounds, "rows": rows}, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
