"""The open-loop baseline of the CPG action space: constant actions, no policy.

Every learned CPG policy should beat this. For a grid of constant actions (the same μ
and ω for all legs) it runs episodes (10 s, ``--duration``) on flat ground over several seeds, then
reports the fastest action that never fell and, for each commanded speed, the
constant action whose speed is closest (its tracking error). The action space is the
one of a training config (default configs/ppo.yaml) or of a run folder's config.yaml::

    python benchmarks/cpg_constant_baseline.py --seeds 3
    python benchmarks/cpg_constant_baseline.py --seeds 3 --config models/flat_nominal/config.yaml
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import itertools
import json
from pathlib import Path

import numpy as np

from env.quadruped_gym_env import QuadrupedGymEnv
from utils.config import env_kwargs, resolve_config_file


def episode(env: QuadrupedGymEnv, action: np.ndarray, seed: int, steps: int = 1000) -> tuple[float, bool]:
    env.reset(seed=seed)
    x0 = env.state.base_position[0]
    for k in range(steps):
        _, _, terminated, _, info = env.step(action)
        if terminated:
            return float((info["base_position"][0] - x0) / ((k + 1) * env.config.control_dt)), True
    return float((info["base_position"][0] - x0) / (steps * env.config.control_dt)), False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--duration", type=float, default=10.0, help="episode length (s)")
    parser.add_argument("--commands", type=float, nargs="+", default=[0.5, 1.0, 1.5, 2.0])
    parser.add_argument("--config", type=Path, help="YAML with an env section (default configs/ppo.yaml)")
    parser.add_argument("--out", type=Path, default=Path("results/cpg_constant_baseline.json"))
    args = parser.parse_args()
    try:
        config = resolve_config_file(args.config)
    except ValueError as err:
        parser.error(str(err))
    if args.seeds < 1 or not args.duration > 0:
        parser.error("--seeds must be at least 1 and --duration positive")
    kwargs = {k: v for k, v in env_kwargs(config).items() if k in ("action_options", "initial_joint_noise_rad")}
    env = QuadrupedGymEnv(motor_control_mode="CPG", task="velocity", **kwargs)
    rows = []
    for mu, omega in itertools.product(np.linspace(-1, 1, 5), np.linspace(-0.6, 1.0, 9)):
        action = np.array([mu] * 4 + [omega] * 4)
        steps = max(1, int(round(args.duration / env.config.control_dt)))
        results = [episode(env, action, seed, steps) for seed in range(args.seeds)]
        speeds = [s for s, _ in results]
        rows.append({"mu_action": float(mu), "omega_action": float(omega), "speed_mean_m_s": float(np.mean(speeds)),
                     "speed_min_m_s": float(np.min(speeds)), "falls": int(sum(f for _, f in results))})
    safe = [r for r in rows if r["falls"] == 0]
    best = max(safe, key=lambda r: r["speed_mean_m_s"]) if safe else None
    tracking = {}
    for command in args.commands:
        closest = min(safe, key=lambda r: abs(r["speed_mean_m_s"] - command)) if safe else None
        tracking[str(command)] = closest and {**closest, "error_m_s": abs(closest["speed_mean_m_s"] - command)}
    summary = {"seeds": args.seeds, "env_options": kwargs, "fastest_without_falls": best, "closest_per_command": tracking, "grid": rows}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(summary, indent=2))
    if best:
        print(f"fastest constant action without falls: mu={best['mu_action']:+.2f}, omega={best['omega_action']:+.2f} "
              f"-> {best['speed_mean_m_s']:.2f} m/s")
    for command, row in tracking.items():
        if row:
            print(f"command {command} m/s: closest constant action {row['speed_mean_m_s']:.2f} m/s "
                  f"(error {row['error_m_s']:.2f})")
    print(f"{len(safe)}/{len(rows)} constant actions never fell; wrote {args.out}")


if __name__ == "__main__":
    main()
