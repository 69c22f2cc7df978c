"""CPU time of one env step of a config, in this checkout and in others, side by side.

    python benchmarks/env_step_cost.py recipes/a1.yaml:a1_grid_feet --checkout /tmp/before --rounds 3 \\
        --out results/env_step_cost.json

A code change that should make the env cheaper (or must not make it dearer) is measured here:
``--checkout`` names other copies of the project (``git worktree add /tmp/before REV``), each
stepping the same config (a run folder, a config file or a recipe stage, read in each checkout)
with the same seeded random actions (uniform in ±``--action-scale`` of the action box, resetting
on every episode end) in its own process, after ``--warmup`` unmeasured steps. The checkouts
alternate ``--rounds`` times so machine noise hits all alike, and each is timed by its process's
CPU time (``time.process_time``), so other jobs do not count; the table gives the median µs per
env step and each one's ratio to this checkout's.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve()
ROOT = HERE.parent.parent


def measure(root: Path, spec: str, steps: int, warmup: int, seed: int, action_scale: float) -> float:
    """µs of CPU per env step of ``spec``'s env in the checkout at ``root`` (this process imports it)."""
    sys.path.insert(0, str(root))
    import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

    import numpy as np

    from training.recipes import load_run_config
    from utils.config import make_env_fn

    config = load_run_config(spec)
    env = make_env_fn(config, 0, seed, None)()
    try:
        env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        low, high = env.action_space.low, env.action_space.high
        centre, half = (low + high) / 2, (high - low) / 2
        actions = centre + half * action_scale * rng.uniform(-1.0, 1.0, (warmup + steps, *low.shape))
        start = None
        for k, action in enumerate(actions):
            if k == warmup:
                start = time.process_time()
            _, _, terminated, truncated, _ = env.step(action.astype(env.action_space.dtype))
            if terminated or truncated:
                env.reset()
        return (time.process_time() - start) / steps * 1e6
    finally:
        env.close()


def _child(args) -> int:
    print(json.dumps(measure(Path(args.child), args.spec, args.steps, args.warmup, args.seed, args.action_scale)))
    return 0


def _run_in(root: Path, args) -> float:
    """One measurement in a fresh process that imports the project from ``root``, run from there."""
    command = [sys.executable, str(HERE), args.spec, "--child", str(root), "--steps", str(args.steps),
               "--warmup", str(args.warmup), "--seed", str(args.seed), "--action-scale", str(args.action_scale)]
    done = subprocess.run(command, cwd=root, capture_output=True, text=True)
    if done.returncode != 0:
        tail = "\n".join(done.stderr.strip().splitlines()[-5:])
        raise SystemExit(f"env_step_cost: the measurement in {root} failed:\n{tail}")
    return float(done.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", help="a run folder, config file or recipe stage (recipes/a1.yaml:a1_grid_feet)")
    p.add_argument("--checkout", type=Path, action="append", default=[],
                   help="another copy of the project to measure beside this one (repeatable)")
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--warmup", type=int, default=300)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--action-scale", type=float, default=0.3, help="random actions in ± this share of the box")
    p.add_argument("--out", type=Path, help="write the times as JSON here")
    p.add_argument("--child", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.child is not None:
        return _child(args)
    if args.steps < 1 or args.warmup < 0 or args.rounds < 1 or not 0 <= args.action_scale <= 1:
        p.error("--steps and --rounds must be positive, --warmup >= 0 and --action-scale in [0, 1]")
    roots = [ROOT]
    for root in (c.resolve() for c in args.checkout):
        if not (root / "env" / "quadruped_gym_env.py").is_file():
            p.error(f"--checkout {root}: not a copy of this project (no env/quadruped_gym_env.py)")
        if root in roots:
            p.error(f"--checkout {root}: measured already (this checkout is always measured)")
        roots.append(root)
    times = {str(root): [] for root in roots}
    for _ in range(args.rounds):
        for root in roots:
            times[str(root)].append(_run_in(root, args))
    medians = {root: sorted(t)[len(t) // 2] for root, t in times.items()}
    here = medians[str(ROOT)]
    print(f"{args.spec}: µs of CPU per env step, median of {args.rounds} rounds of {args.steps} steps")
    for root, t in times.items():
        print(f"  {root}: {medians[root]:.0f} (rounds {', '.join(f'{v:.0f}' for v in t)}), "
              f"{medians[root] / here:.2f}x this checkout's")
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"spec": args.spec, "steps": args.steps, "rounds": args.rounds,
                                        "seed": args.seed, "action_scale": args.action_scale,
                                        "us_per_step": times, "median_us_per_step": medians}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
