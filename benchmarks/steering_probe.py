"""Which steered gaits stand without a policy: constant actions under the steering prior.

For each planar command (backwards, sideways, turning on the spot, two mixed ones) and each
cell of a grid of constant actions (the same μ and cycle rate on every leg, no step-direction
correction) it runs a short episode per seed in a planar-command config's env and counts the
cells that stood on every seed, with the mean body-frame velocity (vx, vy, ω) of those that
did. A policy trained on a gait starts from what this shows: a command no constant action
survives is one PPO has to find a gait for, not only a speed. ::

    python benchmarks/steering_probe.py --config recipes/omni.yaml:omni_wide recipes/omni.yaml:omni_feedback
    python benchmarks/steering_probe.py --config recipes/omni.yaml:omni_feedback --seeds 3 4 --out results/probe
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
from pathlib import Path

import numpy as np

from env.quadruped_gym_env import QuadrupedGymEnv
from training.recipes import resolved_config
from utils.config import env_kwargs

COMMANDS = {"back": (-0.5, 0.0, 0.0), "left": (0.0, 0.5, 0.0), "right": (0.0, -0.5, 0.0),
            "turn_left": (0.0, 0.0, 1.0), "turn_right": (0.0, 0.0, -1.0), "back_left_turn": (-0.3, 0.2, -0.5),
            "forward_left": (0.5, 0.3, 0.0)}


def constant_action(env: QuadrupedGymEnv, mu: float, hz: float) -> np.ndarray:
    """The modulate action with amplitude ``mu`` and cycle rate ``hz`` on every leg, 0 elsewhere."""
    cfg = env.config.action
    (mu_lo, mu_hi), (om_lo, om_hi) = cfg.mu_range, cfg.omega_range_rad_s
    action = np.zeros(env.action_space.shape)
    action[:4] = (mu - 0.5 * (mu_lo + mu_hi)) / (0.5 * (mu_hi - mu_lo))
    action[4:8] = (2 * np.pi * hz - 0.5 * (om_lo + om_hi)) / (0.5 * (om_hi - om_lo))
    if np.abs(action).max() > 1:
        raise ValueError(f"mu {mu} / {hz} Hz is outside this config's action range")
    return action


def probe(config: dict, seeds: list[int], mus: list[float], rates_hz: list[float], duration_s: float,
          settle_s: float) -> dict:
    kwargs = env_kwargs(config)
    kwargs["task_options"] = dict(kwargs["task_options"], command_resample_s=None)
    env = QuadrupedGymEnv(**kwargs)
    if not env.config.task.planar or env.config.action.cpg_action != "modulate":
        env.close()
        raise SystemExit("the probe needs a planar-command config with the modulate CPG action")
    steps, settle = int(round(duration_s / env.config.control_dt)), int(round(settle_s / env.config.control_dt))
    table = {}
    try:
        for name, command in COMMANDS.items():
            stood, velocities = 0, []
            for mu in mus:
                for hz in rates_hz:
                    action, survived, moved = constant_action(env, mu, hz), True, []
                    for seed in seeds:
                        env.reset(seed=seed, options={"command": command})
                        for k in range(steps):
                            _, _, fell, _, _ = env.step(action)
                            if fell:
                                survived = False
                                break
                            if k >= settle:
                                moved.append([*env.state.base_linear_velocity_body[:2],
                                              env.state.base_angular_velocity_body[2]])
                        if not survived:
                            break
                    if survived:
                        stood += 1
                        velocities.append(np.mean(moved, axis=0))
            table[name] = {"command": list(command), "stood": stood, "cells": len(mus) * len(rates_hz),
                           "mean_velocity": None if not velocities else np.round(np.mean(velocities, 0), 3).tolist()}
    finally:
        env.close()
    return table


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", nargs="+", required=True, help="planar-command configs, run folders' config.yaml or RECIPE:STAGE")
    parser.add_argument("--seeds", type=int, nargs="+", default=[3, 4])
    parser.add_argument("--mu", type=float, nargs="+", default=[1.0, 1.5, 2.0])
    parser.add_argument("--rate-hz", type=float, nargs="+", default=[2.0, 3.0, 4.0])
    parser.add_argument("--duration", type=float, default=4.0, help="episode length (s)")
    parser.add_argument("--settle", type=float, default=1.0, help="seconds before the velocity is averaged")
    parser.add_argument("--out", type=Path, help="folder for probe.json")
    args = parser.parse_args()
    results = {}
    for name in args.config:
        table = probe(resolved_config(name), args.seeds, args.mu, args.rate_hz, args.duration, args.settle)
        results[str(name)] = table
        total = sum(row["stood"] for row in table.values())
        cells = sum(row["cells"] for row in table.values())
        print(f"{name}: {total} of {cells} cells stood on seeds {args.seeds}")
        for row_name, row in table.items():
            print(f"  {row_name:15s} {tuple(row['command'])}: {row['stood']}/{row['cells']}, mean (vx, vy, wz) "
                  f"{row['mean_velocity']}")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "probe.json").write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
