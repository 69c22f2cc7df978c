"""How high a planar-command policy swings each foot on a course, and how high it asks to.

A policy that stops at the first riser of a stair course either does not ask its feet to swing
higher (its ``clearance`` channel) or asks and the legs cannot follow. Per episode, driven along
the course at ``--vx`` with the heading held (as ``benchmarks/a1_targets.py`` drives it), this
prints per leg (FR, FL, RR, RL) the median over its swings of the highest sole above the ground
under it (the foot link's centre less its 2 cm radius, from the engine's link states, over the
world description's ground), the episode mean of the commanded swing height (policies with a
``clearance`` channel), whether it fell and how far the trunk got. ::

    python benchmarks/swing_heights.py --policy runs/a1_grid_climb --course stairs_10cm --seed 46400 --episodes 4
"""

from __future__ import annotations

import utils.reproducibility  # noqa: F401  (first: numpy's SIMD capped before numpy loads)

# isort: split

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the sibling table whose courses this one drives

import numpy as np
from terrain_targets import COURSES

from env.a1 import FOOT_RADIUS_M
from evaluation.replay import LoadedPolicy, heading_command, planar_policy, replay_config
from utils.config import RunFolderError, check_run_folder, make_env_fn

LEGS = ("FR", "FL", "RR", "RL")


def episode_swings(policy: LoadedPolicy, config: dict, seed: int) -> dict:
    """One seeded episode: per leg, the median swing apex and the mean commanded swing height (m)."""
    env = make_env_fn(config, 0, seed, None)()
    try:
        policy.check_spaces(env)
        base = env.unwrapped
        channels = base.config.action.cpg_channels()
        scale = base.config.action.channel_scales().get("clearance")
        group = channels.index("clearance") if scale is not None else None
        obs, _ = env.reset(seed=seed)
        peaks, apexes, commanded = np.zeros(4), [[] for _ in LEGS], []
        steps, done, fell = 0, False, False
        while not done:
            action = policy.act(obs)
            obs, _, terminated, truncated, info = env.step(action)
            steps += 1
            done, fell = terminated or truncated, fell or bool(info["fell"])
            if group is not None:  # the action as the env applied it (mirrored back in a mirror world)
                applied = np.clip(base.applied_action, -1.0, 1.0)[4 * group:4 * group + 4]
                commanded.append(scale[0] + scale[1] * applied)
            feet = base.feet_world()
            sole = feet[:, 2] - FOOT_RADIUS_M - base.terrain.world.height_at(feet[:, :2])
            contact = base.state.foot_contact
            for k in range(4):
                if contact[k] and peaks[k] > 0:
                    apexes[k].append(peaks[k])
                    peaks[k] = 0.0
                elif not contact[k]:
                    peaks[k] = max(peaks[k], sole[k])
        return {"seed": seed, "steps": steps, "seconds": steps * base.config.control_dt, "fell": bool(fell),
                "trunk_x_m": float(base.state.base_position[0]),
                "apex_m": [float(np.median(a)) if a else None for a in apexes],
                "commanded_m": np.mean(commanded, axis=0).tolist() if commanded else None}
    finally:
        env.close()


def _cm(values) -> str:
    return "–" if values is None else " / ".join("–" if v is None else f"{100 * v:.1f}" for v in values)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--policy", type=Path, required=True, help="a planar-command policy's run folder")
    p.add_argument("--course", choices=sorted(COURSES), default="stairs_10cm")
    p.add_argument("--vx", type=float, default=0.8, help="the forward command (m/s), the heading held at 0")
    p.add_argument("--episodes", type=int, default=4)
    p.add_argument("--seed", type=int, required=True, help="the first seed (selection or held out: say which)")
    p.add_argument("--out", type=Path, default=None, help="also write swing_heights.json here")
    args = p.parse_args(argv)
    if args.episodes < 1 or not np.isfinite(args.vx):
        p.error("--episodes must be positive and --vx finite")
    try:
        check_run_folder(args.policy)
        policy = LoadedPolicy(args.policy)
    except RunFolderError as err:
        p.error(f"--policy: {err}")
    if not planar_policy(policy.config):
        p.error(f"--policy {args.policy} takes no planar command (vx, vy, yaw rate): this drives one")
    terrain, options, seconds = COURSES[args.course]
    config = heading_command(replay_config(policy.config, terrain, dict(options), episode_seconds=seconds), args.vx)
    rows = [episode_swings(policy, config, seed) for seed in range(args.seed, args.seed + args.episodes)]
    print(f"{args.policy} on {args.course} at {args.vx} m/s; swing apex and commanded height, cm, "
          f"{' / '.join(LEGS)}")
    print("| seed | apex | commanded | fell | s | trunk x (m) |\n|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['seed']} | {_cm(r['apex_m'])} | {_cm(r['commanded_m'])} | {'yes' if r['fell'] else 'no'} | "
              f"{r['seconds']:.1f} | {r['trunk_x_m']:.2f} |")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / "swing_heights.json").write_text(json.dumps(
            {"policy": str(args.policy), "course": args.course, "vx_m_s": args.vx, "episodes": rows}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
